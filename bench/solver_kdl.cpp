// The IK anchor (anchors/kdl-bench of the shared data folder, ZEBC_SHARED_DIR; issue 6): our solver on the
// 2000 palm-centre targets (position and full rotation) of Orocos KDL's
// benchmark, on a skeleton file reproducing its 9-DOF arm (bench/kdl/arm9.json).
// Success as in kdl-bench: every joint within its limits, |dp| < 1e-3 units,
// |drot| < 1e-3 rad (the angle of R_target^T R). Time: steady_clock around
// each solve. First checks that our FK of each target's joint vector gives
// its pose (the chain is reproduced exactly).
//
//   build/bench/solver_kdl [--targets N] [--explore N] [--refine M] [--iterations I]
//                          [--method dls|jt] [--seed S] [--csv PATH] [--all]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "backend/dependencies/joint_dependencies.h"
#include "backend/kinematics/forward_kinematics.h"
#include "backend/skeleton/load.h"
#include "backend/solver/solve.h"

namespace {
using namespace zebc;

struct KdlTarget {
  std::vector<double> q;  // radians
  Eigen::Vector3d p;
  Eigen::Matrix3d r;
};

std::vector<KdlTarget> read_targets(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    fmt::print(stderr, "solver_kdl: cannot open {} (the KDL anchor's targets, anchors/kdl-bench of the shared data folder: cmake -DZEBC_SHARED_DIR=DIR, or --csv FILE)\n", path);
    std::exit(2);
  }
  std::vector<KdlTarget> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) v.push_back(std::strtod(cell.c_str(), nullptr));
    if (v.size() != 1 + 9 + 3 + 9) continue;
    KdlTarget t;
    t.q.assign(v.begin() + 1, v.begin() + 10);
    t.p = Eigen::Vector3d(v[10], v[11], v[12]);
    for (int i = 0; i < 9; ++i) t.r(i / 3, i % 3) = v[13 + static_cast<std::size_t>(i)];
    out.push_back(t);
  }
  return out;
}

double percentile(std::vector<double> v, double f) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(f * static_cast<double>(v.size())))];
}

// The solver's parameters for the anchor, before the options.
solver::SolverParams anchor_params() {
  solver::SolverParams params;
  // The anchor asks for 1e-3 in position and rotation: accept only converged
  // postures (the product score within 1e-9 of 1: position ~1e-9 units,
  // rotation ~6e-5 rad), and stop at the first one, since no comfort is involved.
  params.acceptance = 1 - 1e-9;
  // kdl-bench judges 1e-3 units and 1e-3 rad: met only at the acceptance score, not the signing tolerances.
  params.place_tolerance_cm = 0;
  params.along_tolerance_deg = 0;
  params.perp_tolerance_deg = 0;
  params.place_weight = 1;  // an exact pose: the weight changes nothing but the path
  params.stop_at_first_accepted = true;
  params.continuity = 0;
  params.exploration_count = 32;
  params.refine_count = 8;
  params.max_iterations = 30;
  params.min_distance_deg = 20;
  return params;
}

// What the run was asked for on the command line.
struct KdlRun {
  std::string csv = std::string(ZEBC_SHARED_DIR) + "/anchors/kdl-bench/targets.csv";
  std::size_t limit = 0;  // --targets N: the first N targets only (0: all)
  bool print_failures = false;  // --failures: each failed target printed as it comes
  solver::SolverParams params = anchor_params();
};

