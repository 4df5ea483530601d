#include "backend/bvh/bvh.h"

#include <array>

namespace zebc::bvh {
namespace {
constexpr std::array<std::string_view, 6> kChannelNames = {
    "Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
}

std::string_view channel_name(Channel c) { return kChannelNames[static_cast<std::size_t>(c)]; }

std::optional<Channel> channel_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kChannelNames.size(); ++i)
    if (kChannelNames[i] == name) return static_cast<Channel>(i);
  return std::nullopt;
}

bool is_rotation(Channel c) { return c >= Channel::Xrotation; }

int channel_axis(Channel c) { return static_cast<int>(c) % 3; }

std::optional<JointId> Bvh::find(std::string_view name) const {
  for (JointId j : joints.ids())
    if (joints[j].name == name) return j;
  return std::nullopt;
}

JointId add_joint(Bvh& doc, std::string name, JointId parent,
                  const Eigen::Vector3d& offset, std::vector<Channel> channels) {
  Joint j;
  j.name = std::move(name);
  j.parent = parent;
  j.offset = offset;
  j.first_channel = doc.channel_count;
  doc.channel_count += channels.size();
  j.channels = std::move(channels);
  return doc.joints.push_back(std::move(j));
}

}  // namespace zebc::bvh
