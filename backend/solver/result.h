// What the solver returns: the posture, and for every constraint its score,
// residual and whether it is met, with statistics and the joints held at a
// limit, so that the compiler can emit the diagnostics of docs/language.md section 9.
#pragma once

#include <string>
#include <vector>

#include "backend/skeleton/model.h"
#include "backend/solver/problem.h"

namespace zebc::solver {

struct ConstraintResult {
  std::string label;
  ConstraintKind kind = ConstraintKind::Place;
  double score = 0;
  double residual = 0;  // centimetres for Place, degrees for Orient
  bool met = false;     // residual within its tolerance (SolverParams::place/along/perp_tolerance_*)
  // Place only: the target lies beyond the reach of the subject's moving
  // chain (sum of its bone lengths from the first moving joint);
  // `out_of_reach_cm` is then the distance left at the best posture found.
  bool out_of_reach = false;
  double out_of_reach_cm = 0;
};

struct SolveStatistics {
  int subproblems = 0;  // groups solved one after the other: independent ones, and a group's arm and hand stages
  int explored = 0;     // candidate postures scored (random draws + the start)
  int refined = 0;      // candidates refined by gradient descent
  int iterations = 0;   // descent iterations over all refined candidates
  // True when the winner met the acceptance threshold before any descent
  // step (straight from exploration), in every sub-problem.
  bool from_exploration = false;
};

// Two body parts interpenetrating (collision.h): "hand(r)", "forearm(l)".
struct CollisionResult {
  std::string first, second;
  double depth_cm = 0;
};

// Why the trunk moved in a group that first tried it upright
// (SolverParams::upright_first) and kept the trunk-free posture: the
// constraint the upright attempt left furthest from met (its index in the
// problem) and its residual there (cm or degrees); -1 when the upright
// attempt met everything but went through the body.
struct TrunkNeed {
  int constraint = -1;
  double upright_residual = 0;
};

struct Solution {
  Posture posture;        // degrees; never outside a joint range
  double ik_score = 0;    // product of the constraint scores
  double comfort = 1;     // the comfort hook's value (1 with the neutral comfort)
  bool accepted = false;  // ik_score >= acceptance, or every constraint met
  std::vector<ConstraintResult> constraints;  // in the problem's order
  std::vector<skeleton::DofId> at_limit;      // movable DOFs sitting on a bound of their range
  // Body collisions left at the posture (collision.h): the deepest overlap
  // of two parts, in cm (0 when none), and every overlapping pair. Contacts
  // the constraints ask for are not counted.
  double penetration_cm = 0;
  std::vector<CollisionResult> collisions;
  std::vector<TrunkNeed> trunk_needs;  // one per group whose trunk left its rest to meet it
  SolveStatistics stats;
};

}  // namespace zebc::solver
