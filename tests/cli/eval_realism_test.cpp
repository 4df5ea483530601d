// `zebc eval --realism` (tools/zebc/cmd_eval_realism.cpp): the realism rates
// of solved signs with the definitions of the project's probe, the worst
// key postures, the contact sheet, the usage errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tests/support/process.h"

namespace fs = std::filesystem;
using nlohmann::json;
using zebc::testing::read_file;
using zebc::testing::run_zebc;

namespace {

zebc::testing::RunResult realism(const std::vector<std::string>& args) {
  fs::current_path(ZEBC_SOURCE_DIR);
  std::vector<std::string> all = {"eval", "--realism", "--stdlib", "stdlib"};
  all.insert(all.end(), args.begin(), args.end());
  return run_zebc(all);
}

// [IMMEUBLE]: two key postures, both hands constrained, the trunk upright,
// no constraint on the head (which stays at rest: references are held).
TEST(EvalRealism, JsonRowsOfOneSign) {
  auto r = realism({"--json", "examples/immeuble.zbd"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["key_postures"], 2);
  ASSERT_EQ(j["rows"].size(), 2u);
  EXPECT_EQ(j["weak_free"], 0);  // both key postures constrain the weak hand
  EXPECT_EQ(j["head_free"], 2);
  EXPECT_EQ(j["head_over_10"], 0);
  for (const json& row : j["rows"]) {
    EXPECT_EQ(row["sign"], "immeuble");
    EXPECT_EQ(row["head_deg"].get<double>(), 0.0) << row.dump();
    EXPECT_GE(row["trunk_deg"].get<double>(), 0.0);
  }
}

TEST(EvalRealism, TextListsTheRatesAndTheWorstAndDrawsTheSheet) {
  const fs::path sheet = fs::temp_directory_path() / "zebc_realism_sheet.svg";
  fs::remove(sheet);
  auto r = realism({"--svg", sheet.string(), "--worst", "3", "examples/immeuble.zbd", "examples/moi.zbd"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("trunk over 10 deg (no trunk constraint): "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("idle weak arm moved over 5 deg: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("worst by trunk: "), std::string::npos) << r.out;
  const std::string svg = read_file(sheet);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("immeuble#0"), std::string::npos);
  fs::remove(sheet);
}

// The same rates as the project's probe (../shared/tools/realism.py) reading
// `zebc compile --format json` of the same signs: signs whose trunk bends,
// whose elbow rises, and one with both hands used.
TEST(EvalRealism, AgreesWithTheProbeOnCompileJson) {
  const fs::path probe = fs::path(ZEBC_SHARED_DIR) / "tools" / "realism.py";
  if (!fs::exists(probe))
    GTEST_SKIP() << "no probe at " << probe.string() << " (set -DZEBC_SHARED_DIR=...; README, \"Data\")";
  const std::vector<std::string> signs = {"examples/immeuble.zbd", "examples/lexicon/aller.zbd",
                                          "examples/lexicon/voir.zbd", "examples/lexicon/telephone.zbd"};
  const fs::path dir = fs::temp_directory_path() / ("zebc-realism-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string jsons;
  for (const std::string& sign : signs) {
    const fs::path out = dir / (fs::path(sign).stem().string() + ".json");
    fs::current_path(ZEBC_SOURCE_DIR);
    auto r = run_zebc({"compile", "--stdlib", "stdlib", sign, "--format", "json", "--seed", "1", "-o", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    jsons += " " + zebc::testing::shell_quote(out.string());
  }
  const fs::path printed = dir / "probe.txt";
  ASSERT_EQ(std::system(("python3 " + zebc::testing::shell_quote(probe.string()) + jsons + " > " +
                         zebc::testing::shell_quote(printed.string()))
                            .c_str()),
            0);
  const std::string text = read_file(printed);
  auto ours = realism([&] {
    std::vector<std::string> a = {"--json"};
    a.insert(a.end(), signs.begin(), signs.end());
    return a;
  }());
  ASSERT_EQ(ours.exit_code, 0) << ours.err;
  const json j = json::parse(ours.out);
  auto pct = [](const json& k, const json& n) { return 100.0 * k.get<double>() / std::max(1.0, n.get<double>()); };
  const std::string expected = fmt::format(
      "realism: trunk {:.0f}% head {:.0f}% idle-arm {} elbow-up {:.0f}% limits {:.2f}", pct(j["trunk_over_10"], j["trunk_free"]),
      pct(j["head_over_10"], j["head_free"]), j["weak_moved"].get<int>(), pct(j["elbow_up"], j["key_postures"]),
      j["limits_per_key_posture"].get<double>());
  EXPECT_NE(text.find(expected + "\n"), std::string::npos) << "ours: " << expected << "\nprobe:\n" << text;
  EXPECT_NE(text.find(fmt::format("key postures: {}\n", j["key_postures"].get<int>())), std::string::npos) << text;
  fs::remove_all(dir);
}

TEST(EvalRealism, BadInputIsReported) {
  EXPECT_EQ(realism({"--worst", "many"}).exit_code, 2);
  EXPECT_EQ(realism({"--svg", "/nonexistent-folder/x.svg", "examples/moi.zbd"}).exit_code, 2);
  auto missing = realism({"examples/no_such_sign.zbd"});
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  EXPECT_NE(missing.err.find("no_such_sign.zbd"), std::string::npos) << missing.err;
}

}  // namespace

namespace {

// The trunk's bend (the sum of its nine angles, the rates' definition) and
// whether every constraint is met, per key posture of `zebc compile --format
// json` on FILE with the extra solver options.
struct KeyPostureTrunk {
  double trunk_deg = 0;
  double widest_trunk_dof_deg = 0;  // the largest of the nine angles
  bool every_constraint_met = true;
};

std::vector<KeyPostureTrunk> compiled_trunks(const std::string& file, const std::vector<std::string>& options) {
  fs::current_path(ZEBC_SOURCE_DIR);
  std::vector<std::string> args = {"compile", "--stdlib", "stdlib", "--format", "json", file};
  args.insert(args.end(), options.begin(), options.end());
  const auto r = run_zebc(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::vector<KeyPostureTrunk> out;
  const json compiled = json::parse(r.out);
  for (const json& sign : compiled["signs"]) {
    for (const json& kp : sign["key_postures"]) {
      KeyPostureTrunk t;
      for (const auto& [name, value] : kp["dofs"].items()) {
        const std::string bone = name.substr(0, name.find('.'));
        if (bone != "belly" && bone != "waist" && bone != "thorax") continue;
        t.trunk_deg += std::abs(value.get<double>());
        t.widest_trunk_dof_deg = std::max(t.widest_trunk_dof_deg, std::abs(value.get<double>()));
      }
      for (const json& c : kp["constraints"]) t.every_constraint_met = t.every_constraint_met && c["met"].get<bool>();
      out.push_back(t);
    }
  }
  return out;
}

}  // namespace

// [CHAT], the whiskers pulled from the cheeks: the arms alone miss the
// first key posture, the trunk-free solve bends the trunk, and the
// straightening (--straighten-steps, on by default) takes part of that bend
// back with every constraint still met; 0 steps keeps the bend as solved.
TEST(EvalRealism, ABentTrunkIsStraightenedWithTheConstraintsStillMet) {
  const auto bent = compiled_trunks("examples/lexicon/chat.zbd", {"--straighten-steps", "0"});
  const auto least = compiled_trunks("examples/lexicon/chat.zbd", {});
  ASSERT_EQ(bent.size(), least.size());
  ASSERT_FALSE(bent.empty());
  EXPECT_GT(bent[0].trunk_deg, 10.0);
  EXPECT_LT(least[0].trunk_deg, bent[0].trunk_deg - 5.0);
  for (std::size_t k = 0; k < least.size(); ++k) {
    EXPECT_TRUE(least[k].every_constraint_met) << "key posture " << k;
    EXPECT_LE(least[k].trunk_deg, bent[k].trunk_deg + 1e-9) << "key posture " << k;
  }
}

// [BEBE], the arms cradling a baby across the body: the arms alone meet
// every key posture with the forearms against the body within the
// capsules' own error (solver::kCapsuleErrorCm), which is no reason to bend
// the trunk (it bent 14-46 degrees to go no deeper than that).
TEST(EvalRealism, AnOverlapWithinTheCapsulesErrorLeavesTheTrunkUpright) {
  for (const char* seed : {"1", "2", "3"}) {
    const auto kps = compiled_trunks("examples/lexicon/bebe.zbd", {"--seed", seed});
    ASSERT_FALSE(kps.empty());
    for (std::size_t k = 0; k < kps.size(); ++k) {
      EXPECT_EQ(kps[k].trunk_deg, 0.0) << "seed " << seed << ", key posture " << k;
      EXPECT_TRUE(kps[k].every_constraint_met) << "seed " << seed << ", key posture " << k;
    }
  }
}

// --hold-trunk: what the arms alone reach. [TELEPHONE]'s first key posture
// (the palm facing across the shoulders, the fingers forward, in front of
// the chest) is then not met, and the trunk is exactly at rest in every key
// posture.
TEST(EvalRealism, HoldTrunkKeepsTheTrunkAtRestAndSaysWhatTheArmsMiss) {
  const auto kps = compiled_trunks("examples/lexicon/telephone.zbd", {"--hold-trunk"});
  ASSERT_EQ(kps.size(), 2u);
  for (const auto& kp : kps) EXPECT_EQ(kp.trunk_deg, 0.0);
  EXPECT_FALSE(kps[0].every_constraint_met);
  fs::current_path(ZEBC_SOURCE_DIR);
  const auto both =
      run_zebc({"compile", "--stdlib", "stdlib", "--hold-trunk", "--free-trunk", "examples/lexicon/telephone.zbd"});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("--free-trunk and --hold-trunk contradict each other"), std::string::npos) << both.err;
  EXPECT_TRUE(both.out.empty());
}

// [FEU], the flames in front of the chest (seed 1): the arms alone miss
// the first key posture by going into the body past the capsules' error;
// the trunk is let out by the least box about rest in which the arms settle
// it (kTrunkBoxesDeg in backend/solver/solve.cpp: 1 degree per trunk angle
// first), where the stiff descent with the trunk's whole range bent it
// 14 degrees in all.
TEST(EvalRealism, TheTrunkIsLetOutByTheLeastBoxThatMeetsTheKeyPosture) {
  const auto kps = compiled_trunks("examples/lexicon/feu.zbd", {"--seed", "1"});
  ASSERT_EQ(kps.size(), 4u);
  EXPECT_TRUE(kps[0].every_constraint_met);
  EXPECT_GT(kps[0].trunk_deg, 0.0);
  EXPECT_LE(kps[0].widest_trunk_dof_deg, 1.0 + 1e-9);
}

// Two flat hands, palms down, fingers forward, side by side 7, 14 and 28 cm
// in front of the abdomen (tests/eval/palms_down_forward.zbd): met by the
// arms alone at every seed, the trunk exactly upright (the issue measured
// them met only with the trunk leaning 25 degrees, and not at all near the
// body).
TEST(EvalRealism, PalmsDownFingersForwardAreMetUprightAtEverySeed) {
  for (const char* reach : {"1", "2", "4"}) {
    for (const char* seed : {"1", "2", "3"}) {
      const auto kps = compiled_trunks("tests/eval/palms_down_forward.zbd",
                                       {"--seed", seed, "--dep", std::string("reach=") + reach});
      ASSERT_EQ(kps.size(), 1u);
      EXPECT_TRUE(kps[0].every_constraint_met) << "reach " << reach << ", seed " << seed;
      EXPECT_EQ(kps[0].trunk_deg, 0.0) << "reach " << reach << ", seed " << seed;
    }
  }
}
