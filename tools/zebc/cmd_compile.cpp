// `zebc compile FILE [-o OUT] [--format json|svg|bvh|gltf|glb|html|all] [--time-unit S]
// [solver options] [--dep NAME=EXPR]... [--deps FILE.json] [--left-handed]
// [--stdlib DIR]`: lowers FILE, runs the IR passes, solves every key posture
// of every sign (backend/compile/solve_module.h) and writes the outputs
// (backend/emit/, backend/animation/): the JSON document (docs/output.md),
// the SVG contact sheets, the BVH and glTF animations, the viewer's page. Without -o the one format asked for goes to stdout; with -o the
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
#include "tools/zebc/compile_run.h"
#include "tools/zebc/viewer_page.h"
#include "tools/zebc/sema_options.h"
#include "tools/zebc/solver_options.h"

namespace zebc::driver {
namespace {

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
    if (item.format == OutputFormat::bvh || item.format == OutputFormat::gltf || item.format == OutputFormat::glb ||
        item.format == OutputFormat::html)
      return true;
  }
  return false;
}

// The viewer's page of the file (docs/viewer.md); throws when the viewer's
// files are missing.
std::string html_page(const CompiledFile& compiled, const CompileSettings& settings) {
  std::string error;
  const auto assets = load_viewer_assets(error);
  if (!assets) throw std::runtime_error(error);
  return view_page(*assets, {compiled_view(compiled, settings)}, settings, nullptr);
}

// Per key posture, its IK score, comfort and constraints met (stdout, with -o).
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
                                 c.residual, c.kind == solver::ConstraintKind::Place ? "cm" : "deg");
      }
    }
  }
}

// Every output's bytes, in the plan's order; throws what the writers throw.
std::vector<emit::OutputFile> render_outputs(const OutputPlan& plan, const CompiledFile& compiled,
                                             const CompileSettings& settings, bool frames) {
  const skeleton::Model& model = settings.toolchain.model();
  const ir::Module& module = compiled.unit.module();
  const emit::Compilation compilation{model, module, compiled.unit.solved(), compiled.unit.sources()};
  const double seconds_per_unit = settings.animation.time_unit_s;
  emit::SvgOptions svg_options;
  svg_options.time_unit_s = seconds_per_unit;
  std::vector<emit::OutputFile> outputs;
  for (const OutputPlan::Item& item : plan.items) {
    std::string bytes;
    switch (item.format) {
      case OutputFormat::json:
        bytes = emit::output_json_text(compilation, compiled.unit.diags().diagnostics(), json_output_options(compiled, settings, frames));
        break;
      case OutputFormat::svg: bytes = emit::contact_sheet_svg(compilation, svg_options); break;
      case OutputFormat::bvh: bytes = animation::write_bvh(model, compiled.animations.front()); break;
      case OutputFormat::gltf:
        bytes = animation::write_gltf(model, gltf_signs(module, compiled.unit.solved(), compiled.animations, seconds_per_unit));
        break;
      case OutputFormat::glb:
        bytes = animation::write_glb(model, gltf_signs(module, compiled.unit.solved(), compiled.animations, seconds_per_unit));
        break;
      case OutputFormat::html: bytes = html_page(compiled, settings); break;
    }
    outputs.push_back({item.path, std::move(bytes)});
  }
  return outputs;
}

// A BVH file holds one skeleton's one animation: one sign.
bool bvh_fits(const OutputPlan& plan, const CompiledFile& compiled) {
  for (const OutputPlan::Item& item : plan.items) {
    if (item.format != OutputFormat::bvh || compiled.unit.module().signs.size() == 1) continue;
    std::cerr << fmt::format("zebc compile: error: a BVH file holds one sign's animation, and `{}` has {} signs: "
                             "put each sign in its own file, or use --format json --frames\n",
                             compiled.unit.path(), compiled.unit.module().signs.size());
    return false;
  }
  return true;
}

// Writes the outputs (stdout for one format without -o) and the summary.
int write_compiled(const OutputPlan& plan, const std::string& output, const CompiledFile& compiled,
                   const CompileSettings& settings, bool frames, int exit_code) {
  std::vector<emit::OutputFile> outputs;
  try {
    outputs = render_outputs(plan, compiled, settings, frames);
  } catch (const std::exception& e) {
    std::cerr << "zebc compile: error: " << e.what() << "\n";
    return kExitUsage;
  }
  if (output.empty()) {  // one format, to stdout
    std::cout << outputs.front().bytes;
    std::cout.flush();
    return std::cout ? exit_code : kExitUsage;
  }
  if (auto err = emit::write_outputs(outputs)) {
    std::cerr << "zebc compile: error: " << *err << "\n";
    return kExitUsage;
  }
  print_summary(compiled.unit.module(), compiled.unit.solved(), compiled.unit.sources());
  for (const emit::OutputFile& f : outputs) std::cout << "wrote " << f.path.string() << "\n";
  std::cout.flush();
  return std::cout ? exit_code : kExitUsage;
}

int run_compile(std::span<const std::string> args) {
  std::vector<std::string> files;
  CompileArgs compile_args;
  bool frames = false;
  std::string output, format = "json";
  ArgParser ap("compile",
               "compile FILE [-o OUT] [--format json|svg|bvh|gltf|glb|html|all] [solver options] [--dep NAME=EXPR]... [--stdlib DIR]");
  ap.positionals(&files, "FILE", 1, "the Zebedee file (.zbd) whose signs to compile");
  ap.option("--output", &output, "OUT",
            "the output file (stdout without it); with --format all a path prefix: OUT.json, OUT.svg, OUT.bvh, OUT.gltf, OUT.html");
  ap.alias("-o", "--output");
  ap.option("--format", &format, "FORMAT", "json (default), svg, bvh, gltf, glb, html or all");
  ap.flag("--frames", &frames, "also write the animation's frames in the JSON output");
  add_compile_options(ap, compile_args);
  if (auto code = ap.parse(args)) return *code;
  if (files.size() != 1) {
    std::cerr << "zebc compile: error: expected one FILE, got " << files.size() << "\n";
    return kExitUsage;
  }
  const auto plan = plan_outputs(format, output);
  if (!plan) return kExitUsage;
  for (const OutputPlan::Item& item : plan->items) {
    if (item.path.empty()) continue;
    if (auto err = emit::check_output_path(item.path)) {
      std::cerr << "zebc compile: error: " << *err << "\n";
      return kExitUsage;
    }
  }
  const auto settings = compile_settings("compile", compile_args);
  if (!settings) return kExitUsage;

  diag::TextRenderer text(std::cerr);
  const auto compiled = lower_file(files[0], *settings, &text);
  if (!compiled->unit.lowered() || compiled->unit.diags().has_errors() || !bvh_fits(*plan, *compiled)) {
    compiled->unit.diags().finish();
    if (!compiled->unit.lowered()) return kExitUsage;
    return compiled->unit.diags().has_errors() ? kExitInputErrors : kExitUsage;
  }
  solve_file(*compiled, *settings, needs_animation(*plan) || frames);
  // From here on the diagnostics are the solver's (an unreachable target, a
  // posture under the acceptance threshold): the outputs are still written,
  // since they show the best posture found, and the exit code says 1.
  const int exit_code = compiled->unit.diags().has_errors() ? kExitInputErrors : kExitOk;
  return write_compiled(*plan, output, *compiled, *settings, frames, exit_code);
}

const CommandRegistration kRegistration("compile", "solve every key posture of a file's signs and write JSON or SVG",
                                        run_compile);

}  // namespace
}  // namespace zebc::driver
