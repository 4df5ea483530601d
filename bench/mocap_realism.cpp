// mocap_realism: the solver measured against people (issue 15, docs/evaluation.md
// "Against people: CMU motion capture"). Every CMU take is retargeted to our
// skeleton (the comfort fit's retargeting); in the frames where the person
// stands upright with a hand in the signing space (backend/realism), that
// hand's palm position and orientation become a posture problem, solved from
// the rest posture by each configuration of bench/mocap_configurations.h;
// the solved arm is compared with the person's: elbow position, swivel
// angle, trunk. The comfort model used on a subject's frames is fitted
// without that subject (cross-validation by subject).
//
//   build/bench/mocap_realism [--data DIR] [--stride K] [--jobs N] [--subjects 1,2] [--config NAME]...
//                             [--json] [--csv FILE]
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "backend/comfort/fit_takes.h"
#include "backend/compile/comfort_hook.h"
#include "backend/compile/evaluation.h"
#include "backend/compile/stdlib_models.h"
#include "backend/kinematics/forward_kinematics.h"
#include "backend/realism/arm_swivel.h"
#include "backend/realism/mocap_frames.h"
#include "backend/realism/palm_problem.h"
#include "backend/realism/posture_comparison.h"
#include "backend/solver/solve.h"
#include "mocap_configurations.h"
#include "mocap_summary.h"

using namespace zebc;
namespace fs = std::filesystem;
using bench::ArmSample;
using bench::Baseline;
using bench::Spread;
using bench::FrameResult;
using bench::Summary;
using compile::quantile;

namespace {

struct Options {
  fs::path data = fs::path(ZEBC_SHARED_DIR) / "data" / "mocap" / "cmu-iclone";
  // Every qualifying frame: the whole run takes seconds at the default
  // configurations (60 fps frames are strongly correlated, so a stride
  // changes the figures little: docs/evaluation.md).
  std::size_t stride = 1;
  int jobs = 2;
  fs::path csv;  // --csv FILE: one row per frame, configuration and arm
  std::vector<int> subjects;         // empty: all
  std::vector<std::string> configs;  // empty: all
  bool json = false;
};

constexpr const char* kUsage =
    "usage: mocap_realism [--data DIR] [--stride K] [--jobs N] [--subjects 1,2] [--config NAME]... [--json] "
    "[--csv FILE]\n";

std::vector<int> parse_subjects(const std::string& list) {
  std::vector<int> out;
  std::size_t begin = 0;
  while (begin <= list.size()) {
    const std::size_t end = std::min(list.find(',', begin), list.size());
    if (end > begin) out.push_back(std::atoi(list.substr(begin, end - begin).c_str()));
    begin = end + 1;
  }
  return out;
}

std::optional<Options> parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--data" && has_value) o.data = argv[++i];
    else if (a == "--stride" && has_value) o.stride = static_cast<std::size_t>(std::max(1, std::atoi(argv[++i])));
    else if (a == "--jobs" && has_value) o.jobs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--subjects" && has_value) o.subjects = parse_subjects(argv[++i]);
    else if (a == "--config" && has_value) o.configs.push_back(argv[++i]);
    else if (a == "--csv" && has_value) o.csv = argv[++i];
    else if (a == "--json") o.json = true;
    else return std::nullopt;
  }
  return o;
}

struct Run {
  const skeleton::Model& model;
  const comfort::RetargetedTakes& takes;
  const realism::SelectedFrames& selected;
  const std::map<int, solver::Comfort>& held_out;  // per subject
  const std::map<int, solver::Comfort>& held_out_signing;  // per subject, fitted on signing-space frames
};

