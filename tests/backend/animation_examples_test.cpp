// The animation of every example: the timeline's frame count and holds, the
// flip bound (no DOF moves further between two frames than the interpolation
// allows), the ranges, and an Arc followed.
#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "animation_fixture.h"
#include "backend/animation/arc_path.h"
#include "backend/dependencies/joint_dependencies.h"
#include "backend/kinematics/forward_kinematics.h"

namespace zebc::testing {
namespace {

// The flip bound of a frame pair. interpolation_step_bound is what slerp
// alone moves a DOF per frame; the joint dependencies re-applied after it
// (Badler's shoulder rhythm re-spreading the arm's elevation over clavicle
// and shoulder, dynamic ranges clamping the shoulder's rotation) may move one
// DOF up to about as fast again: x2. A solved frame (Arc, KEEP) also moves by
// its own correction, capped at frame_iterations x frame_step_deg (20
// degrees), and by the fade of the previous frame's (at most as much): + 2 x
// cap. A flip (an Euler angle jumping to its other solution, a joint turning
// the wrong way round) moves a DOF by 90 to 180 degrees at once.
constexpr double kDependencyFactor = 2.0;

double total_units(const ir::Sign& sign) {
  double t = 0;
  for (const auto& k : sign.key_postures) t += k.duration;
  for (const auto& tr : sign.transitions) t += tr.duration;
  return t;
}

TEST(AnimationExamples, EveryExampleAnimates) {
  ASSERT_GE(animated_examples().size(), 10u);
  for (const AnimatedSign& a : animated_examples()) {
    const animation::AnimationOptions defaults;
    const double seconds = total_units(a.sign) * defaults.time_unit_s;
    EXPECT_EQ(a.animation.frames.size(), static_cast<std::size_t>(std::ceil(seconds * defaults.fps - 1e-9)) + 1) << a.file;
    EXPECT_DOUBLE_EQ(a.animation.frame_time_s, 0.04);
    EXPECT_EQ(a.animation.frames.front().posture, a.solved.key_postures.front().solution.posture) << a.file;
    EXPECT_EQ(a.animation.frames.back().posture, a.solved.key_postures.back().solution.posture) << a.file;
    for (const animation::Frame& f : a.animation.frames) {
      EXPECT_TRUE(dependencies::within_ranges(stdlib_skeleton(), f.posture, 1e-6)) << a.file << " at " << f.time_s;
      if (f.key_posture >= 0) {
        EXPECT_EQ(f.posture, a.solved.key_postures[static_cast<std::size_t>(f.key_posture)].solution.posture)
            << a.file << ": a key posture holds";
      }
    }
  }
}

TEST(AnimationExamples, NoJointFlipsBetweenFrames) {
  const animation::AnimationOptions defaults;
  double worst_excess = -1e9;
  std::string worst;
  for (const AnimatedSign& a : animated_examples()) {
    const auto& frames = a.animation.frames;
    for (std::size_t f = 1; f < frames.size(); ++f) {
      const animation::Frame& prev = frames[f - 1];
      const animation::Frame& cur = frames[f];
      int transition = cur.transition >= 0 ? cur.transition : prev.transition;
      if (transition < 0 && prev.key_posture != cur.key_posture) transition = prev.key_posture;
      Eigen::Index dof = 0;
      const double step = (cur.posture - prev.posture).cwiseAbs().maxCoeff(&dof);
      if (transition < 0) {
        EXPECT_EQ(step, 0.0) << a.file << ": a held key posture does not move";
        continue;
      }
      const auto t = static_cast<std::size_t>(transition);
      const ir::Transition& tr = a.sign.transitions[t];
      double bound = animation::interpolation_step_bound(tr, a.solved.key_postures[t].solution.posture,
                                                         a.solved.key_postures[t + 1].solution.posture, defaults);
      bound *= kDependencyFactor;
      if (!tr.arcs.empty() || !tr.kept.empty()) bound += 2 * defaults.frame_iterations * defaults.frame_step_deg;
      EXPECT_LE(step, bound) << a.file << " frame " << f << " " << stdlib_skeleton().dofs[skeleton::DofId{static_cast<std::uint32_t>(dof)}].name
                             << (tr.arcs.empty() && tr.kept.empty() ? "" : " (solved)") << " from " << prev.posture[dof]
                             << " to " << cur.posture[dof] << " bound " << bound;
      if (step - bound > worst_excess) {
        worst_excess = step - bound;
        worst = fmt::format("{} frame {}: step {:.3f} bound {:.3f}", a.file, f, step, bound);
      }
    }
  }
  std::cout << "closest to the flip bound: " << worst << "\n";
}

// [IMMEUBLE]: `Arc @PA($h) : <0,0,0>` is a straight line between the palm's
// places in the two key postures: within 0.1 units (7 mm), the frames being
// solved by a few capped descent steps each.
TEST(AnimationExamples, ImmeubleFollowsItsStraightArc) {
  const skeleton::Model& model = stdlib_skeleton();
  for (const AnimatedSign& a : animated_examples()) {
    if (a.file != "immeuble") continue;
    kinematics::Data data(model);
    for (const char* name : {"PA(l)", "PA(r)"}) {
      const skeleton::SiteId site = site_id(model, name);
      kinematics::forward_kinematics(model, data, a.solved.key_postures[0].solution.posture);
      const Eigen::Vector3d from = kinematics::site_position(model, data, site);
      kinematics::forward_kinematics(model, data, a.solved.key_postures[1].solution.posture);
      const Eigen::Vector3d to = kinematics::site_position(model, data, site);
      ASSERT_GT((to - from).norm(), 0.5) << "the hands rise";
      double worst = 0;
      int in_transition = 0;
      for (const animation::Frame& f : a.animation.frames) {
        if (f.transition < 0) continue;
        ++in_transition;
        kinematics::forward_kinematics(model, data, f.posture);
        const Eigen::Vector3d p = kinematics::site_position(model, data, site);
        const double along = std::clamp((p - from).dot(to - from) / (to - from).squaredNorm(), 0.0, 1.0);
        worst = std::max(worst, (p - (from + along * (to - from))).norm());
      }
      EXPECT_GE(in_transition, 5);
      EXPECT_LT(worst, 0.1) << name << " strays from the chord (thesis units)";
      std::cout << name << ": largest distance to the chord " << worst << " units\n";
    }
    return;
  }
  FAIL() << "no immeuble example";
}

}  // namespace
}  // namespace zebc::testing