// The run, or the exit code for an unknown option or method (an option
// missing its value exits with 2 at once).
std::variant<KdlRun, int> parse_args(int argc, char** argv) {
  KdlRun run;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        fmt::print(stderr, "{} needs a value\n", a);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--targets") run.limit = std::stoul(next());
    else if (a == "--explore") run.params.exploration_count = std::stoi(next());
    else if (a == "--refine") run.params.refine_count = std::stoi(next());
    else if (a == "--iterations") run.params.max_iterations = std::stoi(next());
    else if (a == "--distance") run.params.min_distance_deg = std::stod(next());
    else if (a == "--damping") run.params.damping = std::stod(next());
    else if (a == "--seed") run.params.seed = std::stoull(next());
    else if (a == "--csv") run.csv = next();
    else if (a == "--all") run.params.stop_at_first_accepted = false;
    else if (a == "--failures") run.print_failures = true;
    else if (a == "--method") {
      auto m = solver::parse_method(next());
      if (!m) {
        fmt::print(stderr, "--method is dls or jt\n");
        return 2;
      }
      run.params.method = *m;
    } else {
      fmt::print(stderr, "unknown option {}\n", a);
      return 2;
    }
  }
  return run;
}

// The arm and what the targets are about on it: the palm centre (position)
// and the tip's frame (rotation: its direction and normal are R's first two columns).
struct Arm {
  const skeleton::Model& model;
  skeleton::SiteId palm;
  skeleton::BoneAxes tip;
};

// The chain check: our FK of KDL's joint vectors must give KDL's poses.
void check_chain(const Arm& arm, kinematics::Data& data, const std::vector<KdlTarget>& targets) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  double worst_p = 0, worst_r = 0;
  for (const KdlTarget& t : targets) {
    skeleton::Posture q(9);
    for (int k = 0; k < 9; ++k) q[k] = t.q[static_cast<std::size_t>(k)] * kDeg;
    kinematics::forward_kinematics(arm.model, data, q);
    worst_p = std::max(worst_p, (kinematics::site_position(arm.model, data, arm.palm) - t.p).norm());
    worst_r = std::max(worst_r, (kinematics::bone_direction(data, arm.tip) - t.r.col(0)).norm() +
                                    (kinematics::bone_normal(data, arm.tip) - t.r.col(1)).norm());
  }
  fmt::print("chain check: our FK of KDL's joint vectors, worst |dp| {:.2e} units, worst axis error {:.2e}\n",
             worst_p, worst_r);
}

// Target `i` as a problem: the palm centre at p, the tip's direction and
// normal along R's first two columns, from `start`.
solver::Problem target_problem(const Arm& arm, const KdlTarget& t, const skeleton::Posture& start, std::size_t i) {
  solver::Problem problem;
  problem.start = start;
  problem.stream = static_cast<int>(i);
  problem.constraints.push_back(solver::place(arm.model, arm.palm, solver::Target::fixed(t.p), "palm centre"));
  problem.constraints.push_back(
      solver::orient_along(solver::Subject::direction(arm.tip), solver::Target::fixed(t.r.col(0)), "x"));
  problem.constraints.push_back(
      solver::orient_along(solver::Subject::normal(arm.tip), solver::Target::fixed(t.r.col(1)), "y"));
  return problem;
}

// kdl-bench's two errors of a posture: |dp| (units) and the angle of
// R_target^T R (radians).
struct PoseError {
  double dp = 0, drot = 0;
};

PoseError pose_error(const Arm& arm, kinematics::Data& data, const KdlTarget& t, const skeleton::Posture& posture) {
  kinematics::forward_kinematics(arm.model, data, posture);
  PoseError e;
  e.dp = (kinematics::site_position(arm.model, data, arm.palm) - t.p).norm();
  Eigen::Matrix3d r;
  r.col(0) = kinematics::bone_direction(data, arm.tip);
  r.col(1) = kinematics::bone_normal(data, arm.tip);
  r.col(2) = r.col(0).cross(r.col(1));
  e.drot = Eigen::AngleAxisd(t.r.transpose() * r).angle();
  return e;
}

// What the solves add up to: every solve's time, the successes' times, and the counts the report prints.
struct Tally {
  std::vector<double> times_us, ok_times_us;
  int success = 0, within = 0, accepted = 0;
  long iterations = 0, refined = 0;
  int from_exploration = 0;
};

