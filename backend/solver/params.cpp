#include "backend/solver/params.h"

#include "backend/solver/problem.h"

#include <cmath>

#include <fmt/format.h>

namespace zebc::solver {

std::optional<std::string> validate(const SolverParams& p) {
  auto bad = [](std::string_view field, std::string_view why) {
    return std::optional<std::string>(fmt::format("{} {}", field, why));
  };
  if (p.exploration_count < 0) return bad("exploration_count", "must be >= 0");
  if (!(p.min_distance_deg >= 0) || !std::isfinite(p.min_distance_deg)) return bad("min_distance_deg", "must be >= 0");
  if (p.refine_count < 1) return bad("refine_count", "must be >= 1");
  if (p.max_iterations < 0) return bad("max_iterations", "must be >= 0");
  if (p.refine_round < 1) return bad("refine_round", "must be >= 1");
  if (p.refine_grace < 0) return bad("refine_grace", "must be >= 0");
  if (p.hold_trunk && !p.upright_first) return bad("hold_trunk", "needs upright_first (the trunk cannot be both held and free)");
  if (p.natural_iterations < 0) return bad("natural_iterations", "must be >= 0");
  if (p.straighten_steps < 0 || p.straighten_steps > 20) return bad("straighten_steps", "must be in 0..20");
  if (!(p.step > 0) || !std::isfinite(p.step)) return bad("step", "must be > 0");
  if (!(p.max_step_deg > 0) || !std::isfinite(p.max_step_deg)) return bad("max_step_deg", "must be > 0");
  if (!(p.damping >= 0) || !std::isfinite(p.damping)) return bad("damping", "must be >= 0");
  if (!(p.acceptance > 0 && p.acceptance <= 1)) return bad("acceptance", "must be in (0, 1]");
  if (!(p.w_comfort >= 0) || !(p.w_ik >= 0) || !std::isfinite(p.w_comfort) || !std::isfinite(p.w_ik)) {
    return bad("w_comfort/w_ik", "must be >= 0");
  }
  if (p.selection == Selection::weighted && p.w_comfort + p.w_ik <= 0) return bad("w_comfort + w_ik", "must be > 0");
  if (!(p.continuity >= 0) || !std::isfinite(p.continuity)) return bad("continuity", "must be >= 0");
  if (!(p.continuity_pull >= 0 && p.continuity_pull <= 1)) return bad("continuity_pull", "must be in [0, 1]");
  for (double t : {p.place_tolerance_cm, p.along_tolerance_deg, p.perp_tolerance_deg}) {
    if (!(t >= 0) || !std::isfinite(t)) return bad("place/along/perp_tolerance", "must be >= 0");
  }
  if (!(p.place_weight > 0) || !std::isfinite(p.place_weight)) return bad("place_weight", "must be > 0");
  if (p.jobs < 1) return bad("jobs", "must be >= 1");
  return std::nullopt;
}

bool within_tolerance(const SolverParams& p, ConstraintKind kind, double residual_cm_or_deg) {
  switch (kind) {
    case ConstraintKind::Place: return residual_cm_or_deg <= p.place_tolerance_cm;
    case ConstraintKind::OrientAlong: return residual_cm_or_deg <= p.along_tolerance_deg;
    case ConstraintKind::OrientPerp: return residual_cm_or_deg <= p.perp_tolerance_deg;
  }
  return false;
}

std::string_view method_name(Method m) {
  return m == Method::jacobian_transpose ? "jt" : "dls";
}
std::string_view selection_name(Selection s) {
  return s == Selection::lexicographic ? "lexicographic" : "weighted";
}
std::optional<Method> parse_method(std::string_view name) {
  if (name == "jt") return Method::jacobian_transpose;
  if (name == "dls") return Method::damped_least_squares;
  return std::nullopt;
}
std::optional<Selection> parse_selection(std::string_view name) {
  if (name == "lexicographic") return Selection::lexicographic;
  if (name == "weighted") return Selection::weighted;
  return std::nullopt;
}

}  // namespace zebc::solver
