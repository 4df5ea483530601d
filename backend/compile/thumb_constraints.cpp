#include "backend/compile/thumb_constraints.h"

namespace zebc::compile {

bool is_thumb_bone(const skeleton::Model& model, skeleton::BoneId bone) {
  for (const skeleton::ThumbCmc& t : model.thumbs) {
    if (skeleton::is_ancestor_or_self(model, t.scaphoid, bone)) return true;
  }
  return false;
}

bool is_thumb_constraint(const skeleton::Model& model, const solver::Constraint& c) {
  return c.subject.bone.valid() && is_thumb_bone(model, c.subject.bone);
}

std::vector<double> thumb_scores(const skeleton::Model& model, const SolvedKeyPosture& solved) {
  std::vector<double> out;
  const std::vector<solver::Constraint>& cs = solved.problem.problem.constraints;
  for (std::size_t i = 0; i < cs.size() && i < solved.solution.constraints.size(); ++i) {
    if (is_thumb_constraint(model, cs[i])) out.push_back(solved.solution.constraints[i].score);
  }
  return out;
}

}  // namespace zebc::compile
