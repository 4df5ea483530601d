// `zebc compile FILE [-o OUT] [--format json|svg|bvh|gltf|glb|all] [--time-unit S]
// [solver options] [--dep NAME=EXPR]... [--deps FILE.json] [--left-handed]
// [--stdlib DIR]`: lowers FILE, runs the IR passes, solves every key posture
// of every sign (backend/compile/solve_module.h) and writes the outputs
// (backend/emit/, backend/animation/): the JSON document (docs/output.md),
// the SVG contact sheets, the BVH and glTF animations. Without -o the one format asked for goes to stdout; with -o the
// files are written all or nothing (tools/zebc/compile_outputs.h), and a
// summary of the scores goes to stdout. Nothing is written when the input
// has errors; the solver's findings do not stop the outputs (exit code 1 if
// one is an error).
//
// Exit code: 0 when every sign compiled, 1 on errors in the input, 2 on
// usage or I/O failure.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "backend/animation/animation.h"
#include "backend/animation/bvh_export.h"
#include "backend/animation/gltf_export.h"
#include "backend/compile/comfort_hook.h"
#include "backend/compile/solve_diagnostics.h"
#include "backend/compile/solve_module.h"
#include "backend/compile/stdlib_models.h"
#include "backend/emit/content_hash.h"
#include "backend/emit/json_output.h"
#include "backend/emit/key_posture_times.h"
#include "backend/emit/output_files.h"
#include "backend/emit/svg_sheet.h"
#include "frontend/diagnostics/render.h"
#include "ir/passes/lower_and_check.h"
#include "tools/zebc/animation_options.h"
#include "tools/zebc/command.h"
#include "tools/zebc/compile_outputs.h"
#include "tools/zebc/sema_options.h"
#include "tools/zebc/solver_options.h"

