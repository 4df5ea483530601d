#include "backend/compile/solve_diagnostics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include <fmt/format.h>

#include "backend/compile/solve_figures.h"
#include "backend/compile/unnatural.h"
#include "backend/solver/collision.h"
#include "frontend/diagnostics/messages.h"
#include "ir/passes/names.h"
#include "ir/passes/notes.h"

namespace zebc::compile {
namespace {

// Quoted constraint texts longer than this are cut (characters of source).
constexpr std::size_t kQuoteLength = 72;
// How many constraints the key posture's diagnostic lists.
constexpr std::size_t kWorstListed = 3;
// How many joints at a limit one key posture reports (those the limit holds
// back hardest); the others are named in a note of the key posture's
// diagnostic, so a thumb stretched towards a far target does not bury the
// warnings under one note per phalanx.
constexpr std::size_t kHeldJointsReported = 3;
// Body collisions deeper than the capsules' own error are reported
// (solver::kCapsuleErrorCm, beyond the soft tissue's give): a shallower
// overlap is within the crude skin's error, and the solver's penalty leaves a
// millimetre or so where arms are brought to touch.
constexpr double kReportedCollisionCm = solver::kCapsuleErrorCm;

bool is_place(solver::ConstraintKind k) { return k == solver::ConstraintKind::Place; }

std::string residual_text(const solver::ConstraintResult& r) {
  return is_place(r.kind) ? diag::msg::LengthCm(r.residual) : diag::msg::AngleDegrees(r.residual);
}

// "1.3 cm from its target" / "12.40° off its direction".
std::string miss_text(const solver::ConstraintResult& r) {
  return is_place(r.kind) ? diag::msg::FromItsTarget(residual_text(r)) : diag::msg::OffItsDirection(residual_text(r));
}

std::string degrees(double v) { return diag::msg::JointDegrees(v); }

// What one key posture's diagnostics need at hand.
struct PostureContext {
  const skeleton::Model& model;
  const ir::Sign& sign;
  const SolvedKeyPosture& solved;
  const solver::SolverParams& params;
  const SourceManager& sources;
  std::string where;  // "key posture 2 of `immeuble`"

