// Shared by the solver benches (solve_bench, quality_bench, handshape_bench):
// their toolchain, the examples lowered the way `zebc compile` does it
// (pipeline::CompilationUnit), and a readable name for a constraint (its
// source line and text) for the reports.
// The thesis' signs and the statistics are backend/compile/evaluation.h's,
// shared with `zebc eval`.
#pragma once

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "backend/compile/evaluation.h"
#include "backend/compile/solve_module.h"
#include "backend/pipeline/compilation_unit.h"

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

// The stdlib's models with the fitted comfort and the default parameters;
// nullopt after printing `BENCH: why` on stderr.
inline std::optional<pipeline::Toolchain> load_toolchain(const char* bench,
                                                         const std::filesystem::path& stdlib = source_dir() / "stdlib") {
  sema::LowerOptions lower;
  lower.stdlib_dir = stdlib.string();
  auto loaded = pipeline::load_toolchain(lower, solver::SolverParams{});
  if (const auto* why = std::get_if<std::string>(&loaded)) {
    fmt::print(stderr, "{}: {}\n", bench, *why);
    return std::nullopt;
  }
  return std::get<pipeline::Toolchain>(std::move(loaded));
}

struct LoweredFile {
  std::string name;
  std::unique_ptr<pipeline::CompilationUnit> unit;

  // Lowered with an error, or not read: nothing to solve.
  bool errors() const { return !unit->solvable(); }
  const ir::Module& module() const { return unit->module(); }

  // "line N: text of the statement" for a constraint of sign `s`.
  std::string describe(const ir::Sign& s, ir::ConstraintId id) const {
    const ir::Constraint& c = s.constraint(id);
    // A kept constraint's range is its KEEP statement's.
    const SourceRange r = c.range;
    if (!r.valid()) return fmt::format("#{}", id.index);
    const SourceManager& sources = unit->sources();
    const auto lc = sources.line_column(r.file, r.begin);
    std::string text(sources.line_text(r.file, lc.line));
    const auto first = text.find_first_not_of(" \t");
    if (first != std::string::npos) text = text.substr(first);
    return fmt::format("#{} {}:{}: {}", id.index, std::filesystem::path(sources.name(r.file)).filename().string(), lc.line, text);
  }
};

// Its diagnostics are not printed (`zebc check` is where to read them).
inline LoweredFile lower_example(const pipeline::Toolchain& toolchain, const std::string& name,
                                 const std::filesystem::path& path) {
  LoweredFile out{name, std::make_unique<pipeline::CompilationUnit>(path.string(), toolchain)};
  out.unit->lower();
  return out;
}

inline LoweredFile lower_example(const pipeline::Toolchain& toolchain, const std::string& name) {
  return lower_example(toolchain, name, source_dir() / "examples" / (name + ".zbd"));
}

}  // namespace zebc::bench
