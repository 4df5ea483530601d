// textDocument/completion and textDocument/signatureHelp, read from the
// text before the cursor (which is mid-edit and seldom parses):
//   after `@`                 the sites of the vocabulary;
//   after `#`                 the macros of the document, its USEd files and
//                             the stdlib (signature and comment);
//   after `DIR!`, `NRM!`, `!` the bones;
//   after `[`                 the DEPs of the sequence;
//   after `$`                 the parameters and `For` variables in reach;
//   elsewhere                 the keywords, directions, sizes and hands, and
//                             the aliases of the sequence or macro.
// Nothing inside a comment. Each item replaces the partial name typed so
// far (a textEdit). Signature help: inside a `#macro(...)` call's
// parentheses, its parameters, the one the cursor is in active.
#pragma once

#include "tools/zebc/lsp_index.h"
#include "tools/zebc/lsp_vocabulary.h"

namespace zebc::lsp {

json completion(SyntaxIndex& index, const BodyVocabulary& vocabulary, Position at);
json signature_help(SyntaxIndex& index, Position at);

}  // namespace zebc::lsp
