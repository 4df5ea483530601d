#include "backend/solver/collision.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "backend/kinematics/forward_kinematics.h"

namespace zebc::solver {
namespace {
using Eigen::Vector3d;

// The radii and placements, in thesis units (1 unit = 7 cm), chosen from the
// skeleton's own body sites so that the skin sites lie on the capsules'
// surfaces and the rest pose touches nothing (docs/solver.md, "Collisions").
constexpr double kTorsoRadius = 1.4;     // 9.8 cm: the chest 20 cm deep (ST, ABST, AB lie 0.1-0.2 outside)
constexpr double kTorsoHalfSpan = 0.6;   // two capsules side by side: the torso 28 cm wide (ARMpit on its side)
constexpr double kTorsoForward = 0.1;    // the capsules' axis, in front of the spine joints
constexpr double kTorsoTop = 19.9;       // height of the segments' top: the caps end at the shoulders
constexpr double kNeckRadius = 0.55;     // 3.9 cm (NK on the surface)
constexpr double kHeadRadius = 1.0;      // 7 cm: the head 14 cm wide (EAR on the surface)
constexpr double kUpperArmRadius = 0.45; // 3.2 cm
constexpr double kForearmRadius = 0.4;   // 2.8 cm
constexpr double kHandRadius = 0.2;      // 1.4 cm: PA and H_BACK on the palm's two faces

std::optional<skeleton::BoneId> bone(const skeleton::Model& m, const std::string& name) {
  return skeleton::find_bone(m, name);
}

// Adds a capsule given in world coordinates at the rest pose.
void add(CapsuleSet& set, const kinematics::Data& rest, int part, skeleton::BoneId b,
         const Vector3d& a_world, const Vector3d& b_world, double radius) {
  const Eigen::Quaterniond inv = rest.joint_rotation[b].conjugate();
  const Vector3d j = rest.joint_position[b];
  Capsule c;
  c.part = part;
  c.bone = b;
  c.a = inv * (a_world - j);
  c.b = inv * (b_world - j);
  c.radius = radius;
  set.capsules.push_back(c);
}

int add_part(CapsuleSet& set, std::string name) {
  set.parts.push_back(std::move(name));
  return static_cast<int>(set.parts.size()) - 1;
}

double point_segment_distance(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

// A capsule's segment in the world, and the sphere around the segment
// (centre, half length): two capsules whose spheres are apart cannot
// overlap, and most pairs are (segment_distance is then not needed).
struct WorldCapsule {
  Vector3d a, b;
  Vector3d centre;
  double half = 0;
};

WorldCapsule world(const kinematics::Data& data, const Capsule& c) {
  const Eigen::Quaterniond& q = data.joint_rotation[c.bone];
  const Vector3d& j = data.joint_position[c.bone];
  WorldCapsule w{j + q * c.a, j + q * c.b, Vector3d::Zero(), 0};
  w.centre = 0.5 * (w.a + w.b);
  w.half = 0.5 * (w.b - w.a).norm();
  return w;
}

// The parts whose surface lies within kContactTolerance of `p` (outside or
// inside: a point deep inside the body is no contact), as a bit set. A
// part's signed distance is the smallest over its capsules.
std::uint64_t parts_near(const CapsuleSet& set, const std::vector<WorldCapsule>& w, const Vector3d& p) {
  std::array<double, 64> nearest;
  nearest.fill(std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < set.capsules.size(); ++i) {
    const Capsule& c = set.capsules[i];
    double& d = nearest[static_cast<std::size_t>(c.part)];
    d = std::min(d, point_segment_distance(p, w[i].a, w[i].b) - c.radius);
  }
  std::uint64_t bits = 0;
  for (std::size_t k = 0; k < set.parts.size() && k < nearest.size(); ++k)
    if (std::abs(nearest[k]) <= kContactTolerance) bits |= std::uint64_t{1} << k;
  return bits;
}
}  // namespace

int CapsuleSet::part(std::string_view name) const {
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (parts[i] == name) return static_cast<int>(i);
  return -1;
}

namespace {

// The parts of the body the arms must keep out of (-1: absent).
struct BodyParts {
  int torso = -1, neck = -1, head = -1;
};
// One arm's parts: the upper arm (shoulder to elbow), the forearm (elbow to
// wrist), the hand (the palm: wrist to the index and to the little knuckle).
struct ArmParts {
  int upper = -1, fore = -1, hand = -1;
};

// The torso: two capsules side by side on each spine segment, so that it
// bends and turns with the spine; the neck and the head.
BodyParts add_body(const skeleton::Model& m, const kinematics::Data& rest, CapsuleSet& set) {
  const auto joint = [&](skeleton::BoneId b) { return rest.joint_position[b]; };
  BodyParts parts;
  const auto belly = bone(m, "belly"), waist = bone(m, "waist"), thorax = bone(m, "thorax");
  if (belly && waist && thorax) {
    parts.torso = add_part(set, "torso");
    const std::array<std::pair<skeleton::BoneId, std::pair<double, double>>, 3> segments{{
        {*belly, {joint(*belly).y(), joint(*waist).y()}},
        {*waist, {joint(*waist).y(), joint(*thorax).y()}},
        {*thorax, {joint(*thorax).y(), std::max(joint(*thorax).y(), kTorsoTop)}},
    }};
    for (const auto& [b, span] : segments) {
      for (double side : {-1.0, 1.0}) {
        const Vector3d lo(side * kTorsoHalfSpan, span.first, kTorsoForward);
        const Vector3d hi(side * kTorsoHalfSpan, span.second, kTorsoForward);
        add(set, rest, parts.torso, b, lo, hi, kTorsoRadius);
      }
    }
  }
  const auto neck = bone(m, "neck"), head = bone(m, "head");
  if (neck && head) {
    parts.neck = add_part(set, "neck");
    add(set, rest, parts.neck, *neck, joint(*neck) + Vector3d(0, 0, 0.1), joint(*head) + Vector3d(0, 0, 0.1),
        kNeckRadius);
    parts.head = add_part(set, "head");
    add(set, rest, parts.head, *head, joint(*head) + Vector3d(0, 0.8, 0.2), joint(*head) + Vector3d(0, 1.0, 0.2),
        kHeadRadius);
  }
  return parts;
}

ArmParts add_arm(const skeleton::Model& m, const kinematics::Data& rest, CapsuleSet& set, const std::string& x) {
  const auto joint = [&](skeleton::BoneId b) { return rest.joint_position[b]; };
  ArmParts arm;
  const auto shoulder = bone(m, "shoulder_" + x), elbow = bone(m, "elbow_" + x), wrist = bone(m, "wrist_" + x);
  if (!shoulder || !elbow || !wrist) return arm;
  arm.upper = add_part(set, "upper_arm(" + x + ")");
  add(set, rest, arm.upper, *shoulder, joint(*shoulder), joint(*elbow), kUpperArmRadius);
  arm.fore = add_part(set, "forearm(" + x + ")");
  add(set, rest, arm.fore, *elbow, joint(*elbow), joint(*wrist), kForearmRadius);
  arm.hand = add_part(set, "hand(" + x + ")");
  for (const char* finger : {"index_1_", "little_1_"}) {
    if (const auto knuckle = bone(m, finger + x)) add(set, rest, arm.hand, *wrist, joint(*wrist), joint(*knuckle), kHandRadius);
  }
  return arm;
}

// What must not interpenetrate: a hand or forearm with the torso, neck or
// head (the upper arm is left out: it hangs against the torso and reaches
// the head from the shoulder, both joints' own business), and any part of
// one arm with any part of the other.
void add_checked_pairs(const BodyParts& body, const std::array<ArmParts, 2>& arms, CapsuleSet& set) {
  const auto check = [&](int a, int b) {
    if (a >= 0 && b >= 0) set.checked.emplace_back(std::min(a, b), std::max(a, b));
  };
  for (const ArmParts& arm : arms) {
    for (int limb : {arm.fore, arm.hand})
      for (int part : {body.torso, body.neck, body.head}) check(limb, part);
  }
  for (int a : {arms[0].upper, arms[0].fore, arms[0].hand})
    for (int b : {arms[1].upper, arms[1].fore, arms[1].hand}) check(a, b);
}

}  // namespace

CapsuleSet capsules_from_model(const skeleton::Model& m) {
  CapsuleSet set;
  set.moves_capsule.assign(m.bone_name.size(), 0);
  kinematics::Data rest(m);
  kinematics::forward_kinematics(m, rest, skeleton::rest_posture(m));
  const BodyParts body = add_body(m, rest, set);
  const std::array<ArmParts, 2> arms{add_arm(m, rest, set, "l"), add_arm(m, rest, set, "r")};
  add_checked_pairs(body, arms, set);
  for (const Capsule& c : set.capsules) {
    for (skeleton::BoneId b : m.bones())
      if (skeleton::is_ancestor_or_self(m, b, c.bone)) set.moves_capsule[b] = 1;
  }
  return set;
}

double segment_distance(const Vector3d& p0, const Vector3d& p1, const Vector3d& q0, const Vector3d& q1) {
  // Closest points of two segments: minimise |p0 + s d1 - (q0 + t d2)| over
  // s, t in [0, 1], clamping s, then t, then s again.
  constexpr double kEps = 1e-12;
  const Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= kEps && e <= kEps) return r.norm();
  if (a <= kEps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kEps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > kEps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p0 + s * d1 - (q0 + t * d2)).norm();
}

Penetration penetration(const CapsuleSet& set, const skeleton::Model& model, const kinematics::Data& data,
                        const std::vector<const Constraint*>& constraints) {
  Penetration out;
  if (set.empty()) return out;
  std::vector<WorldCapsule> w;
  w.reserve(set.capsules.size());
  for (const Capsule& c : set.capsules) w.push_back(world(data, c));

  // The contacts asked for: every Place whose target lies on the body lets
  // the parts around its site touch the parts around its target. Found
  // only once two parts overlap (most postures touch nothing).
  std::vector<std::pair<std::uint64_t, std::uint64_t>> contacts;
  bool contacts_found = false;
  const auto find_contacts = [&] {
    contacts_found = true;
    for (const Constraint* c : constraints) {
      if (c->kind != ConstraintKind::Place) continue;
      const Vector3d target = c->target.evaluate(model, data);
      const std::uint64_t at_target = parts_near(set, w, target);
      if (!at_target) continue;
      const Vector3d site = kinematics::site_position(model, data, c->subject.site);
      contacts.emplace_back(parts_near(set, w, site), at_target);
    }
  };
  const auto exempt = [&](int a, int b) {
    if (!contacts_found) find_contacts();
    const std::uint64_t ba = std::uint64_t{1} << a, bb = std::uint64_t{1} << b;
    for (const auto& [site, target] : contacts) {
      if (((site & ba) && (target & bb)) || ((site & bb) && (target & ba))) return true;
    }
    return false;
  };

  const double soft = kSoftTissueCm / model.unit_cm;
  for (const auto& [pa, pb] : set.checked) {
    double depth = 0;
    for (std::size_t i = 0; i < set.capsules.size(); ++i) {
      if (set.capsules[i].part != pa) continue;
      for (std::size_t j = 0; j < set.capsules.size(); ++j) {
        if (set.capsules[j].part != pb) continue;
        const double reach = set.capsules[i].radius + set.capsules[j].radius - soft;
        // The segments are at least |centres| - both half lengths apart:
        // beyond `reach` (with a margin over rounding) the overlap is not
        // positive, and only a positive one counts.
        const double apart = reach + w[i].half + w[j].half + 1e-9;
        if (apart <= 0 || (w[i].centre - w[j].centre).squaredNorm() > apart * apart) continue;
        const double d = reach - segment_distance(w[i].a, w[i].b, w[j].a, w[j].b);
        depth = std::max(depth, d);
      }
    }
    if (depth > 0 && !exempt(pa, pb)) {
      out.pairs.push_back({pa, pb, depth});
      out.total += depth;
    }
  }
  return out;
}

bool moves_capsules(const CapsuleSet& set, const skeleton::Model& model, const DofList& dofs) {
  for (skeleton::DofId k : dofs) {
    if (set.moves_capsule.empty()) return false;
    if (set.moves_capsule[model.dofs[k].bone]) return true;
  }
  return false;
}

}  // namespace zebc::solver
