// The thumb's constraints of a solved key posture: the ones the thesis'
// thumb evaluation scores (docs/anatomy.md section 3; thesis IV.1.1: "for every
// placement constraint imposed on the thumb, the IK score"), used by the
// handshape test, bench/handshape_bench.cpp and `zebc eval`.
#pragma once

#include <vector>

#include "backend/compile/solve_module.h"
#include "backend/skeleton/model.h"
#include "backend/solver/problem.h"

namespace zebc::compile {

// True for the bones of a thumb: a CMC complex's scaphoid and everything
// below it (trapezium, metacarpal, the two phalanges).
bool is_thumb_bone(const skeleton::Model& model, skeleton::BoneId bone);

// A constraint whose subject (the site placed or the vector oriented) is on
// a thumb bone.
bool is_thumb_constraint(const skeleton::Model& model, const solver::Constraint& c);

// The scores of a solved key posture's thumb constraints, in problem order.
std::vector<double> thumb_scores(const skeleton::Model& model, const SolvedKeyPosture& solved);

}  // namespace zebc::compile
