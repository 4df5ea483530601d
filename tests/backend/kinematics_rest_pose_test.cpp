// Forward kinematics at the rest pose against positions computed by hand
// from docs/anatomy.md 1.1 (lengths) and the file's [choice]s (pelvis at 15.5,
// clavicle joint 0.3 to the side, 1.5 up and 0.35 forward of the thorax
// joint, the clavicle 10 degrees back), and the left/right mirror symmetry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "backend/kinematics/body_measurements.h"
#include "backend/kinematics/data.h"
#include "backend/kinematics/forward_kinematics.h"
#include "tests/backend/skeleton_fixture.h"

namespace {

using Eigen::Vector3d;
using zebc::kinematics::Data;
using zebc::kinematics::forward_kinematics;
using zebc::kinematics::joint_position;
using zebc::kinematics::site_position;
using zebc::testing::bone_id;
using zebc::testing::site_id;
using zebc::testing::stdlib_skeleton;

constexpr double kTol = 1e-5;  // the file rounds offsets to 6 decimals

Vector3d mirror(Vector3d v) { return {-v.x(), v.y(), v.z()}; }

struct RestPose : ::testing::Test {
  const zebc::skeleton::Model& m = stdlib_skeleton();
  Data data{m};
  void SetUp() override { forward_kinematics(m, data); }
  Vector3d joint(const char* name) { return joint_position(data, bone_id(m, name)); }
  Vector3d site(const char* name) { return site_position(m, data, site_id(m, name)); }

