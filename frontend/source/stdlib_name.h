// How diagnostics and outputs name a file of the standard library:
// `<stdlib>/fingers.zbd`, whatever directory the stdlib was read from (the
// build tree, an install, `--stdlib DIR`), so that the same input gives the
// same text on every machine.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace zebc {

inline constexpr std::string_view kStdlibPrefix = "<stdlib>/";

// `<stdlib>/REL` when `path` lies inside `stdlib_dir` (both resolved through
// symlinks and `..`), REL its path below it; "" otherwise.
std::string stdlib_name(const std::string& path, const std::string& stdlib_dir);

// REL for a name stdlib_name made, nullopt for any other name.
std::optional<std::string_view> stdlib_relative(std::string_view name);

}  // namespace zebc
