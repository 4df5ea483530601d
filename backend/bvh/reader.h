// The BVH reader: text -> `Bvh`. Accepts any channel layout and order per
// joint, one ROOT per file. A malformed file is refused with the DataError
// of data files, naming the line, never a crash.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "backend/bvh/bvh.h"
#include "frontend/source/data_error.h"

namespace zebc::bvh {

// The document, or DataError: its message lowercase with no final period,
// its line 1-based (0 when the error is not tied to a line: I/O).
Bvh read_bvh_text(std::string_view text);
Bvh read_bvh_file(const std::filesystem::path& path);

// "file:line: error: message", for printing a take's DataError.
std::string format_error(const std::string& file, const DataError& e);

}  // namespace zebc::bvh
