#include "backend/compile/comfort_hook.h"

#include <memory>
#include <string>
#include <vector>

#include "backend/comfort/scoring.h"

namespace zebc::compile {

solver::Comfort comfort_hook(const skeleton::Model& model, const comfort::ComfortModel& comfort) {
  std::vector<std::string> layout;
  layout.reserve(model.dofs.size());
  for (const skeleton::Dof& d : model.dofs) layout.push_back(d.name);
  auto scorer = std::make_shared<const comfort::ComfortScorer>(comfort, layout);
  return [scorer](const skeleton::Posture& posture) {
    return scorer->score(std::span<const double>(posture.data(), static_cast<std::size_t>(posture.size()))).geometric_mean;
  };
}

}  // namespace zebc::compile
