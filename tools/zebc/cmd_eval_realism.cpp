// `zebc eval --realism [PATH...] [--worst K] [--svg FILE] [--json] [solver
// options]`: the realism rates (backend/compile/realism.h) of every key
// posture of the signs under PATH (files, or folders' *.zbd; default
// `examples examples/lexicon`) solved at the given options (zebc's
// defaults, seed 1): the rates beside the goals, then the worst K
// (default 12) key postures by each rate, and with --svg the worst K by
// their sum (trunk + head + idle weak arm) drawn as a contact sheet. The
// same figures as `realism.py` on `zebc compile --format json` outputs.
// Exit code: 0, 1 if a file does not compile, 2 on usage or I/O failure (a
// missing file among them, as `zebc check`).
#include <algorithm>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "backend/compile/realism.h"
#include "backend/compile/stdlib_models.h"
#include "backend/emit/output_files.h"
#include "backend/emit/svg_worst.h"
#include "backend/pipeline/compilation_unit.h"
#include "frontend/diagnostics/engine.h"
#include "tools/zebc/cmd_eval_realism.h"
#include "tools/zebc/command.h"
#include "tools/zebc/sema_options.h"
#include "tools/zebc/solver_options.h"

namespace zebc::driver {
namespace {

namespace fs = std::filesystem;

// A compiled file: its module and solutions live as long as the rows that
// point into them.
using SolvedFile = std::unique_ptr<pipeline::CompilationUnit>;

std::vector<std::string> input_files(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    if (!fs::is_directory(p)) {
      files.push_back(p);
      continue;
    }
    std::vector<std::string> here;
    for (const fs::directory_entry& e : fs::directory_iterator(p)) {
      if (e.is_regular_file() && e.path().extension() == ".zbd") here.push_back(e.path().string());
    }
    std::sort(here.begin(), here.end());
    files.insert(files.end(), here.begin(), here.end());
  }
  return files;
}

// One measure of a row, and whether the row counts for it.
struct Measure {
  const char* name;
  const char* unit;
  std::function<bool(const compile::KeyPostureRealism&)> counts;
  std::function<double(const compile::KeyPostureRealism&)> value;
};

std::vector<Measure> measures() {
  using R = compile::KeyPostureRealism;
  return {
      {"trunk", "deg", [](const R& r) { return !r.trunk_constrained; }, [](const R& r) { return r.trunk_deg; }},
      {"neck/head", "deg", [](const R& r) { return !r.head_constrained; }, [](const R& r) { return r.head_deg; }},
      {"idle weak arm", "deg", [](const R& r) { return !r.weak_constrained; }, [](const R& r) { return r.weak_arm_deg; }},
      {"elbow above shoulder", "cm", [](const R& r) { return r.elbow_up; }, [](const R& r) { return r.elbow_rise_cm; }},
      {"DOFs at a limit", "", [](const R&) { return true; }, [](const R& r) { return double(r.at_limit); }},
  };
}

// The sum the contact sheet ranks by (realism.py's "worst").
double badness(const compile::KeyPostureRealism& r) {
  return r.trunk_deg + r.head_deg + (r.weak_constrained ? 0.0 : r.weak_arm_deg);
}

std::vector<std::size_t> worst(const std::vector<compile::KeyPostureRealism>& rows, const Measure& m, std::size_t k) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (m.counts(rows[i]) && m.value(rows[i]) > 0) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return m.value(rows[a]) > m.value(rows[b]); });
  if (order.size() > k) order.resize(k);
  return order;
}

std::string label(const compile::KeyPostureRealism& r) { return fmt::format("{}#{}", r.sign, r.key_posture); }

std::string figures(const compile::KeyPostureRealism& r) {
  return fmt::format("trunk {:.0f}°, head {:.0f}°, weak arm {:.0f}°{}, at limit {}", r.trunk_deg, r.head_deg,
                     r.weak_arm_deg, r.weak_constrained ? " (used)" : "", r.at_limit) +
         (r.elbow_up ? fmt::format(", elbow +{:.0f} cm", r.elbow_rise_cm) : std::string());
}

