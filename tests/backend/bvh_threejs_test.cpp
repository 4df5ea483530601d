// A real BVH client: three.js' BVHLoader, run by Node (tests/js), loads every
// example's BVH and its joint world positions, through its own skeleton and
// AnimationMixer, match our forward kinematics within 1e-4 thesis units at
// several frames. The client is installed by js_client.h; without Node or
// npm this test fails: it is part of CI.
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "animation_fixture.h"
#include "backend/animation/bvh_export.h"
#include "backend/kinematics/forward_kinematics.h"
#include "tests/support/js_client.h"

namespace zebc::testing {
namespace {

namespace fs = std::filesystem;

TEST(BvhThreeJs, BvhLoaderSeesOurJointsOnEveryExample) {
  const fs::path work = install_js_clients();
  if (work.empty()) return;
  const skeleton::Model& model = stdlib_skeleton();
  const fs::path bvh_dir = work / "bvh";
  fs::create_directories(bvh_dir);
  std::string files;
  for (const AnimatedSign& a : animated_examples()) {
    const fs::path file = bvh_dir / fmt::format("{}-{}.bvh", a.file, a.sign.name);
    std::ofstream(file) << animation::write_bvh(model, a.animation);
    files += " " + shell_quote(file.string());
  }
  const std::vector<std::size_t> frames{0, 3, 7, 12, 18, 1000000};  // the last one: clamped to the last frame
  std::string frame_list;
  for (std::size_t f : frames) frame_list += (frame_list.empty() ? "" : ",") + std::to_string(f);
  const std::string out = (work / "positions.json").string(), err = (work / "positions.err").string();
  const int code = run_shell(fmt::format("cd {} && node bvh_positions.mjs --frames {}{} >{} 2>{}", shell_quote(work.string()),
                                   frame_list, files, shell_quote(out), shell_quote(err)));
  ASSERT_EQ(code, 0) << read_file(err);
  const nlohmann::json report = nlohmann::json::parse(read_file(out));

  std::size_t leaves = 0;
  for (skeleton::BoneId b : model.bones()) {
    leaves += std::find(model.bone_parent.begin(), model.bone_parent.end(), b) == model.bone_parent.end();
  }
  kinematics::Data data(model);
  double worst = 0;
  std::size_t compared = 0;
  for (const AnimatedSign& a : animated_examples()) {
    const std::string key = (bvh_dir / fmt::format("{}-{}.bvh", a.file, a.sign.name)).string();
    ASSERT_TRUE(report.contains(key)) << key;
    const nlohmann::json& r = report[key];
    ASSERT_EQ(r["frames"].get<std::size_t>(), a.animation.frames.size()) << key;
    if (a.animation.frames.size() > 1) {
      EXPECT_NEAR(r["frame_time"].get<double>(), 0.04, 1e-9);
    }
    for (std::size_t requested : frames) {
      const std::size_t f = std::min(requested, a.animation.frames.size() - 1);
      kinematics::forward_kinematics(model, data, a.animation.frames[f].posture);
      const nlohmann::json& joints = r["positions"][std::to_string(requested)];
      ASSERT_EQ(joints.size(), model.bone_name.size() + leaves) << "joints and end sites";
      for (skeleton::BoneId b : model.bones()) {
        const std::string& name = model.bone_name[b];
        ASSERT_TRUE(joints.contains(name)) << key << ": no joint " << name;
        const auto& p = joints[name];
        const Eigen::Vector3d theirs(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
        const double d = (data.joint_position[b] - theirs / model.unit_cm).norm();
        worst = std::max(worst, d);
        ++compared;
        EXPECT_LT(d, 1e-4) << key << " frame " << f << " joint " << name;
        if (joints.contains(name + ".end")) {
          const auto& e = joints[name + ".end"];
          const Eigen::Vector3d end(e[0].get<double>(), e[1].get<double>(), e[2].get<double>());
          const double de = (kinematics::bone_end(model, data, b) - end / model.unit_cm).norm();
          worst = std::max(worst, de);
          EXPECT_LT(de, 1e-4) << key << " frame " << f << " end of " << name;
        }
      }
    }
  }
  EXPECT_GT(compared, 1000u);
  std::cout << fmt::format("three.js BVHLoader: {} joint positions compared, largest distance {:.3g} thesis units\n",
                           compared, worst);
}

}  // namespace
}  // namespace zebc::testing
