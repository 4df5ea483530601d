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
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "backend/compile/evaluation.h"
#include "backend/compile/solve_module.h"
#include "backend/compile/stdlib_models.h"
#include "backend/emit/svg_view.h"
#include "backend/pipeline/compilation_unit.h"
#include "frontend/diagnostics/engine.h"
#include "frontend/source/xml_text.h"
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
    svg += fmt::format("<text x=\"10\" y=\"{}\">{}</text>\n", y + bar, zebc::xml_escape(r.what));  // "< 0.5"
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

// What the command was asked for, parsed and checked.
struct EvalRun {
  std::string examples = "examples", handshapes = "tests/eval/handshapes.zbd", svg;
  int seeds = 100, hs_solves = 10;
  std::optional<pipeline::Toolchain> toolchain;
};

std::optional<int> positive(const std::string& text, int fallback) {
  if (text.empty()) return fallback;
  try {
    const int v = std::stoi(text);
    if (v >= 1) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// The run, or the exit code when the arguments are not usable.
std::variant<EvalRun, int> parse_eval_args(std::span<const std::string> args) {
  EvalRun run;
  std::string seeds_text, hs_text;
  SemaArgs sema_args;
  SolverArgs solver_args;
  ArgParser ap("eval", "eval [--examples DIR] [--handshapes FILE] [--seeds S] [--hs-solves K] [--svg FILE]\n"
                       "       zebc eval --realism [PATH...] [--worst K] [--svg FILE] [--json]");
  ap.option("--examples", &run.examples, "DIR", "where the seven signs' files are (default examples)");
  ap.option("--handshapes", &run.handshapes, "FILE", "one sign per handshape (default tests/eval/handshapes.zbd)");
  ap.option("--seeds", &seeds_text, "S", "solves per sign, seeds 1..S (default 100)");
  ap.option("--hs-solves", &hs_text, "K", "solves per handshape (default 10)");
  ap.option("--svg", &run.svg, "FILE", "draw the comparison as an SVG chart");
  add_solver_options(ap, solver_args);
  add_sema_options(ap, sema_args);
  if (auto code = ap.parse(args)) return *code;
  const std::optional<int> seeds = positive(seeds_text, 100), hs_solves = positive(hs_text, 10);
  if (!seeds || !hs_solves) {
    std::cerr << "zebc eval: error: --seeds and --hs-solves take a positive integer\n";
    return kExitUsage;
  }
  run.seeds = *seeds;
  run.hs_solves = *hs_solves;
  auto options = lower_options("eval", sema_args);
  auto params = options ? solver_params("eval", solver_args) : std::nullopt;
  if (!options || !params) return kExitUsage;
  run.toolchain = load_toolchain("eval", *options, *params, solver_args);
  if (!run.toolchain) return kExitUsage;
  return run;
}

// A file lowered quietly (`zebc check` is where to read its diagnostics);
// nothing, after saying why, when it cannot be read.
std::unique_ptr<pipeline::CompilationUnit> lower_quietly(const std::string& path, const EvalRun& run) {
  auto unit = std::make_unique<pipeline::CompilationUnit>(path, *run.toolchain);
  if (unit->lower()) return unit;
  const auto& found = unit->diags().diagnostics();
  std::cerr << fmt::format("zebc eval: error: {}\n", found.empty() ? "it cannot be read" : found.front().message);
  return nullptr;
}

// The seven signs x run.seeds solves: the comparison's first rows, or the
// exit code when a sign does not compile.
std::variant<std::vector<Row>, int> evaluate_signs(const EvalRun& run, std::size_t& solutions) {
  std::vector<double> ik, comforts, constraint_scores;
  std::size_t accepted_explore = 0, accepted_descent = 0;
  for (const std::string& name : compile::thesis_evaluation_signs()) {
    const std::string path = (std::filesystem::path(run.examples) / (name + ".zbd")).string();
    const auto unit = lower_quietly(path, run);
    if (!unit) return kExitUsage;
    if (!unit->solvable() || unit->module().signs.empty()) {
      std::cerr << fmt::format("zebc eval: error: {} does not compile (run zebc check {})\n", path, path);
      return kExitInputErrors;
    }
    for (int seed = 1; seed <= run.seeds; ++seed) {
      solver::SolverParams p = run.toolchain->params;
      p.seed = static_cast<std::uint64_t>(seed);
      for (const auto& s : unit->solve_with(p).signs) {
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
  return std::vector<Row>{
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
}

// The handshapes part: its rows, a line per handshape, and a note on what
// was left out.
struct HandshapeFigures {
  std::vector<Row> rows;
  std::vector<std::string> per_handshape;
  std::string note;
};

// Each handshape's thumb constraint scores over run.hs_solves solves.
std::vector<std::vector<double>> thumb_scores(const EvalRun& run, const pipeline::CompilationUnit& unit) {
  const ir::Module& module = unit.module();
  std::vector<std::vector<double>> per_sign(module.signs.size());
  for (int seed = 1; seed <= run.hs_solves; ++seed) {
    solver::SolverParams p = run.toolchain->params;
    p.seed = static_cast<std::uint64_t>(seed);
    for (const compile::SolvedSign& s : unit.solve_with(p).signs) {
      const ir::Sign& sign = module.signs[s.sign];
      for (const auto& k : s.key_postures)
        for (std::size_t c = 0; c < k.solution.constraints.size(); ++c)
          if (is_thumb(sign.constraint(k.problem.ids[c]))) per_sign[s.sign].push_back(k.solution.constraints[c].score);
    }
  }
  return per_sign;
}

// The count of `SEQUENCE`s the file declares (a sign that does not lower,
// a macro missing from the stdlib, is not in the module).
std::size_t declared_signs(const std::string& path) {
  std::ifstream in(path);
  std::size_t declared = 0;
  for (std::string line; std::getline(in, line);) declared += line.rfind("SEQUENCE", 0) == 0;
  return declared;
}

std::optional<HandshapeFigures> evaluate_handshapes(const EvalRun& run) {
  HandshapeFigures f;
  if (!std::filesystem::exists(run.handshapes)) {
    f.note = fmt::format("handshapes: {} not found: part left out", run.handshapes);
    return f;
  }
  const auto unit = lower_quietly(run.handshapes, run);
  if (!unit) return std::nullopt;
  const ir::Module& module = unit->module();
  const std::size_t declared = declared_signs(run.handshapes);
  if (module.signs.size() < declared)
    f.note = fmt::format("handshapes: {} of {} signs of {} do not compile (missing macros?): left out",
                         declared - module.signs.size(), declared, run.handshapes);
  std::vector<double> thumb;
  const std::vector<std::vector<double>> per_sign = thumb_scores(run, *unit);
  for (std::uint32_t si = 0; si < module.signs.size(); ++si) {
    const std::vector<double>& mine = per_sign[si];
    thumb.insert(thumb.end(), mine.begin(), mine.end());
    f.per_handshape.push_back(fmt::format("  {:<10} thumb constraints {:>4}  median {:.4f}  min {:.4f}",
                                          module.signs[si].name, mine.size(), quantile(mine, 0.5), quantile(mine, 0)));
  }
  if (thumb.empty()) return f;
  f.rows = {{"handshapes: thumb score, minimum", quantile(thumb, 0), 0.694, false},
            {"handshapes: thumb scores > 0.92", share_at_least(thumb, 0.92 + 1e-12), 0.90},
            {"handshapes: thumb scores > 0.98", share_at_least(thumb, 0.98 + 1e-12), 0.70},
            {"handshapes: thumb scores >= 0.98 (goal 100 %)", share_at_least(thumb, 0.98), -1},
            {"handshapes: thumb score, median", quantile(thumb, 0.5), -1, false}};
  return f;
}

void print_report(const EvalRun& run, std::size_t solutions, const std::vector<Row>& rows,
                  const HandshapeFigures& hands) {
  std::cout << fmt::format("zebc eval: the seven signs x {} solves ({} key postures), handshapes x {} solves\n",
                           run.seeds, solutions, run.hs_solves);
  std::cout << fmt::format("| {:<48} | {:>10} | {:>10} |\n|{:-<50}|{:-<12}|{:-<12}|\n", "figure", "zebc", "thesis", "",
                           "", "");
  for (const Row& r : rows) {
    std::cout << fmt::format("| {:<48} | {:>10} | {:>10} |\n", r.what, cell(r.ours, r.percent, true),
                             cell(r.thesis, r.percent));
  }
  if (!hands.per_handshape.empty()) {
    std::cout << "per handshape:\n";
    for (const std::string& line : hands.per_handshape) std::cout << line << "\n";
  }
  if (!hands.note.empty()) std::cout << hands.note << "\n";
}

int run_eval(std::span<const std::string> args) {
  if (std::find(args.begin(), args.end(), "--realism") != args.end()) return run_eval_realism(args);
  auto parsed = parse_eval_args(args);
  if (const int* code = std::get_if<int>(&parsed)) return *code;
  const EvalRun& run = std::get<EvalRun>(parsed);
  std::size_t solutions = 0;
  auto signs = evaluate_signs(run, solutions);
  if (const int* code = std::get_if<int>(&signs)) return *code;
  std::vector<Row> rows = std::get<std::vector<Row>>(std::move(signs));
  const std::optional<HandshapeFigures> hands = evaluate_handshapes(run);
  if (!hands) return kExitUsage;
  rows.insert(rows.end(), hands->rows.begin(), hands->rows.end());
  print_report(run, solutions, rows, *hands);
  if (!run.svg.empty()) {
    try {
      write_svg(run.svg, rows);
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
