// The natural posture on the constraint manifold (docs/solver.md, "The
// natural posture"). Once a group's constraints are met, the posture keeps
// moving towards the least effort while they stay met: each step is the
// effort's gradient projected into the null space of the constraints'
// Jacobian (Liegeois 1977; the low-priority posture task of Baerlocher and
// Boulic 2004), plus a damped least-squares correction that holds the
// constraints where the linearisation drifts.
//
// The effort of a posture, over the group's movable DOFs (radians):
//  - comfort: -w_comfort x log(comfort), the comfort model fitted on people;
//  - least angle: w_axial x (q - rest)^2 for the trunk, neck and head (they
//    move only as far as the arms need);
//  - stay: w_stay x (q - start)^2 for the other DOFs (a DOF no constraint
//    needs stays where it was);
//  - limits: w_limit x ((m - d) / m)^2 within the margin m of a bound at
//    distance d (a joint is not parked on its stop).
#pragma once

#include <functional>
#include <vector>

#include "backend/kinematics/data.h"
#include "backend/solver/descent.h"

namespace zebc::solver {

using Comfort = std::function<double(const Posture&)>;

struct EffortWeights {
  double comfort = 4.0;
  double axial = 60.0;    // 10 degrees of trunk bend: 1.8
  double stay = 0.5;
  double limit = 2.0;
  double margin_deg = 10.0;  // at most; 20 % of a narrower range
};

// What the natural phase reads besides the group: per model DOF, 1 for the
// trunk, neck and head (axial); the rest posture and the start; the comfort
// hook; and, when the group is judged for collisions, the depth of the
// body's interpenetration at a posture whose kinematics are in the data.
struct EffortContext {
  const DofMask* axial = nullptr;
  const Posture* rest = nullptr;
  const Posture* start = nullptr;
  const Comfort* comfort = nullptr;
  std::function<double(const kinematics::Data&)> collision_depth;  // empty: not judged
  EffortWeights weights;
};

double effort(const Group& g, const EffortContext& c, const Posture& q);

struct Settled {
  Posture posture;
  int iterations = 0;  // steps kept
  double effort_before = 0, effort_after = 0;
};

// From an accepted posture `q`, at most `iterations` null-space steps, each
// kept only when the effort falls, every constraint stays within its
// tolerance (and the IK score at the group's acceptance, if it was), and the
// body goes through itself no deeper. The result is as accepted as `q`.
Settled settle(const Group& g, Workspace& w, Posture q, const EffortContext& c, int iterations);

}  // namespace zebc::solver
