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
#include "backend/emit/json_output.h"
#include "backend/pipeline/compilation_unit.h"
#include "frontend/diagnostics/engine.h"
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
  pipeline::Toolchain toolchain;
  animation::AnimationOptions animation;
};
std::optional<CompileSettings> compile_settings(const std::string& command, const CompileArgs& args);

// One file through the pipeline, with the animations of its signs when
// asked for. Not movable (the unit's engine reads its sources).
struct CompiledFile {
  CompiledFile(const std::string& file, const pipeline::Toolchain& toolchain) : unit(file, toolchain) {}
  pipeline::CompilationUnit unit;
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