namespace zebc::driver {
namespace {

std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Per key posture, its IK score, comfort and constraints met (stdout, with -o).
// The glTF's signs: each one's animation and key postures (in seconds).
std::vector<animation::GltfSign> gltf_signs(const ir::Module& module, const compile::SolvedModule& solved,
                                            const std::vector<animation::Animation>& animations, double seconds_per_unit) {
  std::vector<animation::GltfSign> out;
  for (std::size_t k = 0; k < solved.signs.size() && k < animations.size(); ++k) {
    const ir::Sign& sign = module.signs[solved.signs[k].sign];
    animation::GltfSign g{sign.name, &animations[k], {}};
    for (const emit::KeyPostureTime& t : emit::key_posture_times(sign))
      g.key_postures.push_back({t.start * seconds_per_unit, t.duration * seconds_per_unit});
    out.push_back(std::move(g));
  }
  return out;
}

bool needs_animation(const OutputPlan& plan) {
  for (const OutputPlan::Item& item : plan.items) {
    if (item.format == OutputFormat::bvh || item.format == OutputFormat::gltf || item.format == OutputFormat::glb)
      return true;
  }
  return false;
}

void print_summary(const ir::Module& module, const compile::SolvedModule& solved, const SourceManager& sources) {
  for (const compile::SolvedSign& s : solved.signs) {
    std::cout << fmt::format("{}\n", module.signs[s.sign].name);
    for (const compile::SolvedKeyPosture& k : s.key_postures) {
      std::size_t met = 0;
      for (const auto& c : k.solution.constraints) met += c.met;
      std::cout << fmt::format("  key posture {}: ik {:.6f}, comfort {:.4f}, {}/{} constraints met\n",
                               k.key_posture + 1, k.solution.ik_score, k.solution.comfort, met,
                               k.solution.constraints.size());
      const ir::Sign& sign = module.signs[s.sign];
      for (std::size_t i = 0; i < k.solution.constraints.size(); ++i) {
        const solver::ConstraintResult& c = k.solution.constraints[i];
        if (c.met) continue;
        std::cout << fmt::format("    unmet: {} score {:.4f} residual {:.3f} {}\n",
                                 compile::quote_constraint(sources, sign.constraint(k.problem.ids[i])), c.score,
                                 c.residual, c.kind == solver::ConstraintKind::place ? "cm" : "deg");
      }
    }
  }
}

int run_compile(std::span<const std::string> args) {
  std::vector<std::string> files;
  SemaArgs sema_args;
  SolverArgs solver_args;
  AnimationArgs animation_args;
  bool frames = false;
  std::string output, format = "json";
  ArgParser ap("compile",
               "compile FILE [-o OUT] [--format json|svg|bvh|gltf|glb|all] [solver options] [--dep NAME=EXPR]... [--stdlib DIR]");
  ap.positionals(&files, "FILE", 1, "the Zebedee file (.zbd) whose signs to compile");
  ap.option("--output", &output, "OUT",
            "the output file (stdout without it); with --format all a path prefix: OUT.json, OUT.svg, OUT.bvh, OUT.gltf");
  ap.alias("-o", "--output");
  ap.option("--format", &format, "FORMAT", "json (default), svg, bvh, gltf, glb or all");
  ap.flag("--frames", &frames, "also write the animation's frames in the JSON output");
  add_animation_options(ap, animation_args);
  add_solver_options(ap, solver_args);
  add_sema_options(ap, sema_args);
  if (auto code = ap.parse(args)) return *code;
  if (files.size() != 1) {
    std::cerr << "zebc compile: error: expected one FILE, got " << files.size() << "\n";
    return kExitUsage;
  }
  auto options = lower_options("compile", sema_args);
  if (!options) return kExitUsage;
  auto params = solver_params("compile", solver_args);
  if (!params) return kExitUsage;
  const auto animation_opts = animation_options("compile", animation_args);
  if (!animation_opts) return kExitUsage;
  const double seconds_per_unit = animation_opts->time_unit_s;
  const auto plan = plan_outputs(format, output);
  if (!plan) return kExitUsage;
  for (const OutputPlan::Item& item : plan->items) {
    if (item.path.empty()) continue;
    if (std::string err = emit::check_output_path(item.path); !err.empty()) {
      std::cerr << "zebc compile: error: " << err << "\n";
      return kExitUsage;
    }
  }

  compile::StdlibModels models = compile::load_stdlib_models(options->stdlib_dir);
  if (!models.error.empty()) {
    std::cerr << "zebc compile: error: " << models.error << "\n";
    return kExitUsage;
  }

  SourceManager sources;
  diag::DiagnosticEngine diags(sources);
  diag::TextRenderer text(std::cerr);
  diags.add_consumer(&text);
  auto module = ir::lower_and_check(files[0], *options, sources, diags);
  if (!module) {
    diags.finish();
    return kExitUsage;
  }
  if (diags.has_errors()) {
    diags.finish();
    return kExitInputErrors;
  }
  // A BVH file holds one skeleton's one animation: one sign.
  for (const OutputPlan::Item& item : plan->items) {
    if (item.format == OutputFormat::bvh && module->signs.size() != 1) {
      diags.finish();
      std::cerr << fmt::format("zebc compile: error: a BVH file holds one sign's animation, and `{}` has {} signs: "
                               "put each sign in its own file, or use --format json --frames\n",
                               files[0], module->signs.size());
      return kExitUsage;
    }
  }

  const solver::Comfort comfort =
      solver_args.no_comfort ? solver::Comfort(solver::neutral_comfort) : compile::comfort_hook(*models.skeleton, *models.comfort);
  const compile::SolvedModule solved = compile::solve_module(*models.skeleton, *module, *params, comfort);
  for (auto& d : compile::solving_diagnostics(*models.skeleton, *module, solved, *params, sources)) diags.report(std::move(d));
  diags.finish();
  // From here on the diagnostics are the solver's (an unreachable target, a
  // posture under the acceptance threshold): the outputs are still written,
  // since they show the best posture found, and the exit code says 1.
  const int exit_code = diags.has_errors() ? kExitInputErrors : kExitOk;

  // The animation, when an output needs it: BVH and glTF always, JSON with --frames.
  std::vector<animation::Animation> animations;
  if (needs_animation(*plan) || frames) {
    for (const compile::SolvedSign& s : solved.signs)
      animations.push_back(animation::animate(*models.skeleton, module->signs[s.sign], s, *animation_opts));
  }

  const emit::Compilation compilation{*models.skeleton, *module, solved, sources};
  emit::JsonOutputOptions json_options;
  json_options.input = files[0];
  json_options.stdlib_dir = options->stdlib_dir;
  json_options.params = *params;
  json_options.neutral_comfort = solver_args.no_comfort;
  json_options.dep_overrides = sema_args.deps;
  json_options.deps_file = sema_args.deps_file;
  json_options.left_handed = sema_args.left_handed;
  json_options.time_unit_s = seconds_per_unit;
  json_options.skeleton_hash = emit::content_hash(file_bytes(std::filesystem::path(options->stdlib_dir) / "skeleton.json"));
  if (frames) {
    for (const animation::Animation& a : animations) {
      emit::SignFrames f;
      f.fps = a.fps;
      f.frame_time_s = a.frame_time_s;
      for (const animation::Frame& frame : a.frames)
        f.frames.push_back({frame.time_s, frame.key_posture, frame.transition, frame.posture});
      json_options.frames.push_back(std::move(f));
    }
  }
  emit::SvgOptions svg_options;
  svg_options.time_unit_s = seconds_per_unit;

  std::vector<emit::OutputFile> outputs;
  for (const OutputPlan::Item& item : plan->items) {
    std::string bytes;
    switch (item.format) {
      case OutputFormat::json: bytes = emit::output_json_text(compilation, diags.diagnostics(), json_options); break;
      case OutputFormat::svg: bytes = emit::contact_sheet_svg(compilation, svg_options); break;
      case OutputFormat::bvh: bytes = animation::write_bvh(*models.skeleton, animations.front()); break;
      case OutputFormat::gltf:
        bytes = animation::write_gltf(*models.skeleton, gltf_signs(*module, solved, animations, seconds_per_unit));
        break;
      case OutputFormat::glb:
        bytes = animation::write_glb(*models.skeleton, gltf_signs(*module, solved, animations, seconds_per_unit));
        break;
    }
    outputs.push_back({item.path, std::move(bytes)});
  }

  if (output.empty()) {  // one format, to stdout
    std::cout << outputs.front().bytes;
    std::cout.flush();
    return std::cout ? exit_code : kExitUsage;
  }
  if (std::string err = emit::write_outputs(outputs); !err.empty()) {
    std::cerr << "zebc compile: error: " << err << "\n";
    return kExitUsage;
  }
  print_summary(*module, solved, sources);
  for (const emit::OutputFile& f : outputs) std::cout << "wrote " << f.path.string() << "\n";
  std::cout.flush();
  return std::cout ? exit_code : kExitUsage;
}

const CommandRegistration kRegistration("compile", "solve every key posture of a file's signs and write JSON or SVG",
                                        run_compile);

}  // namespace
}  // namespace zebc::driver
