#include "backend/solver/group_solve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <numeric>
#include <optional>

#include "backend/dependencies/joint_dependencies.h"
#include "backend/kinematics/forward_kinematics.h"
#include "backend/solver/parallel.h"
#include "backend/solver/posture_distance.h"
#include "backend/solver/random_stream.h"

namespace zebc::solver {
namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// A count or an item number from the parameters and parallel_for (ints,
// none negative) as an index into the candidates and the refinements.
std::size_t as_index(int n) { return static_cast<std::size_t>(std::max(n, 0)); }
// An explored or unaccepted candidate's score is scaled by
// exp(-kExplorePenalty x depth) (a 1 cm overlap: x 0.24); an accepted one's
// selection key loses kSelectPenalty per unit of depth (1 cm: 1.4, more than
// any comfort difference), so a collision-free posture wins when there is one.
constexpr double kExplorePenalty = 10.0;
constexpr double kSelectPenalty = 10.0;
// The effort (natural.h) spans tens of units where comfort spans one: its
// selection loses kEffortSelectPenalty per unit of depth (1 cm: 143), so a
// collision-free posture still wins whenever there is one.
constexpr double kEffortSelectPenalty = 1000.0;
// With the least effort (`natural`), the trunk, neck and head are drawn
// within kAxialSpread of their range around rest: the exploration then
// offers postures that bend them a little, not every bend they allow.
constexpr double kAxialSpread = 0.25;

// A random posture: the movable DOFs uniform in their simple ranges (the
// axial ones near rest, above), the others as in `base`, then every
// dependency.
Posture draw(const Model& model, const Group& g, const Posture& base, std::uint64_t seed,
             const EffortContext* natural) {
  RandomStream rng(seed);
  Posture q = base;
  for (skeleton::DofId dof : g.movable) {
    const skeleton::Dof& d = model.dofs[dof];
    const std::uint32_t k = dof.index;
    q[k] = rng.uniform(d.min_deg, d.max_deg);
    if (natural && (*natural->axial)[dof]) {
      q[k] = (*natural->rest)[k] + kAxialSpread * (q[k] - (*natural->rest)[k]);
    }
  }
  dependencies::apply_all_dependencies(model, q);
  return q;
}

// The `count` best by score, each at least min_distance_deg from those
// picked before if enough qualify (the best others fill in); ties keep the
// candidate order.
std::vector<std::size_t> diverse_best(const Model& model, const Group& g, const std::vector<Posture>& candidates,
                                      const std::vector<double>& scores, const SolverParams& p, std::size_t count) {
  std::vector<std::size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return scores[a] > scores[b]; });
  const std::size_t m = std::min(count, order.size());
  const double threshold = p.min_distance_deg * kRadPerDeg;
  std::vector<std::size_t> picked;
  std::vector<Eigen::Matrix3Xd> picked_t;
  std::vector<char> taken(order.size(), 0);
  for (std::size_t r = 0; r < order.size() && picked.size() < m; ++r) {
    const std::size_t i = order[r];
    Eigen::Matrix3Xd t = directing_vectors(model, candidates[i], g.bones);
    const bool far = threshold <= 0 || std::none_of(picked_t.begin(), picked_t.end(), [&](const Eigen::Matrix3Xd& o) {
                       return posture_distance(t, o) < threshold;
                     });
    if (far) {
      picked.push_back(i);
      picked_t.push_back(std::move(t));
      taken[r] = 1;
    }
  }
  for (std::size_t r = 0; r < order.size() && picked.size() < m; ++r) {
    if (!taken[r]) picked.push_back(order[r]);
  }
  return picked;
}

struct Explored {
  std::vector<Posture> candidates;
  std::vector<double> scores;
};

// The refined candidates, in candidate order: the same for every thread
// count (stop_at_first_accepted stops at the first accepted).
struct Refinements {
  std::vector<Refined> refined;
};

// One group's solve: its context, the workspaces (one per thread, and one
// per refined candidate), and the stages.
class GroupSolve {
 public:
  explicit GroupSolve(const GroupContext& c)
      : c_(c), m_(c.model), g_(c.group), p_(c.params), fk_bones_(bones_read(m_, g_, c.collisions)) {
    for (int w = 0; w < std::max(1, p_.jobs); ++w) spaces_.push_back(workspace());
  }

  GroupOutcome run(const Posture& current, const Posture& anchor, std::uint64_t seed, int batches) {
    GroupOutcome out;
    if (already_met(current, out)) return out;
    const Explored explored = explore(current, seed);
    out.explored = static_cast<int>(explored.candidates.size());
    const Refinements r = refine(explored, anchor, batches);
    select(r, anchor, out);
    if (c_.natural && out.accepted) walk(out);
    return out;
  }

 private:
  std::unique_ptr<Workspace> workspace() const {
    auto w = std::make_unique<Workspace>(g_);
    w->fk_bones = fk_bones_;  // forward kinematics over the bones the group reads only
    return w;
  }
  double depth_at(kinematics::Data& data, const Posture& q) const {
    if (!c_.collisions) return 0.0;
    kinematics::forward_kinematics(m_, data, q, fk_bones_);
    return collision_depth(m_, c_.collisions, data);
  }

