// One input file through the pipeline (docs/architecture.md, "Pipeline"),
// one method per phase, called in this order:
//
//   lower()       read the file, lower it to the IR, run the IR passes
//   solve()       every sign's key postures (or solve_sign, one at a time),
//                 each sign's solving diagnostics reported after it
//   finish()      the diagnostics complete (the consumers' summaries)
//   animate()     the motion of every solved sign
//
// Every command (`zebc compile`, `view`, `check`, `eval`) and benchmark
// drives its files through this class (as Carbon's toolchain does its
// CompilationUnit), so the phases are sequenced once.
// Each compilation owns its sources and diagnostics: nothing is shared
// between two of them but the read-only Toolchain.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "backend/animation/animation.h"
#include "backend/compile/solve_module.h"
#include "backend/pipeline/toolchain.h"
#include "frontend/diagnostics/engine.h"
#include "frontend/source/source_manager.h"
#include "ir/ir.h"

namespace zebc::pipeline {

class CompilationUnit {
 public:
  // `toolchain` must outlive the compilation.
  CompilationUnit(std::string path, const Toolchain& toolchain);
  CompilationUnit(const CompilationUnit&) = delete;  // the engine holds `sources_`
  CompilationUnit& operator=(const CompilationUnit&) = delete;

  // Reads and lowers the file, then runs the IR passes; false when it (or
  // the stdlib) cannot be read (exit 2), after reporting why.
  bool lower();
  // The same on `text` in place of the file's bytes (an editor's unsaved
  // buffer, a test); `USE` paths are still resolved beside `path`.
  bool lower_text(std::string text);
  // Whether solving may start: lowered without an error in the input (a
  // cycle or a conflict leaves the constraints unsolvable as written).
  bool solvable() const;
  // Solves sign `s` of the module and reports its solving diagnostics.
  const compile::SolvedSign& solve_sign(std::uint32_t s);
  // Every sign, in module order.
  void solve();
  // Solves a sign, or every sign, with other parameters and keeps nothing
  // (no diagnostics either): for the evaluations and benchmarks that repeat
  // a solve over seeds.
  compile::SolvedSign solve_sign_with(std::uint32_t s, const solver::SolverParams& params) const;
  compile::SolvedModule solve_with(const solver::SolverParams& params) const;
  void finish() { diags_.finish(); }
  // One animation per solved sign, in the order they were solved.
  std::vector<animation::Animation> animate(const animation::AnimationOptions& options) const;

  const std::string& path() const { return path_; }
  const Toolchain& toolchain() const { return toolchain_; }
  SourceManager& sources() { return sources_; }
  const SourceManager& sources() const { return sources_; }
  diag::DiagnosticEngine& diags() { return diags_; }
  const diag::DiagnosticEngine& diags() const { return diags_; }
  // Lowered (lower() returned true): the module, its signs without errors.
  const ir::Module& module() const { return *module_; }
  bool lowered() const { return module_.has_value(); }
  // The signs solved so far, in the order they were solved.
  const compile::SolvedModule& solved() const { return solved_; }

 private:
  std::string path_;
  const Toolchain& toolchain_;
  SourceManager sources_;
  diag::DiagnosticEngine diags_{sources_};
  std::optional<ir::Module> module_;
  compile::SolvedModule solved_;
};

}  // namespace zebc::pipeline
