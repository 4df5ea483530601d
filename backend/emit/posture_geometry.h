// The geometry of one solved key posture, computed once for every emitter:
// forward kinematics of the solution, each bone's local rotation, each
// constraint's subject and target evaluated on the solved posture, and the
// sites the constraints touch. Lengths stay in skeleton units here; the
// emitters convert (model.unit_cm).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "backend/compile/solve_module.h"
#include "backend/kinematics/data.h"
#include "backend/skeleton/model.h"

namespace zebc::emit {

struct ConstraintGeometry {
  // Place: the subject site's position and the target point. Orient: the
  // subject vector (unit) and the target direction (unit).
  Eigen::Vector3d subject = Eigen::Vector3d::Zero();
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  // Where to draw an orientation from: the joint of the subject's bone.
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
  bool place = false;
  skeleton::SiteId site;  // Place: the subject site
};

struct PostureGeometry {
  explicit PostureGeometry(const skeleton::Model& model) : data(model) {}

  kinematics::Data data;                          // the solved posture's frames
  skeleton::PerBone<Eigen::Quaterniond> local_rotation;  // relative to its parent
  skeleton::PerBone<Eigen::Vector3d> bone_end;           // world
  std::vector<ConstraintGeometry> constraints;     // per solution constraint
  std::vector<skeleton::SiteId> constrained_sites;  // subjects and targets of Place, sorted, unique
};

// The solution's posture (the rest posture if it has none).
PostureGeometry posture_geometry(const skeleton::Model& model, const compile::SolvedKeyPosture& solved);

}  // namespace zebc::emit
