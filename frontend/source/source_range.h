// Locations in source files: a file id and byte offsets into its contents.
// Lines and columns are never stored; the source manager computes them when a
// diagnostic or a dump is printed (Clang's habit: locations stay small).
#pragma once

#include <cstdint>

#include "frontend/source/index.h"

namespace zebc {

// A file registered with a SourceManager; an index into its file table.
using FileId = Index<struct FileTag>;

// A half-open byte range [begin, end) in one file. An empty range (begin ==
// end) is a point, e.g. where a missing token should be inserted.
struct SourceRange {
  FileId file;
  std::uint32_t begin = 0;
  std::uint32_t end = 0;

  constexpr bool valid() const { return file.valid(); }
  constexpr std::uint32_t size() const { return end - begin; }
  friend constexpr bool operator==(const SourceRange&, const SourceRange&) = default;

  // The smallest range covering both (same file assumed).
  static constexpr SourceRange join(SourceRange a, SourceRange b) {
    if (!a.valid()) return b;
    if (!b.valid()) return a;
    return {a.file, a.begin < b.begin ? a.begin : b.begin, a.end > b.end ? a.end : b.end};
  }
};

}  // namespace zebc