// Every target solved from KDL's seed and judged as kdl-bench does; with
// --failures, each failure printed as it comes.
Tally solve_targets(const Arm& arm, kinematics::Data& data, const std::vector<KdlTarget>& targets,
                    const KdlRun& run) {
  skeleton::Posture mid(9);
  mid << 15, 7.5, 65, 0, 80, 75, 75, 5, 10;  // KDL's seed, as candidate 0
  Tally tally;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const KdlTarget& t = targets[i];
    const solver::Problem problem = target_problem(arm, t, mid, i);
    const auto t0 = std::chrono::steady_clock::now();
    const solver::Solution s = solver::solve(arm.model, problem, run.params);
    const auto t1 = std::chrono::steady_clock::now();
    const double us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    tally.times_us.push_back(us);
    const PoseError e = pose_error(arm, data, t, s.posture);
    const bool in_limits = dependencies::within_ranges(arm.model, s.posture, 0.0);
    tally.within += in_limits;
    tally.accepted += s.accepted;
    tally.iterations += s.stats.iterations;
    tally.refined += s.stats.refined;
    tally.from_exploration += s.stats.from_exploration;
    if (in_limits && e.dp < 1e-3 && e.drot < 1e-3) {
      ++tally.success;
      tally.ok_times_us.push_back(us);
    } else if (run.print_failures) {
      fmt::print("failure #{}: dp {:.2e} drot {:.2e} within {} score {:.9f} refined {} iterations {}\n", i, e.dp,
                 e.drot, in_limits, s.ik_score, s.stats.refined, s.stats.iterations);
    }
  }
  return tally;
}

// The parameters, the success rate and the times, then a RESULT line in kdl-bench's own format to set beside
// its output.
void print_report(const solver::SolverParams& params, std::size_t targets, const Tally& tally) {
  const std::vector<double>& times_us = tally.times_us;
  const double n = static_cast<double>(targets);
  fmt::print("params: method {} explore {} refine {} min_distance {} deg iterations {} damping {} acceptance 1-1e-9 "
             "stop_at_first_accepted {} seed {}\n",
             solver::method_name(params.method), params.exploration_count, params.refine_count,
             params.min_distance_deg, params.max_iterations, params.damping, params.stop_at_first_accepted,
             params.seed);
  fmt::print("targets {}  success {} ({:.2f} %)  within limits {}  accepted {}\n", targets, tally.success,
             100.0 * tally.success / n, tally.within, tally.accepted);
  fmt::print("time per solve (us): median {:.1f}  p95 {:.1f}  mean {:.1f}  max {:.1f}; over successes median {:.1f}\n",
             percentile(times_us, 0.5), percentile(times_us, 0.95),
             [&] { double s = 0; for (double v : times_us) s += v; return s / n; }(), percentile(times_us, 1.0),
             percentile(tally.ok_times_us, 0.5));
  fmt::print("mean refined {:.2f}  mean iterations {:.2f}  accepted straight from exploration {}\n",
             static_cast<double>(tally.refined) / n, static_cast<double>(tally.iterations) / n,
             tally.from_exploration);
  fmt::print("RESULT,zebc_solver,{},{},{:.1f},{:.1f}\n", targets, tally.success, percentile(times_us, 0.5),
             percentile(times_us, 0.95));
}
}  // namespace

int main(int argc, char** argv) {
  auto parsed = parse_args(argc, argv);
  if (const int* code = std::get_if<int>(&parsed)) return *code;
  const KdlRun& run = std::get<KdlRun>(parsed);
  const skeleton::Model model = skeleton::load_model(std::string(ZEBC_SOURCE_DIR) + "/bench/kdl/arm9.json");
  std::vector<KdlTarget> targets = read_targets(run.csv);
  if (run.limit > 0 && run.limit < targets.size()) targets.resize(run.limit);
  const Arm arm{model, *skeleton::find_site(model, "PALM"), *skeleton::find_bone_vector(model, "tip")};
  kinematics::Data data(model);
  check_chain(arm, data, targets);
  const Tally tally = solve_targets(arm, data, targets, run);
  print_report(run.params, targets.size(), tally);
  return 0;
}