std::string pct(std::size_t k, std::size_t n) {
  return fmt::format("{:.0f} %", n ? 100.0 * static_cast<double>(k) / static_cast<double>(n) : 0.0);
}

void print_rates(const compile::RealismRates& r) {
  std::cout << fmt::format("key postures: {}\n", r.key_postures);
  std::cout << fmt::format("trunk over 10 deg (no trunk constraint): {} of {} (goal <= 5 %); over 25: {}\n",
                           pct(r.trunk_moved, r.trunk_free), r.trunk_free, pct(r.trunk_bent, r.trunk_free));
  std::cout << fmt::format("neck/head over 10 deg (no head constraint): {} of {} (goal 0 %)\n",
                           pct(r.head_moved, r.head_free), r.head_free);
  std::cout << fmt::format("idle weak arm moved over 5 deg: {} of {} (goal 0)\n", r.weak_moved, r.weak_free);
  std::cout << fmt::format("elbow above shoulder: {} (goal <= 5 %)\n", pct(r.elbow_up, r.key_postures));
  std::cout << fmt::format("arm/trunk/neck DOFs at a limit per key posture: {:.2f} (goal <= 0.25)\n",
                           r.limits_per_key_posture);
  std::cout << fmt::format("comfort: median {:.3f}\n", r.median_comfort);
  std::cout << fmt::format("goals: {}\n", compile::realism_goals_met(r) ? "met" : "not met");
}

void print_worst(const std::vector<compile::KeyPostureRealism>& rows, std::size_t k) {
  for (const Measure& m : measures()) {
    const std::vector<std::size_t> w = worst(rows, m, k);
    std::string line;
    for (std::size_t i : w) line += fmt::format("{}{} {:.1f}{}", line.empty() ? "" : ", ", label(rows[i]), m.value(rows[i]), m.unit);
    std::cout << fmt::format("worst by {}: {}\n", m.name, line.empty() ? "none" : line);
  }
}

struct Run {
  const pipeline::Toolchain& toolchain;
  std::size_t worst;
  std::string svg;
  bool json;
};

// Lowers and solves one file; nullptr (reported) if it does not compile.
SolvedFile solve_file(const Run& run, const std::string& path) {
  auto unit = std::make_unique<pipeline::CompilationUnit>(path, run.toolchain);  // its diagnostics: `zebc check`
  if (!unit->lower() || !unit->solvable()) {
    std::cerr << fmt::format("zebc eval: error: {} does not compile (run zebc check {})\n", path, path);
    return nullptr;
  }
  unit->solve();
  return unit;
}

nlohmann::json rows_json(const std::vector<compile::KeyPostureRealism>& rows, const compile::RealismRates& r) {
  nlohmann::json out = {{"key_postures", r.key_postures},  {"trunk_free", r.trunk_free},
                        {"trunk_over_10", r.trunk_moved},   {"trunk_over_25", r.trunk_bent},
                        {"head_free", r.head_free},         {"head_over_10", r.head_moved},
                        {"weak_free", r.weak_free},         {"weak_moved", r.weak_moved},
                        {"elbow_up", r.elbow_up},           {"limits_per_key_posture", r.limits_per_key_posture},
                        {"median_comfort", r.median_comfort}, {"goals_met", compile::realism_goals_met(r)}};
  out["rows"] = nlohmann::json::array();
  for (const compile::KeyPostureRealism& row : rows) {
    out["rows"].push_back({{"file", row.file}, {"sign", row.sign}, {"key_posture", row.key_posture},
                           {"trunk_deg", row.trunk_deg}, {"head_deg", row.head_deg},
                           {"weak_arm_deg", row.weak_arm_deg}, {"elbow_up", row.elbow_up},
                           {"at_limit", row.at_limit}, {"comfort", row.comfort}});
  }
  return out;
}

