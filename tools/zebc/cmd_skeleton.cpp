// `zebc skeleton`: what the skeleton file of the standard library describes:
// the block hierarchy as a tree, every DOF with its range, every body site
// with its world position in the rest pose, and the rest pose's proportions.
#include <iostream>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "backend/kinematics/body_measurements.h"
#include "backend/kinematics/data.h"
#include "backend/kinematics/forward_kinematics.h"
#include "backend/skeleton/load.h"
#include "frontend/source/data_error.h"
#include "tools/zebc/args.h"
#include "tools/zebc/command.h"

namespace zebc::driver {
namespace {

using skeleton::BlockId;
using skeleton::Model;

std::string axis_name(skeleton::Axis a) { return std::string(1, "xyz"[static_cast<int>(a)]); }

std::string vec(const Eigen::Vector3d& v) { return fmt::format("({:.3f}, {:.3f}, {:.3f})", v.x(), v.y(), v.z()); }

void print_block(const Model& m, BlockId id, int depth, std::ostream& os) {
  const skeleton::Block& b = m.blocks[id];
  std::string line = fmt::format("{:{}}{} [level {}{}", "", 2 * depth, b.name, b.level,
                                 b.conscious ? ", conscious" : ", unconscious");
  if (b.terminal()) {
    line += ", bone";
    const auto bone = skeleton::find_bone(m, b.name);
    for (skeleton::DofId k : m.bone_dofs[*bone]) line += fmt::format(" {}", m.dofs[k].movement);
  }
  line += "]";
  if (b.entry.valid()) line += fmt::format(" entry {}", m.blocks[b.entry].name);
  if (b.exit.valid()) line += fmt::format(" exit {}", m.blocks[b.exit].name);
  if (!b.connections.empty()) {
    line += " ->";
    for (BlockId c : b.connections) line += " " + m.blocks[c].name;
  }
  os << line << "\n";
  for (BlockId c : b.children) print_block(m, c, depth + 1, os);
}

void print_text(const Model& m, const kinematics::Data& rest, std::ostream& os) {
  os << fmt::format("skeleton `{}`: 1 unit = {} cm; {} blocks, {} bones, {} DOFs, {} sites\n\nblocks:\n", m.name,
                    m.unit_cm, m.blocks.blocks.size(), m.bone_count(), m.dof_count(), m.site_count());
  print_block(m, m.blocks.root, 1, os);
  os << "\nDOFs (degrees):\n";
  for (const skeleton::Dof& d : m.dofs) {
    os << fmt::format("  {:<28} {}{} {:>7.1f} .. {:<7.1f} {}\n", d.name, d.sign < 0 ? "-" : "+", axis_name(d.axis),
                      d.min_deg, d.max_deg, d.summary);
  }
  os << "\nsites (rest pose, world units; +Y up, +Z forward, +X the signer's left):\n";
  for (skeleton::SiteId s : m.sites.ids()) {
    const skeleton::Site& site = m.sites[s];
    os << fmt::format("  {:<12} {:<12} {}\n", site.name, m.bone_name[site.bone],
                      vec(kinematics::site_position(m, rest, s)));
  }
  os << "\nrest pose proportions (cm; typical adult range):\n";
  for (const auto& meas : kinematics::measure_rest_pose(m)) {
    os << fmt::format("  {:<18} {:6.1f}   ({:.0f}..{:.0f})  {}\n", meas.name, meas.cm, meas.norm_lo_cm,
                      meas.norm_hi_cm, meas.summary);
  }
}

using nlohmann::json;

json vec_json(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

// The block hierarchy: each block with its parent, children and connections.
json blocks_json(const Model& m) {
  json blocks = json::array();
  for (const skeleton::Block& b : m.blocks.blocks) {
    json j{{"name", b.name}, {"level", b.level}, {"conscious", b.conscious}, {"terminal", b.terminal()}};
    j["side"] = std::string(ir::side_letter(b.side));
    j["parent"] = b.parent.valid() ? json(m.blocks[b.parent].name) : json(nullptr);
    json children = json::array(), connections = json::array();
    for (BlockId c : b.children) children.push_back(m.blocks[c].name);
    for (BlockId c : b.connections) connections.push_back(m.blocks[c].name);
    j["children"] = children;
    j["connections"] = connections;
    if (b.entry.valid()) j["entry"] = m.blocks[b.entry].name;
    if (b.exit.valid()) j["exit"] = m.blocks[b.exit].name;
    blocks.push_back(j);
  }
  return blocks;
}

// Each hand block with its fingers.
json hands_json(const Model& m) {
  json hands = json::array();
  for (const skeleton::Block& b : m.blocks.blocks) {
    if (b.level != 1 || b.name.rfind("hand", 0) != 0) continue;
    json fingers = json::array();
    for (BlockId c : b.children) {
      if (!m.blocks[c].terminal()) fingers.push_back(m.blocks[c].name);
    }
    hands.push_back({{"block", b.name}, {"side", std::string(ir::side_letter(b.side))}, {"fingers", fingers}});
  }
  return hands;
}

json bones_json(const Model& m, const kinematics::Data& rest) {
  json bones = json::array();
  for (skeleton::BoneId b : m.bones()) {
    json dofs = json::array();
    for (skeleton::DofId k : m.bone_dofs[b]) dofs.push_back(m.dofs[k].name);
    const skeleton::BoneId parent = m.bone_parent[b];
    bones.push_back({{"name", m.bone_name[b]},
                     {"parent", parent.valid() ? json(m.bone_name[parent]) : json(nullptr)},
                     {"length", m.bone_length[b]},
                     {"rest_position", vec_json(rest.joint_position[b])},
                     {"dofs", dofs}});
  }
  return bones;
}

// The DOFs, the sites at rest and the rest pose's proportions.
void add_dofs_sites_measurements(const Model& m, const kinematics::Data& rest, json& out) {
  json dofs = json::array();
  for (const skeleton::Dof& d : m.dofs) {
    dofs.push_back({{"name", d.name}, {"bone", m.bone_name[d.bone]}, {"axis", axis_name(d.axis)},
                    {"sign", d.sign}, {"min", d.min_deg}, {"max", d.max_deg}, {"summary", d.summary}});
  }
  out["dofs"] = dofs;
  json sites = json::array();
  for (skeleton::SiteId s : m.sites.ids()) {
    const skeleton::Site& site = m.sites[s];
    sites.push_back({{"name", site.name}, {"bone", m.bone_name[site.bone]},
                     {"position", vec_json(kinematics::site_position(m, rest, s))}});
  }
  out["sites"] = sites;
  json measurements = json::array();
  for (const auto& meas : kinematics::measure_rest_pose(m)) {
    measurements.push_back({{"name", meas.name}, {"cm", meas.cm}, {"norm_cm", {meas.norm_lo_cm, meas.norm_hi_cm}},
                            {"summary", meas.summary}});
  }
  out["measurements"] = measurements;
}

json to_json(const Model& m, const kinematics::Data& rest) {
  json out;
  out["skeleton"] = m.name;
  out["unit_cm"] = m.unit_cm;
  out["blocks"] = blocks_json(m);
  out["hands"] = hands_json(m);
  out["bones"] = bones_json(m, rest);
  add_dofs_sites_measurements(m, rest, out);
  return out;
}

int run(std::span<const std::string> args) {
  std::string stdlib, format = "text";
  ArgParser parser("skeleton", "skeleton [--stdlib DIR] [--format text|json]");
  parser.option("--stdlib", &stdlib, "DIR", "the standard library folder (its skeleton.json)");
  parser.option("--format", &format, "FORMAT", "text (default) or json");
  if (auto code = parser.parse(args)) return *code;
  if (format != "text" && format != "json") {
    std::cerr << fmt::format("zebc skeleton: error: unknown format `{}` (text or json)\n", format);
    return kExitUsage;
  }
  Model model;
  try {
    model = skeleton::load_model(skeleton::skeleton_path(resolve_stdlib(stdlib)));
  } catch (const DataError& e) {
    std::cerr << fmt::format("zebc skeleton: error: {}\n", e.what());
    return kExitUsage;  // the stdlib is the tool's own data: an I/O-class failure
  }
  kinematics::Data rest(model);
  kinematics::forward_kinematics(model, rest);
  if (format == "json") {
    std::cout << to_json(model, rest).dump(1) << "\n";
  } else {
    print_text(model, rest, std::cout);
  }
  return kExitOk;
}

const CommandRegistration registration("skeleton", "list the skeleton: blocks, DOFs, sites and rest proportions", run);

}  // namespace
}  // namespace zebc::driver
