#include "backend/kinematics/jacobians.h"

#include <numbers>

#include "backend/kinematics/forward_kinematics.h"

namespace zebc::kinematics {
namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

void prepare(const skeleton::Model& model, Eigen::Matrix3Xd& jacobian) {
  if (jacobian.cols() != model.dof_count()) jacobian.resize(3, model.dof_count());
  jacobian.setZero();
}

// Calls column(k, joint) for every DOF k that moves `bone` (its own and its
// ancestors'), joint the bone it turns, walking the flat parent array up to the root.
template <class Fn>
void for_each_moving_dof(const skeleton::Model& model, skeleton::BoneId bone, Fn column) {
  for (skeleton::BoneId b = bone; b.valid(); b = model.bone_parent[b]) {
    for (skeleton::DofId k : model.bone_dofs[b]) column(k, b);
  }
}
}  // namespace

void point_jacobian(const skeleton::Model& model, const Data& data, skeleton::BoneId bone,
                    const Eigen::Vector3d& world_point, Eigen::Matrix3Xd& jacobian) {
  prepare(model, jacobian);
  for_each_moving_dof(model, bone, [&](skeleton::DofId k, skeleton::BoneId joint) {
    // A rotation about axis a through pivot c moves p at a x (p - c) per radian.
    jacobian.col(k.index) = kRadPerDeg * data.dof_axis.col(k.index).cross(world_point - data.joint_position[joint]);
  });
}

void site_jacobian(const skeleton::Model& model, const Data& data, skeleton::SiteId site,
                   Eigen::Matrix3Xd& jacobian) {
  point_jacobian(model, data, model.site(site).bone, site_position(model, data, site), jacobian);
}

void bone_vector_jacobian(const skeleton::Model& model, const Data& data, skeleton::BoneId bone,
                          const Eigen::Vector3d& local, Eigen::Matrix3Xd& jacobian) {
  prepare(model, jacobian);
  const Eigen::Vector3d v = bone_vector(data, bone, local);
  for_each_moving_dof(model, bone, [&](skeleton::DofId k, skeleton::BoneId) {
    jacobian.col(k.index) = kRadPerDeg * data.dof_axis.col(k.index).cross(v);
  });
}

void site_jacobian(const skeleton::Model& model, const Data& data, skeleton::SiteId site,
                   const skeleton::PerDof<int>& column_of, Eigen::Matrix3Xd& jacobian) {
  const skeleton::BoneId bone = model.site(site).bone;
  const Eigen::Vector3d p = site_position(model, data, site);
  jacobian.setZero();
  for_each_moving_dof(model, bone, [&](skeleton::DofId k, skeleton::BoneId joint) {
    const int c = column_of[k];
    if (c >= 0) jacobian.col(c) = kRadPerDeg * data.dof_axis.col(k.index).cross(p - data.joint_position[joint]);
  });
}

void bone_vector_jacobian(const skeleton::Model& model, const Data& data, skeleton::BoneId bone,
                          const Eigen::Vector3d& local, const skeleton::PerDof<int>& column_of, Eigen::Matrix3Xd& jacobian) {
  const Eigen::Vector3d v = bone_vector(data, bone, local);
  jacobian.setZero();
  for_each_moving_dof(model, bone, [&](skeleton::DofId k, skeleton::BoneId) {
    const int c = column_of[k];
    if (c >= 0) jacobian.col(c) = kRadPerDeg * data.dof_axis.col(k.index).cross(v);
  });
}

}  // namespace zebc::kinematics
