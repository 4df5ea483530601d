// textDocument/documentSymbol: the outline of a document, as a tree of
// DocumentSymbols. Each SEQUENCE (kind Module) holds its DEPs (Constant),
// aliases (Variable), key postures (Object, "key posture N", numbered from 1
// as the diagnostics number them) and transitions (Event); a key posture
// holds the aliases of its sections. Each MACRO (Function) holds the aliases
// of its body. `detail` is the declaration's text (`= @ABST + <FWD | 4>`,
// `KEY_POSTURE(0)`, `($h, $dir)`).
#pragma once

#include "tools/zebc/lsp_index.h"

namespace zebc::lsp {

json document_symbols(SyntaxIndex& index);

}  // namespace zebc::lsp
