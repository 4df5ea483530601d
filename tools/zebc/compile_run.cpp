#include "tools/zebc/compile_run.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "backend/emit/content_hash.h"

namespace zebc::driver {
namespace {

std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

void add_compile_options(ArgParser& parser, CompileArgs& args) {
  add_animation_options(parser, args.animation);
  add_solver_options(parser, args.solver);
  add_sema_options(parser, args.sema);
}

std::optional<CompileSettings> compile_settings(const std::string& command, const CompileArgs& args) {
  auto lower = lower_options(command, args.sema);
  if (!lower) return std::nullopt;
  auto params = solver_params(command, args.solver);
  if (!params) return std::nullopt;
  auto animation = animation_options(command, args.animation);
  if (!animation) return std::nullopt;
  auto toolchain = load_toolchain(command, *lower, *params, args.solver);
  if (!toolchain) return std::nullopt;
  return CompileSettings{args, std::move(*toolchain), *animation};
}

std::unique_ptr<CompiledFile> lower_file(const std::string& file, const CompileSettings& settings,
                                         diag::DiagnosticConsumer* printer) {
  auto compiled = std::make_unique<CompiledFile>(file, settings.toolchain);
  if (printer) compiled->unit.diags().add_consumer(printer);
  compiled->unit.lower();
  return compiled;
}

void solve_file(CompiledFile& compiled, const CompileSettings& settings, bool animate) {
  compiled.unit.solve();
  compiled.unit.finish();
  if (animate) compiled.animations = compiled.unit.animate(settings.animation);
}

emit::JsonOutputOptions json_output_options(const CompiledFile& compiled, const CompileSettings& settings, bool frames) {
  emit::JsonOutputOptions o;
  o.input = compiled.unit.path();
  o.stdlib_dir = settings.toolchain.lower.stdlib_dir;
  o.params = settings.toolchain.params;
  o.neutral_comfort = settings.args.solver.no_comfort;
  o.dep_overrides = settings.args.sema.deps;
  o.deps_file = settings.args.sema.deps_file;
  o.left_handed = settings.args.sema.left_handed;
  o.time_unit_s = settings.animation.time_unit_s;
  o.skeleton_hash = emit::content_hash(file_bytes(std::filesystem::path(o.stdlib_dir) / "skeleton.json"));
  if (!frames) return o;
  for (const animation::Animation& a : compiled.animations) {
    emit::SignFrames f;
    f.fps = a.fps;
    f.frame_time_s = a.frame_time_s;
    for (const animation::Frame& frame : a.frames) f.frames.push_back({frame.time_s, frame.key_posture, frame.transition, frame.posture});
    o.frames.push_back(std::move(f));
  }
  return o;
}

}  // namespace zebc::driver
