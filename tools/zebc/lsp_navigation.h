// Going from a name to where it is declared and used:
//   textDocument/definition  a macro (defined in the document, a USEd file
//                            or the stdlib), a DEP, an alias, a variable;
//                            on a USE path, the file it reaches;
//   textDocument/references  a macro's calls in every loaded file; a DEP's,
//                            alias' or variable's uses in the document; a
//                            site's or bone's uses in the document;
//   textDocument/rename      an alias, a DEP or a variable (a macro
//                            parameter, a `For` variable) of the document,
//                            every use with it, as resolved by scope
//                            (lsp_occurrences.h); prepareRename says which.
// Macros are not renamed: their calls may be in files the editor has not
// opened (the stdlib's).
#pragma once

#include "tools/zebc/lsp_index.h"

namespace zebc::lsp {

json definition(SyntaxIndex& index, Position at);
json references(SyntaxIndex& index, Position at, bool include_declaration);
json prepare_rename(SyntaxIndex& index, Position at);
// Throws RequestError when the name under `at` cannot be renamed or
// `new_name` is not a valid one.
json rename(SyntaxIndex& index, Position at, const std::string& new_name);

}  // namespace zebc::lsp