  const ir::Constraint& constraint(std::size_t i) const { return sign.constraint(solved.problem.ids[i]); }
  std::string quote(std::size_t i) const { return quote_constraint(sources, constraint(i)); }
};

// Where a diagnostic about `c` points: its range, if it has one.
std::optional<SourceRange> at(const ir::Constraint& c) {
  return c.range.valid() ? std::optional(c.range) : std::nullopt;
}

diag::Diagnostic out_of_reach(const PostureContext& p, std::size_t i) {
  const solver::ConstraintResult& r = p.solved.solution.constraints[i];
  const ir::Constraint& c = p.constraint(i);
  diag::Diagnostic d = diag::msg::OutOfReachBy(at(c), p.quote(i), r.out_of_reach_cm, p.where);
  const Reach reach = reach_of(p.model, p.solved.problem.problem, p.solved.solution, p.params, i);
  const std::string site = ir::describe(c.subject);
  if (reach.valid) {
    const std::string& root = p.model.bone_name[reach.root];
    d.note(diag::msg::ChainReaches(root, site, reach.length_cm, reach.root_to_target_cm, root));
    d.note(diag::msg::BringTargetCloser(r.out_of_reach_cm, root));
  }
  ir::add_context_notes(d, c);
  return d;
}

diag::Diagnostic approximate(const PostureContext& p, std::size_t i) {
  const solver::ConstraintResult& r = p.solved.solution.constraints[i];
  const ir::Constraint& c = p.constraint(i);
  diag::Diagnostic d = diag::msg::MetApproximately(at(c), p.quote(i), p.where, format_score(r.score, p.params.acceptance),
                                                   p.params.acceptance, miss_text(r));
  ir::add_context_notes(d, c);
  return d;
}

// "its maximum (145.0°)" or "the maximum of its dynamic range (112.3°, set by `wrist_r.flexion`)".
std::string bound_text(const skeleton::Model& model, const HeldJoint& h) {
  const char* which = h.bound == Bound::min ? "minimum" : "maximum";
  if (!h.dynamic) return diag::msg::ItsBound(which, degrees(h.value_deg));
  std::vector<std::string> drivers;
  for (skeleton::RangeId k : model.range_of_dof[h.dof]) {
    const std::string& name = model.dof(model.dynamic_ranges[k].driver).name;
    if (std::find(drivers.begin(), drivers.end(), name) == drivers.end()) drivers.push_back(name);
  }
  std::string by;
  for (std::size_t k = 0; k < drivers.size(); ++k) by += fmt::format("{}`{}`", k ? ", " : "", drivers[k]);
  return diag::msg::BoundOfDynamicRange(which, degrees(h.value_deg), by.empty() ? "" : diag::msg::SetBy(by));
}

diag::Diagnostic joint_at_limit(const PostureContext& p, const HeldJoint& h) {
  const skeleton::Dof& dof = p.model.dof(h.dof);
  const std::size_t first = h.pulled_by.front();
  const ir::Constraint& c = p.constraint(first);
  diag::Diagnostic d = diag::msg::HeldAtBound(at(c), dof.name, bound_text(p.model, h), p.where, p.quote(first));
  d.note(diag::msg::JointRange(dof.name, dof.summary.empty() ? dof.movement : dof.summary, degrees(dof.min_deg),
                               degrees(dof.max_deg)));
  for (std::size_t k = 1; k < h.pulled_by.size(); ++k) {
    const ir::Constraint& other = p.constraint(h.pulled_by[k]);
    d.note(diag::msg::AlsoPulledBy(p.quote(h.pulled_by[k])), at(other));
  }
  ir::add_context_notes(d, c);
  return d;
}

diag::Diagnostic below_threshold(const PostureContext& p, const ir::KeyPosture& key,
                                 const std::vector<HeldJoint>& unreported) {
  const solver::Solution& s = p.solved.solution;
  diag::Diagnostic d =
      diag::msg::BestScoreUnder(key.range.valid() ? std::optional(key.range) : std::nullopt, p.where,
                                format_score(s.ik_score, p.params.acceptance), p.params.acceptance);
  // The worst constraints, lowest score first (ties in problem order).
  std::vector<std::size_t> order(s.constraints.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return s.constraints[a].score < s.constraints[b].score; });
  std::size_t unmet = 0;
  for (const auto& r : s.constraints) unmet += !r.met;
  const std::size_t listed = std::min(order.size(), kWorstListed);
  for (std::size_t k = 0; k < listed; ++k) {
    const std::size_t i = order[k];
    const solver::ConstraintResult& r = s.constraints[i];
    const ir::Constraint& c = p.constraint(i);
    const std::string score = format_score(r.score, p.params.acceptance);
    d.note(k == 0 ? diag::msg::WorstConstraint(p.quote(i), score, miss_text(r))
                  : diag::msg::ThenConstraint(p.quote(i), score, miss_text(r)),
           at(c));
  }
  if (unmet > listed) d.note(diag::msg::MoreNotMet(unmet - listed));
  if (unmet == 0) d.note(diag::msg::ProductFallsUnder());
  if (!unreported.empty()) {
    std::string names;
    for (std::size_t k = 0; k < unreported.size(); ++k)
      names += fmt::format("{}`{}`", k ? ", " : "", p.model.dof(unreported[k].dof).name);
    d.note(diag::msg::AlsoHeldAtLimit(names));
  }
  return d;
}

diag::Diagnostic body_collision(const PostureContext& p, const ir::KeyPosture& key,
                                const solver::CollisionResult& c) {
  diag::Diagnostic d = diag::msg::Interpenetrate(key.range.valid() ? std::optional(key.range) : std::nullopt, c.first,
                                                 c.second, c.depth_cm, p.where);
  d.note(diag::msg::CapsuleApproximation(kReportedCollisionCm, solver::kSoftTissueCm));
  d.note(diag::msg::MoveTargetsOutOfBody(c.first, c.second));
  return d;
}

// Z0607: what the description forces on the signer, and by how much.
diag::Diagnostic unnatural_message(const PostureContext& p, const Unnatural& u, std::optional<SourceRange> at) {
  const std::string forced = u.constraint >= 0 ? p.quote(static_cast<std::size_t>(u.constraint)) : "";
  switch (u.kind) {
    case UnnaturalKind::trunk:
      if (u.constraint < 0) return diag::msg::TrunkBendsArmsThroughBody(at, degrees(u.amount), p.where);
      return diag::msg::TrunkBendsToMeet(
          at, degrees(u.amount), p.where, forced,
          is_place(p.solved.problem.problem.constraints[static_cast<std::size_t>(u.constraint)].kind)
              ? diag::msg::ResidualCm(u.upright_residual)
              : degrees(u.upright_residual));
    case UnnaturalKind::elbow_up: return diag::msg::ElbowRises(at, u.amount, p.where, forced);
    case UnnaturalKind::at_limit: break;
  }
  return diag::msg::JointHeldAtStop(at, p.model.dof(u.dof).name, u.at_max ? "maximum" : "minimum", degrees(u.amount),
                                    p.where, forced);
}

diag::Diagnostic unnatural_posture(const PostureContext& p, const ir::KeyPosture& key, const Unnatural& u) {
  const bool at = u.constraint >= 0 && static_cast<std::size_t>(u.constraint) < p.solved.problem.ids.size();
  const SourceRange range = at ? p.constraint(static_cast<std::size_t>(u.constraint)).range : key.range;
  diag::Diagnostic d = unnatural_message(p, u, range.valid() ? std::optional(range) : std::nullopt);
  d.note(u.kind == UnnaturalKind::trunk ? diag::msg::KeepTrunkUpright() : diag::msg::DescribeAsMade());
  if (at) ir::add_context_notes(d, p.constraint(static_cast<std::size_t>(u.constraint)));
  return d;
}

std::string collapse(std::string_view text) {
  std::string out;
  bool space = false;
  for (char ch : text) {
    const bool ws = ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '\f' || ch == '\v';
    if (ws) {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    // Other control characters would garble a terminal or an XML report.
    out += static_cast<unsigned char>(ch) < 0x20 || ch == 0x7F ? '?' : ch;
  }
  return out;
}

// Cuts at a character boundary (never inside a UTF-8 sequence).
std::string cut(std::string text) {
  if (text.size() <= kQuoteLength) return text;
  std::size_t at = kQuoteLength;
  while (at > 0 && (static_cast<unsigned char>(text[at]) & 0xC0) == 0x80) --at;
  text.resize(at);
  return text + "...";
}

}  // namespace

std::string format_score(double score, double threshold) {
  for (int digits = 4; digits < 12; ++digits) {
    std::string s = fmt::format("{:.{}f}", score, digits);
    if (score >= threshold || std::stod(s) < threshold) return s;
  }
  return fmt::format("{:.12f}", score);
}

std::string quote_constraint(const SourceManager& sources, const ir::Constraint& c) {
  std::string text;
  if (c.range.valid() && c.range.file.index < sources.file_count()) {
    std::string_view all = sources.contents(c.range.file);
    if (c.range.begin <= c.range.end && c.range.end <= all.size())
      text = cut(collapse(all.substr(c.range.begin, c.range.size())));
  }
  if (text.empty()) return fmt::format("`{}`", ir::describe(c));
  if (c.expansion.empty()) return fmt::format("`{}`", text);
  return fmt::format("`{}` (`{}`)", text, ir::describe(c.subject));
}

std::vector<diag::Diagnostic> sign_diagnostics(const skeleton::Model& model, const ir::Sign& sign,
                                               const SolvedSign& solved, const solver::SolverParams& params,
                                               const SourceManager& sources) {
  std::vector<diag::Diagnostic> out;
  for (const SolvedKeyPosture& kp : solved.key_postures) {
    if (kp.key_posture >= sign.key_postures.size()) continue;
    PostureContext p{model, sign, kp, params, sources, ir::posture_label(sign, kp.key_posture)};
    for (const solver::IrMappingError& e : kp.problem.errors) {
      const ir::Constraint& c = sign.constraint(e.constraint);
      diag::Diagnostic d = diag::msg::LeftOut(at(c), quote_constraint(sources, c), e.message, p.where);
      ir::add_context_notes(d, c);
      out.push_back(std::move(d));
    }
    const solver::Solution& s = kp.solution;
    const std::size_t n = std::min(s.constraints.size(), kp.problem.ids.size());
    for (std::size_t i = 0; i < n; ++i) {
      const solver::ConstraintResult& r = s.constraints[i];
      if (r.met) continue;
      out.push_back(r.out_of_reach ? out_of_reach(p, i) : approximate(p, i));
    }
    std::vector<HeldJoint> held = held_joints(model, kp.problem.problem, s);
    std::stable_sort(held.begin(), held.end(), [](const HeldJoint& a, const HeldJoint& b) { return a.gain > b.gain; });
    std::vector<HeldJoint> unreported;
    for (std::size_t k = 0; k < held.size(); ++k) {
      if (held[k].pulled_by.front() >= n) continue;
      if (k < kHeldJointsReported) out.push_back(joint_at_limit(p, held[k]));
      else unreported.push_back(held[k]);
    }
    const ir::KeyPosture& key = sign.key_postures[kp.key_posture];
    for (const solver::CollisionResult& c : s.collisions)
      if (c.depth_cm > kReportedCollisionCm) out.push_back(body_collision(p, key, c));
    // One warning per kind; the other joints on a stop are its notes.
    std::optional<diag::Diagnostic> on_stop;
    for (const Unnatural& u : unnatural_features(model, kp.problem.problem, s)) {
      if (u.constraint >= static_cast<int>(n)) continue;
      if (u.kind != UnnaturalKind::at_limit) {
        out.push_back(unnatural_posture(p, key, u));
      } else if (!on_stop) {
        on_stop = unnatural_posture(p, key, u);
      } else {
        on_stop->note(diag::msg::AlsoUnnatural(unnatural_message(p, u, std::nullopt).message));

      }
    }
    if (on_stop) out.push_back(std::move(*on_stop));
    if (!s.accepted) out.push_back(below_threshold(p, key, unreported));
  }
  return out;
}

std::vector<diag::Diagnostic> solving_diagnostics(const skeleton::Model& model, const ir::Module& module,
                                                  const SolvedModule& solved, const solver::SolverParams& params,
                                                  const SourceManager& sources) {
  std::vector<diag::Diagnostic> out;
  for (const SolvedSign& s : solved.signs) {
    if (s.sign >= module.signs.size()) continue;
    for (auto& d : sign_diagnostics(model, module.signs[s.sign], s, params, sources)) out.push_back(std::move(d));
  }
  return out;
}

}  // namespace zebc::compile
