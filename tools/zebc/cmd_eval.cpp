// `zebc eval [--examples DIR] [--handshapes FILE] [--seeds S] [--hs-solves K]
// [--svg FILE] [solver options] [--stdlib DIR]`: the thesis' chapter IV
// protocol (docs/anatomy.md sections 3 and 6.7) rerun on our solver, printed beside
// the thesis' figures:
//  - the seven signs (DIR/table.zbd, miroir, appartement, froid, arbre, a_moi,
//    vingt) x S solves (seeds 1..S): the quantiles of the key postures' IK
//    scores and of the constraint scores, the shares >= 0.99, >= 0.95 and
//    < 0.5, the share of accepted solutions found by exploration alone and
//    after descent (SolveStatistics::from_exploration), and the Pearson
//    correlation between IK score and comfort;
//  - the handshapes (FILE, one sign per handshape) x K solves: the quantiles
//    of the thumb constraints' scores, per handshape the median and minimum.
//    A missing file or a sign that does not lower (a macro not in the
//    stdlib) is reported and left out.
// `--svg FILE` draws the comparison as bars (written to FILE.tmp, then
// renamed). Exit code: 0, 1 if a sign of the seven does not lower, 2 on
// usage or I/O failure.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "backend/compile/comfort_hook.h"
#include "backend/compile/evaluation.h"
#include "backend/compile/solve_module.h"
#include "backend/compile/stdlib_models.h"
#include "backend/emit/svg_view.h"
#include "frontend/diagnostics/engine.h"
#include "ir/passes/lower_and_check.h"
#include "tools/zebc/cmd_eval_realism.h"
#include "tools/zebc/command.h"
#include "tools/zebc/sema_options.h"
#include "tools/zebc/solver_options.h"

namespace zebc::driver {
namespace {

using compile::quantile;
using compile::share_at_least;

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const auto n = static_cast<double>(x.size());
  if (x.size() < 2) return 0;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx /= n, my /= n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0;
}

bool is_thumb(const ir::Constraint& c) {
  if (const auto* s = std::get_if<ir::SiteRef>(&c.subject)) return s->name.rfind("T_", 0) == 0;
  return std::get<ir::BoneVectorRef>(c.subject).bone == "thumb";
}

// One row of the comparison: ours beside the thesis' (negative: no figure).
struct Row {
  std::string what;
  double ours = 0, thesis = -1;
  bool percent = true;
};

// `v` < 0 marks a missing thesis figure (ours are always printed: a
// correlation may be negative).
std::string cell(double v, bool percent, bool ours = false) {
  if (v < 0 && !ours) return "-";
  return percent ? fmt::format("{:.1f} %", 100 * v) : fmt::format("{:.4f}", v);
}

void write_svg(const std::string& path, const std::vector<Row>& rows) {
  const int bar = 14, gap = 10, left = 330, width = 300;
  const int height = 40 + static_cast<int>(rows.size()) * (2 * bar + gap) + 30;
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" font-family=\"sans-serif\" "
      "font-size=\"12\">\n<text x=\"10\" y=\"20\" font-size=\"14\">zebc eval: ours (blue) beside the thesis "
      "(grey)</text>\n",
      left + width + 90, height);
  int y = 40;
  for (const Row& r : rows) {
    svg += fmt::format("<text x=\"10\" y=\"{}\">{}</text>\n", y + bar, emit::xml_escape(r.what));  // "< 0.5"
    const double ours = std::clamp(std::abs(r.ours), 0.0, 1.0);
    svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{:.1f}\" height=\"{}\" fill=\"#3465a4\"/>", left, y,
                       ours * width, bar);
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{}\">{}</text>\n", left + ours * width + 4, y + bar - 2,
                       cell(r.ours, r.percent, true));
    y += bar;
    if (r.thesis >= 0) {
      const double thesis = std::clamp(r.thesis, 0.0, 1.0);
      svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{:.1f}\" height=\"{}\" fill=\"#babdb6\"/>", left, y,
                         thesis * width, bar);
      svg += fmt::format("<text x=\"{:.1f}\" y=\"{}\">{}</text>\n", left + thesis * width + 4, y + bar - 2,
                         cell(r.thesis, r.percent));
    }
    y += bar + gap;
  }
  svg += "</svg>\n";
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << svg;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

