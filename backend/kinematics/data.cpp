#include "backend/kinematics/data.h"

namespace zebc::kinematics {

Data::Data(const skeleton::Model& model)
    : posture(skeleton::rest_posture(model)),
      joint_rotation(static_cast<std::size_t>(model.bone_count()), Eigen::Quaterniond::Identity()),
      joint_position(static_cast<std::size_t>(model.bone_count()), Eigen::Vector3d::Zero()),
      dof_axis(Eigen::Matrix3Xd::Zero(3, model.dof_count())),
      recomputed(static_cast<std::size_t>(model.bone_count()), 0),
      stale(static_cast<std::size_t>(model.bone_count()), 0) {}

}  // namespace zebc::kinematics
