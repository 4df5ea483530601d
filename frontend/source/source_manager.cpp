#include "frontend/source/source_manager.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <system_error>

#include "frontend/source/utf8.h"

namespace zebc {

struct SourceManager::File {
  std::string name;
  std::string display_name;  // empty: `name`
  std::string contents;
  std::vector<std::uint32_t> line_starts;  // offset of the first byte of each line
  std::vector<TextOrigin> origins;         // a translation's (add_translation)
};

SourceManager::SourceManager() = default;
SourceManager::~SourceManager() = default;

FileId SourceManager::add_file(std::string name, std::string contents) {
  constexpr std::size_t kMax = std::numeric_limits<std::uint32_t>::max() - 1;
  if (contents.size() > kMax) contents.resize(kMax);
  auto f = std::make_unique<File>();
  f->name = std::move(name);
  f->contents = std::move(contents);
  f->line_starts.push_back(0);
  const std::string& c = f->contents;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c[i] == '\n') f->line_starts.push_back(static_cast<std::uint32_t>(i + 1));
  return files_.push_back(std::move(f));
}

FileId SourceManager::add_translation(std::string name, std::string contents, std::vector<TextOrigin> origins) {
  const FileId id = add_file(std::move(name), std::move(contents));
  files_.back()->origins = std::move(origins);
  return id;
}

std::optional<SourceRange> SourceManager::origin(SourceRange r) const {
  if (!files_.contains(r.file)) return std::nullopt;
  const std::vector<TextOrigin>& origins = files_[r.file]->origins;
  auto after = std::upper_bound(origins.begin(), origins.end(), r.begin,
                                [](std::uint32_t at, const TextOrigin& o) { return at < o.begin; });
  if (after == origins.begin()) return std::nullopt;
  return std::prev(after)->from;
}

LoadResult SourceManager::load_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) {
    return {std::nullopt, LoadError{LoadErrorKind::NotFound, path, "no such file or directory"}};
  }
  if (fs::is_directory(status)) {
    return {std::nullopt, LoadError{LoadErrorKind::IsDirectory, path, "is a directory"}};
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    int err = errno;
    return {std::nullopt, LoadError{LoadErrorKind::Unreadable, path,
                                    err ? std::strerror(err) : "cannot be opened"}};
  }
  std::string data;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    data.append(buf, static_cast<std::size_t>(in.gcount()));
    if (data.size() > std::numeric_limits<std::uint32_t>::max() - 1) {
      return {std::nullopt, LoadError{LoadErrorKind::TooLarge, path, "is larger than 4 GiB"}};
    }
    if (in.eof()) break;
  }
  if (in.bad()) {
    return {std::nullopt, LoadError{LoadErrorKind::Unreadable, path, "read error"}};
  }
  return {add_file(path, std::move(data)), std::nullopt};
}

std::size_t SourceManager::file_count() const { return files_.size(); }

IndexRange<FileTag> SourceManager::files() const { return files_.ids(); }

const SourceManager::File& SourceManager::file(FileId id) const {
  if (!files_.contains(id)) throw std::out_of_range("invalid FileId");
  return *files_[id];
}

const std::string& SourceManager::name(FileId id) const { return file(id).name; }

const std::string& SourceManager::display_name(FileId id) const {
  const File& f = file(id);
  return f.display_name.empty() ? f.name : f.display_name;
}

void SourceManager::set_display_name(FileId id, std::string name) {
  if (!files_.contains(id)) throw std::out_of_range("invalid FileId");
  files_[id]->display_name = std::move(name);
}

std::string_view SourceManager::contents(FileId id) const { return file(id).contents; }

std::uint32_t SourceManager::line_count(FileId id) const {
  return static_cast<std::uint32_t>(file(id).line_starts.size());
}

std::uint32_t SourceManager::line_start(FileId id, std::uint32_t line) const {
  const File& f = file(id);
  if (line == 0) line = 1;
  if (line > f.line_starts.size()) return static_cast<std::uint32_t>(f.contents.size());
  return f.line_starts[line - 1];
}

LineColumn SourceManager::line_column(FileId id, std::uint32_t offset) const {
  const File& f = file(id);
  offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(f.contents.size()));
  auto it = std::upper_bound(f.line_starts.begin(), f.line_starts.end(), offset);
  auto line = static_cast<std::uint32_t>(it - f.line_starts.begin());  // >= 1
  std::uint32_t start = f.line_starts[line - 1];
  std::string_view prefix(f.contents.data() + start, offset - start);
  return {line, static_cast<std::uint32_t>(utf8::count_chars(prefix)) + 1};
}

std::string_view SourceManager::line_text(FileId id, std::uint32_t line) const {
  const File& f = file(id);
  if (line == 0 || line > f.line_starts.size()) return {};
  std::uint32_t start = f.line_starts[line - 1];
  std::uint32_t end = line < f.line_starts.size() ? f.line_starts[line] - 1
                                                  : static_cast<std::uint32_t>(f.contents.size());
  std::string_view text(f.contents.data() + start, end - start);
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  return text;
}

}  // namespace zebc
