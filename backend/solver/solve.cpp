#include "backend/solver/solve.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include "backend/dependencies/joint_dependencies.h"
#include "backend/kinematics/forward_kinematics.h"
#include "backend/solver/group_solve.h"
#include "backend/solver/random_stream.h"
#include "backend/solver/report.h"
#include "backend/solver/subproblems.h"

namespace zebc::solver {
namespace {
// Least effort (SolverParams::natural): the trunk, neck and head are stiff
// in the descent, their Jacobian columns scaled by kAxialStiffness, so a
// move of theirs costs about 11 times an arm's of the same angle.
constexpr double kAxialStiffness = 0.3;
// Least effort: an upright attempt that its first batch does not settle is
// searched again wider before the trunk is freed, kWideExploration times
// the explored postures and kWideRefine times the refined candidates over
// every batch, from its own random stream (kWideStream).
constexpr int kWideExploration = 4;
constexpr int kWideRefine = 2;
constexpr std::uint64_t kWideStream = 0x57494445;
// Least effort: before the trunk is freed to its whole range, it is let
// out by these half-widths about rest (degrees, per trunk DOF), widening;
// the first box in which the arms settle the group gives the least angle.
constexpr double kTrunkBoxesDeg[] = {1.0, 3.0, 8.0};

// The DOFs of the bones of a block and of its sub-blocks: `trunk`, what the
// upright attempt holds still (SolverParams::upright_first); `spine`, the
// trunk, neck and head, which the least effort moves by the least angle.
DofMask block_dofs(const Model& model, const char* name) {
  DofMask out(model.dofs.size(), 0);
  const auto block = skeleton::find_block(model, name);
  if (!block) return out;
  for (skeleton::BoneId b : model.bones()) {
    for (skeleton::BlockId k = model.bone_block[b]; k.valid(); k = model.blocks[k].parent) {
      if (k != *block) continue;
      for (skeleton::DofId d : model.bone_dofs[b]) out[d] = 1;
      break;
    }
  }
  return out;
}

// One problem's solve: the groups one after the other from `current_`,
// each upright first, then trunk-free if it must (least effort first), a
// group that orients a palm in stages (the arm, then each hand's fingers).
class ProblemSolve {
 public:
  ProblemSolve(const Model& model, const Problem& problem, const SolverParams& params, const Comfort& comfort)
      : m_(model), problem_(problem), p_(params), hook_(comfort ? comfort : Comfort(neutral_comfort)),
        start_(start_of(model, problem)), rest_(skeleton::rest_posture(model)), capsules_(capsules_from_model(model)),
        trunk_(block_dofs(model, "trunk")), axial_(block_dofs(model, "spine")), owned_(subject_dofs(model, problem)),
        current_(start_), moves_(model.dofs.size(), 0) {
    collisions_.capsules = &capsules_;
    for (const Constraint& c : problem.constraints) collisions_.constraints.push_back(&c);
    natural_.axial = &axial_;
    natural_.rest = &rest_;
    natural_.start = &start_;
    natural_.comfort = &hook_;
  }

  Solution run();

 private:
  static Posture start_of(const Model& model, const Problem& problem) {
    Posture start = problem.start.size() == 0 ? skeleton::rest_posture(model) : problem.start;
    if (start.size() != model.dof_count()) throw std::invalid_argument("solver: the start posture has the wrong size");
    dependencies::apply_all_dependencies(model, start);
    return start;
  }
  const EffortContext* natural() const { return p_.natural ? &natural_ : nullptr; }
  SolverParams params_for(std::size_t members) const;
  std::vector<const Constraint*> members_of(const ConstraintGroup& cg) const;
  Group stiffened(Group g) const;
  bool can_collide(const Group& g) const;
  double depth_of(const GroupOutcome& o, const Group& g) const;
  // Clear of the body within the capsules' own error (kCapsuleErrorCm).
  bool clear(double depth) const { return depth <= kCapsuleErrorCm / m_.unit_cm; }
  GroupOutcome group(const Group& g, const Posture& from, std::uint64_t seed, const SolverParams& gp,
                     int batches = kRefineBatches);
  void count(const GroupOutcome& o);
  GroupOutcome solve_one(const ConstraintGroup& cg, std::uint64_t seed);
  // The upright attempt's outcome and how deep it goes through the body.
  struct Upright {
    GroupOutcome outcome;
    double depth = 0;
  };
  std::optional<Upright> upright(const ConstraintGroup& cg, const std::vector<const Constraint*>& members,
                                 std::uint64_t seed, const SolverParams& gp);
  GroupOutcome trunk_free(const Group& g, const std::optional<Upright>& held, std::uint64_t seed,
                          const SolverParams& gp);
  GroupOutcome least_trunk(const Group& whole, const std::vector<const Constraint*>& members, const Upright& held,
                           std::uint64_t seed, const SolverParams& gp, bool& settled);
  Model trunk_boxed(double half_deg) const;
  void widen(const Group& g, const Posture& straight, std::uint64_t seed, const SolverParams& gp, Upright& u);
  std::optional<Group> arms_group(const ConstraintGroup& cg, const std::vector<const Constraint*>& members,
                                  const SolverParams& gp) const;
  Posture bent_by(const Posture& arms, const Posture& bend, double fraction) const;
  GroupOutcome straighten(const Group& arms, GroupOutcome bent, double depth, std::uint64_t seed,
                          const SolverParams& gp);
  void solve_staged(const ConstraintGroup& cg, const StagedGroup& staged, std::uint64_t seed);

