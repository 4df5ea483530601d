// Every name written in one file, with the scope it is in, and how a use
// resolves to its declaration: what hover, definition, references and
// rename are built on. The scopes follow semantic analysis' frames
// (ir/sema/lowerer.h): the file; a SEQUENCE (its DEPs and aliases), each
// section of a key posture, a transition, a `For` body (its variable); a
// MACRO (its parameters and aliases) is a barrier that no outer name
// crosses (hygiene). An alias or a variable is the last declaration of its
// name before the use in the innermost scope that has one; a `[dep]` the
// DEP of its sequence. Macros are global (a name defined in any loaded
// file): SyntaxIndex resolves them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frontend/ast/ast.h"

namespace zebc::lsp {

enum class SymbolKind { Site, Bone, Macro, Dep, Alias, Variable, Use };

struct Occurrence {
  SymbolKind kind = SymbolKind::Site;
  std::string name;  // without its sigil
  // The name as written: `@PA`, `palm` (after DIR!), `#wrench` (a call),
  // `wrench` (after MACRO), `loc` (in `[loc]` or after DEP), `top`, `$h`,
  // a USE's string with its quotes.
  SourceRange range;
  bool declaration = false;
  std::uint32_t scope = 0;  // where it is written; a declaration, where it declares
};

struct Scope {
  std::uint32_t parent = 0;
  bool barrier = false;  // a macro body
};

class Occurrences {
 public:
  explicit Occurrences(const ast::File& file);

  // The occurrence under `offset` (a cursor just after a name counts).
  const Occurrence* at(std::uint32_t offset) const;
  // The declaration `o` refers to (`o` itself when it is one); nullptr when
  // it resolves to nothing here (a direction, a size, a hand; macros, sites
  // and bones are not declared in a file).
  const Occurrence* declaration_of(const Occurrence& o) const;
  // `decl` and every occurrence that resolves to it, in source order.
  std::vector<const Occurrence*> references_to(const Occurrence& decl) const;
  const std::vector<Occurrence>& all() const { return all_; }

 private:
  friend class OccurrenceWalker;
  std::vector<Scope> scopes_{Scope{}};
  std::vector<Occurrence> all_;
};

}  // namespace zebc::lsp
