// Body collisions (backend/solver/collision.h): the capsules of the thesis
// signer, penetration between them, the contacts a description asks for,
// and the solver's penalty (a solution avoids a collision when it can).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "backend/compile/solve_module.h"
#include "backend/solver/collision.h"
#include "frontend/diagnostics/engine.h"
#include "ir/passes/passes.h"
#include "ir/sema/lower.h"
#include "solver_fixture.h"

namespace zebc::testing {
namespace {

using Eigen::Vector3d;

struct Posed {
  const skeleton::Model& m;
  kinematics::Data data;
  Posed(const skeleton::Model& model, skeleton::Posture q) : m(model), data(model) {
    dependencies::apply_all_dependencies(m, q);
    kinematics::forward_kinematics(m, data, q);
  }
};

skeleton::Posture rest() { return skeleton::rest_posture(stdlib_skeleton()); }

void set_dof(skeleton::Posture& q, const std::string& dof, double deg) { q[dof_id(stdlib_skeleton(), dof).index] = deg; }

bool has_pair(const solver::CapsuleSet& set, const solver::Penetration& p, const std::string& a, const std::string& b) {
  for (const solver::PartPenetration& pp : p.pairs) {
    const std::string& x = set.parts[static_cast<std::size_t>(pp.a)];
    const std::string& y = set.parts[static_cast<std::size_t>(pp.b)];
    if ((x == a && y == b) || (x == b && y == a)) return pp.depth > 0;
  }
  return false;
}

TEST(Collision, SegmentDistance) {
  const Vector3d o(0, 0, 0), x(1, 0, 0);
  EXPECT_NEAR(solver::segment_distance(o, x, Vector3d(0.5, 1, -1), Vector3d(0.5, 1, 1)), 1.0, 1e-12);  // crossing
  EXPECT_NEAR(solver::segment_distance(o, x, Vector3d(2, 0, 0), Vector3d(3, 0, 0)), 1.0, 1e-12);      // collinear
  EXPECT_NEAR(solver::segment_distance(o, x, Vector3d(0, 2, 0), Vector3d(1, 2, 0)), 2.0, 1e-12);      // parallel
  EXPECT_NEAR(solver::segment_distance(o, x, Vector3d(-1, 1, 0), Vector3d(-1, 1, 0)), std::sqrt(2.0), 1e-12);  // a point
}

TEST(Collision, TheSignerHasItsCapsules) {
  const solver::CapsuleSet set = solver::capsules_from_model(stdlib_skeleton());
  for (const char* part : {"torso", "neck", "head", "upper_arm(l)", "forearm(l)", "hand(l)", "upper_arm(r)",
                           "forearm(r)", "hand(r)"})
    EXPECT_GE(set.part(part), 0) << part;
  EXPECT_FALSE(set.checked.empty());
  // The KDL arm has none of the signer's bones: no capsules, no penalty.
  EXPECT_TRUE(solver::capsules_from_model(kdl_arm()).empty());
}

TEST(Collision, TheRestPoseTouchesNothing) {
  const skeleton::Model& m = stdlib_skeleton();
  const solver::CapsuleSet set = solver::capsules_from_model(m);
  Posed p(m, rest());
  const solver::Penetration pen = solver::penetration(set, m, p.data, {});
  EXPECT_EQ(pen.total, 0.0);
  EXPECT_TRUE(pen.pairs.empty());
}

TEST(Collision, AForearmAcrossTheBellyIsInsideTheTorso) {
  const skeleton::Model& m = stdlib_skeleton();
  const solver::CapsuleSet set = solver::capsules_from_model(m);
  // The right elbow flexed at 90 degrees and the arm turned inwards: the
  // forearm and the hand sweep through the belly.
  skeleton::Posture q = rest();
  set_dof(q, "elbow_r.flexion", 90);
  set_dof(q, "shoulder_r.rotation", -90);
  Posed p(m, q);
  const solver::Penetration pen = solver::penetration(set, m, p.data, {});
  EXPECT_TRUE(has_pair(set, pen, "forearm(r)", "torso"));
  EXPECT_GT(pen.total, 0.5);
  // Turned outwards instead, the forearm points away from the body.
  set_dof(q, "shoulder_r.rotation", 60);
  Posed out(m, q);
  EXPECT_FALSE(has_pair(set, solver::penetration(set, m, out.data, {}), "forearm(r)", "torso"));
}

TEST(Collision, AContactOnTheBodyIsNoCollision) {
  const skeleton::Model& m = stdlib_skeleton();
  const solver::CapsuleSet set = solver::capsules_from_model(m);
  skeleton::Posture q = rest();
  set_dof(q, "elbow_r.flexion", 90);
  set_dof(q, "shoulder_r.rotation", -90);
  Posed p(m, q);
  // Place the right palm on the belly, on the other side of which it is now
  // sunk: the hand and the torso may touch, the forearm may not.
  const skeleton::SiteId pa = site_id(m, "PA(r)");
  ASSERT_TRUE(has_pair(set, solver::penetration(set, m, p.data, {}), "hand(r)", "torso"));
  solver::Constraint on_belly = solver::place(m, pa, solver::Target::site_of(m, site_id(m, "AB")), "on the belly");
  const solver::Penetration pen = solver::penetration(set, m, p.data, {&on_belly});
  EXPECT_FALSE(has_pair(set, pen, "hand(r)", "torso"));
  EXPECT_TRUE(has_pair(set, pen, "forearm(r)", "torso"));
  // A target far in front of the body asks for no contact.
  const Vector3d ab = kinematics::site_position(m, p.data, site_id(m, "AB"));
  solver::Constraint in_front = solver::place(m, pa, solver::Target::fixed(ab + Vector3d(0, 0, 4)), "in front");
  EXPECT_TRUE(has_pair(set, solver::penetration(set, m, p.data, {&in_front}), "hand(r)", "torso"));
}

TEST(Collision, ForearmsThroughEachOtherAreDetected) {
  const skeleton::Model& m = stdlib_skeleton();
  const solver::CapsuleSet set = solver::capsules_from_model(m);
  // Both elbows flexed and both arms turned inwards: the forearms meet in
  // front of the belly, at the same height and depth.
  skeleton::Posture q = rest();
  for (const char* s : {"l", "r"}) {
    set_dof(q, std::string("elbow_") + s + ".flexion", 90);
    set_dof(q, std::string("shoulder_") + s + ".antepulsion", 40);
    set_dof(q, std::string("shoulder_") + s + ".rotation", -60);
  }
  Posed p(m, q);
  const solver::Penetration pen = solver::penetration(set, m, p.data, {});
  EXPECT_TRUE(has_pair(set, pen, "forearm(l)", "forearm(r)") || has_pair(set, pen, "hand(l)", "forearm(r)") ||
              has_pair(set, pen, "forearm(l)", "hand(r)"));
}

TEST(Collision, EveryPairsDepthIsTheDeepestOverlapOfItsCapsules) {
  // penetration() skips the capsule pairs whose bounding spheres are apart;
  // over random postures (many of them overlapping) every checked pair's
  // depth must still be the deepest positive overlap of its capsules,
  // computed here directly from segment_distance.
  const skeleton::Model& m = stdlib_skeleton();
  const solver::CapsuleSet set = solver::capsules_from_model(m);
  const double soft = solver::kSoftTissueCm / m.unit_cm;
  int overlapping = 0;
  for (std::uint64_t seed = 1; seed <= 1000; ++seed) {
    Posed p(m, random_posture(m, seed));
    const solver::Penetration pen = solver::penetration(set, m, p.data, {});
    std::vector<solver::PartPenetration> expected;
    double total = 0;
    for (const auto& [pa, pb] : set.checked) {
      double depth = 0;
      for (const solver::Capsule& ci : set.capsules) {
        if (ci.part != pa) continue;
        for (const solver::Capsule& cj : set.capsules) {
          if (cj.part != pb) continue;
          const auto world = [&](const solver::Capsule& c, const Vector3d& v) {
            return Vector3d(p.data.joint_position[c.bone] + p.data.joint_rotation[c.bone] * v);
          };
          const double d = ci.radius + cj.radius - soft -
                           solver::segment_distance(world(ci, ci.a), world(ci, ci.b), world(cj, cj.a), world(cj, cj.b));
          depth = std::max(depth, d);
        }
      }
      if (depth > 0) {
        expected.push_back({pa, pb, depth});
        total += depth;
      }
    }
    SCOPED_TRACE(seed);
    ASSERT_EQ(pen.pairs.size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
      EXPECT_EQ(pen.pairs[k].a, expected[k].a);
      EXPECT_EQ(pen.pairs[k].b, expected[k].b);
      EXPECT_EQ(pen.pairs[k].depth, expected[k].depth);
    }
    EXPECT_EQ(pen.total, total);
    if (!expected.empty()) ++overlapping;
  }
  EXPECT_GT(overlapping, 30);  // the random postures do collide
}

// Both palms placed on the other side, in front of the belly at one height:
// the forearms must cross. The penalty keeps them from passing through each
// other: over a few seeds the solutions overlap less than without it.
TEST(Collision, CrossedArmsArePenalised) {
  const skeleton::Model& m = stdlib_skeleton();
  Posed p(m, rest());
  const Vector3d ab = kinematics::site_position(m, p.data, site_id(m, "AB"));
  solver::Problem problem;
  problem.constraints.push_back(solver::place(m, site_id(m, "PA(r)"),
                                              solver::Target::fixed(ab + Vector3d(1.2, 1.5, 2.2)), "right palm left"));
  problem.constraints.push_back(solver::place(m, site_id(m, "PA(l)"),
                                              solver::Target::fixed(ab + Vector3d(-1.2, 1.5, 2.2)), "left palm right"));
  double with = 0, without = 0;
  int clear = 0, accepted = 0, accepted_without = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    solver::SolverParams params;
    params.seed = seed;
    const solver::Solution avoided = solver::solve(m, problem, params);
    accepted += avoided.accepted;
    with += avoided.penetration_cm;
    clear += avoided.collisions.empty();
    params.avoid_collisions = false;
    const solver::Solution ignored = solver::solve(m, problem, params);
    without += ignored.penetration_cm;  // still measured and reported
    accepted_without += ignored.accepted;
    std::printf("seed %d: with %.3f cm (%s), without %.3f cm (%s)\n", static_cast<int>(seed), avoided.penetration_cm,
                avoided.accepted ? "accepted" : "not accepted", ignored.penetration_cm,
                ignored.accepted ? "accepted" : "not accepted");
  }
  EXPECT_GT(without, 0.0);
  EXPECT_LT(with, without);
  EXPECT_GE(clear, 3) << "total penetration " << with << " cm";
  EXPECT_GE(accepted, 5);
  EXPECT_GE(accepted_without, 5);
}

// [ARBRE]: the weak hand under the strong elbow (the asked contact), and no
// part of one arm through the other (the thesis' figure has the hand through
// the forearm).
TEST(Collision, ArbreHasNoPenetrationButItsContact) {
  const std::string root = ZEBC_SOURCE_DIR;
  SourceManager sources;
  diag::DiagnosticEngine diags(sources);
  sema::LowerOptions options;
  options.stdlib_dir = root + "/stdlib";
  std::optional<ir::Module> module = sema::lower_file(root + "/examples/arbre.zbd", options, sources, diags);
  ASSERT_TRUE(module);
  for (auto& d : ir::run_passes(*module)) diags.report(std::move(d));
  ASSERT_FALSE(diags.has_errors());
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    solver::SolverParams params;
    params.seed = seed;
    const compile::SolvedModule solved = compile::solve_module(stdlib_skeleton(), *module, params);
    for (const compile::SolvedSign& sign : solved.signs) {
      for (const compile::SolvedKeyPosture& k : sign.key_postures) {
        std::string pairs;
        for (const solver::CollisionResult& c : k.solution.collisions)
          pairs += c.first + "/" + c.second + " " + std::to_string(c.depth_cm) + " cm; ";
        // Beyond the soft tissue's give (collision.h), at most a millimetre:
        // the penalty brings the arms to touch, not to stay apart.
        EXPECT_LT(k.solution.penetration_cm, 0.1) << "seed " << seed << " key posture " << k.key_posture << ": " << pairs;
      }
    }
  }
}

}  // namespace
}  // namespace zebc::testing
