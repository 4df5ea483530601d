// Reading "blocks": first the hierarchy alone (every structural error is
// found before any geometry is read), then Algorithme 2, then the bones.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "backend/skeleton/load_steps.h"
#include "frontend/source/data_error.h"

namespace zebc::skeleton::load_steps {
namespace {

using json_reader::Reader;

std::string block_what(const std::string& name) { return fmt::format("block `{}`", name); }

Side read_side(const Reader& r) {
  const std::string s = r.string_or("side", "");
  if (s.empty()) return Side::None;
  if (s == "l") return Side::Left;
  if (s == "r") return Side::Right;
  r.fail(fmt::format("field `side` must be \"l\" or \"r\", not \"{}\"", s));
}

// Containment: names, parents, a single root, no cycle.
void read_containment(const Json& list, const std::string& source, Model& m) {
  BlockHierarchy& h = m.blocks;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string what = fmt::format("block #{}", i);
    json_reader::require_object(list[i], source, "", what);
    Reader r(list[i], source, "", what);
    Block b;
    b.name = r.string("name");
    if (b.name.empty()) r.fail("field `name` must not be empty");
    Reader named(list[i], source, b.name, block_what(b.name));
    if (!m.block_index.emplace(b.name, BlockId{static_cast<std::uint32_t>(i)}).second) named.fail("duplicate block name");
    b.summary = named.string_or("summary", "");
    b.level = named.has("level") ? named.integer("level") : 0;
    b.conscious = named.boolean_or("conscious", false);
    b.side = read_side(named);
    h.blocks.push_back(std::move(b));
  }
  for (BlockId id : h.blocks.ids()) {
    Block& b = h[id];
    Reader r(list[id.index], source, b.name, block_what(b.name));
    if (!r.has("parent")) {
      if (h.root.valid()) {
        r.fail(fmt::format("a second root (no parent); `{}` is the root already", h[h.root].name));
      }
      h.root = id;
      continue;
    }
    const std::string parent = r.string("parent");
    auto it = m.block_index.find(parent);
    if (it == m.block_index.end()) r.fail(fmt::format("unknown parent `{}`", parent));
    b.parent = it->second;
    h[b.parent].children.push_back(id);
  }
  if (!h.root.valid()) throw DataError("", fmt::format("{}: no root block (every block has a parent)", source));
  for (BlockId id : h.blocks.ids()) {
    BlockId up = id;
    for (std::size_t steps = 0; up.valid(); ++steps) {
      if (steps > h.blocks.size()) {
        throw DataError(h[id].name, fmt::format("{}: block `{}`: its parents form a cycle", source,
                                                    h[id].name));
      }
      up = h[up].parent;
    }
  }
}

// The sub-block a non-terminal block names as its `key` (entry or exit).
BlockId child_named(const Model& m, const Reader& r, const Block& b, const char* key) {
  const std::string name = r.string(key);
  auto it = m.block_index.find(name);
  if (it == m.block_index.end()) r.fail(fmt::format("its {} `{}` is not a known block", key, name));
  const BlockId id = it->second;
  if (m.blocks[id].parent != m.block_index.at(b.name)) {
    r.fail(fmt::format("its {} `{}` is not one of its sub-blocks", key, name));
  }
  return id;
}

// Block i's horizontal connections: to siblings, each with one antecedent.
void read_connections(const Reader& r, BlockId from, Model& m) {
  BlockHierarchy& h = m.blocks;
  Block& b = h[from];
  for (const Json& c : r.array("connections")) {
    if (!c.is_string()) r.fail("`connections` must list block names");
    const std::string name = c.get<std::string>();
    auto it = m.block_index.find(name);
    if (it == m.block_index.end()) r.fail(fmt::format("connection to an unknown block `{}`", name));
    const BlockId to = it->second;
    if (h[to].parent != b.parent) r.fail(fmt::format("connection to `{}`, which is not a sibling", name));
    if (h[to].antecedent.valid()) {
      r.fail(fmt::format("connection to `{}`, which already has the antecedent `{}`", name, h[h[to].antecedent].name));
    }
    h[to].antecedent = from;
    b.connections.push_back(to);
  }
}

// Following antecedents must end, and end at the parent's entry: the
// connections inside a block form a tree rooted at its entry.
void check_reachable(const Reader& r, const BlockHierarchy& h, BlockId id) {
  const Block& b = h[id];
  BlockId first = id;
  for (std::size_t steps = 0; h[first].antecedent.valid(); ++steps) {
    if (steps > h.blocks.size()) r.fail("its connections form a cycle");
    first = h[first].antecedent;
  }
  if (b.parent.valid() && !h[b.parent].entry.valid()) {
    r.fail(fmt::format("its parent `{}` names no entry, so its bones cannot be reached", h[b.parent].name));
  }
  if (b.parent.valid() && h[b.parent].entry != first) {
    r.fail(fmt::format("it cannot be reached from the entry of `{}` through connections", h[b.parent].name));
  }
  if (!b.connections.empty() && !b.terminal() && !b.exit.valid()) {
    r.fail("it has connections but no exit sub-block to leave from");
  }
}

// Entries, exits and horizontal connections, with the thesis' rules.
void read_links(const Json& list, const std::string& source, Model& m) {
  BlockHierarchy& h = m.blocks;
  for (BlockId id : h.blocks.ids()) {
    Block& b = h[id];
    Reader r(list[id.index], source, b.name, block_what(b.name));
    const bool has_bone = r.has("bone");
    if (b.terminal()) {
      if (!has_bone) r.fail("it has neither sub-blocks nor a `bone`");
      if (r.has("entry") || r.has("exit")) r.fail("a terminal block (a bone) cannot name an entry or exit");
    } else {
      if (has_bone) r.fail("it has sub-blocks and a `bone`: only terminal blocks are bones");
      if (!r.has("entry") && !r.has("exit")) r.fail("a non-terminal block must name an entry or an exit sub-block");
      if (r.has("entry")) b.entry = child_named(m, r, b, "entry");
      if (r.has("exit")) b.exit = child_named(m, r, b, "exit");
    }
    if (r.has("connections")) read_connections(r, id, m);
  }
  for (BlockId id : h.blocks.ids()) {
    check_reachable(Reader(list[id.index], source, h[id].name, block_what(h[id].name)), h, id);
  }
  if (h[h.root].antecedent.valid()) {
    throw DataError(h[h.root].name, fmt::format("{}: the root block `{}` cannot be connected to", source,
                                                    h[h.root].name));
  }
}

Axis read_axis(const Reader& r) {
  const std::string a = r.string("axis");
  if (a == "x") return Axis::x;
  if (a == "y") return Axis::y;
  if (a == "z") return Axis::z;
  r.fail(fmt::format("field `axis` must be \"x\", \"y\" or \"z\", not \"{}\"", a));
}

Eigen::Quaterniond read_frame(const Reader& bone) {
  json_reader::require_object(bone.get("frame"), bone.source(), bone.entry_name(), bone.what() + " frame");
  Reader frame(bone.get("frame"), bone.source(), bone.entry_name(), bone.what() + " frame");
  const Eigen::Vector3d x = frame.vector3("x");
  const Eigen::Vector3d z = frame.vector3("z");
  constexpr double kTolerance = 1e-4;  // the file rounds to 6 decimals
  if (std::abs(x.norm() - 1) > kTolerance || std::abs(z.norm() - 1) > kTolerance ||
      std::abs(x.dot(z)) > kTolerance) {
    frame.fail("`x` and `z` must be orthogonal unit vectors");
  }
  // Re-orthonormalise what the file rounded.
  const Eigen::Vector3d xn = x.normalized();
  const Eigen::Vector3d zn = (z - z.dot(xn) * xn).normalized();
  Eigen::Matrix3d r;
  r.col(0) = xn;
  r.col(1) = zn.cross(xn);
  r.col(2) = zn;
  return Eigen::Quaterniond(r).normalized();
}

// A bone's DOFs as the file lists them: named, each about its own axis.
std::vector<Dof> read_dofs(const Reader& bone, const std::string& source, const std::string& bone_name, BoneId id) {
  std::vector<Dof> dofs;
  if (!bone.has("dofs")) return dofs;
  for (const Json& d : bone.array("dofs")) {
    json_reader::require_object(d, source, bone_name, block_what(bone_name) + " dof");
    Reader first(d, source, bone_name, block_what(bone_name) + " dof");
    Dof dof;
    dof.movement = first.string("name");
    if (dof.movement.empty()) first.fail("a DOF's `name` must not be empty");
    dof.name = bone_name + "." + dof.movement;
    Reader r(d, source, dof.name, fmt::format("dof `{}`", dof.name));
    dof.summary = r.string_or("summary", "");
    dof.bone = id;
    dof.axis = read_axis(r);
    dof.sign = r.number_or("sign", 1.0);
    if (dof.sign != 1.0 && dof.sign != -1.0) r.fail("field `sign` must be 1 or -1");
    dof.min_deg = r.number("min");
    dof.max_deg = r.number("max");
    if (dof.min_deg > dof.max_deg) r.fail(fmt::format("min {} > max {}", dof.min_deg, dof.max_deg));
    for (const Dof& other : dofs) {
      if (other.movement == dof.movement) r.fail("duplicate DOF name");
      if (other.axis == dof.axis) r.fail(fmt::format("a second DOF about axis of `{}`", other.name));
    }
    dofs.push_back(std::move(dof));
  }
  return dofs;
}

void read_bones(const Json& list, const std::string& source, Model& m) {
  const BoneTree tree = build_bone_tree(m.blocks);
  std::size_t terminals = 0;
  for (const Block& b : m.blocks.blocks) terminals += b.terminal() ? 1 : 0;
  if (tree.node_block.size() != terminals) {
    throw DataError("", fmt::format("{}: {} of {} bones are reachable from the root", source,
                                        tree.node_block.size(), terminals));
  }
  PerBone<Eigen::Quaterniond> world(tree.node_block.size());
  for (BoneId id : tree.node_block.ids()) {
    const BlockId block = tree.node_block[id];
    const Block& b = m.blocks[block];
    Reader owner(list[block.index], source, b.name, block_what(b.name));
    json_reader::require_object(owner.get("bone"), source, b.name, block_what(b.name) + " bone");
    Reader bone(owner.get("bone"), source, b.name, block_what(b.name) + " bone");
    const BoneId parent = tree.node_parent[id];
    const Eigen::Vector3d offset_world = bone.vector3("offset");
    world[id] = read_frame(bone);
    const Eigen::Quaterniond parent_world = parent.valid() ? world[parent] : Eigen::Quaterniond::Identity();
    m.bone_name.push_back(b.name);
    m.bone_block.push_back(block);
    m.bone_parent.push_back(parent);
    m.bone_side.push_back(b.side);
    m.bone_offset.push_back(parent_world.conjugate() * offset_world);
    m.bone_rest.push_back((parent_world.conjugate() * world[id]).normalized());
    const double length = bone.number_or("length", 0.0);
    if (length < 0) bone.fail("field `length` must not be negative");
    m.bone_length.push_back(length);
    m.bone_index.emplace(b.name, id);

    std::vector<Dof> dofs = read_dofs(bone, source, b.name, id);
    // Application order q_rest * qZ * qY * qX: z first.
    std::sort(dofs.begin(), dofs.end(), [](const Dof& a, const Dof& b2) { return a.axis > b2.axis; });
    const DofId first{static_cast<std::uint32_t>(m.dofs.size())};
    for (Dof& d : dofs) {
      const std::string name = d.name;
      m.dof_index.emplace(name, m.dofs.push_back(std::move(d)));
    }
    m.bone_dofs.push_back(DofRange(first, DofId{static_cast<std::uint32_t>(m.dofs.size())}));
  }
}

}  // namespace

void read_blocks(const Json& doc, const std::string& source, Model& model) {
  Reader top(doc, source, "", "the skeleton file");
  const Json& list = top.array("blocks");
  if (list.empty()) top.fail("`blocks` is empty");
  read_containment(list, source, model);
  read_links(list, source, model);
  read_bones(list, source, model);
}

}  // namespace zebc::skeleton::load_steps
