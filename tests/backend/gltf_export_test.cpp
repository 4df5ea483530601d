// The glTF document's structure (backend/animation/gltf_export.h), read
// back from the GLB's chunks: nodes that follow the skeleton with the rest
// pose as the bind pose, inverse bind matrices that undo it, rotations that
// are the identity at rest and the bone's turn otherwise, and the errors.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "backend/animation/gltf_export.h"
#include "backend/kinematics/forward_kinematics.h"
#include "solver_fixture.h"

namespace zebc::testing {
namespace {

using nlohmann::json;

std::uint32_t u32_at(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

// The GLB's document and its binary chunk.
struct Glb {
  json doc;
  std::string bin;
  explicit Glb(const std::string& bytes) {
    const std::uint32_t json_length = u32_at(bytes, 12);
    doc = json::parse(bytes.substr(20, json_length));
    bin = bytes.substr(20 + json_length + 8, u32_at(bytes, 20 + json_length));
  }
  // Accessor `a`'s floats.
  std::vector<float> floats(int a) const {
    const json& accessor = doc["accessors"][static_cast<std::size_t>(a)];
    const json& view = doc["bufferViews"][accessor["bufferView"].get<std::size_t>()];
    std::vector<float> out(view["byteLength"].get<std::size_t>() / sizeof(float));
    std::memcpy(out.data(), bin.data() + view["byteOffset"].get<std::size_t>(), out.size() * sizeof(float));
    return out;
  }
};

// An animation of `postures`, one frame each, 1/25 s apart.
animation::Animation frames_of(const std::vector<skeleton::Posture>& postures) {
  animation::Animation a;
  for (std::size_t f = 0; f < postures.size(); ++f) a.frames.push_back({static_cast<double>(f) * a.frame_time_s, postures[f], 0, -1});
  return a;
}

TEST(GltfExport, NodesFollowTheSkeletonAndTheBindPoseIsRest) {
  const skeleton::Model& m = stdlib_skeleton();
  const animation::Animation a = frames_of({skeleton::rest_posture(m), random_posture(m, 7)});
  const Glb glb(animation::write_glb(m, {{"sign", &a, {{0.0, 0.0}}}}));
  kinematics::Data rest(m);
  kinematics::forward_kinematics(m, rest, skeleton::rest_posture(m));
  const std::vector<float> inverse_bind = glb.floats(glb.doc["skins"][0]["inverseBindMatrices"].get<int>());
  for (skeleton::BoneId b : m.bones()) {
    const json& node = glb.doc["nodes"][b.index];  // node i is bone i
    EXPECT_EQ(node["name"], m.bone_name[b]);
    EXPECT_FALSE(node.contains("rotation")) << m.bone_name[b];
    // The translations down the chain add up to the rest joint (metres).
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    for (skeleton::BoneId k = b; k.valid(); k = m.parent(k)) {
      const json& t = glb.doc["nodes"][k.index]["translation"];
      at += Eigen::Vector3d(t[0].get<double>(), t[1].get<double>(), t[2].get<double>());
    }
    EXPECT_LT((at * 100 / m.unit_cm - rest.joint_position[b]).norm(), 1e-9) << m.bone_name[b];
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(inverse_bind[16 * b.index + 12 + static_cast<std::size_t>(k)], -at[k], 1e-6);
  }
  EXPECT_EQ(glb.doc["nodes"][m.bone_name.size()]["mesh"], 0);
  // Frame 0 is the rest pose: every rotation the identity; frame 1 turns
  // the bones that moved.
  const json& animation = glb.doc["animations"][0];
  bool turned = false;
  for (const json& channel : animation["channels"]) {
    if (channel["target"]["path"] != "rotation") continue;
    const std::vector<float> q = glb.floats(animation["samplers"][channel["sampler"].get<std::size_t>()]["output"].get<int>());
    ASSERT_EQ(q.size(), 8u);
    EXPECT_NEAR(q[3], 1.0f, 1e-6f);
    EXPECT_NEAR(q[4] * q[4] + q[5] * q[5] + q[6] * q[6] + q[7] * q[7], 1.0f, 1e-5f);
    turned = turned || q[7] < 0.999f;
  }
  EXPECT_TRUE(turned);
}

TEST(GltfExport, ASkeletonWithoutTheSignersCapsulesDrawsItsBones) {
  const skeleton::Model& arm = kdl_arm();
  const animation::Animation a = frames_of({skeleton::rest_posture(arm)});
  const Glb glb(animation::write_glb(arm, {{"arm", &a, {}}}));
  ASSERT_EQ(glb.doc["meshes"].size(), 1u);
  EXPECT_GT(glb.doc["accessors"][glb.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<std::size_t>()]["count"], 0);
  EXPECT_EQ(glb.doc["skins"][0]["joints"].size(), arm.bone_name.size());
}

TEST(GltfExport, NoSignOrNoFrameIsAnError) {
  const skeleton::Model& m = stdlib_skeleton();
  EXPECT_THROW(animation::write_gltf(m, {}), std::invalid_argument);
  const animation::Animation empty;
  EXPECT_THROW(animation::write_glb(m, {{"empty", &empty, {}}}), std::invalid_argument);
  EXPECT_THROW(animation::write_glb(m, {{"none", nullptr, {}}}), std::invalid_argument);
}

}  // namespace
}  // namespace zebc::testing