  bool already_met(const Posture& current, GroupOutcome& out);
  Explored explore(const Posture& current, std::uint64_t seed);
  Refinements refine(const Explored& e, const Posture& anchor, int batches);
  bool refine_in_order(std::size_t begin, std::size_t& m);
  bool refine_in_rounds(std::size_t begin, std::size_t m);
  void select(const Refinements& r, const Posture& anchor, GroupOutcome& out);
  double selection_key(const Refined& r, double depth, double away, bool any_accepted, bool any_exact, double& tie) const;
  void walk(GroupOutcome& out);

  const GroupContext& c_;
  const Model& m_;
  const Group& g_;
  const SolverParams& p_;
  const skeleton::PerBone<char> fk_bones_;
  std::vector<std::unique_ptr<Workspace>> spaces_;  // per thread
  std::vector<std::unique_ptr<Workspace>> own_;     // per refined candidate
  std::vector<std::unique_ptr<Refinement>> runs_;
};

// 0. A group that the current posture already meets exactly, clear of the
// body, is left as it is (continuity: a handshape kept from the previous
// key posture does not move, nor does anything else that need not).
bool GroupSolve::already_met(const Posture& current, GroupOutcome& out) {
  Workspace& space = *spaces_.front();
  const double start_score = ik_score(g_, space, current);
  if (start_score < p_.acceptance || collision_depth(m_, c_.collisions, space.data) > 0) return false;
  out.posture = current;
  out.explored = 1;
  out.from_exploration = true;
  out.accepted = true;
  out.ik_score = start_score;
  return true;
}

// 1. Exploration: candidate 0 is the current posture (continuity), the
// others random; scored by IK score, less for going through the body.
Explored GroupSolve::explore(const Posture& current, std::uint64_t seed) {
  const int count = p_.exploration_count + 1;
  Explored e{std::vector<Posture>(as_index(count)), std::vector<double>(as_index(count))};
  parallel_for(count, p_.jobs, [&](int item, int w) {
    const std::size_t i = as_index(item);
    Posture q = i == 0 ? current : draw(m_, g_, current, derive_seed(seed, i), c_.natural);
    Workspace& space = *spaces_[as_index(w)];
    e.scores[i] = ik_score(g_, space, q) * std::exp(-kExplorePenalty * collision_depth(m_, c_.collisions, space.data));
    e.candidates[i] = std::move(q);
  });
  return e;
}

// 2-3. The M best, diverse, refined; while none of them is settled (an
// accepted candidate that collides with nothing: the selection prefers
// those), the next M diverse ones, up to `batches` batches. Picked batch by
// batch: the greedy choice of the first k diverse candidates does not
// depend on how many are asked for after them.
Refinements GroupSolve::refine(const Explored& e, const Posture& anchor, int batches) {
  const std::size_t per_batch = as_index(p_.refine_count);
  std::size_t m = 0;
  for (std::size_t batch = 0; batch < as_index(batches); ++batch) {
    const std::vector<std::size_t> picked = diverse_best(m_, g_, e.candidates, e.scores, p_, per_batch * (batch + 1));
    if (m >= picked.size()) break;
    const std::size_t begin = m;
    m = std::min(picked.size(), m + per_batch);
    for (std::size_t j = begin; j < m; ++j) {
      own_.push_back(workspace());
      runs_.push_back(std::make_unique<Refinement>(g_, *own_.back(), e.candidates[picked[j]], anchor, p_));
    }
    if (p_.stop_at_first_accepted) {
      if (refine_in_order(begin, m)) break;
    } else if (refine_in_rounds(begin, m)) {
      break;
    }
  }
  Refinements r;
  for (std::size_t j = 0; j < m; ++j) r.refined.push_back(runs_[j]->result());
  return r;
}

// With stop_at_first_accepted: one candidate after the other, each to its
// end, up to the first accepted one (in candidate order: the same for any
// thread count). True once one is accepted, the candidates after it dropped.
bool GroupSolve::refine_in_order(std::size_t begin, std::size_t& m) {
  for (std::size_t j = begin; j < m; ++j) {
    runs_[j]->run(std::numeric_limits<int>::max());
    if (runs_[j]->result().accepted) {
      m = j + 1;
      return true;
    }
  }
  return false;
}

