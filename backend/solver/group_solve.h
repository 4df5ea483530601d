// One group's solve (thesis III.3, docs/solver.md "The method"), as stages
// that a short plan strings together: already met? -> exploration ->
// refinement in batches -> selection -> the walk down the effort. Each
// stage reads the group's context and the previous stage's result only.
#pragma once

#include <cstdint>
#include <vector>

#include "backend/solver/collision.h"
#include "backend/solver/descent.h"
#include "backend/solver/natural.h"

namespace zebc::solver {

// What the collision penalty needs (collision.h): the capsules and every
// constraint of the problem (their contacts are allowed).
struct Collisions {
  const CapsuleSet* capsules = nullptr;
  std::vector<const Constraint*> constraints;
};

// The total interpenetration at the posture whose kinematics are in `data`
// (0 without collisions).
double collision_depth(const Model& model, const Collisions* c, const kinematics::Data& data);

// The bones a group's workspaces must compute: what its constraints read,
// and with collisions the capsules' bones and what the contacts read
// (penetration evaluates every Place of the problem).
skeleton::PerBone<char> bones_read(const Model& model, const Group& g, const Collisions* collisions);

// Refinement batches of M candidates each while none is settled: a group
// that the best M explored postures do not solve often has a solution among
// the next ones (docs/solver.md, "Refinement batches"), and a group solved
// in the first batch costs nothing more.
inline constexpr int kRefineBatches = 4;

// What a group's solve reads: the group and its parameters, the comfort
// hook, the collision context (null: not judged), the effort (null: no
// least effort, selection by comfort).
struct GroupContext {
  const Model& model;
  const Group& group;
  const SolverParams& params;
  const Comfort& comfort;
  const Collisions* collisions = nullptr;
  const EffortContext* natural = nullptr;
};

struct GroupOutcome {
  Posture posture;
  int explored = 0, refined = 0, iterations = 0;
  bool from_exploration = false;
  bool accepted = false;
  double ik_score = 0;
};

// From `current` (candidate 0), continuity measured against `anchor`, up to
// `batches` refinement batches. Deterministic for any params.jobs.
GroupOutcome solve_group(const GroupContext& context, const Posture& current, const Posture& anchor,
                         std::uint64_t seed, int batches = kRefineBatches);

}  // namespace zebc::solver
