#include "backend/solver/natural.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Cholesky>

#include "backend/dependencies/joint_dependencies.h"

namespace zebc::solver {
namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// Comfort's derivative by central differences over this step (degrees): the
// densities are tabulated every 0.1 degree with kernels of a few degrees, so
// a wider step reads their slope rather than the sampling noise.
constexpr double kComfortStepDeg = 2.0;
// Damping of the projection and of the correction (per radian squared):
// near-singular directions of the constraints are neither trusted as free
// nor inverted at full gain.
constexpr double kDamping = 1e-4;
// The step length of the effort's direction (its largest DOF change, in
// degrees): starts here, grows after a kept step, shrinks after a refused
// one; the phase ends below the smallest.
constexpr double kFirstStepDeg = 4.0, kLargestStepDeg = 12.0, kSmallestStepDeg = 0.05;
// A DOF this close to a bound (degrees) is on it.
constexpr double kOnBound = 1e-6;
// Gauss-Newton steps that bring a trial back onto the constraints.
constexpr int kProjections = 3;
// A kept step that lowers the effort by less than this (relative) ends the walk.
constexpr double kNegligible = 1e-6;

double limit_margin(const Group& g, const EffortContext& c, skeleton::DofId dof, const Posture& q, double& slope) {
  const dependencies::DofBounds b = dependencies::dof_bounds(*g.model, q, dof);
  const double margin = std::min(c.weights.margin_deg, 0.2 * (b.max - b.min));
  slope = 0;
  if (!(margin > 0)) return 0;
  const double low = q[dof.index] - b.min, high = b.max - q[dof.index];
  const double d = std::min(low, high);
  if (d >= margin) return 0;
  const double x = (margin - std::max(d, 0.0)) / margin;
  // d(x^2)/dq in per-degree: x shrinks as q moves away from the near bound.
  slope = 2 * x / margin * (low <= high ? -1.0 : 1.0);
  return x * x;
}

double quadratic_terms(const Group& g, const EffortContext& c, const Posture& q) {
  double e = 0;
  for (skeleton::DofId dof : g.movable) {
    const bool axial = (*c.axial)[dof] != 0;
    const std::uint32_t k = dof.index;
    const double from = axial ? (*c.rest)[k] : (*c.start)[k];
    const double dr = (q[k] - from) * kRadPerDeg;
    e += (axial ? c.weights.axial : c.weights.stay) * dr * dr;
    double slope = 0;
    e += c.weights.limit * limit_margin(g, c, dof, q, slope);
  }
  return e;
}

double comfort_term(const EffortContext& c, const Posture& q) {
  const double v = (*c.comfort)(q);
  return v > 0 ? -c.weights.comfort * std::log(v) : 0.0;
}

// d(effort)/d(stepped DOF), per radian. The comfort part by central
// differences of the DOF alone (its distribution's followers are left:
// their share is small and the trunk's has the least-angle term).
Eigen::VectorXd effort_gradient(const Group& g, const EffortContext& c, const Posture& q) {
  Eigen::VectorXd grad(static_cast<Eigen::Index>(g.stepped.size()));
  Posture probe = q;
  for (std::size_t i = 0; i < g.stepped.size(); ++i) {
    const skeleton::DofId dof = g.stepped[i];
    const bool axial = (*c.axial)[dof] != 0;
    const std::uint32_t k = dof.index;
    const double from = axial ? (*c.rest)[k] : (*c.start)[k];
    double slope = 0;
    limit_margin(g, c, dof, q, slope);
    double d = 2 * (axial ? c.weights.axial : c.weights.stay) * (q[k] - from) * kRadPerDeg;
    d += c.weights.limit * slope * kDegPerRad;
    probe[k] = q[k] + kComfortStepDeg;
    const double up = comfort_term(c, probe);
    probe[k] = q[k] - kComfortStepDeg;
    const double down = comfort_term(c, probe);
    probe[k] = q[k];
    d += (up - down) / (2 * kComfortStepDeg) * kDegPerRad;
    grad[static_cast<Eigen::Index>(i)] = d;
  }
  return grad;
}

// The step at w's posture q (its Jacobian and residual assembled): with a
// task t, t projected into the null space, t - (J^T J + m I)^-1 J^T J t;
// without one, the correction (J^T J + m I)^-1 J^T r back onto the
// constraints. The two are not summed: a posture met within the tolerances
// has a residual whose full correction moves it further than the task's
// step and raised the effort, so that half the walks kept no step
// (measured on examples and lexicon: 348 of 681; 266 with the task alone,
// the corrections then run only when a trial leaves the tolerances). A DOF
// on a bound that the step would push past it is taken out (its column and
// task zeroed) and the step solved again: clamped afterwards, it would
// spoil the step.
Eigen::VectorXd manifold_step(const Group& g, const Workspace& w, const Posture& q, const Eigen::VectorXd* task) {
  Eigen::MatrixXd j = w.jacobian;
  Eigen::VectorXd t = task ? *task : Eigen::VectorXd::Zero(j.cols());
  Eigen::VectorXd step;
  for (int pass = 0; pass < 4; ++pass) {
    Eigen::MatrixXd normal = j.transpose() * j;
    normal.diagonal().array() += kDamping;
    const Eigen::LLT<Eigen::MatrixXd> llt(normal);
    step = task ? Eigen::VectorXd(t - llt.solve(j.transpose() * (j * t))) : Eigen::VectorXd(llt.solve(j.transpose() * w.residual));
    bool locked = false;
    for (Eigen::Index k = 0; k < step.size(); ++k) {
      const skeleton::DofId dof = g.stepped[static_cast<std::size_t>(k)];
      const dependencies::DofBounds b = dependencies::dof_bounds(*g.model, q, dof);
      const double to = q[dof.index] + step[k] * column_scale(g, static_cast<std::size_t>(k)) * kDegPerRad;
      if ((to > b.max && q[dof.index] >= b.max - kOnBound) || (to < b.min && q[dof.index] <= b.min + kOnBound)) {
        if (j.col(k).isZero() && t[k] == 0) continue;
        j.col(k).setZero();
        t[k] = 0;
        locked = true;
      }
    }
    if (!locked) break;
  }
  return step;
}

struct Judged {
  double effort = 0, score = 0, depth = 0;
  bool met = false;  // every constraint within its tolerance, or the IK score at the group's acceptance
  // Whether the trial is as met as the posture the phase started from: met,
  // and its IK score at least the start's (or the acceptance): the walk
  // must not spend the tolerances (an orientation drifting by 5 degrees).
  bool as_met(double floor) const { return met && score >= floor; }
};

Judged judge(const Group& g, Workspace& w, const EffortContext& c, const Posture& q, bool with_jacobian) {
  Judged j;
  j.score = assemble(g, w, q, with_jacobian);
  j.met = w.all_met || j.score >= g.params->acceptance;
  j.depth = c.collision_depth ? c.collision_depth(w.data) : 0.0;
  j.effort = effort(g, c, q);
  return j;
}

// A posture met only by the tolerances (its IK score under the group's
// acceptance) is first brought nearer its targets by the corrections alone,
// each kept while it raises the score without unmeeting anything or going
// deeper into the body: the walk's floor is then as high as the start
// allows (its task-only steps do not raise the score themselves).
void tighten(const Group& g, Workspace& w, const EffortContext& c, Posture& q, Judged& now) {
  for (int r = 0; r < kProjections && now.met && now.score < g.params->acceptance; ++r) {
    Posture next = apply_step(g, q, manifold_step(g, w, q, nullptr), *g.params);
    const Judged trial = judge(g, w, c, next, true);
    if (!(trial.met && trial.score > now.score && trial.depth <= now.depth + 1e-12)) break;
    q = std::move(next);
    now = trial;
  }
  now = judge(g, w, c, q, true);  // the workspace back at q
}
}  // namespace

