#include "backend/pipeline/compilation_unit.h"

#include <utility>

#include "backend/compile/solve_diagnostics.h"
#include "ir/passes/lower_and_check.h"

namespace zebc::pipeline {

CompilationUnit::CompilationUnit(std::string path, const Toolchain& toolchain)
    : path_(std::move(path)), toolchain_(toolchain) {}

bool CompilationUnit::lower() {
  module_ = ir::lower_and_check(path_, toolchain_.lower, sources_, diags_);
  return module_.has_value();
}

bool CompilationUnit::lower_text(std::string text) {
  const FileId file = sources_.add_file(path_, std::move(text));
  module_ = ir::lower_and_check(file, toolchain_.lower, sources_, diags_);
  return module_.has_value();
}

bool CompilationUnit::solvable() const { return module_ && !diags_.has_errors(); }

const compile::SolvedSign& CompilationUnit::solve_sign(std::uint32_t s) {
  const ir::Sign& sign = module_->signs.at(s);
  solved_.signs.push_back(
      compile::solve_sign(toolchain_.model(), sign, s, toolchain_.params, toolchain_.comfort));
  const compile::SolvedSign& solved = solved_.signs.back();
  for (auto& d : compile::sign_diagnostics(toolchain_.model(), sign, solved, toolchain_.params, sources_))
    diags_.report(std::move(d));
  return solved;
}

void CompilationUnit::solve() {
  for (std::uint32_t s = 0; s < module_->signs.size(); ++s) solve_sign(s);
}

compile::SolvedSign CompilationUnit::solve_sign_with(std::uint32_t s, const solver::SolverParams& params) const {
  return compile::solve_sign(toolchain_.model(), module_->signs.at(s), s, params, toolchain_.comfort);
}

compile::SolvedModule CompilationUnit::solve_with(const solver::SolverParams& params) const {
  return compile::solve_module(toolchain_.model(), *module_, params, toolchain_.comfort);
}

std::vector<animation::Animation> CompilationUnit::animate(const animation::AnimationOptions& options) const {
  std::vector<animation::Animation> out;
  for (const compile::SolvedSign& s : solved_.signs)
    out.push_back(animation::animate(toolchain_.model(), module_->signs[s.sign], s, options));
  return out;
}

}  // namespace zebc::pipeline
