#include "backend/animation/gltf_body.h"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include <Eigen/Geometry>

#include "backend/kinematics/forward_kinematics.h"
#include "backend/solver/collision.h"

namespace zebc::animation {
namespace {

using Eigen::Vector3d;

constexpr int kSides = 8;  // the prisms' sides
constexpr double kEyeRadius = 0.09, kNoseRadius = 0.12;  // thesis units (6 and 8 mm)
constexpr double kFaceForward = 0.15;                    // thesis units (1 cm)
constexpr double kClavicleRadius = 0.3;                  // thesis units (2 cm)

Vector3d side_color(skeleton::Side side) {
  switch (side) {
    case skeleton::Side::Right: return {0.16, 0.38, 0.75};
    case skeleton::Side::Left: return {0.85, 0.45, 0.10};
    case skeleton::Side::None: break;
  }
  return {0.45, 0.45, 0.45};
}

struct MeshWriter {
  BodyMesh& mesh;
  double metres;  // per thesis unit

  // One flat triangle bound to `bone`, its normal facing away from `inside`.
  void triangle(skeleton::BoneId bone, Vector3d a, Vector3d b, Vector3d c, const Vector3d& inside, const Vector3d& color) {
    Vector3d n = (b - a).cross(c - a);
    // A capsule of no length (an eye) has a band of no width: nothing to draw.
    if (!(n.norm() > 1e-12)) return;
    if (n.dot(a - inside) < 0) {
      std::swap(b, c);
      n = -n;
    }
    n.normalize();
    if (mesh.positions.size() / 3 + 3 > std::numeric_limits<std::uint16_t>::max())
      throw std::invalid_argument("glTF: the body mesh has more vertices than 16-bit indices reach");
    for (const Vector3d* p : {&a, &b, &c}) {
      mesh.indices.push_back(static_cast<std::uint16_t>(mesh.positions.size() / 3));
      for (int k = 0; k < 3; ++k) {
        mesh.positions.push_back(static_cast<float>((*p)[k] * metres));
        mesh.normals.push_back(static_cast<float>(n[k]));
        mesh.colors.push_back(static_cast<float>(color[k]));
      }
      mesh.joints.insert(mesh.joints.end(), {static_cast<std::uint8_t>(bone.index), 0, 0, 0});
      mesh.weights.insert(mesh.weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
    }
  }

  // The capsule from `a` to `b` of `radius` (world, units): an octagonal
  // prism with a rounded cap on each end (a ring at 45 degrees, then a tip).
  void capsule(skeleton::BoneId bone, const Vector3d& a, const Vector3d& b, double radius, const Vector3d& color) {
    Vector3d axis = b - a;
    if (axis.norm() < 1e-9) axis = Vector3d::UnitY() * 1e-3;
    const Vector3d along = axis.normalized();
    const Vector3d u = along.unitOrthogonal(), v = along.cross(u);
    const Vector3d centre = 0.5 * (a + b);
    const double c45 = std::sqrt(0.5);
    using Ring = std::array<Vector3d, kSides>;
    const auto ring = [&](const Vector3d& at, double r) {
      Ring out;
      for (int k = 0; k < kSides; ++k) {
        const double t = 2 * std::numbers::pi * k / kSides;
        out[static_cast<std::size_t>(k)] = at + r * (std::cos(t) * u + std::sin(t) * v);
      }
      return out;
    };
    const Ring ring_a = ring(a, radius), ring_b = ring(b, radius);
    const Ring cap_a = ring(a - c45 * radius * along, c45 * radius), cap_b = ring(b + c45 * radius * along, c45 * radius);
    const Vector3d tip_a = a - radius * along, tip_b = b + radius * along;
    const auto band = [&](const Ring& p, const Ring& q, std::size_t k) {
      const std::size_t next = (k + 1) % kSides;
      triangle(bone, p[k], p[next], q[next], centre, color);
      triangle(bone, p[k], q[next], q[k], centre, color);
    };
    for (std::size_t k = 0; k < kSides; ++k) {
      const std::size_t next = (k + 1) % kSides;
      band(ring_a, ring_b, k);
      band(cap_a, ring_a, k);
      band(ring_b, cap_b, k);
      triangle(bone, cap_a[k], cap_a[next], tip_a, centre, color);
      triangle(bone, cap_b[k], cap_b[next], tip_b, centre, color);
    }
  }
};

// The face, so that the head shows where it looks: the eyes (dark) and the
// nose (the head's grey), at the skeleton's own sites EYE(l), EYE(r) and NO.
void add_face(const skeleton::Model& model, const kinematics::Data& rest, std::vector<BodyPart>& out) {
  const auto head = [&](const char* name) -> std::optional<skeleton::SiteId> { return skeleton::find_site(model, name); };
  const auto bone_of = [&](skeleton::SiteId s) { return model.site(s).bone; };
  for (const char* eye : {"EYE(l)", "EYE(r)"}) {
    if (const auto s = head(eye)) {
      const Vector3d at = kinematics::site_position(model, rest, *s);
      out.push_back({bone_of(*s), at, at, kEyeRadius, {0.08, 0.08, 0.08}});
    }
  }
  if (const auto s = head("NO")) {
    const Vector3d tip = kinematics::site_position(model, rest, *s);
    const Vector3d root = tip + Vector3d(0, 0.15, -0.35);  // up the bridge, back into the face
    out.push_back({bone_of(*s), root, tip, kNoseRadius, side_color(skeleton::Side::None)});
  }
}

bool is_phalanx(const std::string& name) {
  for (const char* finger : {"thumb_", "index_", "middle_", "ring_", "little_"})
    if (name.rfind(finger, 0) == 0) return true;
  return false;
}

// A skeleton without the thesis signer's capsules (the KDL arm): each bone
// drawn to its children's joints, as thin as a phalanx.
void add_bones_to_children(const skeleton::Model& model, const kinematics::Data& rest, std::vector<BodyPart>& out) {
  for (skeleton::BoneId b : model.bones()) {
    for (skeleton::BoneId c : model.bones()) {
      if (model.bone_parent[c] == b)
        out.push_back({b, rest.joint_position[b], rest.joint_position[c], kPhalanxRadius, side_color(model.bone_side[b])});
    }
  }
}

// The collarbones, which no collision capsule covers: without them the
// arms float beside the torso.
void add_clavicles(const skeleton::Model& model, const kinematics::Data& rest, std::vector<BodyPart>& out) {
  for (skeleton::BoneId b : model.bones()) {
    if (model.bone_name[b].rfind("clavicle", 0) != 0) continue;
    for (skeleton::BoneId c : model.bones()) {
      if (model.bone_parent[c] == b)
        out.push_back({b, rest.joint_position[b], rest.joint_position[c], kClavicleRadius, side_color(model.bone_side[b])});
    }
  }
}

}  // namespace

std::vector<BodyPart> body_parts(const skeleton::Model& model) {
  std::vector<BodyPart> parts;
  kinematics::Data rest(model);
  kinematics::forward_kinematics(model, rest, skeleton::rest_posture(model));
  const solver::CapsuleSet capsules = solver::capsules_from_model(model);
  const int head = capsules.part("head");
  for (const solver::Capsule& c : capsules.capsules) {
    const skeleton::BoneId b = c.bone;
    // The head drawn a little forward of its collision capsule, so that
    // the face's sites (FH, EYE) lie on it.
    const Vector3d shift = c.part == head ? Vector3d(0, 0, kFaceForward) : Vector3d::Zero();
    const Vector3d a = kinematics::bone_vector(rest, c.bone, c.a) + rest.joint_position[b] + shift;
    const Vector3d e = kinematics::bone_vector(rest, c.bone, c.b) + rest.joint_position[b] + shift;
    parts.push_back({b, a, e, c.radius, side_color(model.bone_side[b])});
  }
  if (capsules.empty()) {
    add_bones_to_children(model, rest, parts);
  } else {
    add_clavicles(model, rest, parts);
    add_face(model, rest, parts);
  }
  for (skeleton::BoneId b : model.bones()) {
    if ((capsules.empty() || is_phalanx(model.bone_name[b])) && model.bone_length[b] > 0)
      parts.push_back({b, kinematics::joint_position(rest, b), kinematics::bone_end(model, rest, b), kPhalanxRadius,
                       side_color(model.bone_side[b])});
  }
  return parts;
}

BodyMesh body_mesh(const skeleton::Model& model) {
  if (model.bone_count() > 256) throw std::invalid_argument("glTF: more bones than JOINTS_0's bytes can index");
  BodyMesh mesh;
  MeshWriter out{mesh, model.unit_cm / 100.0};
  for (const BodyPart& p : body_parts(model)) out.capsule(p.bone, p.a, p.b, p.radius, p.color);
  return mesh;
}

}  // namespace zebc::animation