double effort(const Group& g, const EffortContext& c, const Posture& q) {
  return quadratic_terms(g, c, q) + comfort_term(c, q);
}

Settled settle(const Group& g, Workspace& w, Posture q, const EffortContext& c, int iterations) {
  Settled out;
  w.band = false;
  Judged now = judge(g, w, c, q, true);
  out.effort_before = now.effort;
  tighten(g, w, c, q, now);
  const double floor = std::min(now.score, g.params->acceptance);
  double length = kFirstStepDeg;
  for (int it = 0; it < iterations && length >= kSmallestStepDeg && !g.stepped.empty() && now.met; ++it) {
    const Eigen::VectorXd grad = effort_gradient(g, c, q);
    const double largest = grad.cwiseAbs().maxCoeff();
    if (!(largest > 0)) break;
    // Steepest in true radians, written in the group's scaled coordinates.
    Eigen::VectorXd task = -grad * (length * kRadPerDeg / largest);
    for (Eigen::Index k = 0; k < task.size(); ++k) task[k] /= column_scale(g, static_cast<std::size_t>(k));
    Posture next = apply_step(g, q, manifold_step(g, w, q, &task), *g.params);
    Judged trial = judge(g, w, c, next, true);
    // Back onto the constraints: the step is exact to first order only.
    for (int r = 0; r < kProjections && !trial.as_met(floor); ++r) {
      next = apply_step(g, next, manifold_step(g, w, next, nullptr), *g.params);
      trial = judge(g, w, c, next, true);
    }
    const bool kept = trial.as_met(floor) && trial.effort < now.effort && trial.depth <= now.depth + 1e-12;
    if (kept) {
      const bool negligible = now.effort - trial.effort < kNegligible * (1 + now.effort);
      q = std::move(next);
      now = trial;
      ++out.iterations;
      length = std::min(kLargestStepDeg, 1.5 * length);
      if (negligible) break;
    } else {
      now = judge(g, w, c, q, true);  // the workspace back at q
      length *= 0.3;
    }
  }
  out.effort_after = now.effort;
  out.posture = std::move(q);
  return out;
}

}  // namespace zebc::solver
