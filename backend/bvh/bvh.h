// The in-memory BVH document: a joint hierarchy (parents before children, in
// file order) and a block of motion samples, one row of channel values per
// frame. This is the shared representation of the BVH reader, the BVH writer
// and the kinematics over BVH takes; it holds no parsing state.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "frontend/source/indexed_vector.h"

namespace zebc::bvh {

// One animated value of a joint. Rotations are in degrees, positions in the
// file's length unit.
enum class Channel : std::uint8_t {
  Xposition,
  Yposition,
  Zposition,
  Xrotation,
  Yrotation,
  Zrotation,
};

std::string_view channel_name(Channel c);
std::optional<Channel> channel_from_name(std::string_view name);
bool is_rotation(Channel c);
int channel_axis(Channel c);  // 0 = X, 1 = Y, 2 = Z

// A joint of `Bvh::joints`, and what is kept per joint (a pose).
using JointId = Index<struct JointTag>;
template <class T>
using PerJoint = IndexedVector<JointTag, T>;

struct Joint {
  std::string name;
  JointId parent;  // none for the root
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // from the parent, in the parent's frame
  std::vector<Channel> channels;                     // in file order
  std::size_t first_channel = 0;                     // column of channels[0] in a frame row
  std::optional<Eigen::Vector3d> end_site;           // `End Site` offset, for a leaf
};

struct Bvh {
  PerJoint<Joint> joints;  // the first is the root; parents before children
  double frame_time = 0.0;    // seconds per frame
  std::size_t frame_count = 0;
  std::size_t channel_count = 0;  // values per frame row
  std::vector<double> values;     // frame_count * channel_count, frame-major

  std::optional<JointId> find(std::string_view name) const;
  const Joint& joint(JointId id) const { return joints[id]; }
  std::span<const double> frame(std::size_t f) const {
    return {values.data() + f * channel_count, channel_count};
  }
  std::span<double> frame(std::size_t f) { return {values.data() + f * channel_count, channel_count}; }
};

// Appends a joint and assigns its channel columns (after every existing
// joint's); for building documents in code (writers, tests). `parent` is
// none for the root.
JointId add_joint(Bvh& doc, std::string name, JointId parent,
                  const Eigen::Vector3d& offset, std::vector<Channel> channels);

}  // namespace zebc::bvh
