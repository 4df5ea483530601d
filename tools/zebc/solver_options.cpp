#include "tools/zebc/solver_options.h"

#include <charconv>
#include <cmath>
#include <iostream>
#include <thread>
#include <variant>

#include <fmt/format.h>

namespace zebc::driver {
namespace {

template <class T>
bool parse_number(const std::string& text, T& out) {
  if (text.empty()) return false;
  if constexpr (std::is_floating_point_v<T>) {
    // from_chars for double is in libstdc++ 11+; stay strict about the whole text.
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !std::isfinite(v)) return false;
    out = static_cast<T>(v);
    return true;
  } else {
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && ptr == text.data() + text.size();
  }
}

}  // namespace

void add_solver_options(ArgParser& p, SolverArgs& a) {
  p.option("--explore", &a.exploration, "N", "random postures explored per key posture (default 64)");
  p.option("--min-distance", &a.min_distance, "DEG", "least posture distance between refined candidates (default 10)");
  p.option("--refine", &a.refine, "M", "candidates refined by gradient descent (default 4)");
  p.option("--iterations", &a.iterations, "K", "descent iteration limit per candidate (default 60)");
  p.option("--refine-round", &a.refine_round, "K",
           "candidates are refined side by side in rounds of K iterations (default 10)");
  p.option("--refine-grace", &a.refine_grace, "R",
           "rounds left to the unaccepted candidates once one is accepted (default 1)");
  p.option("--step", &a.step, "S", "descent step scale, 1 = full step (default 1)");
  p.option("--acceptance", &a.acceptance, "T", "IK score at which a posture is accepted (default 0.999)");
  p.option("--method", &a.method, "dls|jt", "descent: damped least squares (default) or Jacobian transpose");
  p.option("--selection", &a.selection, "lexicographic|weighted", "how the final posture is chosen (default lexicographic)");
  p.option("--w-comfort", &a.w_comfort, "W", "comfort weight of --selection weighted (default 0.5)");
  p.option("--w-ik", &a.w_ik, "W", "IK-score weight of --selection weighted (default 0.5)");
  p.option("--continuity", &a.continuity, "C", "penalty per radian of distance to the previous key posture (default 0.05)");
  p.option("--seed", &a.seed, "N", "random seed (default 1); same seed, same bytes");
  p.option("--jobs", &a.jobs, "N", "threads (default: the number of cores); never changes the output");
  p.alias("-j", "--jobs");
  p.flag("--no-comfort", &a.no_comfort, "select with a neutral comfort instead of stdlib/comfort.json");
  p.flag("--free-trunk", &a.free_trunk, "move the trunk from the start, without the upright attempt first");
  p.flag("--hold-trunk", &a.hold_trunk, "keep the trunk at rest throughout: what the arms alone reach (a diagnostic)");
  p.flag("--move-references", &a.move_references,
         "let a body part that a target only reads (e.g. @CHIN, @SH(w)) move to meet the constraint");
  p.flag("--no-natural", &a.no_natural, "keep the selected posture as refined, without the walk down the effort");
  p.option("--natural-iterations", &a.natural_iterations, "K",
           "steps of the walk down the effort once the constraints are met (default 40)");
  p.option("--straighten-steps", &a.straighten_steps, "K",
           "halvings of a bent trunk tried back towards upright, the arms still meeting the constraints (default 3; 0: none)");
}

std::optional<solver::SolverParams> solver_params(const std::string& command, const SolverArgs& a) {
  solver::SolverParams p;
  p.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool ok = true;
  auto bad = [&](const char* option, const std::string& value, const char* expected) {
    std::cerr << fmt::format("zebc {}: error: invalid {} `{}`: expected {}\n", command, option, value, expected);
    ok = false;
  };
  auto integer = [&](const std::string& v, int& out, const char* option) {
    if (!v.empty() && !parse_number(v, out)) bad(option, v, "an integer");
  };
  auto real = [&](const std::string& v, double& out, const char* option) {
    if (!v.empty() && !parse_number(v, out)) bad(option, v, "a number");
  };
  integer(a.exploration, p.exploration_count, "--explore");
  real(a.min_distance, p.min_distance_deg, "--min-distance");
  integer(a.refine, p.refine_count, "--refine");
  integer(a.iterations, p.max_iterations, "--iterations");
  integer(a.refine_round, p.refine_round, "--refine-round");
  integer(a.refine_grace, p.refine_grace, "--refine-grace");
  real(a.step, p.step, "--step");
  real(a.acceptance, p.acceptance, "--acceptance");
  real(a.w_comfort, p.w_comfort, "--w-comfort");
  real(a.w_ik, p.w_ik, "--w-ik");
  real(a.continuity, p.continuity, "--continuity");
  integer(a.jobs, p.jobs, "--jobs");
  integer(a.natural_iterations, p.natural_iterations, "--natural-iterations");
  integer(a.straighten_steps, p.straighten_steps, "--straighten-steps");
  p.upright_first = !a.free_trunk;
  p.hold_trunk = a.hold_trunk;
  if (a.free_trunk && a.hold_trunk) {
    std::cerr << fmt::format("zebc {}: error: --free-trunk and --hold-trunk contradict each other: choose one\n", command);
    ok = false;
  }
  p.hold_references = !a.move_references;
  p.natural = !a.no_natural;
  if (!a.seed.empty() && !parse_number(a.seed, p.seed)) bad("--seed", a.seed, "a non-negative integer");
  if (!a.method.empty()) {
    if (auto m = solver::parse_method(a.method)) p.method = *m;
    else bad("--method", a.method, "dls or jt");
  }
  if (!a.selection.empty()) {
    if (auto s = solver::parse_selection(a.selection)) p.selection = *s;
    else bad("--selection", a.selection, "lexicographic or weighted");
  }
  if (ok && p.jobs > 256) bad("--jobs", a.jobs, "at most 256 threads");
  if (!ok) return std::nullopt;
  if (auto why = solver::validate(p)) {
    std::cerr << fmt::format("zebc {}: error: invalid solver parameters: {}\n", command, *why);
    return std::nullopt;
  }
  return p;
}

std::optional<pipeline::Toolchain> load_toolchain(const std::string& command, const sema::LowerOptions& lower,
                                                  const solver::SolverParams& params, const SolverArgs& args) {
  auto loaded = pipeline::load_toolchain(lower, params,
                                         args.no_comfort ? pipeline::ComfortChoice::neutral : pipeline::ComfortChoice::fitted);
  if (auto* error = std::get_if<std::string>(&loaded)) {
    std::cerr << fmt::format("zebc {}: error: {}\n", command, *error);
    return std::nullopt;
  }
  return std::get<pipeline::Toolchain>(std::move(loaded));
}

}  // namespace zebc::driver
