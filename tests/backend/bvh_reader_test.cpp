// The BVH reader: handmade files (every rotation order, mixed channel
// layouts), malformed files (each error names its line, nothing crashes) and
// every take shipped in ../shared/data/mocap/cmu-iclone.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "backend/bvh/kinematics.h"
#include "backend/bvh/reader.h"

namespace zebc::bvh {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

const char* kTwoJoints = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Chest
  {
    OFFSET 0 10 0
    CHANNELS 3 Zrotation Yrotation Xrotation
    End Site
    {
      OFFSET 0 5 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.033333
1 2 3 0 0 0 0 0 0
-1.5 2e1 +3 10 20 30 40 50 60
)";

Bvh must_read(std::string_view text) {
  try {
    return read_bvh_text(text);
  } catch (const DataError& e) {
    ADD_FAILURE() << e.what();
    return {};
  }
}

// What a refused text's DataError says.
struct Refusal {
  std::size_t line = 0;
  std::string message;
};

Refusal must_fail(std::string_view text) {
  try {
    read_bvh_text(text);
  } catch (const DataError& e) {
    return {e.line(), e.what()};
  }
  ADD_FAILURE() << "read without an error";
  return {};
}

TEST(BvhReader, ReadsHierarchyChannelsAndMotion) {
  Bvh doc = must_read(kTwoJoints);
  ASSERT_EQ(doc.joints.size(), 2u);
  EXPECT_EQ(doc.joints[JointId{0}].name, "Hips");
  EXPECT_FALSE(doc.joints[JointId{0}].parent.valid());
  EXPECT_EQ(doc.joints[JointId{1}].name, "Chest");
  ASSERT_TRUE(doc.joints[JointId{1}].parent.valid());
  EXPECT_EQ(doc.joints[JointId{1}].parent.index, 0u);
  EXPECT_EQ(doc.joints[JointId{1}].offset, Eigen::Vector3d(0, 10, 0));
  ASSERT_TRUE(doc.joints[JointId{1}].end_site);
  EXPECT_EQ(*doc.joints[JointId{1}].end_site, Eigen::Vector3d(0, 5, 0));
  EXPECT_EQ(doc.joints[JointId{0}].channels,
            (std::vector<Channel>{Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                  Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}));
  EXPECT_EQ(doc.joints[JointId{1}].first_channel, 6u);
  EXPECT_EQ(doc.channel_count, 9u);
  EXPECT_EQ(doc.frame_count, 2u);
  EXPECT_DOUBLE_EQ(doc.frame_time, 0.033333);
  auto f1 = doc.frame(1);
  EXPECT_DOUBLE_EQ(f1[0], -1.5);
  EXPECT_DOUBLE_EQ(f1[1], 20.0);
  EXPECT_DOUBLE_EQ(f1[2], 3.0);
  EXPECT_DOUBLE_EQ(f1[8], 60.0);
  EXPECT_EQ(doc.find("Chest")->index, 1u);
  EXPECT_FALSE(doc.find("Head"));
}

// Every order of the three rotation channels composes as written.
TEST(BvhReader, EachRotationOrderComposesInFileOrder) {
  std::array<char, 3> axes = {'X', 'Y', 'Z'};
  std::sort(axes.begin(), axes.end());
  const std::array<double, 3> angles = {25.0, -40.0, 70.0};
  int orders = 0;
  do {
    std::string text = fmt::format(
        "HIERARCHY\nROOT A\n{{\n OFFSET 0 0 0\n CHANNELS 3 {}rotation {}rotation {}rotation\n"
        " End Site\n {{\n  OFFSET 0 1 0\n }}\n}}\nMOTION\nFrames: 1\nFrame Time: 0.1\n{} {} {}\n",
        axes[0], axes[1], axes[2], angles[0], angles[1], angles[2]);
    Bvh doc = must_read(text);
    ASSERT_EQ(doc.joints.size(), 1u);
    Eigen::Quaterniond expected = Eigen::Quaterniond::Identity();
    for (int i = 0; i < 3; ++i)
      expected = expected * Eigen::Quaterniond(Eigen::AngleAxisd(angles[i] * kDeg, Eigen::Vector3d::Unit(axes[i] - 'X')));
    Eigen::Quaterniond got = local_rotation(doc, JointId{0}, 0);
    EXPECT_NEAR(std::abs(got.dot(expected)), 1.0, 1e-12) << axes[0] << axes[1] << axes[2];
    ++orders;
  } while (std::next_permutation(axes.begin(), axes.end()));
  EXPECT_EQ(orders, 6);
}

TEST(BvhReader, PositionChannelsMayBeAnywhereAndAnySubset) {
  const char* text = R"(HIERARCHY
ROOT A
{
  OFFSET 1 0 0
  CHANNELS 2 Yrotation Zposition
  JOINT B
  {
    OFFSET 0 2 0
    CHANNELS 0
    JOINT C
    {
      OFFSET 0 0 3
      CHANNELS 1 Xrotation
      End Site
      {
        OFFSET 0 0 0
      }
    }
  }
}
MOTION
Frames: 1
Frame Time: 1
90 5 90
)";
  Bvh doc = must_read(text);
  ASSERT_EQ(doc.joints.size(), 3u);
  EXPECT_EQ(doc.channel_count, 3u);
  EXPECT_TRUE(doc.joints[JointId{1}].channels.empty());
  EXPECT_EQ(doc.joints[JointId{2}].first_channel, 2u);
  Pose pose;
  forward_kinematics(doc, 0, pose);
  // A at (1,0,5), turned 90 degrees about Y: B's offset (0,2,0) stays, C's
  // offset (0,0,3) in A's frame points along world +X.
  EXPECT_TRUE(pose.world_position[JointId{0}].isApprox(Eigen::Vector3d(1, 0, 5)));
  EXPECT_TRUE(pose.world_position[JointId{1}].isApprox(Eigen::Vector3d(1, 2, 5)));
  EXPECT_TRUE(pose.world_position[JointId{2}].isApprox(Eigen::Vector3d(4, 2, 5), 1e-12));
  Eigen::Quaterniond expected = Eigen::Quaterniond(Eigen::AngleAxisd(90 * kDeg, Eigen::Vector3d::UnitY())) *
                                Eigen::Quaterniond(Eigen::AngleAxisd(90 * kDeg, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(std::abs(pose.world_rotation[JointId{2}].dot(expected)), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(relative_rotation(pose, JointId{0}, JointId{2}).dot(
                  Eigen::Quaterniond(Eigen::AngleAxisd(90 * kDeg, Eigen::Vector3d::UnitX())))),
              1.0, 1e-12);
}

TEST(BvhReader, AcceptsCrlfAndBlankLinesBetweenFrames) {
  std::string text = kTwoJoints;
  std::string crlf;
  for (char c : text) crlf += (c == '\n') ? std::string("\r\n") : std::string(1, c);
  crlf += "\r\n\r\n";
  Bvh doc = must_read(crlf);
  EXPECT_EQ(doc.frame_count, 2u);
  EXPECT_DOUBLE_EQ(doc.frame(1)[8], 60.0);
}

TEST(BvhReader, RefusesASecondRootNamingBoth) {
  std::string text = R"(HIERARCHY
ROOT A
{
  OFFSET 0 0 0
  CHANNELS 0
}
ROOT B
{
  OFFSET 0 0 0
  CHANNELS 0
}
MOTION
Frames: 0
Frame Time: 1
)";
  Refusal e = must_fail(text);
  EXPECT_EQ(e.line, 7u);
  EXPECT_NE(e.message.find("second root `B`"), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("`A`, is at line 2"), std::string::npos) << e.message;
}

struct BadCase {
  const char* what;
  std::string from, to;  // replace `from` in kTwoJoints by `to`
  std::size_t line;
  const char* message;
};

TEST(BvhReader, MalformedFilesNameTheLine) {
  const std::vector<BadCase> cases = {
      {"no header", "HIERARCHY", "HIERARCHIE", 1, "expected `HIERARCHY`"},
      {"unknown channel", "Zrotation Yrotation Xrotation", "Zrotation Yrotation Wrotation", 9, "unknown channel `Wrotation`"},
      {"repeated channel", "Zrotation Yrotation Xrotation", "Zrotation Zrotation Xrotation", 9, "listed twice"},
      {"channel count", "CHANNELS 3", "CHANNELS 7", 9, "channel count from 0 to 6"},
      {"short offset", "OFFSET 0 10 0", "OFFSET 0 10", 9, "expected a number"},
      {"duplicate joint", "JOINT Chest", "JOINT Hips", 6, "defined twice"},
      {"stray word", "    End Site", "    Banana\n    End Site", 10, "found `Banana`"},
      {"missing motion", "MOTION", "MOTON", 16, "expected `MOTION`"},
      {"bad frame count", "Frames: 2", "Frames: two", 17, "frame count"},
      {"bad frame time", "Frame Time: 0.033333", "Frame Time: -1", 18, "must be positive"},
      {"short row", "1 2 3 0 0 0 0 0 0", "1 2 3 0 0 0 0 0", 19, "frame 1 has 8 values, expected 9"},
      {"long row", "40 50 60", "40 50 60 70", 20, "frame 2 has 10 values"},
      {"not a number", "40 50 60", "40 x50 60", 20, "frame 2: expected a number, found `x50`"},
      {"nan", "40 50 60", "40 nan 60", 20, "expected a number"},
      {"missing frames", "Frames: 2", "Frames: 3", 21, "ends after 2 of its 3 frames"},
      {"extra frames", "Frames: 2", "Frames: 1", 20, "more motion rows than the 1 frames"},
  };
  for (const auto& c : cases) {
    std::string text = kTwoJoints;
    auto at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.what;
    text.replace(at, c.from.size(), c.to);
    Refusal e = must_fail(text);
    EXPECT_EQ(e.line, c.line) << c.what << ": " << e.message;
    EXPECT_NE(e.message.find(c.message), std::string::npos) << c.what << ": " << e.message;
  }
}

TEST(BvhReader, EveryTruncationFailsCleanly) {
  const std::string text = kTwoJoints;
  // Any cut before the last frame row starts loses something the file needs.
  const std::size_t last_row = text.rfind("-1.5");
  for (std::size_t n = 0; n < last_row; ++n) {
    EXPECT_THROW(read_bvh_text(std::string_view(text).substr(0, n)), DataError) << n;
  }
  EXPECT_NO_THROW(read_bvh_text(text));
}

TEST(BvhReader, DeepNestingIsRefusedNotACrash) {
  std::string text = "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\n";
  for (int i = 1; i < 5000; ++i) text += fmt::format("JOINT J{}\n{{\nOFFSET 0 0 0\n", i);
  Refusal e = must_fail(text);
  EXPECT_NE(e.message.find("nested deeper"), std::string::npos) << e.message;
}

TEST(BvhReader, MissingFileIsAnIoError) {
  try {
    read_bvh_file("/nonexistent/zebc/take.bvh");
    ADD_FAILURE() << "a missing file was read";
  } catch (const DataError& e) {
    EXPECT_EQ(e.line(), 0u);
    EXPECT_EQ(format_error("take.bvh", e), "take.bvh: error: cannot open the file");
  }
  EXPECT_EQ(format_error("a.bvh", DataError("", "boom", 3)), "a.bvh:3: error: boom");
}

// Every shipped take reads, with the CC_Base upper body the comfort fit uses.
TEST(BvhReader, ReadsEveryShippedTake) {
  const std::filesystem::path dir = std::filesystem::path(ZEBC_SHARED_DIR) / "data/mocap/cmu-iclone";
  if (!std::filesystem::is_directory(dir))
    GTEST_SKIP() << "no CMU motion capture folder " << dir << " (set -DZEBC_SHARED_DIR=...; README, \"Data\")";
  std::vector<std::filesystem::path> takes;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".bvh") takes.push_back(e.path());
  std::sort(takes.begin(), takes.end());
  EXPECT_EQ(takes.size(), 61u);
  std::size_t frames = 0;
  Pose pose;
  for (const auto& path : takes) {
    const Bvh doc = read_bvh_file(path);
    frames += doc.frame_count;
    EXPECT_EQ(doc.values.size(), doc.frame_count * doc.channel_count) << path;
    EXPECT_NEAR(doc.frame_time, 1.0 / 60.0, 1e-5) << path;
    for (const char* name : {"CC_Base_Hip", "CC_Base_Waist", "CC_Base_Spine01", "CC_Base_Spine02",
                             "CC_Base_L_Clavicle", "CC_Base_L_Upperarm", "CC_Base_L_Forearm", "CC_Base_L_Hand",
                             "CC_Base_R_Clavicle", "CC_Base_R_Upperarm", "CC_Base_R_Forearm", "CC_Base_R_Hand"})
      EXPECT_TRUE(doc.find(name)) << path << " lacks " << name;
    // The head is above the hips in the first frame: +Y is up.
    forward_kinematics(doc, 0, pose);
    EXPECT_GT(pose.world_position[*doc.find("CC_Base_Head")].y(),
              pose.world_position[*doc.find("CC_Base_Hip")].y() + 40)
        << path;
  }
  EXPECT_EQ(frames, 26468u);  // as the data's README says
}

}  // namespace
}  // namespace zebc::bvh

