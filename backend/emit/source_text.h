// How the emitters name source locations: `FILE:LINE:COL-LINE:COL` (1-based,
// end exclusive) as the IR dump does (docs/ir.md), files of the standard
// library as `<stdlib>/NAME` wherever it is installed, so outputs do not
// depend on the install path.
#pragma once

#include <string>

#include "frontend/source/source_manager.h"
#include "frontend/source/source_range.h"

namespace zebc::emit {

// Empty when the range has no file.
std::string range_text(const SourceManager& sources, const SourceRange& range, const std::string& stdlib_dir);
// The source text the range covers (empty without a file).
std::string covered_text(const SourceManager& sources, const SourceRange& range);

}  // namespace zebc::emit
