// The source manager owns the contents of every file of a run and maps byte
// offsets to 1-based line and column numbers (columns count characters, i.e.
// UTF-8 code points; an invalid byte counts as one character).
//
// Registered contents never move or change, so string_views into them stay
// valid for the manager's lifetime. Reading is thread-safe; adding files
// while other threads read is not (add every file first, or synchronise).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/source/indexed_vector.h"
#include "frontend/source/source_range.h"

namespace zebc {

struct LineColumn {
  std::uint32_t line = 1;    // 1-based
  std::uint32_t column = 1;  // 1-based, in characters
};

// Why a file could not be loaded.
enum class LoadErrorKind { NotFound, IsDirectory, Unreadable, TooLarge };

struct LoadError {
  LoadErrorKind kind;
  std::string path;
  std::string reason;  // e.g. "no such file or directory"
};

// Either a file id or the reason it could not be loaded.
struct LoadResult {
  std::optional<FileId> file;
  std::optional<LoadError> error;
};

// Where a part of a translated file came from: from offset `begin` of the
// translation on (up to the next origin's), the text was made from `from`,
// a range of another file (a SiGML sign's Zebedee from its XML elements).
struct TextOrigin {
  std::uint32_t begin = 0;
  SourceRange from;
};

class SourceManager {
 public:
  SourceManager();
  ~SourceManager();
  SourceManager(const SourceManager&) = delete;
  SourceManager& operator=(const SourceManager&) = delete;

  // Registers an in-memory buffer under `name` (the name printed in
  // diagnostics). Contents larger than 4 GiB - 1 are truncated.
  FileId add_file(std::string name, std::string contents);
  // A file made from others by a translation (`origins` ascending by
  // `begin`): diagnostics in it are reported where its text came from.
  FileId add_translation(std::string name, std::string contents, std::vector<TextOrigin> origins);
  // The range `r` came from, when r's file is a translation and an origin
  // covers r's start.
  std::optional<SourceRange> origin(SourceRange r) const;

  // Reads `path` from disk; `path` as given becomes the file's name.
  LoadResult load_file(const std::string& path);

  std::size_t file_count() const;
  // Every registered file's id, in the order they were added.
  IndexRange<FileTag> files() const;
  // The name the file was registered under: the path it was read from.
  const std::string& name(FileId file) const;
  // The name diagnostics print: `name` unless set_display_name gave another
  // (the loader names stdlib files `<stdlib>/fingers.zbd`, stdlib_name.h).
  const std::string& display_name(FileId file) const;
  void set_display_name(FileId file, std::string name);
  std::string_view contents(FileId file) const;

  // Offsets past the end clamp to the end of the file.
  LineColumn line_column(FileId file, std::uint32_t offset) const;
  // 1-based line number -> the line's text without its line terminator.
  std::string_view line_text(FileId file, std::uint32_t line) const;
  std::uint32_t line_count(FileId file) const;
  // Byte offset where a 1-based line starts.
  std::uint32_t line_start(FileId file, std::uint32_t line) const;

 private:
  struct File;
  const File& file(FileId id) const;
  IndexedVector<FileTag, std::unique_ptr<File>> files_;
};

}  // namespace zebc