int run_eval(std::span<const std::string> args) {
  if (std::find(args.begin(), args.end(), "--realism") != args.end()) return run_eval_realism(args);
  std::string examples = "examples", handshapes = "tests/eval/handshapes.zbd", seeds_text, hs_text, svg;
  SemaArgs sema_args;
  SolverArgs solver_args;
  ArgParser ap("eval", "eval [--examples DIR] [--handshapes FILE] [--seeds S] [--hs-solves K] [--svg FILE]\n"
                       "       zebc eval --realism [PATH...] [--worst K] [--svg FILE] [--json]");
  ap.option("--examples", &examples, "DIR", "where the seven signs' files are (default examples)");
  ap.option("--handshapes", &handshapes, "FILE", "one sign per handshape (default tests/eval/handshapes.zbd)");
  ap.option("--seeds", &seeds_text, "S", "solves per sign, seeds 1..S (default 100)");
  ap.option("--hs-solves", &hs_text, "K", "solves per handshape (default 10)");
  ap.option("--svg", &svg, "FILE", "draw the comparison as an SVG chart");
  add_solver_options(ap, solver_args);
  add_sema_options(ap, sema_args);
  if (auto code = ap.parse(args)) return *code;
  int seeds = 100, hs_solves = 10;
  try {
    if (!seeds_text.empty()) seeds = std::stoi(seeds_text);
    if (!hs_text.empty()) hs_solves = std::stoi(hs_text);
  } catch (const std::exception&) {
    std::cerr << "zebc eval: error: --seeds and --hs-solves take a positive integer\n";
    return kExitUsage;
  }
  if (seeds < 1 || hs_solves < 1) {
    std::cerr << "zebc eval: error: --seeds and --hs-solves take a positive integer\n";
    return kExitUsage;
  }
  auto options = lower_options("eval", sema_args);
  if (!options) return kExitUsage;
  auto params = solver_params("eval", solver_args);
  if (!params) return kExitUsage;
  const std::optional<SolverModels> models = load_solver_models("eval", options->stdlib_dir, solver_args);
  if (!models) return kExitUsage;
  const skeleton::Model& model = models->model();
  const solver::Comfort& comfort = models->comfort;

  // The seven signs.
  std::vector<double> ik, comforts, constraint_scores;
  std::size_t accepted_explore = 0, accepted_descent = 0, solutions = 0;
  for (const std::string& name : compile::thesis_evaluation_signs()) {
    const std::string path = (std::filesystem::path(examples) / (name + ".zbd")).string();
    SourceManager sources;
    diag::DiagnosticEngine quiet(sources);  // no consumer: `zebc check` is where to read them
    auto module = ir::lower_and_check(path, *options, sources, quiet);
    if (!module) return kExitUsage;
    if (quiet.has_errors() || module->signs.empty()) {
      std::cerr << fmt::format("zebc eval: error: {} does not compile (run zebc check {})\n", path, path);
      return kExitInputErrors;
    }
    for (int seed = 1; seed <= seeds; ++seed) {
      solver::SolverParams p = *params;
      p.seed = static_cast<std::uint64_t>(seed);
      const compile::SolvedModule solved = compile::solve_module(model, *module, p, comfort);
      for (const auto& s : solved.signs) {
        for (const auto& k : s.key_postures) {
          ik.push_back(k.solution.ik_score);
          comforts.push_back(k.solution.comfort);
          solutions += 1;
          if (k.solution.accepted) (k.solution.stats.from_exploration ? accepted_explore : accepted_descent) += 1;
          for (const auto& c : k.solution.constraints) constraint_scores.push_back(c.score);
        }
      }
    }
  }
  const auto n = static_cast<double>(std::max<std::size_t>(1, solutions));
  std::vector<Row> rows = {
      {"signs: key postures, IK score >= 0.99", share_at_least(ik, 0.99), 0.70},
      {"signs: key postures, IK score >= 0.95", share_at_least(ik, 0.95), 0.75},
      {"signs: key postures, IK score < 0.5", 1 - share_at_least(ik, 0.5), 0.10},
      {"signs: accepted straight from exploration", static_cast<double>(accepted_explore) / n, 0.42},
      {"signs: accepted after descent", static_cast<double>(accepted_descent) / n, 0.33},
      {"signs: constraint scores >= 0.99", share_at_least(constraint_scores, 0.99), -1},
      {"signs: constraint scores < 0.5", 1 - share_at_least(constraint_scores, 0.5), -1},
      {"signs: Pearson r (IK score, comfort)", pearson(ik, comforts), 0.0113, false},
      {"signs: IK score, minimum", quantile(ik, 0), -1, false},
      {"signs: IK score, 10 % quantile", quantile(ik, 0.1), -1, false},
      {"signs: IK score, median", quantile(ik, 0.5), -1, false},
      {"signs: constraint score, minimum", quantile(constraint_scores, 0), -1, false},
  };

  // The handshapes.
  std::vector<std::string> per_handshape;
  std::vector<double> thumb;
  std::string hs_note;
  if (!std::filesystem::exists(handshapes)) {
    hs_note = fmt::format("handshapes: {} not found: part left out", handshapes);
  } else {
    SourceManager sources;
    diag::DiagnosticEngine quiet(sources);
    auto module = ir::lower_and_check(handshapes, *options, sources, quiet);
    if (!module) return kExitUsage;
    // A sign that did not lower (a macro missing from the stdlib) is not in the module.
    std::ifstream in(handshapes);
    std::size_t declared = 0;
    for (std::string line; std::getline(in, line);) declared += line.rfind("SEQUENCE", 0) == 0;
    if (module->signs.size() < declared) {
      hs_note = fmt::format("handshapes: {} of {} signs of {} do not compile (missing macros?): left out",
                            declared - module->signs.size(), declared, handshapes);
    }
    for (std::uint32_t si = 0; si < module->signs.size(); ++si) {
      std::vector<double> mine;
      for (int seed = 1; seed <= hs_solves; ++seed) {
        solver::SolverParams p = *params;
        p.seed = static_cast<std::uint64_t>(seed);
        const compile::SolvedSign s = compile::solve_sign(model, module->signs[si], si, p, comfort);
        for (const auto& k : s.key_postures) {
          for (std::size_t c = 0; c < k.solution.constraints.size(); ++c) {
            if (is_thumb(module->signs[si].constraint(k.problem.ids[c]))) mine.push_back(k.solution.constraints[c].score);
          }
        }
      }
      thumb.insert(thumb.end(), mine.begin(), mine.end());
      per_handshape.push_back(fmt::format("  {:<10} thumb constraints {:>4}  median {:.4f}  min {:.4f}",
                                          module->signs[si].name, mine.size(), quantile(mine, 0.5), quantile(mine, 0)));
    }
    if (!thumb.empty()) {
      rows.push_back({"handshapes: thumb score, minimum", quantile(thumb, 0), 0.694, false});
      rows.push_back({"handshapes: thumb scores > 0.92", share_at_least(thumb, 0.92 + 1e-12), 0.90});
      rows.push_back({"handshapes: thumb scores > 0.98", share_at_least(thumb, 0.98 + 1e-12), 0.70});
      rows.push_back({"handshapes: thumb scores >= 0.98 (goal 100 %)", share_at_least(thumb, 0.98), -1});
      rows.push_back({"handshapes: thumb score, median", quantile(thumb, 0.5), -1, false});
    }
  }

  std::cout << fmt::format("zebc eval: the seven signs x {} solves ({} key postures), handshapes x {} solves\n",
                           seeds, solutions, hs_solves);
  std::cout << fmt::format("| {:<48} | {:>10} | {:>10} |\n|{:-<50}|{:-<12}|{:-<12}|\n", "figure", "zebc", "thesis", "",
                           "", "");
  for (const Row& r : rows) {
    std::cout << fmt::format("| {:<48} | {:>10} | {:>10} |\n", r.what, cell(r.ours, r.percent, true),
                             cell(r.thesis, r.percent));
  }
  if (!per_handshape.empty()) {
    std::cout << "per handshape:\n";
    for (const std::string& line : per_handshape) std::cout << line << "\n";
  }
  if (!hs_note.empty()) std::cout << hs_note << "\n";
  if (!svg.empty()) {
    try {
      write_svg(svg, rows);
    } catch (const std::exception& e) {
      std::cerr << "zebc eval: error: " << e.what() << "\n";
      return kExitUsage;
    }
  }
  std::cout.flush();
  return std::cout ? kExitOk : kExitUsage;
}

const CommandRegistration kRegistration("eval", "rerun the thesis' chapter IV evaluation (signs and handshapes)",
                                        run_eval);

}  // namespace
}  // namespace zebc::driver
