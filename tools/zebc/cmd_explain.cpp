// `zebc explain CODE`: the catalogue's long explanation of a diagnostic.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "frontend/diagnostics/catalogue.h"
#include "tools/zebc/args.h"
#include "tools/zebc/command.h"

namespace zebc::driver {
namespace {

// A message's format as a reader sees it: each argument an ellipsis.
std::string shown_format(std::string_view format) {
  std::string out;
  for (std::size_t i = 0; i < format.size(); ++i) {
    const char c = format[i];
    if ((c == '{' || c == '}') && i + 1 < format.size() && format[i + 1] == c) {
      out += c;
      ++i;
    } else if (c == '{') {
      out += "\u2026";
      i = std::min(format.find('}', i), format.size());
    } else {
      out += c;
    }
  }
  return out;
}

// The primary messages a code's diagnostics say (their notes are left out:
// they are the context of a message, not what is wrong).
std::string messages_of(diag::Code code) {
  std::string out;
  for (const diag::WordsInfo& w : diag::words())
    if (w.code == code && !w.note) out += fmt::format("  {}\n", shown_format(w.format));
  return out.empty() ? out : "\nMessages:\n" + out;
}

int run_explain(std::span<const std::string> args) {
  std::vector<std::string> codes;
  std::string stdlib;
  ArgParser ap("explain", "explain CODE...");
  ap.positionals(&codes, "CODE", 1, "a diagnostic code such as Z0101");
  ap.option("--stdlib", &stdlib, "DIR", "standard library directory (unused by explain)");
  if (auto code = ap.parse(args)) return *code;
  int status = kExitOk;
  for (std::size_t i = 0; i < codes.size(); ++i) {
    const diag::CodeInfo* ci = diag::find_code(codes[i]);
    if (ci == nullptr) {
      const auto& near = diag::closest_code(codes[i]);
      std::cerr << fmt::format("zebc explain: error: unknown diagnostic code `{}`; did you mean `{}` ({})?\n",
                               codes[i], near.id, near.summary);
      status = kExitUsage;
      continue;
    }
    if (i > 0) std::cout << "\n";
    std::cout << fmt::format("{} ({}): {}\n\n{}\n{}", ci->id, diag::severity_name(ci->default_severity), ci->summary,
                             ci->explanation, messages_of(ci->code));
  }
  return status;
}

const CommandRegistration kRegistration("explain", "print the long explanation of a diagnostic code", run_explain);

}  // namespace
}  // namespace zebc::driver
