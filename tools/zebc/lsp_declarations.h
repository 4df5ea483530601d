// Finding the tree node behind a name: the DEP, alias, `For` or macro
// parameter a declaration occurrence stands for, the SEQUENCE or MACRO
// around an offset, and the file a `USE` path reaches (resolved as the
// loader resolves it: beside the using file, then in the stdlib).
#pragma once

#include <optional>
#include <string>

#include "frontend/ast/ast.h"

namespace zebc::lsp {

const ast::Sequence* sequence_at(const ast::File& file, std::uint32_t offset);
const ast::Macro* macro_at(const ast::File& file, std::uint32_t offset);
const ast::Dep* dep_named_at(const ast::File& file, SourceRange name);
// The statement declaring the alias whose name is at `name`.
const ast::Stmt* alias_named_at(const ast::File& file, SourceRange name);
// The `For` whose variable is at `var`.
const ast::Stmt* for_declaring(const ast::File& file, SourceRange var);
const ast::Use* use_at(const ast::File& file, std::uint32_t offset);

std::optional<std::string> resolve_use(const std::string& using_path, const std::string& stdlib_dir,
                                       const std::string& use_path);

}  // namespace zebc::lsp