FrameResult solve_frame(const Run& run, const bench::MocapConfiguration& config, const realism::PalmProblem& palms,
                        const realism::PostureComparer& comparer, std::size_t index, kinematics::Data& person,
                        kinematics::Data& solved) {
  const realism::MocapFrame& f = run.selected.frames[index];
  kinematics::forward_kinematics(run.model, person, run.takes.takes[f.take].postures[f.posture]);
  const solver::Problem problem = palms.build(person, f.hands, static_cast<int>(index));
  solver::SolverParams params;
  config.set(params);
  params.jobs = 1;  // the frames are spread over the threads instead
  static const solver::Comfort neutral = solver::neutral_comfort;
  const solver::Comfort& comfort =
      !config.comfort ? neutral : (config.signing_comfort ? run.held_out_signing : run.held_out).at(f.subject);
  const auto t0 = std::chrono::steady_clock::now();
  const solver::Solution s = solver::solve(run.model, problem, params, comfort);
  const auto t1 = std::chrono::steady_clock::now();
  kinematics::forward_kinematics(run.model, solved, s.posture);
  FrameResult r;
  r.comparison = comparer.compare(person, solved, f.hands);
  r.all_met = std::all_of(s.constraints.begin(), s.constraints.end(), [](const auto& c) { return c.met; });
  r.ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  return r;
}

// Every selected frame under one configuration, on `jobs` threads (each
// frame's result lands in its slot: the output does not depend on `jobs`).
std::vector<FrameResult> run_configuration(const Run& run, const bench::MocapConfiguration& config, int jobs) {
  std::vector<FrameResult> results(run.selected.frames.size());
  const realism::PalmProblem palms(run.model);
  const realism::PostureComparer comparer(run.model);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    kinematics::Data person(run.model), solved(run.model);
    for (std::size_t i = next++; i < results.size(); i = next++)
      results[i] = solve_frame(run, config, palms, comparer, i, person, solved);
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < jobs; ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  return results;
}

// The comfort model of each subject's frames, fitted on the other subjects' takes.
std::map<int, solver::Comfort> held_out_comfort(const skeleton::Model& model, const comfort::RetargetedTakes& takes,
                                                const realism::SelectedFrames& selected) {
  std::map<int, solver::Comfort> out;
  for (const auto& [subject, counts] : selected.per_subject) {
    if (counts.selected == 0) continue;  // no frame to solve with it
    comfort::TakeExclusion exclude{{fmt::format("{:03}_", subject)}};
    const comfort::FitReport fit = comfort::fit_comfort_model(model, takes, "mocap_realism", exclude);
    out.emplace(subject, compile::comfort_hook(model, fit.model));
  }
  return out;
}

// The takes with only their frames that `selected` keeps (a hand in the
// signing space, the trunk upright), for a comfort fit of what people do
// there.
comfort::RetargetedTakes signing_frames_only(const comfort::RetargetedTakes& takes,
                                             const realism::SelectedFrames& selected) {
  comfort::RetargetedTakes out = takes;
  for (comfort::RetargetedTake& t : out.takes) {
    t.postures.clear();
    t.trunk_tilt_deg.clear();
  }
  for (const realism::MocapFrame& f : selected.frames) {
    out.takes[f.take].postures.push_back(takes.takes[f.take].postures[f.posture]);
    out.takes[f.take].trunk_tilt_deg.push_back(takes.takes[f.take].trunk_tilt_deg[f.posture]);
  }
  return out;
}

// "001_01.bvh frame 123 (right)": the file's frame number, 1-based.
std::string describe(const Run& run, const ArmSample& a) {
  const realism::MocapFrame& f = run.selected.frames[a.frame];
  const comfort::RetargetedTake& t = run.takes.takes[f.take];
  return fmt::format("{} frame {} ({})", t.file, t.first_frame + f.posture + 1, a.side == 0 ? "left" : "right");
}

}  // namespace