namespace zebc::bvh {
namespace {

// set_local_rotation inverts local_rotation for every order of the channels.
TEST(BvhKinematics, SetLocalRotationInvertsLocalRotation) {
  std::array<Channel, 3> order = {Channel::Xrotation, Channel::Yrotation, Channel::Zrotation};
  const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
  int orders = 0;
  do {
    Bvh doc;
    add_joint(doc, "A", JointId(), Eigen::Vector3d::Zero(),
              {Channel::Xposition, order[0], Channel::Yposition, order[1], order[2]});
    doc.frame_count = 1;
    doc.values.assign(doc.channel_count, 0.0);
    ASSERT_TRUE(set_local_rotation(doc, JointId{0}, 0, q));
    EXPECT_NEAR(std::abs(local_rotation(doc, JointId{0}, 0).dot(q)), 1.0, 1e-12);
    EXPECT_EQ(doc.values[0], 0.0);  // positions untouched
    ++orders;
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_EQ(orders, 6);
  Bvh two;
  add_joint(two, "A", JointId(), Eigen::Vector3d::Zero(), {Channel::Xrotation, Channel::Yrotation});
  two.frame_count = 1;
  two.values.assign(2, 0.0);
  EXPECT_FALSE(set_local_rotation(two, JointId{0}, 0, q));
}

}  // namespace
}  // namespace zebc::bvh
