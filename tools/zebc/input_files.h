// The files a command reads: each PATH that is a file, and the files of each
// directory (searched recursively) whose extension is one of `extensions`,
// sorted by path so that the order and the output are deterministic; a file
// named twice is read once. A PATH that does not exist is reported and
// skipped (`io_failure`: exit code 2).
#pragma once

#include <string>
#include <vector>

#include "frontend/diagnostics/engine.h"

namespace zebc::driver {

std::vector<std::string> collect_files(const std::vector<std::string>& paths,
                                       const std::vector<std::string>& extensions, diag::DiagnosticEngine& diags,
                                       bool& io_failure);

}  // namespace zebc::driver
