// Shared by the solver benches (solve_bench, quality_bench): the examples
// lowered to IR (ir::lower_and_check, the way `zebc compile` does it) and a
// readable name for a constraint (its source line and text) for the reports.
// The thesis' signs and the statistics are backend/compile/evaluation.h's,
// shared with `zebc eval`.
#pragma once

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "backend/compile/comfort_hook.h"
#include "backend/compile/evaluation.h"
#include "backend/compile/solve_module.h"
#include "backend/compile/stdlib_models.h"
#include "frontend/diagnostics/engine.h"
#include "ir/passes/lower_and_check.h"

namespace zebc::bench {

inline std::filesystem::path source_dir() { return ZEBC_SOURCE_DIR; }

// Every examples/*.zbd, sorted by name (not examples/lexicon or lib).
inline std::vector<std::string> all_examples() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(source_dir() / "examples")) {
    if (e.is_regular_file() && e.path().extension() == ".zbd") out.push_back(e.path().stem().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct LoweredFile {
  std::string name;
  std::unique_ptr<SourceManager> sources;
  std::optional<ir::Module> module;
  bool errors = false;

  // "line N: text of the statement" for a constraint of sign `s`.
  std::string describe(const ir::Sign& s, ir::ConstraintId id) const {
    const ir::Constraint& c = s.constraint(id);
    // A kept constraint's range is its KEEP statement's.
    const SourceRange r = c.range;
    if (!r.valid()) return fmt::format("#{}", id.index);
    const auto lc = sources->line_column(r.file, r.begin);
    std::string text(sources->line_text(r.file, lc.line));
    const auto first = text.find_first_not_of(" \t");
    if (first != std::string::npos) text = text.substr(first);
    return fmt::format("#{} {}:{}: {}", id.index, std::filesystem::path(sources->name(r.file)).filename().string(), lc.line, text);
  }
};

inline LoweredFile lower_example(const std::string& name, const std::filesystem::path& path) {
  LoweredFile out;
  out.name = name;
  out.sources = std::make_unique<SourceManager>();
  diag::DiagnosticEngine diags(*out.sources);
  sema::LowerOptions options;
  options.stdlib_dir = (source_dir() / "stdlib").string();
  out.module = ir::lower_and_check(path.string(), options, *out.sources, diags);
  out.errors = !out.module || diags.has_errors();
  return out;
}

inline LoweredFile lower_example(const std::string& name) {
  return lower_example(name, source_dir() / "examples" / (name + ".zbd"));
}

}  // namespace zebc::bench