  // Hand-computed: the spine is vertical, the arm hangs straight down.
  const double thorax_y = 15.5 + 2.04 + 2.04;
  const double c10 = std::cos(10 * std::numbers::pi / 180), s10 = std::sin(10 * std::numbers::pi / 180);
  const Vector3d shoulder_l{0.3 + 2.24 * c10, thorax_y + 1.5, 0.35 - 2.24 * s10};
  // The arm's segments: upper arm 4.64, forearm 3.64 units (docs/skeleton.md,
  // section 5: Winter's fractions of the height, not the thesis' 5.0 and 3.5).
  const double upper_arm = 4.64, forearm = 3.64;
  const Vector3d wrist_l = shoulder_l - Vector3d(0, upper_arm + forearm, 0);
  // The left hand: fingers down (-Y), thumb side forward (+Z), palm towards -X.
  Vector3d fingertip(double metacarpal, double radial, double phalanges) {
    return wrist_l + Vector3d(0, -std::sqrt(metacarpal * metacarpal - radial * radial) - phalanges, radial);
  }
};

TEST_F(RestPose, SpineAndHead) {
  EXPECT_TRUE(joint("belly").isApprox(Vector3d(0, 15.5, 0), kTol));
  EXPECT_TRUE(joint("thorax").isApprox(Vector3d(0, thorax_y, 0), kTol));
  EXPECT_TRUE(joint("head").isApprox(Vector3d(0, thorax_y + 1.74 + 1.74, 0), kTol));
  EXPECT_NEAR(zebc::kinematics::bone_end(m, data, bone_id(m, "head")).y(), thorax_y + 3.48 + 1.9, kTol);
  EXPECT_TRUE(site("HEAD").isApprox(Vector3d(0, 24.1, 0.35), kTol));
}

TEST_F(RestPose, ShouldersElbowsWrists) {
  EXPECT_LT((joint("shoulder_l") - shoulder_l).norm(), kTol);
  EXPECT_LT((joint("shoulder_r") - mirror(shoulder_l)).norm(), kTol);
  EXPECT_LT((joint("elbow_l") - (shoulder_l - Vector3d(0, upper_arm, 0))).norm(), kTol);
  EXPECT_LT((joint("wrist_l") - wrist_l).norm(), kTol);
  EXPECT_LT((joint("wrist_r") - mirror(wrist_l)).norm(), kTol);
}

TEST_F(RestPose, Fingertips) {
  EXPECT_LT((site("I_TIP(l)") - fingertip(1.390, 0.6, 0.570 + 0.297 + 0.294)).norm(), kTol);
  EXPECT_LT((site("M_TIP(l)") - fingertip(1.257, 0.2, 0.655 + 0.361 + 0.312)).norm(), kTol);
  EXPECT_LT((site("R_TIP(l)") - fingertip(1.060, -0.2, 0.598 + 0.332 + 0.313)).norm(), kTol);
  EXPECT_LT((site("L_TIP(l)") - fingertip(1.050, -0.6, 0.440 + 0.240 + 0.280)).norm(), kTol);
  EXPECT_LT((site("M_TIP(r)") - mirror(fingertip(1.257, 0.2, 1.328))).norm(), kTol);
}

TEST_F(RestPose, ThumbTip) {
  // Palm basis of the left hand: towards the fingers, palmar, radial.
  const Vector3d down(0, -1, 0), palmar(-1, 0, 0), radial(0, 0, 1);
  const double a = 9 * std::numbers::pi / 180;
  // The thesis' translations from each parent (annexe 2): scaphoid 0.32 from
  // the wrist, trapezium 0.10, metacarpal 0.20, proximal 0.63, distal 0.45,
  // then the distal phalanx 0.40 (anthropometric table).
  const Vector3d scaphoid = wrist_l + 0.32 * (down + palmar + 2.0 * radial).normalized();
  const Vector3d axis = std::cos(a) * down + std::sin(a) * radial;  // the 9 degree opposition axis
  const Vector3d thumb = (down + 0.3 * palmar + 0.55 * radial).normalized();
  const Vector3d tip = scaphoid + 0.10 * axis + (0.20 + 0.63 + 0.45 + 0.40) * thumb;
  // The MCP joint lies 1.18 units from the wrist, as the anthropometric
  // table's thumb metacarpal (0.336 x the thesis' forearm of 3.5) says.
  EXPECT_NEAR((joint("thumb_2_l") - wrist_l).norm(), 1.18, 0.02);
  EXPECT_LT((site("T_TIP(l)") - tip).norm(), kTol);
  EXPECT_LT((site("T_TIP(r)") - mirror(tip)).norm(), kTol);
}

TEST_F(RestPose, EverySidedSiteAndBoneIsTheMirrorOfItsOtherSide) {
  int pairs = 0;
  for (zebc::skeleton::SiteId s : m.sites.ids()) {
    const std::string& name = m.sites[s].name;
    const Vector3d p = site_position(m, data, s);
    const auto open = name.find("(l");
    if (open == std::string::npos) {
      if (name.find("(r") == std::string::npos) {
        EXPECT_NEAR(p.x(), 0.0, 1e-12) << name;  // on the midline
      }
      continue;
    }
    std::string other = name;
    other[open + 1] = 'r';
    EXPECT_LT((site_position(m, data, site_id(m, other)) - mirror(p)).norm(), 1e-9) << name;
    ++pairs;
  }
  EXPECT_EQ(pairs, (m.site_count() - 11) / 2);  // 11 unsided sites
  for (zebc::skeleton::BoneId b : m.bones()) {
    const std::string& name = m.bone_name[b];
    if (name.size() < 2 || name.substr(name.size() - 2) != "_l") continue;
    const std::string other = name.substr(0, name.size() - 2) + "_r";
    EXPECT_LT((joint(other.c_str()) - mirror(joint(name.c_str()))).norm(), 1e-9) << name;
  }
}

TEST_F(RestPose, LanguageBoneVectorsPointWhereTheLanguageSays) {
  auto dir = [&](const char* key) {
    return zebc::kinematics::bone_direction(data, *zebc::skeleton::find_bone_vector(m, key));
  };
  auto nrm = [&](const char* key) {
    return zebc::kinematics::bone_normal(data, *zebc::skeleton::find_bone_vector(m, key));
  };
  const Vector3d up(0, 1, 0), fwd(0, 0, 1), left(1, 0, 0);
  EXPECT_LT((dir("head") - up).norm(), kTol);
  EXPECT_LT((nrm("head") - fwd).norm(), kTol);  // out of the face
  EXPECT_LT((nrm("thorax") - fwd).norm(), kTol);
  // Palms face the thighs: the left palm's normal points right (-X), the right one's left.
  EXPECT_LT((dir("palm(l)") + up).norm(), kTol);  // wrist to knuckles: down
  EXPECT_LT((nrm("palm(l)") + left).norm(), kTol);
  EXPECT_LT((nrm("palm(r)") - left).norm(), kTol);
  EXPECT_LT((nrm("forearm(l)") - nrm("palm(l)")).norm(), kTol);  // its palmar face
  EXPECT_LT((nrm("forearm(r)") - nrm("palm(r)")).norm(), kTol);
  EXPECT_LT((dir("index(r,3)") + up).norm(), kTol);
  EXPECT_LT((nrm("index(r,3)") - left).norm(), kTol);  // the pad faces the palm's side
  EXPECT_LT((dir("arm(l)") + up).norm(), kTol);
  EXPECT_LT((nrm("arm(r)") - fwd).norm(), kTol);
  EXPECT_GT(dir("clavicle(l)").x(), 0.9);  // from the sternum outwards
  EXPECT_LT(dir("clavicle(r)").x(), -0.9);
  EXPECT_GT(dir("thumb(l,1)").z(), 0.3);  // thumbs forward
  EXPECT_GT(dir("thumb(r,2)").z(), 0.3);
}

TEST_F(RestPose, ProportionsAreWithinAdultNorms) {
  const auto all = zebc::kinematics::measure_rest_pose(m);
  EXPECT_GE(all.size(), 12u);
  for (const auto& meas : all) {
    EXPECT_GE(meas.cm, meas.norm_lo_cm) << meas.name;
    EXPECT_LE(meas.cm, meas.norm_hi_cm) << meas.name;
  }
}

}  // namespace
