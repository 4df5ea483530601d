#include "backend/animation/gltf_export.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "backend/animation/bone_tracks.h"
#include "backend/animation/gltf_body.h"
#include "backend/animation/gltf_buffer.h"
#include "backend/kinematics/forward_kinematics.h"

namespace zebc::animation {
namespace {

using nlohmann::json;

// The skeleton's root: the first bone without a parent.
skeleton::BoneId root_bone(const skeleton::Model& model) {
  for (skeleton::BoneId b : model.bones())
    if (!model.bone_parent[b].valid()) return b;
  return {};
}

// The joints: node i is bone i, translated from its parent's rest joint.
void add_skeleton(const skeleton::Model& model, const kinematics::Data& rest, json& doc, GltfBuffer& buffer) {
  const double metres = model.unit_cm / 100.0;
  const skeleton::PerBone<Eigen::Vector3d> offsets = rest_offsets(model);
  std::vector<float> inverse_bind;
  for (skeleton::BoneId b : model.bones()) {
    const skeleton::BoneId parent = model.bone_parent[b];
    const Eigen::Vector3d at = rest.joint_position[b];
    json node = {{"name", model.bone_name[b]}};
    node["translation"] = {offsets[b].x(), offsets[b].y(), offsets[b].z()};
    doc["nodes"].push_back(std::move(node));
    if (parent.valid()) doc["nodes"][parent.index]["children"].push_back(b.index);
    // Column-major: the identity with the rest position undone.
    const float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, static_cast<float>(-at.x() * metres),
                         static_cast<float>(-at.y() * metres), static_cast<float>(-at.z() * metres), 1};
    inverse_bind.insert(inverse_bind.end(), m, m + 16);
  }
  json joints = json::array();
  for (skeleton::BoneId b : model.bones()) joints.push_back(b.index);
  const std::uint32_t root = root_bone(model).index;
  doc["skins"].push_back({{"name", "signer"},
                          {"joints", joints},
                          {"skeleton", root},
                          {"inverseBindMatrices", buffer.floats(inverse_bind, "MAT4", ViewTarget::none)}});
}

// The body's mesh on a node of its own; false (nothing added) when the
// skeleton has no bone to draw.
bool add_body(const skeleton::Model& model, json& doc, GltfBuffer& buffer) {
  const BodyMesh mesh = body_mesh(model);
  if (mesh.positions.empty()) return false;
  json attributes = {{"POSITION", buffer.floats(mesh.positions, "VEC3", ViewTarget::vertices, true)},
                     {"NORMAL", buffer.floats(mesh.normals, "VEC3", ViewTarget::vertices)},
                     {"COLOR_0", buffer.floats(mesh.colors, "VEC3", ViewTarget::vertices)},
                     {"JOINTS_0", buffer.bytes(mesh.joints, "VEC4", ViewTarget::vertices)},
                     {"WEIGHTS_0", buffer.floats(mesh.weights, "VEC4", ViewTarget::vertices)}};
  const int indices = buffer.shorts(mesh.indices, "SCALAR", ViewTarget::indices);
  doc["materials"].push_back({{"name", "body"},
                              {"pbrMetallicRoughness", {{"baseColorFactor", {1.0, 1.0, 1.0, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.8}}}});
  doc["meshes"].push_back({{"name", "body"}, {"primitives", {{{"attributes", attributes}, {"indices", indices}, {"material", 0}}}}});
  doc["nodes"].push_back({{"name", "body"}, {"mesh", 0}, {"skin", 0}});
  return true;
}

void add_animation(const skeleton::Model& model, const GltfSign& sign, json& doc,
                   GltfBuffer& buffer) {
  if (!sign.animation || sign.animation->frames.empty()) throw std::invalid_argument("glTF: a sign without frames");
  std::vector<float> times;
  for (const Frame& f : sign.animation->frames) times.push_back(static_cast<float>(f.time_s));
  const int input = buffer.floats(times, "SCALAR", ViewTarget::none, true);
  const BoneTracks tracks = bone_tracks(model, *sign.animation);
  const auto& rotations = tracks.rotations;
  json animation = {{"name", sign.name}, {"samplers", json::array()}, {"channels", json::array()}};
  const auto channel = [&](int node, const char* path, int output) {
    animation["samplers"].push_back({{"input", input}, {"output", output}, {"interpolation", "LINEAR"}});
    animation["channels"].push_back(
        {{"sampler", animation["samplers"].size() - 1}, {"target", {{"node", node}, {"path", path}}}});
  };
  for (skeleton::BoneId b : rotations.ids()) {
    const int node = static_cast<int>(b.index);
    channel(node, "rotation", buffer.floats(rotations[b], "VEC4", ViewTarget::none));
    if (!model.bone_parent[b].valid()) channel(node, "translation", buffer.floats(tracks.root_path, "VEC3", ViewTarget::none));
  }
  json markers = json::array();
  for (std::size_t k = 0; k < sign.key_postures.size(); ++k)
    markers.push_back({{"key_posture", k + 1}, {"start_s", sign.key_postures[k].start_s}, {"hold_s", sign.key_postures[k].hold_s}});
  animation["extras"] = {{"fps", sign.animation->fps}, {"key_postures", markers}};
  doc["animations"].push_back(std::move(animation));
}

// The document with its buffer's bytes beside it (not yet referenced).
json document(const skeleton::Model& model, const std::vector<GltfSign>& signs, const GltfOptions& options,
              std::string& bytes) {
  if (signs.empty()) throw std::invalid_argument("glTF: no sign to write");
  json doc = {{"asset", {{"version", "2.0"}, {"generator", options.generator}}}, {"scene", 0}};
  GltfBuffer buffer(doc);
  kinematics::Data rest(model);
  kinematics::forward_kinematics(model, rest, skeleton::rest_posture(model));
  add_skeleton(model, rest, doc, buffer);
  const bool body = add_body(model, doc, buffer);
  for (const GltfSign& s : signs) add_animation(model, s, doc, buffer);
  json nodes = {root_bone(model).index};
  if (body) nodes.push_back(model.bone_count());
  doc["scenes"] = {{{"name", "signer"}, {"nodes", nodes}}};
  bytes = buffer.data();
  while (bytes.size() % 4 != 0) bytes.push_back('\0');
  return doc;
}

void append_u32(std::string& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}

}  // namespace

std::string write_gltf(const skeleton::Model& model, const std::vector<GltfSign>& signs, const GltfOptions& options) {
  std::string bytes;
  json doc = document(model, signs, options, bytes);
  doc["buffers"] = {{{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + base64(bytes)}}};
  return doc.dump() + "\n";
}

std::string write_glb(const skeleton::Model& model, const std::vector<GltfSign>& signs, const GltfOptions& options) {
  std::string bytes;
  json doc = document(model, signs, options, bytes);
  doc["buffers"] = {{{"byteLength", bytes.size()}}};
  std::string text = doc.dump();
  while (text.size() % 4 != 0) text.push_back(' ');
  std::string out;
  append_u32(out, 0x46546C67);  // "glTF"
  append_u32(out, 2);
  append_u32(out, static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bytes.size()));
  append_u32(out, static_cast<std::uint32_t>(text.size()));
  append_u32(out, 0x4E4F534A);  // "JSON"
  out += text;
  append_u32(out, static_cast<std::uint32_t>(bytes.size()));
  append_u32(out, 0x004E4942);  // "BIN\0"
  out += bytes;
  return out;
}

}  // namespace zebc::animation
