// The canonical layout of a Zebedee file (docs/fmt.md): the AST walked in
// source order, each token handed to the Printer with its canonical spelling
// and spacing.
#pragma once

#include <string>
#include <string_view>

#include "frontend/ast/ast.h"

namespace zebc::format {

// `file` must have been parsed from `source` without syntax errors. Throws
// LayoutMismatch (printer.h) if the tree and the text disagree.
std::string lay_out(const ast::File& file, std::string_view source);

}  // namespace zebc::format
