// The immutable skeleton model (docs/architecture.md, "Model"): built once from
// `stdlib/skeleton.json`, then only read, so one model is shared by every
// solving thread without locks. Pinocchio/ozz style: the bone tree is flat
// arrays in depth-first order (a parent's index is below its children's),
// DOFs are slices of the posture vector, everything is addressed by typed ids.
//
// Conventions (docs/anatomy.md 1.2): world +Y up, +Z forward, +X the signer's left;
// lengths in thesis units (`unit_cm` centimetres each); angles in degrees.
// Each bone's local frame: x its directing axis (joint towards child), z its
// flexion axis, y = z x x (the side flexion moves towards: palmar, anterior).
// A bone's local rotation is q_rest * qZ * qY * qX, each DOF turning by
// sign * angle about its local axis. At the rest pose every DOF is 0.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "backend/skeleton/block_hierarchy.h"
#include "backend/skeleton/ids.h"

namespace zebc::skeleton {

// The posture: one angle per DOF, in degrees, indexed by DofId.
using Posture = Eigen::VectorXd;

enum class Axis : std::uint8_t { x = 0, y = 1, z = 2 };

struct Dof {
  std::string name;        // "<bone>.<movement>", e.g. "elbow_l.flexion"
  std::string movement;    // "flexion", "abduction", "opposition"...
  std::string summary;     // the anatomical meaning of a positive angle
  BoneId bone;
  Axis axis = Axis::x;
  double sign = 1.0;       // +1 or -1: mirrors the movement on the right side
  double min_deg = 0.0;    // simple range (docs/anatomy.md 2.1)
  double max_deg = 0.0;
};

// (min, max) of `dof` interpolated linearly as `driver` goes over
// [driver_lo, driver_hi], held outside (docs/anatomy.md 2.2).
struct DynamicRange {
  DofId dof;
  DofId driver;
  double driver_lo = 0, driver_hi = 0;
  double min_at_lo = 0, min_at_hi = 0;
  double max_at_lo = 0, max_at_hi = 0;
};

// A distribution of a conscious movement over unconscious DOFs (docs/anatomy.md 2.3).
struct Distribution {
  enum class Kind : std::uint8_t {
    ratio,            // dofs {source, target}: target = weights[0] * source (DIP = 2/3 PIP)
    badler_shoulder,  // dofs {clavicle elevation, clavicle antepulsion,
                      //       shoulder elevation, shoulder antepulsion}
    weights,          // dofs share their sum: dofs[i] = weights[i] * total (the spine)
  };
  std::string name;
  Kind kind = Kind::ratio;
  std::vector<DofId> dofs;
  std::vector<double> weights;
};

// The thumb's carpo-metacarpal complex (docs/anatomy.md section 3).
struct ThumbCmc {
  Side side = Side::None;
  BlockId block;
  BoneId scaphoid, trapezium, metacarpal;
  DofId opposition, flexion;  // the scaphoid's X and Z DOFs
  double axis_angle_deg = 9.0;
};

struct Site {
  std::string name;  // canonical language spelling: "ABST", "PA(l)", "I_KN(r,2)"
  BoneId bone;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // in the bone's local frame
};

// The two axes a bone vector of the language names, resolved on the model:
// `DIR!palm(l)` is `dir` of bone `bone`, `NRM!palm(l)` its `nrm` (the IR's
// unresolved reference is ir::BoneVectorRef).
struct BoneAxes {
  BoneId bone;
  Eigen::Vector3d dir = Eigen::Vector3d::UnitX();  // in the bone's local frame
  Eigen::Vector3d nrm = Eigen::Vector3d::UnitY();
};

struct Model {
  std::string name;
  double unit_cm = 7.0;
  BlockHierarchy blocks;

  // The bone tree (Algorithme 2), depth-first, parents before children.
  PerBone<std::string> bone_name;
  PerBone<BlockId> bone_block;
  PerBone<BoneId> bone_parent;                // none for the root
  PerBone<Side> bone_side;
  PerBone<Eigen::Vector3d> bone_offset;       // joint position in the parent's frame
  PerBone<Eigen::Quaterniond> bone_rest;      // rest rotation relative to the parent
  PerBone<double> bone_length;                // joint to the bone's end along local x
  PerBone<DofRange> bone_dofs;                // in application order z, y, x

  PerDof<Dof> dofs;  // the posture layout
  IndexedVector<SiteTag, Site> sites;
  IndexedVector<RangeTag, DynamicRange> dynamic_ranges;
  IndexedVector<DistributionTag, Distribution> distributions;
  std::vector<ThumbCmc> thumbs;

  // Dependency indices, per DOF: the dynamic ranges it drives, the distributions it is in.
  PerDof<std::vector<RangeId>> ranges_driven_by;
  PerDof<std::vector<RangeId>> range_of_dof;  // dynamic ranges bounding the DOF
  PerDof<std::vector<DistributionId>> distributions_of;

  std::map<std::string, BoneAxes, std::less<>> bone_vectors;  // "palm(l)", "index(r,3)", "head"
  std::map<std::string, BoneId, std::less<>> bone_index;
  std::map<std::string, DofId, std::less<>> dof_index;
  std::map<std::string, SiteId, std::less<>> site_index;
  std::map<std::string, BlockId, std::less<>> block_index;

  // Counts as Eigen sizes (the posture has dof_count() entries).
  int bone_count() const { return static_cast<int>(bone_name.size()); }
  int dof_count() const { return static_cast<int>(dofs.size()); }
  int site_count() const { return static_cast<int>(sites.size()); }
  IndexRange<BoneTag> bones() const { return bone_name.ids(); }
  const Dof& dof(DofId id) const { return dofs[id]; }
  const Site& site(SiteId id) const { return sites[id]; }
  BoneId parent(BoneId b) const { return bone_parent[b]; }
};

// Lookups by name; nullopt when the name is unknown.
std::optional<BoneId> find_bone(const Model& m, std::string_view name);
std::optional<DofId> find_dof(const Model& m, std::string_view name);
std::optional<SiteId> find_site(const Model& m, std::string_view canonical_name);
std::optional<BlockId> find_block(const Model& m, std::string_view name);
std::optional<BoneAxes> find_bone_vector(const Model& m, std::string_view canonical_name);

// The canonical spelling of a language site or bone with its arguments:
// ("I_KN", left, 2) -> "I_KN(l,2)"; ("PA", right) -> "PA(r)"; ("ABST") -> "ABST".
std::string language_key(std::string_view name, Side side = Side::None, int phalanx = 0);

// The rest posture: every DOF at 0.
Posture rest_posture(const Model& m);

// True when `ancestor` is `b` or one of its ancestors in the bone tree.
bool is_ancestor_or_self(const Model& m, BoneId ancestor, BoneId b);


}  // namespace zebc::skeleton