  const Model& m_;
  const Problem& problem_;
  const SolverParams& p_;
  const Comfort hook_;
  const Posture start_, rest_;
  const CapsuleSet capsules_;
  const DofMask trunk_, axial_, owned_;
  Collisions collisions_;
  EffortContext natural_;
  Posture current_;
  DofMask moves_;
  SolveStatistics stats_;
  std::vector<TrunkNeed> trunk_needs_;
  std::vector<std::unique_ptr<Model>> boxes_;  // trunk_boxed, per kTrunkBoxesDeg, made when first needed
};

// Each group's share of the acceptance threshold, so that the product of
// the groups' scores passes it when every group passes its own.
SolverParams ProblemSolve::params_for(std::size_t members) const {
  SolverParams gp = p_;
  gp.acceptance = std::pow(p_.acceptance, static_cast<double>(members) / static_cast<double>(problem_.constraints.size()));
  return gp;
}

std::vector<const Constraint*> ProblemSolve::members_of(const ConstraintGroup& cg) const {
  std::vector<const Constraint*> members;
  for (std::size_t c : cg.constraints) members.push_back(&problem_.constraints[c]);
  return members;
}

// The trunk, neck and head stiff in the descent (kAxialStiffness).
Group ProblemSolve::stiffened(Group g) const {
  if (!p_.natural) return g;
  g.scale.assign(g.stepped.size(), 1.0);
  for (std::size_t k = 0; k < g.stepped.size(); ++k) {
    if (axial_[g.stepped[k]]) g.scale[k] = kAxialStiffness;
  }
  return g;
}

// Only groups that place or orient a body part carrying a capsule (a hand,
// an arm) are penalised: a group of finger constraints moves the arm only
// as noise (its targets follow the palm), and judging its candidates by
// that noise spoils them.
bool ProblemSolve::can_collide(const Group& g) const {
  return p_.avoid_collisions && moves_capsules(capsules_, m_, g.movable) &&
         std::any_of(g.constraints.begin(), g.constraints.end(), [&](const Constraint* c) {
           return c->subject.bone.valid() && capsules_.moves_capsule[c->subject.bone];
         });
}

double ProblemSolve::depth_of(const GroupOutcome& o, const Group& g) const {
  if (!can_collide(g)) return 0.0;
  kinematics::Data judge(m_);
  kinematics::forward_kinematics(m_, judge, o.posture, bones_read(m_, g, &collisions_));
  return collision_depth(m_, &collisions_, judge);
}

GroupOutcome ProblemSolve::group(const Group& g, const Posture& from, std::uint64_t seed, const SolverParams& gp,
                                 int batches) {
  const GroupContext c{*g.model, g, gp, hook_, can_collide(g) ? &collisions_ : nullptr, natural()};
  GroupOutcome o = solve_group(c, from, start_, seed, batches);
  count(o);
  return o;
}

void ProblemSolve::count(const GroupOutcome& o) {
  stats_.explored += o.explored;
  stats_.refined += o.refined;
  stats_.iterations += o.iterations;
}

// Upright first: the arms alone, the trunk held at rest (whatever the
// previous key posture needed: a trunk bent for one key posture is not
// kept for the next). Nothing when the group moves no trunk DOF, or only
// the trunk. The descent would otherwise bend the trunk freely, the
// cheapest way to bring both hands towards a target.
std::optional<ProblemSolve::Upright> ProblemSolve::upright(const ConstraintGroup& cg,
                                                           const std::vector<const Constraint*>& members,
                                                           std::uint64_t seed, const SolverParams& gp) {
  const std::optional<Group> g = arms_group(cg, members, gp);
  if (!g) return std::nullopt;
  const Posture straight = bent_by(current_, current_, 0.0);
  Upright u;
  // One batch first: most groups the arms settle are settled among the M
  // best (all batches when the trunk is held).
  u.outcome = group(*g, straight, seed, gp, p_.hold_trunk ? kRefineBatches : 1);
  u.depth = depth_of(u.outcome, *g);
  if (p_.natural && !(u.outcome.accepted && clear(u.depth))) widen(*g, straight, seed, gp, u);
  return u;
}

// The upright attempt searched wider (kWideExploration, kWideRefine); its
// outcome replaces the first one's when it is accepted and the first is
// not, when both are and it goes through the body less, or when neither is
// and it scores higher. Measured (docs/solver.md, "Least effort"): trunk
// over 10 degrees 32 % -> 29 % of key postures; the solve time's median
// unchanged, its 95th percentile about doubled.
void ProblemSolve::widen(const Group& g, const Posture& straight, std::uint64_t seed, const SolverParams& gp,
                         Upright& u) {
  SolverParams wide = gp;
  wide.exploration_count = gp.exploration_count * kWideExploration;
  wide.refine_count = gp.refine_count * kWideRefine;
  GroupOutcome again = group(g, straight, derive_seed(seed, kWideStream), wide, kRefineBatches);
  const double depth = depth_of(again, g);
  const bool better = (again.accepted && !u.outcome.accepted) || (again.accepted && depth < u.depth) ||
                      (!again.accepted && !u.outcome.accepted && again.ik_score > u.outcome.ik_score);
  if (better) {
    u.outcome = std::move(again);
    u.depth = depth;
  }
}

// The group's arms alone, the trunk held (stiff neck and head); nothing
// when the group moves no trunk DOF, or only the trunk, or without the
// upright attempt.
std::optional<Group> ProblemSolve::arms_group(const ConstraintGroup& cg, const std::vector<const Constraint*>& members,
                                              const SolverParams& gp) const {
  DofList arms;
  for (skeleton::DofId k : cg.dofs) {
    if (!trunk_[k]) arms.push_back(k);
  }
  if (!p_.upright_first || arms.size() == cg.dofs.size() || arms.empty()) return std::nullopt;
  return stiffened(make_group(m_, members, std::move(arms), gp));
}

// `arms` with its trunk DOFs at `fraction` of the way from rest to
// `bend`'s (0: the trunk upright, 1: as `bend`), the dependencies applied.
Posture ProblemSolve::bent_by(const Posture& arms, const Posture& bend, double fraction) const {
  Posture q = arms;
  for (skeleton::DofId k : m_.dofs.ids()) {
    if (trunk_[k]) q[k.index] = rest_[k.index] + fraction * (bend[k.index] - rest_[k.index]);
  }
  dependencies::apply_all_dependencies(m_, q);
  return q;
}

// The trunk free, least effort first: the descent from the upright
// attempt's best posture alone, the trunk stiff, bends it only as far as
// that posture misses; the whole trunk-free exploration only if that is not
// settled.
GroupOutcome ProblemSolve::trunk_free(const Group& g, const std::optional<Upright>& held, std::uint64_t seed,
                                      const SolverParams& gp) {
  if (held && p_.natural) {
    SolverParams one = gp;
    one.exploration_count = 0;
    one.refine_count = 1;
    GroupOutcome nearest = group(g, held->outcome.posture, seed, one, 1);
    // Settled: accepted and clear of the body (kept when the upright
    // attempt went through it, the descent from there often goes through
    // it too: measured, 30 lexicon collisions instead of 42).
    if (nearest.accepted && clear(depth_of(nearest, g))) return nearest;
  }
  return group(g, held ? held->outcome.posture : current_, seed, gp);
}

// The model with each trunk DOF's range narrowed to rest +- half_deg.
Model ProblemSolve::trunk_boxed(double half_deg) const {
  Model boxed = m_;
  for (skeleton::DofId k : boxed.dofs.ids()) {
    if (!trunk_[k]) continue;
    skeleton::Dof& d = boxed.dofs[k];
    d.min_deg = std::max(d.min_deg, rest_[k.index] - half_deg);
    d.max_deg = std::min(d.max_deg, rest_[k.index] + half_deg);
  }
  return boxed;
}

// The trunk let out by the least box of kTrunkBoxesDeg in which the group
// is settled (its IK score at the acceptance, clear of the body), from the
// upright attempt's best posture; `settled` false (and the last box's
// outcome) when none is. A box's posture met only within the tolerances
// does not settle it: the trunk's whole range may meet the group exactly
// (measured: the tolerances spent against the box's edge, trunk over 10
// degrees 23 -> 22 % of key postures, but key postures with an IK score
// >= 0.99 in `zebc eval` 88 -> 79 %).
GroupOutcome ProblemSolve::least_trunk(const Group& whole, const std::vector<const Constraint*>& members,
                                       const Upright& held, std::uint64_t seed, const SolverParams& gp, bool& settled) {
  GroupOutcome o;
  settled = false;
  for (std::size_t b = 0; b < std::size(kTrunkBoxesDeg) && !settled; ++b) {
    if (boxes_.size() <= b) boxes_.push_back(std::make_unique<Model>(trunk_boxed(kTrunkBoxesDeg[b])));
    const Group g = stiffened(make_group(*boxes_[b], members, whole.movable, gp));
    o = group(g, held.outcome.posture, seed, gp, 1);
    settled = o.ik_score >= gp.acceptance && clear(depth_of(o, g));
  }
  return o;
}

// The least angle of the trunk (least effort): a trunk-free posture that
// bends the trunk is straightened back towards upright while the arms alone
// still meet the group from there, clear of the body as far as it was. The
// fractions of its bend are tried by bisection (SolverParams::straighten_steps
// halvings after upright itself: the bend kept is within 1/2^steps of the
// least that holds on that line), each an arms-only descent from the arms of the
// best posture found so far; the least bend that holds is kept. Measured
// (docs/solver.md, "Least effort"): the bent trunks are seldom straightened
// much, the arms being at their stops where the trunk takes over.
GroupOutcome ProblemSolve::straighten(const Group& arms, GroupOutcome bent, double depth, std::uint64_t seed,
                                      const SolverParams& gp) {
  SolverParams one = gp;
  one.exploration_count = 0;
  one.refine_count = 1;
  const Posture bend = bent.posture;
  // As met as the bent posture: straightening must not spend the
  // tolerances (an orientation 5 degrees off to spare the trunk).
  const double floor = std::min(bent.ik_score, gp.acceptance);
  double lo = 0.0, hi = 1.0, fraction = 0.0;
  for (int step = 0; step <= p_.straighten_steps; ++step) {
    GroupOutcome o = group(arms, bent_by(bent.posture, bend, fraction), seed, one, 1);
    const bool holds = o.accepted && o.ik_score >= floor && depth_of(o, arms) <= std::max(depth, 0.0);
    if (holds) {
      hi = fraction;
      bent = std::move(o);
      if (hi == 0.0) break;
    } else {
      lo = fraction;
    }
    fraction = 0.5 * (lo + hi);
  }
  return bent;
}

// Solves one group from current_ and moves current_ to its posture. The
// trunk-free posture replaces the upright one when it is accepted and the
// upright one is not, when both are and it goes through the body less, or
// when neither is and its IK score is higher; the constraint the upright
// attempt missed is then recorded.
GroupOutcome ProblemSolve::solve_one(const ConstraintGroup& cg, std::uint64_t seed) {
  const std::vector<const Constraint*> members = members_of(cg);
  const SolverParams gp = params_for(members.size());
  const Group g = stiffened(make_group(m_, members, cg.dofs, gp));
  for (skeleton::DofId k : g.movable) moves_[k] = 1;
  ++stats_.subproblems;
  const std::optional<Upright> held = upright(cg, members, seed, gp);
  GroupOutcome o = held ? held->outcome : GroupOutcome{};
  if (!held || !((held->outcome.accepted && clear(held->depth)) || p_.hold_trunk)) {
    bool boxed = false;
    GroupOutcome freed;
    if (held && p_.natural) freed = least_trunk(g, members, *held, seed, gp, boxed);
    if (!boxed) freed = trunk_free(g, held, seed, gp);
    const bool better = !held || (freed.accepted && !held->outcome.accepted) ||
                        (freed.accepted && held->outcome.accepted && depth_of(freed, g) < held->depth) ||
                        (!freed.accepted && !held->outcome.accepted && freed.ik_score > held->outcome.ik_score);
    if (better) {
      if (held && p_.natural && p_.straighten_steps > 0 && freed.accepted) {
        const double depth = depth_of(freed, g);
        freed = straighten(*arms_group(cg, members, gp), std::move(freed), depth, seed, gp);
      }
      o = std::move(freed);
      if (held) trunk_needs_.push_back(worst_unmet(m_, problem_, members, held->outcome.posture, p_));
    }
  }
  current_ = o.posture;
  stats_.from_exploration = stats_.from_exploration && o.from_exploration;
  return o;
}

// The arm, then each hand's fingers (subproblems.h, stage_hands); if the
// stages do not meet the whole group, the whole group from the same start,
// as if the stages had not run, keeping the staged posture if it scores
// higher than an unaccepted joint solve.
void ProblemSolve::solve_staged(const ConstraintGroup& cg, const StagedGroup& staged, std::uint64_t seed) {
  const Posture before = current_;
  const bool exploration_before = stats_.from_exploration;
  const std::size_t needs_before = trunk_needs_.size();
  solve_one(staged.arm, seed);
  for (std::size_t h = 0; h < staged.hands.size(); ++h) solve_one(staged.hands[h], derive_seed(seed, h + 1));
  const std::vector<const Constraint*> members = members_of(cg);
  const SolverParams gp = params_for(members.size());
  const Group whole = make_group(m_, members, cg.dofs, gp);
  Workspace w(whole);
  const double staged_score = ik_score(whole, w, current_);
  if (staged_score >= gp.acceptance || w.all_met) return;
  const Posture staged_posture = current_;
  const bool staged_exploration = stats_.from_exploration;
  current_ = before;
  stats_.from_exploration = exploration_before;
  trunk_needs_.resize(needs_before);
  const GroupOutcome joint = solve_one(cg, seed);
  stats_.subproblems -= 1;  // the stages counted; the joint solve is a retry
  if (!joint.accepted && joint.ik_score < staged_score) {
    current_ = staged_posture;
    stats_.from_exploration = staged_exploration;
  }
}

Solution ProblemSolve::run() {
  const std::vector<ConstraintGroup> groups = split_problem(m_, problem_, p_.split_subproblems, p_.hold_references);
  const std::uint64_t problem_seed = derive_seed(p_.seed, static_cast<std::uint64_t>(problem_.stream));
  stats_.from_exploration = !groups.empty();
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    const std::uint64_t seed = derive_seed(problem_seed, gi);
    const auto staged =
        p_.split_subproblems ? stage_hands(m_, problem_, groups[gi], p_.hold_references ? &owned_ : nullptr) : std::nullopt;
    if (staged) {
      solve_staged(groups[gi], *staged, seed);
    } else {
      solve_one(groups[gi], seed);
    }
  }
  Solution s = report(m_, problem_, moves_, std::move(current_), p_, hook_, collisions_);
  s.stats = stats_;
  s.trunk_needs = std::move(trunk_needs_);
  return s;
}
}  // namespace

double neutral_comfort(const Posture&) { return 1.0; }

Solution solve(const Model& model, const Problem& problem, const SolverParams& params, const Comfort& comfort) {
  if (auto why = validate(params)) throw std::invalid_argument("solver parameters: " + *why);
  return ProblemSolve(model, problem, params, comfort).run();
}

std::vector<Solution> solve_sequence(const Model& model, std::vector<Problem> problems, const SolverParams& params,
                                     const Comfort& comfort) {
  std::vector<Solution> out;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    Problem& p = problems[i];
    if (i > 0) p.start = out.back().posture;
    p.stream = static_cast<int>(i);
    out.push_back(solve(model, p, params, comfort));
  }
  return out;
}

}  // namespace zebc::solver
