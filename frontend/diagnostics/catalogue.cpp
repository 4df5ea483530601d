#include "frontend/diagnostics/catalogue.h"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

namespace zebc::diag {
namespace {
constexpr CodeInfo kCatalogue[] = {
#define ZEBC_DIAGNOSTIC(name, code, severity, summary, explanation) \
  {Code::name, #name, code, Severity::severity, summary, explanation},
#define ZEBC_MESSAGE(name, code, format, ...)
#define ZEBC_NOTE(name, code, format, ...)
#include "frontend/diagnostics/catalogue.def"
#undef ZEBC_NOTE
#undef ZEBC_MESSAGE
#undef ZEBC_DIAGNOSTIC
};

constexpr WordsInfo kWords[] = {
#define ZEBC_DIAGNOSTIC(name, code, severity, summary, explanation)
#define ZEBC_MESSAGE(name, code, format, ...) {#name, Code::code, false, format},
#define ZEBC_NOTE(name, code, format, ...) {#name, Code::code, true, format},
#include "frontend/diagnostics/catalogue.def"
#undef ZEBC_NOTE
#undef ZEBC_MESSAGE
#undef ZEBC_DIAGNOSTIC
};

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::span<const CodeInfo> catalogue() { return kCatalogue; }

std::span<const WordsInfo> words() { return kWords; }

const CodeInfo& info(Code code) { return kCatalogue[static_cast<std::size_t>(code)]; }

const CodeInfo* find_code(std::string_view id) {
  std::string u = upper(id);
  for (const auto& c : kCatalogue)
    if (c.id == u) return &c;
  return nullptr;
}

const CodeInfo& closest_code(std::string_view id) {
  std::string u = upper(id);
  const CodeInfo* best = &kCatalogue[0];
  std::size_t best_d = static_cast<std::size_t>(-1);
  for (const auto& c : kCatalogue) {
    std::size_t d = edit_distance(u, c.id);
    if (d < best_d) best_d = d, best = &c;
  }
  return *best;
}

}  // namespace zebc::diag
