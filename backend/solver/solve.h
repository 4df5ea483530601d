// The posture solver (thesis chapter III, docs/anatomy.md section 6), for one key
// posture or a sequence of them:
//  1. exploration: N random postures, each movable DOF uniform in its range,
//     the dependencies applied, plus the starting posture; scored by IK score;
//  2. the M best, kept diverse by the thesis' posture distance (a candidate is
//     taken, best first, when it is at least min_distance_deg from every one
//     taken; if fewer than M are, the best others fill in);
//  3. each refined by gradient descent (descent.h) up to the acceptance
//     threshold or the iteration limit;
//  4. selection: lexicographic by default (among the accepted, the most
//     comfortable, then the nearest to the starting posture; if none is
//     accepted, the best IK score), or weighted (w_comfort C + w_ik IK).
// Independent groups of constraints are solved one after the other
// (subproblems.h). Deterministic: every random draw comes from a stream
// derived from (seed, problem.stream, group, candidate), and the threads'
// results are reduced in candidate order, so any `jobs` gives the same bytes.
#pragma once

#include <functional>
#include <vector>

#include "backend/skeleton/model.h"
#include "backend/solver/params.h"
#include "backend/solver/problem.h"
#include "backend/solver/result.h"

namespace zebc::solver {

// The comfort hook: a posture's comfort in [0, 1] (docs/anatomy.md section 5).
// The real model comes from backend/comfort; until it is plugged in,
// neutral_comfort (1 everywhere) makes the lexicographic rule pick the
// accepted posture nearest to the start.
using Comfort = std::function<double(const Posture&)>;
double neutral_comfort(const Posture&);

// Throws std::invalid_argument when `params` is invalid (validate) or the
// start posture has the wrong size.
Solution solve(const Model& model, const Problem& problem, const SolverParams& params,
               const Comfort& comfort = neutral_comfort);

// Key postures in order: each one's start is the previous solution (the
// first one's start is problems[0].start or the rest posture); stream i.
std::vector<Solution> solve_sequence(const Model& model, std::vector<Problem> problems,
                                     const SolverParams& params, const Comfort& comfort = neutral_comfort);

}  // namespace zebc::solver
