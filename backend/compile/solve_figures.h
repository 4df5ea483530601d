// The figures behind the solving diagnostics (solve_diagnostics.h), read off
// a solved posture: which joints sit on a bound with an unmet constraint
// pulling them past it, and the reach of a Place subject's chain. Numbers
// only, no wording. Whether a constraint is met or out of reach is never
// decided here: that is the solver's verdict (ConstraintResult).
#pragma once

#include <cstddef>
#include <vector>

#include "backend/skeleton/model.h"
#include "backend/solver/params.h"
#include "backend/solver/problem.h"
#include "backend/solver/result.h"

namespace zebc::compile {

enum class Bound : unsigned char { min, max };

struct HeldJoint {
  skeleton::DofId dof;
  Bound bound = Bound::min;
  double value_deg = 0;  // the posture's angle (on the bound)
  bool dynamic = false;  // the bound comes from a dynamic range, not the simple range
  // Indices into solution.constraints of the unmet constraints that depend
  // on the DOF and whose score would grow past the bound, ascending.
  std::vector<std::size_t> pulled_by;
  // The largest score gain of a puller for the probe step past the bound:
  // how hard the limit holds it back, to rank joints.
  double gain = 0;
};

// For each DOF of solution.at_limit (in its order) that at least one unmet
// constraint pulls: the bound and the pulling constraints. A constraint
// pulls when turning the DOF slightly past the bound (everything else held)
// raises its score, so the limit is what stops the solver there. A joint on
// a bound that nothing pulls (straight fingers on their extension stop) is
// left out: it is where the description wants it.
std::vector<HeldJoint> held_joints(const skeleton::Model& model, const solver::Problem& problem,
                                   const solver::Solution& solution);

// The chain of a Place subject as the solver measures its reach
// (docs/solver.md, "Out of reach"): from the first joint the solve moves
// down to the site; its length and how far its root is from the target at
// the solved posture. `valid` is false when nothing moves the subject.
struct Reach {
  bool valid = false;
  skeleton::BoneId root;  // the chain's first moving bone
  skeleton::BoneId tip;   // the bone carrying the site
  double length_cm = 0;
  double root_to_target_cm = 0;
};
Reach reach_of(const skeleton::Model& model, const solver::Problem& problem, const solver::Solution& solution,
               const solver::SolverParams& params, std::size_t constraint);

}  // namespace zebc::compile
