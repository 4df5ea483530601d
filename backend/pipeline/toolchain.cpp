#include "backend/pipeline/toolchain.h"

#include <utility>

#include "backend/compile/comfort_hook.h"

namespace zebc::pipeline {

Toolchain Toolchain::with_params(const solver::SolverParams& other) const {
  Toolchain t = *this;
  t.params = other;
  return t;
}

std::variant<Toolchain, std::string> load_toolchain(sema::LowerOptions lower, solver::SolverParams params,
                                                    ComfortChoice comfort) {
  std::shared_ptr<compile::StdlibModels> models;
  try {
    models = std::make_shared<compile::StdlibModels>(compile::load_stdlib_models(lower.stdlib_dir));
  } catch (const DataError& e) {
    return std::string(e.what());  // the driver reports it (exit 2)
  }
  Toolchain t{std::move(lower), params, models, solver::neutral_comfort};
  if (comfort == ComfortChoice::fitted) t.comfort = compile::comfort_hook(models->skeleton, models->comfort);
  return t;
}

}  // namespace zebc::pipeline
