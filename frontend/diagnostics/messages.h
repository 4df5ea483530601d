// The words of every diagnostic, declared in catalogue.def beside their code:
// a primary message (ZEBC_MESSAGE) makes a Diagnostic of its code, and the
// text of a note, a label or a fix-it (ZEBC_NOTE) makes a string. Each format
// is checked against its argument types when zebc is compiled, so a call
// site can neither pass the wrong number of arguments nor a wrong type, and
// every sentence zebc says can be read (and reviewed) in one file.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include <fmt/format.h>

#include "frontend/diagnostics/diagnostic.h"

namespace zebc::diag {

// The text of a note, a label or a fix-it.
template <class... Args>
struct Text {
  fmt::format_string<Args...> format;

  // The format was checked when the catalogue was compiled, hence vformat.
  std::string operator()(std::type_identity_t<Args>... args) const {
    return fmt::vformat(fmt::string_view(format), fmt::make_format_args(args...));
  }
};

// A primary message: calling it makes the diagnostic, with its code's
// default severity, at `at`.
template <Code C, class... Args>
struct Message {
  fmt::format_string<Args...> format;

  Diagnostic operator()(std::optional<SourceRange> at, std::type_identity_t<Args>... args) const {
    return Diagnostic::make(C, fmt::vformat(fmt::string_view(format), fmt::make_format_args(args...)), at);
  }
};

namespace msg {
#define ZEBC_DIAGNOSTIC(name, code, severity, summary, explanation)
#define ZEBC_MESSAGE(name, code, format, ...) \
  inline constexpr Message<Code::code __VA_OPT__(, ) __VA_ARGS__> name{format};
#define ZEBC_NOTE(name, code, format, ...) inline constexpr Text<__VA_ARGS__> name{format};
#include "frontend/diagnostics/catalogue.def"
#undef ZEBC_NOTE
#undef ZEBC_MESSAGE
#undef ZEBC_DIAGNOSTIC
}  // namespace msg

}  // namespace zebc::diag
