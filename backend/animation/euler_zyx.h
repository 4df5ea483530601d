// Splitting a rotation into intrinsic Z, Y, X turns, R = Rz(z) * Ry(y) * Rx(x)
// (the order of a bone's DOFs, skeleton/model.h, and of the BVH channels,
// bvh_export.h). Every rotation has two such triples, (x, y, z) and
// (x + 180, 180 - y, z + 180) in degrees; near y = +-90 (gimbal lock) only
// z -+ x is defined and x is taken from `x_hint` so that the triple still
// rebuilds R exactly.
#pragma once

#include <array>

#include <Eigen/Geometry>

namespace zebc::animation {

// The two triples, as angles about (x, y, z) in degrees.
std::array<Eigen::Vector3d, 2> zyx_solutions(const Eigen::Quaterniond& r, double x_hint_deg);

// `angle` plus the whole turns (360 degrees) that bring it nearest `reference`.
double nearest_turn(double angle, double reference);

}  // namespace zebc::animation