// The batch's candidates side by side in rounds of `refine_round`
// iterations (a candidate may move to another thread between rounds).
// Between rounds, on states every thread count reaches alike: once one is
// settled, the unaccepted others get `refine_grace` more rounds and are
// stopped where they are. True when one is settled.
bool GroupSolve::refine_in_rounds(std::size_t begin, std::size_t m) {
  kinematics::Data round_data(m_);
  auto settled = [&](const Refinement& r) {
    return r.finished() && r.result().accepted && depth_at(round_data, r.result().posture) <= 0;
  };
  int grace = -1;  // rounds left to the unaccepted candidates, once one is settled
  bool any_settled = false;
  for (;;) {
    std::vector<Refinement*> active;
    for (std::size_t j = begin; j < m; ++j) {
      if (!runs_[j]->finished()) active.push_back(runs_[j].get());
    }
    if (active.empty()) break;
    parallel_for(static_cast<int>(active.size()), p_.jobs, [&](int i, int) { active[as_index(i)]->run(p_.refine_round); });
    for (std::size_t j = begin; j < m && !any_settled; ++j) any_settled = settled(*runs_[j]);
    if (any_settled) {
      grace = grace < 0 ? p_.refine_grace : grace - 1;
      if (grace <= 0) {
        for (std::size_t j = begin; j < m; ++j) runs_[j]->stop();
      }
    }
  }
  return any_settled;
}

// The key a refined candidate is selected by (the highest wins); -inf
// when it does not compete (unaccepted among accepted ones, or accepted by
// the tolerances only when another converged exactly).
double GroupSolve::selection_key(const Refined& r, double depth, double away, bool any_accepted, bool any_exact,
                                 double& tie) const {
  tie = 0;
  if (p_.selection == Selection::weighted) {
    return p_.w_comfort * c_.comfort(r.posture) + p_.w_ik * r.ik_score - p_.continuity * away - kSelectPenalty * depth;
  }
  if (!any_accepted) return r.ik_score * std::exp(-kExplorePenalty * depth);
  if (!r.accepted || (any_exact && r.ik_score < p_.acceptance)) return -std::numeric_limits<double>::infinity();
  tie = -away;
  // The least effort (natural.h: comfort, the trunk's least angle, staying,
  // limits), or the thesis' comfort with continuity.
  return c_.natural ? -effort(g_, *c_.natural, r.posture) - kEffortSelectPenalty * depth
                    : c_.comfort(r.posture) - p_.continuity * away - kSelectPenalty * depth;
}

// 4. Selection among the candidates every thread count refines.
void GroupSolve::select(const Refinements& r, const Posture& anchor, GroupOutcome& out) {
  const Eigen::Matrix3Xd anchor_t = directing_vectors(m_, anchor, g_.bones);
  bool any_accepted = false, any_exact = false;
  for (const Refined& c : r.refined) {
    any_accepted = any_accepted || c.accepted;
    any_exact = any_exact || c.ik_score >= p_.acceptance;
  }
  kinematics::Data data(m_);
  std::optional<std::size_t> best;
  double best_key = -std::numeric_limits<double>::infinity(), best_tie = 0;
  for (std::size_t j = 0; j < r.refined.size(); ++j) {
    const Refined& c = r.refined[j];
    out.refined += 1;
    out.iterations += c.iterations;
    const double depth = depth_at(data, c.posture);
    const double away = p_.continuity > 0 ? posture_distance(directing_vectors(m_, c.posture, g_.bones), anchor_t) : 0.0;
    double tie = 0;
    const double key = selection_key(c, depth, away, any_accepted, any_exact, tie);
    if (key == -std::numeric_limits<double>::infinity()) continue;
    if (!best || key > best_key || (key == best_key && tie > best_tie)) {
      best = j;
      best_key = key;
      best_tie = tie;
    }
  }
  const Refined& chosen = r.refined[best.value_or(0)];
  out.posture = chosen.posture;
  out.from_exploration = chosen.accepted && chosen.iterations == 0;
  out.accepted = chosen.accepted;
  out.ik_score = chosen.ik_score;
}

// 5. The natural posture: down the effort, the constraints held.
void GroupSolve::walk(GroupOutcome& out) {
  EffortContext c = *c_.natural;
  if (c_.collisions) c.collision_depth = [&](const kinematics::Data& d) { return collision_depth(m_, c_.collisions, d); };
  Settled walked = settle(g_, *spaces_.front(), std::move(out.posture), c, p_.natural_iterations);
  out.posture = std::move(walked.posture);
  out.ik_score = ik_score(g_, *spaces_.front(), out.posture);
  out.iterations += walked.iterations;
}
}  // namespace

double collision_depth(const Model& model, const Collisions* c, const kinematics::Data& data) {
  return c ? penetration(*c->capsules, model, data, c->constraints).total : 0.0;
}

skeleton::PerBone<char> bones_read(const Model& model, const Group& g, const Collisions* collisions) {
  skeleton::PerBone<char> bones(model.bone_name.size(), 0);
  for (const Constraint* c : g.constraints) add_bones_read(model, *c, bones);
  if (collisions) {
    for (const Capsule& capsule : collisions->capsules->capsules) add_bone_chain(model, capsule.bone, bones);
    for (const Constraint* c : collisions->constraints) {
      if (c->kind == ConstraintKind::Place) add_bones_read(model, *c, bones);
    }
  }
  return bones;
}

GroupOutcome solve_group(const GroupContext& context, const Posture& current, const Posture& anchor,
                         std::uint64_t seed, int batches) {
  return GroupSolve(context).run(current, anchor, seed, batches);
}

}  // namespace zebc::solver
