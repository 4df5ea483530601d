// The pipeline of the commands that compile a file to its outputs (`zebc
// compile`, `zebc view`, its watch server): the options they share, then
// lower and check -> solve every key posture -> solving diagnostics ->
// animate, each step once here.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "backend/animation/animation.h"
#include "backend/compile/solve_module.h"
#include "backend/emit/json_output.h"
#include "frontend/diagnostics/engine.h"
#include "frontend/source/source_manager.h"
#include "ir/ir.h"
#include "tools/zebc/animation_options.h"
#include "tools/zebc/sema_options.h"
#include "tools/zebc/solver_options.h"

namespace zebc::driver {

struct CompileArgs {
  SemaArgs sema;
  SolverArgs solver;
  AnimationArgs animation;
};
void add_compile_options(ArgParser& parser, CompileArgs& args);

// The options read, the stdlib's models loaded; nullopt after a usage
// error on stderr (`zebc COMMAND: error: ...`).
struct CompileSettings {
  CompileArgs args;
  sema::LowerOptions lower;
  solver::SolverParams params;
  animation::AnimationOptions animation;
  std::shared_ptr<const SolverModels> models;
};
std::optional<CompileSettings> compile_settings(const std::string& command, const CompileArgs& args);

// One file through the pipeline. Not movable (the engine reads `sources`).
struct CompiledFile {
  std::string file;
  SourceManager sources;
  diag::DiagnosticEngine diags{sources};
  std::optional<ir::Module> module;  // nullopt: the file could not be read
  std::optional<compile::SolvedModule> solved;
  std::vector<animation::Animation> animations;  // one per solved sign, when asked for
};

// Lowers and checks `file`; its diagnostics go to `printer` too (if any).
std::unique_ptr<CompiledFile> lower_file(const std::string& file, const CompileSettings& settings,
                                         diag::DiagnosticConsumer* printer);
// Solves a lowered file without errors, reports the solver's findings and
// finishes the diagnostics; animates every sign when `animate`.
void solve_file(CompiledFile& compiled, const CompileSettings& settings, bool animate);

// How the JSON output records the options; with the frames of `animations`
// when `frames`.
emit::JsonOutputOptions json_output_options(const CompiledFile& compiled, const CompileSettings& settings, bool frames);

}  // namespace zebc::driver
