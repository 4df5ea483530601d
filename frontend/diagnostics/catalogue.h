// The diagnostic codes (declared in catalogue.def) and their metadata.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "frontend/diagnostics/severity.h"

namespace zebc::diag {

enum class Code : std::uint16_t {
#define ZEBC_DIAGNOSTIC(name, code, severity, summary, explanation) name,
#define ZEBC_MESSAGE(name, code, format, ...)
#define ZEBC_NOTE(name, code, format, ...)
#include "frontend/diagnostics/catalogue.def"
#undef ZEBC_NOTE
#undef ZEBC_MESSAGE
#undef ZEBC_DIAGNOSTIC
};

struct CodeInfo {
  Code code;
  std::string_view name;        // the enumerator, e.g. "UnexpectedToken"
  std::string_view id;          // e.g. "Z0101"
  Severity default_severity;
  std::string_view summary;     // one line
  std::string_view explanation; // several lines, for `zebc explain`
};

// One of the words a code's diagnostics say (messages.h), for `zebc explain`
// and the catalogue's tests.
struct WordsInfo {
  std::string_view name;    // e.g. "ExpectedFound"
  Code code;                // the diagnostic it belongs to
  bool note;                // a note, label or fix-it text, not a primary message
  std::string_view format;  // fmt syntax, e.g. "expected {}, found {}"
};

// Every code, in catalogue order.
std::span<const CodeInfo> catalogue();
const CodeInfo& info(Code code);
// Looks up "Z0101" (case-insensitive); nullptr if unknown.
const CodeInfo* find_code(std::string_view id);
// The catalogue id closest to `id` (edit distance), for "did you mean".
const CodeInfo& closest_code(std::string_view id);
// Every message and note, in catalogue order.
std::span<const WordsInfo> words();

}  // namespace zebc::diag
