#include "backend/emit/posture_geometry.h"

#include <algorithm>

#include "backend/kinematics/forward_kinematics.h"

namespace zebc::emit {

PostureGeometry posture_geometry(const skeleton::Model& model, const compile::SolvedKeyPosture& solved) {
  PostureGeometry g(model);
  const skeleton::Posture& posture = solved.solution.posture;
  kinematics::forward_kinematics(model, g.data,
                                 posture.size() == model.dof_count() ? posture : skeleton::rest_posture(model));
  for (skeleton::BoneId bone : model.bones()) {
    g.local_rotation.push_back(kinematics::local_rotation(model, g.data.posture, bone));
    g.bone_end.push_back(kinematics::bone_end(model, g.data, bone));
  }
  for (const solver::Constraint& c : solved.problem.problem.constraints) {
    ConstraintGeometry cg;
    cg.target = c.target.evaluate(model, g.data);
    cg.anchor = kinematics::joint_position(g.data, c.subject.bone);
    if (c.kind == solver::ConstraintKind::Place) {
      cg.place = true;
      cg.site = c.subject.site;
      cg.subject = kinematics::site_position(model, g.data, c.subject.site);
      g.constrained_sites.push_back(c.subject.site);
      if (c.target.source == solver::Target::Source::site) g.constrained_sites.push_back(c.target.site);
    } else {
      cg.subject = kinematics::bone_vector(g.data, c.subject.bone, c.subject.local).normalized();
      if (cg.target.norm() > 0) cg.target.normalize();
    }
    g.constraints.push_back(cg);
  }
  std::sort(g.constrained_sites.begin(), g.constrained_sites.end());
  g.constrained_sites.erase(std::unique(g.constrained_sites.begin(), g.constrained_sites.end()),
                            g.constrained_sites.end());
  return g;
}

}  // namespace zebc::emit
