#include "backend/compile/solve_module.h"

namespace zebc::compile {

SolvedSign solve_sign(const skeleton::Model& model, const ir::Sign& sign, std::uint32_t sign_index,
                      const solver::SolverParams& params, const solver::Comfort& comfort) {
  SolvedSign solved;
  solved.sign = sign_index;
  std::vector<solver::Problem> problems;
  for (std::uint32_t k = 0; k < sign.key_postures.size(); ++k) {
    SolvedKeyPosture kp;
    kp.key_posture = k;
    kp.problem = solver::problem_from_key_posture(model, sign, sign.key_postures[k]);
    kp.problem.problem.stream = static_cast<int>(k);
    problems.push_back(kp.problem.problem);
    solved.key_postures.push_back(std::move(kp));
  }
  std::vector<solver::Solution> solutions = solver::solve_sequence(model, std::move(problems), params, comfort);
  for (std::size_t k = 0; k < solutions.size(); ++k) solved.key_postures[k].solution = std::move(solutions[k]);
  return solved;
}

SolvedModule solve_module(const skeleton::Model& model, const ir::Module& module, const solver::SolverParams& params,
                          const solver::Comfort& comfort) {
  SolvedModule solved;
  for (std::uint32_t s = 0; s < module.signs.size(); ++s)
    solved.signs.push_back(solve_sign(model, module.signs[s], s, params, comfort));
  return solved;
}

}  // namespace zebc::compile
