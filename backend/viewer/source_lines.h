// The source text a range points at, for the viewer's tooltips and lists:
// ranges as the JSON output writes them (`FILE:LINE:COL-LINE:COL`, files of
// the standard library as `<stdlib>/NAME`), files read once from disk.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace zebc::viewer {

class SourceLines {
 public:
  explicit SourceLines(std::string stdlib_dir) : stdlib_dir_(std::move(stdlib_dir)) {}

  // The first line of the text at `range`, from its column, spaces trimmed
  // ("" when the file or the line cannot be read).
  std::string text(const std::string& range);
  // The whole line `range` starts on, trimmed.
  std::string line(const std::string& range);
  // `FILE:LINE:COL` of the range's start ("" when it is not a range).
  static std::string location(const std::string& range);

 private:
  const std::vector<std::string>* lines_of(const std::string& file);

  std::string stdlib_dir_;
  std::map<std::string, std::vector<std::string>> files_;
};

}  // namespace zebc::viewer
