// Every parameter of the posture solver (thesis annexe 3, docs/anatomy.md section
// 6) in one struct, with the defaults chosen by measurement (docs/solver.md).
// `validate` names the first bad field; the solver refuses invalid params.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "ir/kinds.h"

namespace zebc::solver {

enum class Method : std::uint8_t {
  jacobian_transpose,     // Heloir 2008: J^T e, scaled by the error (Buss' optimal step)
  damped_least_squares,   // J^T (J J^T + lambda^2 I)^-1 e, with joint-limit locking
};

enum class Selection : std::uint8_t {
  lexicographic,  // among accepted postures the most comfortable; else the best IK score
  weighted,       // the thesis: max of w_comfort * comfort + w_ik * ik_score
};

struct SolverParams {
  // Exploration (Monte-Carlo): random postures drawn, each free DOF uniform in
  // its range, plus the starting posture (the previous key posture).
  int exploration_count = 64;
  // Two refined candidates differ by at least this thesis distance (degrees:
  // the Euclidean norm over bones of the angle between directing vectors).
  double min_distance_deg = 10.0;
  // Candidates refined by gradient descent (the best by IK score, kept diverse).
  int refine_count = 4;
  int max_iterations = 60;
  // The candidates are refined side by side in rounds of this many
  // iterations; once one is accepted, the unaccepted others get
  // `refine_grace` more rounds and are stopped there (most of the descent's
  // time went into candidates that never converge: docs/solver.md).
  int refine_round = 10;
  int refine_grace = 1;
  // Scales each descent step (1 = the full Gauss-Newton / optimal JT step).
  double step = 1.0;
  // Largest change of one DOF in one step (degrees): keeps linearisation honest.
  double max_step_deg = 30.0;
  // Initial damping of damped least squares (adapted Levenberg-Marquardt style).
  double damping = 0.01;
  // A posture is accepted when its IK score (product of constraint scores)
  // reaches this; descent stops there.
  double acceptance = 0.999;
  // When each constraint counts as met (docs/solver.md, "Met"): a Place
  // within place_tolerance_cm of its target, an OrientAlong within
  // along_tolerance_deg, an OrientPerp within perp_tolerance_deg of 90
  // degrees (each keeps its score >= 0.99). A posture whose every constraint
  // is met is accepted as well, and the descent stops there.
  double place_tolerance_cm = 0.05;
  double along_tolerance_deg = 5.0;
  double perp_tolerance_deg = 0.5;
  // Weight of a Place's residual rows against an Orient's in the descent (a
  // Place row is in skeleton units, an Orient row about radians). The score
  // of a Place falls linearly with the distance (exp(-d)), an OrientAlong's
  // quadratically with the angle ((1 + cos a) / 2 ~ 1 - a^2/4): where a place
  // and an orientation cannot both be met (a joint at its limit), the weight
  // could put the compromise where it costs the score least; measured, 10
  // made the examples worse (docs/solver.md), so 1 by default.
  double place_weight = 1.0;
  Method method = Method::damped_least_squares;
  Selection selection = Selection::lexicographic;
  double w_comfort = 0.5, w_ik = 0.5;  // weighted selection only
  // Continuity: candidate 0 is the starting posture (the previous key
  // posture), and selection subtracts `continuity` x the thesis distance to
  // it (radians) from each candidate's comfort, a small penalty that keeps the
  // free DOFs near it and breaks ties when comfort is neutral.
  double continuity = 0.05;
  // Optionally, each DLS step also pulls the DOFs towards the start by this
  // fraction of the gap, in the null space of the constraints (dropped as
  // soon as it slows convergence). Off by default: measured slower (docs/solver.md).
  double continuity_pull = 0.0;
  // Stop refining at the first accepted candidate (in candidate order). Only
  // sensible when comfort cannot tell accepted postures apart.
  bool stop_at_first_accepted = false;
  // Solve independent sub-problems (e.g. a hand's fingers relative to its palm,
  // the arms and spine) separately.
  bool split_subproblems = true;
  // Solve each group with the trunk held upright (at rest) first, and free
  // the trunk only when that is not accepted clear of the body.
  bool upright_first = true;
  // The trunk held at rest throughout (a diagnostic: what the arms alone
  // reach): the upright attempt with every refinement batch, never freed.
  bool hold_trunk = false;
  // References are held: a body part that a target only reads (a site or
  // vector of a part with no constraint of its own in the key posture:
  // `@CHIN`, `@SH(w) - @SH(s)`) is not moved to help meet it.
  bool hold_references = true;
  // The natural posture (natural.h): once accepted, up to this many steps
  // down the effort (comfort, least angle of the trunk and head, limits) in
  // the null space of the constraints.
  bool natural = true;
  int natural_iterations = 40;
  // With `natural`, a trunk that the arms alone could not spare is
  // straightened back towards upright by up to this many halvings of its
  // bend while the arms still meet the constraints (0: kept as bent).
  int straighten_steps = 3;
  std::uint64_t seed = 1;
  int jobs = 1;  // threads; results are identical for any value
  // Penalise candidates whose arms pass through the body or each other
  // (collision.h) in exploration and selection.
  bool avoid_collisions = true;
};

// The name and reason of the first invalid field, or nullopt.
std::optional<std::string> validate(const SolverParams& p);

// Whether a constraint's residual (cm for Place, degrees for Orient) is
// within its tolerance: the constraint is met.
using ConstraintKind = ir::ConstraintKind;
bool within_tolerance(const SolverParams& p, ConstraintKind kind, double residual_cm_or_deg);

std::string_view method_name(Method m);
std::string_view selection_name(Selection s);
std::optional<Method> parse_method(std::string_view name);  // "jt" / "dls"
std::optional<Selection> parse_selection(std::string_view name);  // "lexicographic" / "weighted"

}  // namespace zebc::solver