namespace {

// The results of one subject's frames.
std::vector<FrameResult> of_subject(const Run& run, const std::vector<FrameResult>& results, int subject) {
  std::vector<FrameResult> out;
  for (std::size_t i = 0; i < results.size(); ++i)
    if (run.selected.frames[i].subject == subject) out.push_back(results[i]);
  return out;
}

nlohmann::json figures_json(const Summary& s) {
  auto pair = [](const Spread& x) { return nlohmann::json{{"median", x.median}, {"p90", x.p90}}; };
  nlohmann::json swivel = pair(s.swivel_deg), trunk = pair(s.trunk_deg);
  trunk["person_tilt_median"] = s.person_tilt_median;
  trunk["solved_tilt_median"] = s.solved_tilt_median;
  swivel["mean"] = s.swivel_mean;
  swivel["rms"] = s.swivel_rms;
  swivel["signed_median"] = s.swivel_signed_median;
  return {{"frames", s.frames},          {"arms", s.arms},         {"success_rate", s.success},
          {"elbow_cm", pair(s.elbow_cm)}, {"swivel_deg", swivel},  {"trunk_deg", trunk},
          {"solve_ms", pair(s.ms)},       {"undefined_swivel", s.undefined_swivel}};
}

struct ConfigurationRun {
  const bench::MocapConfiguration* config;
  std::vector<FrameResult> results;  // per selected frame
  Summary all;
  std::map<int, Summary> per_subject;
};

nlohmann::json report_json(const Run& run, const Options& o, const std::vector<ConfigurationRun>& runs,
                           const Baseline& baseline) {
  nlohmann::json subjects = nlohmann::json::object();
  for (const auto& [subject, c] : run.selected.per_subject)
    subjects[std::to_string(subject)] = {{"frames", c.frames},         {"upright", c.upright},
                                         {"qualifying", c.qualifying}, {"selected", c.selected},
                                         {"both_hands", c.both_hands}};
  nlohmann::json configs = nlohmann::json::array();
  for (const ConfigurationRun& r : runs) {
    nlohmann::json j = figures_json(r.all);
    j["name"] = r.config->name;
    j["summary"] = r.config->summary;
    j["comfort"] = r.config->comfort ? "held-out" : "neutral";
    for (const auto& [subject, s] : r.per_subject) j["per_subject"][std::to_string(subject)] = figures_json(s);
    for (const ArmSample& a : r.all.worst)
      j["worst"].push_back({{"frame", describe(run, a)},
                            {"swivel_error_deg", a.arm.swivel_error_deg},
                            {"person_swivel_deg", a.arm.person_swivel_deg},
                            {"solved_swivel_deg", a.arm.solved_swivel_deg},
                            {"elbow_cm", a.arm.elbow_cm}});
    configs.push_back(j);
  }
  const nlohmann::json constant = {{"median", baseline.swivel_deg.median}, {"p90", baseline.swivel_deg.p90},
                                    {"mean", baseline.mean}, {"rms", baseline.rms}};
  return {{"data", o.data.string()},
          {"stride", o.stride},
          {"subjects", subjects},
          {"configurations", configs},
          {"constant_swivel_baseline_deg", constant}};
}

void print_selection(const Run& run, const Options& o) {
  std::printf("frames (stride %zu over each take's qualifying frames)\n", o.stride);
  std::printf("%-8s %8s %8s %11s %9s %10s\n", "subject", "frames", "upright", "qualifying", "selected", "both hands");
  realism::SubjectCounts total;
  for (const auto& [subject, c] : run.selected.per_subject) {
    std::printf("%-8d %8zu %8zu %11zu %9zu %10zu\n", subject, c.frames, c.upright, c.qualifying, c.selected,
                c.both_hands);
    total.frames += c.frames, total.upright += c.upright, total.qualifying += c.qualifying;
    total.selected += c.selected, total.both_hands += c.both_hands;
  }
  std::printf("%-8s %8zu %8zu %11zu %9zu %10zu\n\n", "all", total.frames, total.upright, total.qualifying,
              total.selected, total.both_hands);
}

void print_figures_row(const std::string& name, const Summary& s) {
  std::printf("%-12s %6zu %5zu %7.1f%% %6.1f %6.1f %6.1f %6.1f %6.1f %6.1f %+7.1f %6.1f %6.1f %5.1f/%-5.1f %7.2f\n",
              name.c_str(), s.frames, s.arms, 100.0 * s.success, s.elbow_cm.median, s.elbow_cm.p90,
              s.swivel_deg.median, s.swivel_deg.p90, s.swivel_mean, s.swivel_rms, s.swivel_signed_median,
              s.trunk_deg.median, s.trunk_deg.p90, s.person_tilt_median, s.solved_tilt_median, s.ms.median);
}

void print_table(const Run& run, const Options& o, const std::vector<ConfigurationRun>& runs, const Baseline& baseline) {
  print_selection(run, o);
  const char* header =
      "%-12s %6s %5s %8s %6s %6s %6s %6s %6s %6s %7s %6s %6s %11s %7s\n";
  std::printf("against the person: success = every constraint met; elbow: distance between the elbows, cm; "
              "swivel: |solved - person| deg (median, p90, mean, RMS; signed median: + the solver's elbow further "
              "out); trunk: angle between the two thoraxes, deg, and the median tilt of the person's / the "
              "solver's thorax from the vertical; ms: median solve time\n");
  std::printf(header, "config", "frames", "arms", "success", "elbow", "p90", "swivel", "p90", "mean", "rms", "signed",
              "trunk", "p90", "tilt p/s", "ms");
  for (const ConfigurationRun& r : runs) print_figures_row(r.config->name, r.all);
  std::printf("baseline, no solver: each subject's swivel guessed as the other subjects' median: "
              "swivel %.1f, p90 %.1f, mean %.1f, rms %.1f\n",
              baseline.swivel_deg.median, baseline.swivel_deg.p90, baseline.mean, baseline.rms);
  for (const ConfigurationRun& r : runs) {
    std::printf("\n%s per subject\n", r.config->name.c_str());
    for (const auto& [subject, s] : r.per_subject) print_figures_row(fmt::format("  subject {}", subject), s);
  }
  for (const ConfigurationRun& r : runs) {
    std::printf("\n%s: worst swivel errors\n", r.config->name.c_str());
    for (const ArmSample& a : r.all.worst)
      std::printf("  %-32s error %+7.1f (person %+7.1f, solved %+7.1f), elbow %5.1f cm\n", describe(run, a).c_str(),
                  a.arm.swivel_error_deg, a.arm.person_swivel_deg, a.arm.solved_swivel_deg, a.arm.elbow_cm);
  }
}

// The person's hand, as a swivel model would read it: the wrist joint from
// the gleno-humeral one (cm) and the palm's normal and direction, mirrored
// for the left arm so that +X points away from the body on either side.
std::array<double, 9> person_hand(const Run& run, const realism::MocapFrame& f, int side, kinematics::Data& d) {
  const char* s = side == 0 ? "l" : "r";
  kinematics::forward_kinematics(run.model, d, run.takes.takes[f.take].postures[f.posture]);
  const Eigen::Vector3d reach = (kinematics::joint_position(d, *skeleton::find_bone(run.model, fmt::format("wrist_{}", s))) -
                                 kinematics::joint_position(d, *skeleton::find_bone(run.model, fmt::format("shoulder_{}", s)))) *
                                run.model.unit_cm;
  const auto palm = *skeleton::find_bone_vector(run.model, fmt::format("palm({})", s));
  const Eigen::Vector3d n = kinematics::bone_normal(d, palm), dir = kinematics::bone_direction(d, palm);
  const double out = side == 0 ? 1.0 : -1.0;  // +X is the signer's left: outward for the left arm
  return {out * reach.x(), reach.y(), reach.z(), out * n.x(), n.y(), n.z(), out * dir.x(), dir.y(), dir.z()};
}

// One row per configuration, frame and compared arm: for analysis beyond the
// summary (tools/realism/swivel_predictability.py reads the hand columns).
bool write_csv(const Run& run, const std::vector<ConfigurationRun>& runs, const fs::path& path) {
  std::FILE* out = std::fopen(path.string().c_str(), "w");
  if (!out) return false;
  std::fprintf(out, "config,take,frame,subject,side,all_met,elbow_cm,person_swivel_deg,solved_swivel_deg,"
                    "swivel_error_deg,trunk_deg,person_tilt_deg,solved_tilt_deg,solve_ms,"
                    "reach_out_cm,reach_up_cm,reach_fwd_cm,palm_normal_out,palm_normal_up,palm_normal_fwd,"
                    "palm_dir_out,palm_dir_up,palm_dir_fwd\n");
  kinematics::Data d(run.model);
  for (const ConfigurationRun& r : runs)
    for (std::size_t i = 0; i < r.results.size(); ++i) {
      const realism::MocapFrame& f = run.selected.frames[i];
      const comfort::RetargetedTake& t = run.takes.takes[f.take];
      const FrameResult& x = r.results[i];
      for (int side = 0; side < 2; ++side) {
        const auto& a = x.comparison.arms[side];
        if (!a) continue;
        const std::array<double, 9> h = person_hand(run, f, side, d);
        std::fprintf(out, "%s,%s,%zu,%d,%s,%d,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f", r.config->name.c_str(),
                     t.file.c_str(), t.first_frame + f.posture + 1, f.subject, side == 0 ? "left" : "right",
                     x.all_met ? 1 : 0, a->elbow_cm, a->person_swivel_deg, a->solved_swivel_deg, a->swivel_error_deg,
                     x.comparison.trunk_deg, x.comparison.person_trunk_tilt_deg, x.comparison.solved_trunk_tilt_deg,
                     x.ms);
        for (double v : h) std::fprintf(out, ",%.4f", v);
        std::fprintf(out, "\n");
      }
    }
  return std::fclose(out) == 0;
}

// The configurations asked for (all when none is named); empty if a name is unknown.
std::vector<bench::MocapConfiguration> chosen_configurations(const Options& o) {
  std::vector<bench::MocapConfiguration> all = bench::mocap_configurations(), out;
  if (o.configs.empty()) return all;
  for (const std::string& name : o.configs) {
    auto it = std::find_if(all.begin(), all.end(), [&](const auto& c) { return c.name == name; });
    if (it == all.end()) {
      std::fprintf(stderr, "mocap_realism: no configuration `%s`\n", name.c_str());
      return {};
    }
    out.push_back(*it);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const std::optional<Options> options = parse_options(argc, argv);
  if (!options) {
    std::fprintf(stderr, "%s", kUsage);
    return 2;
  }
  const Options& o = *options;
  std::error_code ec;
  if (!fs::is_directory(o.data, ec)) {
    std::fprintf(stderr,
                 "mocap_realism: no motion capture folder %s (the CMU takes, data/mocap/cmu-iclone of the shared "
                 "data folder: cmake -DZEBC_SHARED_DIR=DIR, or --data DIR)\n",
                 o.data.string().c_str());
    return 2;
  }
  const std::vector<bench::MocapConfiguration> configs = chosen_configurations(o);
  if (configs.empty()) return 2;
  std::optional<compile::StdlibModels> models;
  std::optional<comfort::RetargetedTakes> retargeted;
  try {
    models = compile::load_stdlib_models(fs::path(ZEBC_SOURCE_DIR) / "stdlib");
    retargeted = comfort::retarget_takes(models->skeleton, o.data);
  } catch (const DataError& e) {
    std::fprintf(stderr, "mocap_realism: %s\n", e.what());
    return models ? 1 : 2;  // the takes (1), or the stdlib (2)
  }
  const skeleton::Model& model = models->skeleton;
  const comfort::RetargetedTakes& takes = *retargeted;
  const realism::SigningSpace space(model);
  realism::FrameSelection selection;
  selection.stride = o.stride;
  selection.subjects = o.subjects;
  const realism::SelectedFrames selected = realism::select_frames(model, space, takes, selection);
  const std::map<int, solver::Comfort> held_out = held_out_comfort(model, takes, selected);
  const std::map<int, solver::Comfort> held_out_signing =
      held_out_comfort(model, signing_frames_only(takes, selected), selected);
  const Run run{model, takes, selected, held_out, held_out_signing};
  std::vector<ConfigurationRun> runs;
  for (const bench::MocapConfiguration& c : configs) {
    const std::vector<FrameResult> results = run_configuration(run, c, o.jobs);
    ConfigurationRun r{&c, results, summarise(results, 5), {}};
    for (const auto& [subject, counts] : selected.per_subject)
      if (counts.selected > 0) r.per_subject.emplace(subject, summarise(of_subject(run, results, subject), 0));
    runs.push_back(std::move(r));
  }
  if (!o.csv.empty() && !write_csv(run, runs, o.csv)) {
    std::fprintf(stderr, "mocap_realism: cannot write %s\n", o.csv.string().c_str());
    return 2;
  }
  std::vector<int> subjects;
  for (const realism::MocapFrame& f : selected.frames) subjects.push_back(f.subject);
  const Baseline baseline = runs.empty() ? Baseline{} : bench::constant_swivel_baseline(runs.front().results, subjects);
  if (o.json) std::printf("%s\n", report_json(run, o, runs, baseline).dump(2).c_str());
  else print_table(run, o, runs, baseline);
  return 0;
}
