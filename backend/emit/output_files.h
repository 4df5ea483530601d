// Writing a compilation's outputs all or nothing: every file's bytes go to a
// temporary file beside it first; only when all are written are they renamed
// over their targets, so a failure (a full disk, an unwritable folder, a
// directory in the way) leaves no output half-written, and none new.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace zebc::emit {

struct OutputFile {
  std::filesystem::path path;
  std::string bytes;
};

// What failed, naming the path (e.g. "`out/x.json` is a directory",
// "cannot create `out/.x.json.tmp-42`: Permission denied"), or nullopt when
// every file was written. On failure no target is created or changed.
std::optional<std::string> write_outputs(const std::vector<OutputFile>& files);

// What can be told before writing (so before a long solve): why `path`
// cannot be written, or nullopt when it names a possible file in an
// existing directory.
std::optional<std::string> check_output_path(const std::filesystem::path& path);

}  // namespace zebc::emit
