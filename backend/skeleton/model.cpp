#include "backend/skeleton/model.h"

#include <fmt/format.h>

namespace zebc::skeleton {
namespace {
template <class IdT>
std::optional<IdT> lookup(const std::map<std::string, IdT, std::less<>>& index, std::string_view name) {
  auto it = index.find(name);
  if (it == index.end()) return std::nullopt;
  return it->second;
}
}  // namespace

std::optional<BoneId> find_bone(const Model& m, std::string_view name) {
  return lookup(m.bone_index, name);
}
std::optional<DofId> find_dof(const Model& m, std::string_view name) {
  return lookup(m.dof_index, name);
}
std::optional<SiteId> find_site(const Model& m, std::string_view canonical_name) {
  return lookup(m.site_index, canonical_name);
}
std::optional<BlockId> find_block(const Model& m, std::string_view name) {
  return lookup(m.block_index, name);
}
std::optional<BoneAxes> find_bone_vector(const Model& m, std::string_view canonical_name) {
  auto it = m.bone_vectors.find(canonical_name);
  if (it == m.bone_vectors.end()) return std::nullopt;
  return it->second;
}

std::string language_key(std::string_view name, Side side, int phalanx) {
  if (side == Side::None) return std::string(name);
  if (phalanx <= 0) return fmt::format("{}({})", name, ir::side_letter(side));
  return fmt::format("{}({},{})", name, ir::side_letter(side), phalanx);
}

Posture rest_posture(const Model& m) { return Posture::Zero(m.dof_count()); }

bool is_ancestor_or_self(const Model& m, BoneId ancestor, BoneId b) {
  for (BoneId i = b; i.valid(); i = m.parent(i)) {
    if (i == ancestor) return true;
  }
  return false;
}

}  // namespace zebc::skeleton