std::string sheet(const Run& run, const std::vector<compile::KeyPostureRealism>& rows,
                  const std::vector<const compile::SolvedKeyPosture*>& solved) {
  std::vector<std::size_t> order(rows.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return badness(rows[a]) > badness(rows[b]); });
  if (order.size() > run.worst) order.resize(run.worst);
  std::vector<emit::SheetEntry> entries;
  for (std::size_t i : order) entries.push_back({solved[i], label(rows[i]), figures(rows[i])});
  return emit::key_posture_sheet_svg(
      run.toolchain.model(), fmt::format("zebc eval --realism: the {} key postures that move the trunk, head and idle arm most", entries.size()),
      entries);
}

int realism_report(const Run& run, const std::vector<std::string>& files) {
  for (const std::string& path : files) {
    if (!fs::is_regular_file(path)) {
      std::cerr << fmt::format("zebc eval: error: cannot read `{}`: no such file\n", path);
      return kExitUsage;
    }
  }
  std::vector<SolvedFile> solved;
  for (const std::string& path : files) {
    SolvedFile f = solve_file(run, path);
    if (!f) return kExitInputErrors;
    solved.push_back(std::move(f));
  }
  std::vector<compile::KeyPostureRealism> rows;
  std::vector<const compile::SolvedKeyPosture*> postures;
  for (const SolvedFile& f : solved) {
    std::vector<compile::KeyPostureRealism> mine = compile::realism_rows(run.toolchain.model(), f->module(), f->solved(), f->path());
    rows.insert(rows.end(), mine.begin(), mine.end());
    for (const compile::SolvedSign& s : f->solved().signs)
      for (const compile::SolvedKeyPosture& k : s.key_postures) postures.push_back(&k);
  }
  const compile::RealismRates rates = compile::realism_rates(rows);
  if (run.json) {
    std::cout << rows_json(rows, rates).dump(2) << "\n";
  } else {
    print_rates(rates);
    print_worst(rows, run.worst);
  }
  if (!run.svg.empty()) {
    if (const auto why = emit::write_outputs({{run.svg, sheet(run, rows, postures)}})) {
      std::cerr << "zebc eval: error: " << *why << "\n";
      return kExitUsage;
    }
  }
  std::cout.flush();
  return std::cout ? kExitOk : kExitUsage;
}
}  // namespace

int run_eval_realism(std::span<const std::string> args) {
  std::vector<std::string> paths;
  std::string svg, worst_text;
  bool json = false, realism = false;
  SemaArgs sema_args;
  SolverArgs solver_args;
  ArgParser ap("eval", "eval --realism [PATH...] [--worst K] [--svg FILE] [--json]");
  ap.flag("--realism", &realism, "the realism rates of the signs under PATH (default examples examples/lexicon)");
  ap.option("--worst", &worst_text, "K", "how many key postures each worst list names (default 12)");
  ap.option("--svg", &svg, "FILE", "draw the worst key postures as a contact sheet");
  ap.flag("--json", &json, "print the rates and every key posture's figures as JSON");
  ap.positionals(&paths, "PATH", 0, "sign files, or folders of *.zbd (default examples examples/lexicon)");
  add_solver_options(ap, solver_args);
  add_sema_options(ap, sema_args);
  if (auto code = ap.parse(args)) return *code;
  std::size_t k = 12;
  if (!worst_text.empty()) {
    try {
      k = static_cast<std::size_t>(std::stoul(worst_text));
    } catch (const std::exception&) {
      std::cerr << "zebc eval: error: --worst takes a positive integer\n";
      return kExitUsage;
    }
  }
  if (paths.empty()) paths = {"examples", "examples/lexicon"};
  auto options = lower_options("eval", sema_args);
  auto params = solver_params("eval", solver_args);
  if (!options || !params) return kExitUsage;
  if (!svg.empty()) {
    if (const auto why = emit::check_output_path(svg)) {
      std::cerr << "zebc eval: error: " << *why << "\n";
      return kExitUsage;
    }
  }
  const auto toolchain = load_toolchain("eval", *options, *params, solver_args);
  if (!toolchain) return kExitUsage;
  return realism_report({*toolchain, k, svg, json}, input_files(paths));
}

}  // namespace zebc::driver
