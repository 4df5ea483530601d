// Real glTF clients (tests/js/gltf_check.mjs, installed by js_client.h): the
// Khronos glTF validator and three.js' GLTFLoader read the .gltf and .glb of
// every example and every lexicon sign. The validator finds no error and no
// warning; three.js sees the skin's 47 joints, one animation per sign with
// its name, duration and a track per bone plus the root's translation, and
// the key postures in its extras; and playing the animation with its own
// AnimationMixer puts every joint where our forward kinematics does (1e-4
// thesis units, float precision) at several frames.
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "animation_fixture.h"
#include "backend/animation/gltf_export.h"
#include "backend/emit/key_posture_times.h"
#include "backend/kinematics/forward_kinematics.h"
#include "tests/support/js_client.h"

namespace zebc::testing {
namespace {

namespace fs = std::filesystem;

animation::GltfSign gltf_sign(const AnimatedSign& a) {
  animation::GltfSign g{a.sign.name, &a.animation, {}};
  for (const emit::KeyPostureTime& t : emit::key_posture_times(a.sign))
    g.key_postures.push_back({t.start * emit::kDefaultTimeUnitSeconds, t.duration * emit::kDefaultTimeUnitSeconds});
  return g;
}

// Writes each sign as .gltf and .glb in `dir`; the files and their signs.
std::vector<std::pair<fs::path, const AnimatedSign*>> write_files(const std::vector<AnimatedSign>& signs, const fs::path& dir) {
  fs::create_directories(dir);
  std::vector<std::pair<fs::path, const AnimatedSign*>> out;
  for (const AnimatedSign& a : signs) {
    const std::vector<animation::GltfSign> one{gltf_sign(a)};
    const fs::path base = dir / fmt::format("{}-{}", a.file, a.sign.name);
    std::ofstream(fs::path(base).replace_extension(".gltf")) << animation::write_gltf(stdlib_skeleton(), one);
    std::ofstream(fs::path(base).replace_extension(".glb"), std::ios::binary) << animation::write_glb(stdlib_skeleton(), one);
    out.emplace_back(fs::path(base).replace_extension(".gltf"), &a);
    out.emplace_back(fs::path(base).replace_extension(".glb"), &a);
  }
  return out;
}

nlohmann::json run_check(const fs::path& work, const std::vector<std::pair<fs::path, const AnimatedSign*>>& files,
                         const std::string& frames) {
  std::string names;
  for (const auto& [path, sign] : files) names += " " + shell_quote(path.string());
  const std::string out = (work / "gltf.json").string(), err = (work / "gltf.err").string();
  const int code = run_shell(fmt::format("cd {} && node gltf_check.mjs --frames {}{} >{} 2>{}", shell_quote(work.string()),
                                         frames, names, shell_quote(out), shell_quote(err)));
  EXPECT_EQ(code, 0) << read_file(err);
  return code == 0 ? nlohmann::json::parse(read_file(out)) : nlohmann::json::object();
}

// What the validator and three.js say of one file, against the sign.
void expect_read_as_written(const nlohmann::json& r, const AnimatedSign& a, const std::string& key) {
  const skeleton::Model& model = stdlib_skeleton();
  EXPECT_EQ(r["errors"].get<int>(), 0) << key << ": " << r["messages"].dump(1);
  EXPECT_EQ(r["warnings"].get<int>(), 0) << key << ": " << r["messages"].dump(1);
  EXPECT_EQ(r["joints"].get<int>(), model.bone_count()) << key;
  ASSERT_EQ(r["animations"].size(), 1u) << key;
  EXPECT_EQ(r["animations"][0]["name"].get<std::string>(), a.sign.name) << key;
  EXPECT_NEAR(r["animations"][0]["duration"].get<double>(), a.animation.frames.back().time_s, 1e-5) << key;
  EXPECT_EQ(r["animations"][0]["tracks"].get<int>(), model.bone_count() + 1) << key;
  ASSERT_EQ(r["key_postures"][0].size(), a.sign.key_postures.size()) << key;
}

TEST(GltfThreeJs, ValidatorAndGltfLoaderReadEveryExampleAsWritten) {
  const fs::path work = install_js_clients();
  if (work.empty()) return;
  const auto files = write_files(animated_examples(), work / "gltf-examples");
  const std::vector<std::size_t> frames{0, 3, 7, 12, 1000000};  // the last one: clamped to the last frame
  const nlohmann::json report = run_check(work, files, "0,3,7,12,1000000");
  const skeleton::Model& model = stdlib_skeleton();
  kinematics::Data data(model);
  double worst = 0;
  for (const auto& [path, a] : files) {
    const std::string key = path.string();
    ASSERT_TRUE(report.contains(key)) << key;
    expect_read_as_written(report[key], *a, key);
    for (std::size_t requested : frames) {
      const std::size_t f = std::min(requested, a->animation.frames.size() - 1);
      kinematics::forward_kinematics(model, data, a->animation.frames[f].posture);
      const nlohmann::json& joints = report[key]["positions"][std::to_string(requested)];
      for (skeleton::BoneId b : model.bones()) {
        const auto& p = joints[model.bone_name[b]];
        const Eigen::Vector3d theirs(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
        const double d = (data.joint_position[b] - theirs * 100.0 / model.unit_cm).norm();
        worst = std::max(worst, d);
        EXPECT_LT(d, 1e-4) << key << " frame " << f << " joint " << model.bone_name[b];
      }
    }
  }
  std::cout << fmt::format("glTF: {} files valid, joints within {:.3g} thesis units of our kinematics\n", files.size(), worst);
}

TEST(GltfThreeJs, EveryLexiconSignIsValid) {
  const fs::path work = install_js_clients();
  if (work.empty()) return;
  static const std::vector<AnimatedSign> lexicon = animate_files(sign_files("examples/lexicon"));
  ASSERT_GE(lexicon.size(), 72u);
  const auto files = write_files(lexicon, work / "gltf-lexicon");
  const nlohmann::json report = run_check(work, files, "0");
  for (const auto& [path, a] : files) {
    ASSERT_TRUE(report.contains(path.string())) << path;
    expect_read_as_written(report[path.string()], *a, path.string());
  }
}

}  // namespace
}  // namespace zebc::testing
