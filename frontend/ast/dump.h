// The stable JSON dump of an AST (`zebc parse --dump-ast`). Every node is an
// object with "kind" and "range": {"file", "begin", "end"}, each position
// {"line", "column", "offset"} (1-based line/column, end exclusive), then its
// fields; children are nested objects, lists are arrays. Field order is
// fixed, so the dump is byte-stable for golden tests.
#pragma once

#include <string>

#include "frontend/ast/ast.h"

namespace zebc {
class SourceManager;
}

namespace zebc::ast {

// `ranges` false: every range is null, so that two texts with the same
// shape dump the same (format::ast_shape).
std::string dump_json(const File& file, const SourceManager& sources, int indent = 2, bool ranges = true);

}  // namespace zebc::ast
