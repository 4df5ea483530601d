#include "backend/kinematics/data.h"

namespace zebc::kinematics {

Data::Data(const skeleton::Model& model)
    : posture(skeleton::rest_posture(model)),
      joint_rotation(model.bone_name.size(), Eigen::Quaterniond::Identity()),
      joint_position(model.bone_name.size(), Eigen::Vector3d::Zero()),
      dof_axis(Eigen::Matrix3Xd::Zero(3, model.dof_count())),
      recomputed(model.bone_name.size(), 0),
      stale(model.bone_name.size(), 0) {}

}  // namespace zebc::kinematics
