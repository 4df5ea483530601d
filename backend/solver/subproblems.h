// Independent sub-problems: constraints whose DOF sets (constraint_dofs in
// problem.h) do not overlap are solved separately, e.g. each finger's
// constraints relative to its own palm apart from the arm and spine. The
// product of the groups' scores is the problem's score, and a smaller space
// explores far better with the same number of random draws.
#pragma once

#include <optional>
#include <vector>

#include "backend/solver/problem.h"

namespace zebc::solver {

struct ConstraintGroup {
  std::vector<std::size_t> constraints;  // indices into the problem's constraints, ascending
  DofList dofs;                          // the DOFs the group moves, ascending
};

// Groups in a fixed order (by their first constraint). With `split` false,
// one group holding everything, moving movable_dofs(problem). With
// `hold_references`, a target's chains add only the DOFs the problem's
// subjects own (subject_dofs): a part only read as a reference is held.
std::vector<ConstraintGroup> split_problem(const Model& model, const Problem& problem, bool split,
                                           bool hold_references);

// A group solved in stages, the arm before the fingers (thesis III.3: each
// hand's fingers relative to its palm). A handshape's finger targets are
// derived from the palm's when the key posture orients the palm (the IR
// replaces DIR!palm by its target), so they are world directions and tie
// every finger to the whole arm in one large group; once the arm has put the
// palm on its targets, they are met by the finger DOFs alone.
//  - `arm`: every constraint but the fingers', with its DOFs;
//  - `hands`: per hand, the constraints on its finger and thumb bones that
//    no arm constraint's DOFs reach (a fingertip placed on the body stays in
//    `arm` with the finger it moves), moving that hand's finger DOFs only.
struct StagedGroup {
  ConstraintGroup arm;
  std::vector<ConstraintGroup> hands;
};

// Nothing when the group does not separate so (no finger constraint, or
// nothing else), or the skeleton has no `hand_l`/`hand_r` block.
// `owned`: as constraint_dofs' (the DOFs the subjects own), or null.
std::optional<StagedGroup> stage_hands(const Model& model, const Problem& problem, const ConstraintGroup& group,
                                       const DofMask* owned);

}  // namespace zebc::solver
