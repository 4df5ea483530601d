#include "backend/animation/animation.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "backend/animation/arc_path.h"
#include "backend/animation/easing.h"
#include "backend/animation/posture_interpolation.h"
#include "backend/dependencies/joint_dependencies.h"
#include "backend/kinematics/forward_kinematics.h"
#include "backend/solver/ir_problem.h"
#include "backend/solver/solve.h"

namespace zebc::animation {
namespace {

using skeleton::Model;
using skeleton::Posture;

struct ArcOnPath {
  skeleton::SiteId site;
  ArcPath path;
};

// What one transition needs at each of its frames.
struct TransitionPlan {
  const Posture* from = nullptr;
  const Posture* to = nullptr;
  double accel = 0;
  std::vector<ArcOnPath> arcs;
  std::vector<solver::Constraint> kept;  // the KEEP constraints in force
  bool solved() const { return !arcs.empty() || !kept.empty(); }
};

// The bulge of an arc, read on `posture` (it may name body sites, e.g.
// `<@SH(r) - @NK | 1>`): evaluated as the target of a stand-in Place
// constraint, so that it goes through the solver's own expression evaluator.
Eigen::Vector3d bulge_at(const Model& model, const ir::Sign& sign, const ir::Arc& arc, const kinematics::Data& data) {
  ir::Sign probe = sign;
  ir::Constraint c;
  c.kind = ir::ConstraintKind::Place;
  c.subject = arc.site;
  c.target = arc.bulge;
  ir::KeyPosture key;
  key.constraints.push_back(probe.constraints.push_back(c));
  const solver::IrProblem p = solver::problem_from_key_posture(model, probe, key);
  if (p.problem.constraints.empty()) return Eigen::Vector3d::Zero();  // unknown names: reported by the passes
  return p.problem.constraints[0].target.evaluate(model, data);
}

TransitionPlan plan_transition(const Model& model, const ir::Sign& sign, std::size_t index, const Posture& from,
                               const Posture& to) {
  const ir::Transition& t = sign.transitions[index];
  TransitionPlan plan;
  plan.from = &from;
  plan.to = &to;
  plan.accel = t.accel;
  kinematics::Data before(model), after(model);
  kinematics::forward_kinematics(model, before, from);
  kinematics::forward_kinematics(model, after, to);
  for (const ir::Arc& arc : t.arcs) {
    const auto site = skeleton::find_site(model, solver::skeleton_key(arc.site));
    if (!site) continue;  // unknown site: the IR passes report it
    plan.arcs.push_back({*site, ArcPath(kinematics::site_position(model, before, *site),
                                        kinematics::site_position(model, after, *site),
                                        bulge_at(model, sign, arc, before))});
  }
  ir::KeyPosture kept;
  kept.constraints = t.kept;
  plan.kept = solver::problem_from_key_posture(model, sign, kept).problem.constraints;
  return plan;
}

solver::SolverParams frame_params(const AnimationOptions& options) {
  solver::SolverParams p;
  p.exploration_count = 0;  // the interpolated posture only: no random candidate, no jump
  p.refine_count = 1;
  p.max_iterations = options.frame_iterations;
  // Small steps: a frame corrects its start by at most frame_iterations x
  // max_step_deg per DOF, so the solved frames cannot jump to another solution.
  p.max_step_deg = options.frame_step_deg;
  p.jobs = 1;
  // A frame corrects an interpolation whose trunk the key postures already
  // chose: one descent with everything free, no upright attempt first.
  p.upright_first = false;
  // ...and keeps the interpolation where the constraints allow: no walk
  // down the effort (the key postures are natural already).
  p.natural = false;
  return p;
}

// The correction the solver made to the interpolated posture at the previous
// solved frame of a transition, carried to the next one: each frame starts
// from its interpolated posture plus that correction, faded out towards the
// transition's end (where the next key posture needs none), so consecutive
// frames solve nearby problems from nearby postures and the descent cannot
// jump to another solution.
struct Carried {
  Posture correction;  // empty: none yet
  double progress = 0;
};

Posture transition_posture(const Model& model, const TransitionPlan& plan, double t, const solver::SolverParams& params,
                           Carried& carried) {
  const double s = eased_progress(t, plan.accel);
  Posture q = interpolate_posture(model, *plan.from, *plan.to, s);
  if (!plan.solved() || s <= 0.0 || s >= 1.0) return q;
  solver::Problem problem;
  problem.constraints = plan.kept;
  for (const ArcOnPath& arc : plan.arcs) {
    problem.constraints.push_back(solver::place(model, arc.site, solver::Target::fixed(arc.path.point(s)), "arc"));
  }
  problem.start = q;
  if (carried.correction.size() == q.size() && carried.progress < 1.0) {
    problem.start += carried.correction * ((1.0 - s) / (1.0 - carried.progress));
    dependencies::apply_all_dependencies(model, problem.start);
  }
  Posture solved = solver::solve(model, problem, params).posture;
  // The descent may still hand back a posture far from its start (a joint
  // limit unlocked, a distribution re-spread): a frame's correction is capped
  // at what its iterations could make in small steps.
  const double cap = params.max_iterations * params.max_step_deg;
  solved = problem.start + (solved - problem.start).cwiseMax(-cap).cwiseMin(cap);
  dependencies::apply_all_dependencies(model, solved);
  carried.correction = solved - q;
  carried.progress = s;
  return solved;
}

}  // namespace

std::optional<std::string> validate(const AnimationOptions& o) {
  if (!std::isfinite(o.fps) || o.fps <= 0 || o.fps > kMaxFps) {
    return fmt::format("fps: must be a number > 0 and <= {}, got {}", kMaxFps, o.fps);
  }
  if (!std::isfinite(o.time_unit_s) || o.time_unit_s <= 0) {
    return fmt::format("time unit: must be a number of seconds > 0, got {}", o.time_unit_s);
  }
  if (o.frame_iterations < 1) return fmt::format("frame iterations: must be >= 1, got {}", o.frame_iterations);
  if (!(o.frame_step_deg > 0)) return fmt::format("frame step: must be > 0 degrees, got {}", o.frame_step_deg);
  return std::nullopt;
}

double interpolation_step_bound(const ir::Transition& transition, const Posture& from, const Posture& to,
                                const AnimationOptions& options) {
  const double frames = transition.duration * options.time_unit_s * options.fps;
  const double largest = (to - from).cwiseAbs().maxCoeff();
  if (frames <= 1.0) return largest + 1.0;  // a transition shorter than a frame may jump all the way
  return largest * max_easing_speed(transition.accel) / frames + 1.0;
}

Animation animate(const Model& model, const ir::Sign& sign, const compile::SolvedSign& solved,
                  const AnimationOptions& options) {
  if (auto bad = validate(options)) throw std::invalid_argument("animation options: " + *bad);
  if (solved.key_postures.size() != sign.key_postures.size() ||
      sign.transitions.size() + 1 != sign.key_postures.size()) {
    throw std::invalid_argument("animate: the solved sign does not match the sign's timeline");
  }
  for (const compile::SolvedKeyPosture& k : solved.key_postures) {
    if (k.solution.posture.size() != model.dof_count()) throw std::invalid_argument("animate: posture size mismatch");
  }
  std::vector<TransitionPlan> plans;
  for (std::size_t i = 0; i < sign.transitions.size(); ++i) {
    plans.push_back(plan_transition(model, sign, i, solved.key_postures[i].solution.posture,
                                    solved.key_postures[i + 1].solution.posture));
  }

  // Segment boundaries in abstract units: hold 0, transition 0, hold 1, ...
  std::vector<double> ends;
  double total = 0;
  for (std::size_t i = 0; i < sign.key_postures.size(); ++i) {
    total += sign.key_postures[i].duration;
    ends.push_back(total);
    if (i < sign.transitions.size()) {
      total += sign.transitions[i].duration;
      ends.push_back(total);
    }
  }

  Animation out;
  out.fps = options.fps;
  out.frame_time_s = 1.0 / options.fps;
  const double total_s = total * options.time_unit_s;
  const double frames = std::ceil(total_s * options.fps - 1e-9) + 1;
  if (!(frames <= static_cast<double>(kMaxFrames))) {
    throw std::invalid_argument(fmt::format("animate: {} frames is more than the {} an animation may have", frames, kMaxFrames));
  }
  const auto count = static_cast<std::size_t>(frames);
  const solver::SolverParams params = frame_params(options);
  std::vector<Carried> carried(plans.size());
  for (std::size_t f = 0; f < count; ++f) {
    Frame frame;
    frame.time_s = static_cast<double>(f) * out.frame_time_s;
    const double t = frame.time_s / options.time_unit_s;
    std::size_t seg = 0;
    while (seg + 1 < ends.size() && t > ends[seg]) ++seg;
    if (seg % 2 == 0) {
      frame.key_posture = static_cast<int>(seg / 2);
      frame.posture = solved.key_postures[seg / 2].solution.posture;
    } else {
      const std::size_t i = seg / 2;
      frame.transition = static_cast<int>(i);
      const double start = ends[seg - 1], length = ends[seg] - ends[seg - 1];
      frame.posture = transition_posture(model, plans[i], length > 0 ? (t - start) / length : 1.0, params, carried[i]);
    }
    out.frames.push_back(std::move(frame));
  }
  return out;
}

}  // namespace zebc::animation
