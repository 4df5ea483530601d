// The one exception for an unreadable or invalid data file: the skeleton,
// the comfort model, a motion-capture take (docs/architecture.md, "Errors").
// Such a file is rejected whole; the message names the file's offending
// entry (a block, a DOF, a key) or line so the user can find it, and nothing
// half-loaded is returned. Errors in the signs themselves are diagnostics,
// never this.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace zebc {

class DataError : public std::runtime_error {
 public:
  // `entry`: the offending entry's name, or empty for a file-level error;
  // `line`: 1-based, or 0 when the error is not tied to a line.
  DataError(std::string entry, const std::string& message, std::size_t line = 0)
      : std::runtime_error(message), entry_(std::move(entry)), line_(line) {}
  const std::string& entry() const { return entry_; }
  std::size_t line() const { return line_; }

 private:
  std::string entry_;
  std::size_t line_;
};

}  // namespace zebc
