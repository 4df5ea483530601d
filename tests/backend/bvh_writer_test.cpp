// The BVH writer and the animation's BVH: the safe profile (one ROOT with 6
// channels, 3 rotation channels in one order everywhere, End Sites, Frame
// Time digits), and a round trip through the project's BVH reader: forward
// kinematics of the parsed file gives our joints, bone ends and sites within
// 1e-6 thesis units on every frame of every example.
#include <regex>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "animation_fixture.h"
#include "backend/animation/bvh_export.h"
#include "backend/bvh/kinematics.h"
#include "backend/bvh/reader.h"
#include "backend/bvh/writer.h"
#include "backend/kinematics/forward_kinematics.h"

namespace zebc::testing {
namespace {

using bvh::Channel;

TEST(BvhWriter, WritesWhatTheReaderReadsBack) {
  bvh::Bvh doc;
  const auto root = bvh::add_joint(doc, "hips", bvh::JointId(), {0, 10, 0},
                                   {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation,
                                    Channel::Yrotation, Channel::Xrotation});
  const auto spine = bvh::add_joint(doc, "spine", root, {0, 5, 0}, {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation});
  bvh::add_joint(doc, "leg", root, {1, -5, 0}, {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation});
  doc.joints[spine].end_site = Eigen::Vector3d(0, 2, 0);
  doc.frame_count = 2;
  doc.frame_time = 1.0 / 30.0;
  doc.values = {0, 0, 0, 10, 20, 30, -0.0, 1.5, 2.5, -3.5, 4.5, 5.5,
                1, 2, 3, 40, 50, 60, 70, 80, 90, 100, 110, 120};
  const std::string text = bvh::write_bvh_text(doc);
  EXPECT_NE(text.find("Frame Time: 0.0333333333\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("-0.000"), std::string::npos) << "no negative zero";
  const bvh::Bvh back = bvh::read_bvh_text(text);  // a DataError fails the test
  ASSERT_EQ(back.joints.size(), 3u);
  EXPECT_EQ(back.joints[bvh::JointId{2}].name, "leg");
  ASSERT_TRUE(back.joints[bvh::JointId{1}].end_site);
  EXPECT_TRUE(back.joints[bvh::JointId{1}].end_site->isApprox(Eigen::Vector3d(0, 2, 0)));
  ASSERT_TRUE(back.joints[bvh::JointId{2}].end_site) << "every leaf has an End Site";
  EXPECT_EQ(back.values.size(), doc.values.size());
  for (std::size_t i = 0; i < doc.values.size(); ++i) EXPECT_NEAR(back.values[i], doc.values[i], 1e-9);
  EXPECT_EQ(bvh::write_bvh_text(back), text) << "a fixed point";
}

TEST(BvhWriter, RefusesWhatBvhCannotHold) {
  bvh::Bvh doc;
  EXPECT_THROW(bvh::write_bvh_text(doc), std::invalid_argument);
  bvh::add_joint(doc, "two words", bvh::JointId(), {0, 0, 0}, {Channel::Zrotation});
  doc.frame_count = 1;
  doc.values = {0};
  EXPECT_THROW(bvh::write_bvh_text(doc), std::invalid_argument);
}

TEST(AnimationBvh, SafeProfile) {
  const skeleton::Model& model = stdlib_skeleton();
  const AnimatedSign& a = animated_examples().front();
  const std::string text = animation::write_bvh(model, a.animation);
  EXPECT_EQ(text.rfind("HIERARCHY\nROOT belly\n", 0), 0u) << text.substr(0, 100);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n') > 0, true);
  const std::regex channels(R"(CHANNELS (\d) ([A-Za-z ]+)\n)");
  int six = 0, three = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), channels); it != std::sregex_iterator(); ++it) {
    if ((*it)[1] == "6") {
      ++six;
      EXPECT_EQ((*it)[2], "Xposition Yposition Zposition Zrotation Yrotation Xrotation");
    } else {
      ++three;
      EXPECT_EQ((*it)[1], "3");
      EXPECT_EQ((*it)[2], "Zrotation Yrotation Xrotation");
    }
  }
  EXPECT_EQ(six, 1);
  EXPECT_EQ(three, model.bone_count() - 1);
  const std::regex frame_time(R"(Frame Time: (\d+\.\d+)\n)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, frame_time));
  const std::string digits = m[1].str().substr(m[1].str().find_first_not_of("0."));
  EXPECT_GE(digits.size() - (digits.find('.') != std::string::npos ? 1 : 0), 7u) << m[1];
  const std::regex names(R"((ROOT|JOINT) ([^\n]+)\n)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), names); it != std::sregex_iterator(); ++it) {
    EXPECT_TRUE(std::regex_match((*it)[2].str(), std::regex("[A-Za-z][A-Za-z0-9_]*"))) << (*it)[2];
  }
  const std::optional<bvh::Bvh> doc = bvh::read_bvh_text(text);
  EXPECT_EQ(doc->frame_count, a.animation.frames.size());
  for (bvh::JointId j : doc->joints.ids()) {
    const bool leaf = std::none_of(doc->joints.begin(), doc->joints.end(),
                                   [&](const bvh::Joint& k) { return k.parent == j; });
    EXPECT_EQ(doc->joints[j].end_site.has_value(), leaf) << doc->joints[j].name;
  }
  EXPECT_EQ(animation::write_bvh(model, a.animation), text) << "deterministic";
}

// Every example, every frame: joints, bone ends (End Sites) and body sites.
TEST(AnimationBvh, RoundTripThroughTheReaderGivesOurKinematics) {
  const skeleton::Model& model = stdlib_skeleton();
  kinematics::Data rest(model), data(model);
  kinematics::forward_kinematics(model, rest, skeleton::rest_posture(model));
  double worst = 0;
  for (const AnimatedSign& a : animated_examples()) {
    const bvh::Bvh doc = bvh::read_bvh_text(animation::write_bvh(model, a.animation));
    ASSERT_EQ(doc.joints.size(), model.bone_name.size());
    EXPECT_NEAR(doc.frame_time, a.animation.frame_time_s, 1e-10);
    ASSERT_EQ(doc.frame_count, a.animation.frames.size());
    bvh::Pose pose;
    for (std::size_t f = 0; f < doc.frame_count; ++f) {
      bvh::forward_kinematics(doc, f, pose);
      kinematics::forward_kinematics(model, data, a.animation.frames[f].posture);
      auto check = [&](const Eigen::Vector3d& ours, const Eigen::Vector3d& from_bvh_cm, const std::string& what) {
        const double d = (ours - from_bvh_cm / model.unit_cm).norm();
        worst = std::max(worst, d);
        EXPECT_LT(d, 1e-6) << a.file << " frame " << f << " " << what;
      };
      for (skeleton::BoneId b : model.bones()) {
        const bvh::JointId i{b.index};  // joint i of the BVH is bone i
        ASSERT_EQ(doc.joints[i].name, model.bone_name[b]);
        check(data.joint_position[b], pose.world_position[i], model.bone_name[b]);
        if (doc.joints[i].end_site) {
          check(kinematics::bone_end(model, data, b),
                pose.world_position[i] + pose.world_rotation[i] * *doc.joints[i].end_site, model.bone_name[b] + " end");
        }
      }
      // A site is rigid in its bone: at rest its offset in world axes is
      // R_rest * offset, and the BVH joint's world rotation carries it.
      for (zebc::skeleton::SiteId s : model.sites.ids()) {
        const skeleton::Site& site = model.sites[s];
        const bvh::JointId joint{site.bone.index};
        const Eigen::Vector3d rest_offset_cm = rest.joint_rotation[site.bone] * site.offset * model.unit_cm;
        check(kinematics::site_position(model, data, s),
              pose.world_position[joint] + pose.world_rotation[joint] * rest_offset_cm, site.name);
      }
    }
  }
  std::cout << "largest round-trip distance: " << worst << " thesis units\n";
}

}  // namespace
}  // namespace zebc::testing
