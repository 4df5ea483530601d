#include "backend/viewer/source_lines.h"

#include <fstream>
#include <regex>

namespace zebc::viewer {
namespace {

struct RangeStart {
  std::string file;
  std::size_t line = 0, column = 0;  // 1-based; 0 when not a range
};

RangeStart parse(const std::string& range) {
  static const std::regex pattern(R"(^(.+):(\d+):(\d+)-\d+:\d+$)");
  std::smatch m;
  if (!std::regex_match(range, m, pattern)) return {};
  return {m[1].str(), std::stoul(m[2].str()), std::stoul(m[3].str())};
}

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

}  // namespace

const std::vector<std::string>* SourceLines::lines_of(const std::string& file) {
  if (auto it = files_.find(file); it != files_.end()) return &it->second;
  const std::string prefix = "<stdlib>/";
  const std::string path = file.rfind(prefix, 0) == 0 ? stdlib_dir_ + "/" + file.substr(prefix.size()) : file;
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return &files_.emplace(file, std::move(lines)).first->second;
}

std::string SourceLines::line(const std::string& range) {
  const RangeStart at = parse(range);
  if (at.line == 0) return "";
  const auto* lines = lines_of(at.file);
  return at.line <= lines->size() ? trim((*lines)[at.line - 1]) : "";
}

std::string SourceLines::text(const std::string& range) {
  const RangeStart at = parse(range);
  if (at.line == 0) return "";
  const auto* lines = lines_of(at.file);
  if (at.line > lines->size()) return "";
  const std::string& l = (*lines)[at.line - 1];
  return trim(at.column - 1 < l.size() ? l.substr(at.column - 1) : l);
}

std::string SourceLines::location(const std::string& range) {
  const RangeStart at = parse(range);
  return at.line == 0 ? "" : at.file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
}

}  // namespace zebc::viewer
