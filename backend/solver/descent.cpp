#include "backend/solver/descent.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Cholesky>

#include "backend/dependencies/joint_dependencies.h"
#include "backend/kinematics/forward_kinematics.h"
#include "backend/kinematics/jacobians.h"
#include "backend/solver/dependency_jacobian.h"

namespace zebc::solver {
namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

int rows_of(ConstraintKind k) { return k == ConstraintKind::orient_perp ? 1 : 3; }

// The chord (|target - vector| for unit vectors) of half the OrientAlong
// tolerance: the dead band of an orientation's residual.
double orient_slack(const SolverParams& p) {
  return 2 * std::sin(0.25 * p.along_tolerance_deg * kRadPerDeg);
}

// The Jacobian of a site, bone-vector or differentiable expression target
// into w.point_jacobian; false for a fixed target or an expression without a
// Jacobian (held fixed within an iteration).
bool target_jacobian(const Model& m, Workspace& w, const Target& t) {
  if (t.source == Target::Source::site) {
    kinematics::site_jacobian(m, w.data, t.site, w.point_jacobian);
    return true;
  }
  if (t.source == Target::Source::bone_vector) {
    kinematics::bone_vector_jacobian(m, w.data, t.bone, t.local, w.point_jacobian);
    return true;
  }
  if (t.source == Target::Source::expression && t.jacobian) {
    w.point_jacobian.setZero();
    t.jacobian(m, w.data, w.point_jacobian);
    return true;
  }
  return false;
}

// FK, targets, residual and (optionally) the reduced Jacobian. Returns the
// IK score.
double assemble(const Group& g, Workspace& w, const Posture& q, bool with_jacobian) {
  const Model& m = *g.model;
  kinematics::forward_kinematics(m, w.data, q);
  double score = 1;
  int row = 0;
  w.all_met = true;
  if (with_jacobian) w.full_jacobian.setZero();
  for (std::size_t i = 0; i < g.constraints.size(); ++i) {
    const Constraint& c = *g.constraints[i];
    const Eigen::Vector3d t = c.target.evaluate(m, w.data);
    w.targets[i] = t;
    const ConstraintValue value = evaluate(m, w.data, c, t);
    score *= value.score;
    w.all_met = w.all_met && within_tolerance(*g.params, c.kind,
                                              c.kind == ConstraintKind::place ? value.residual * m.unit_cm : value.residual);
    if (c.kind == ConstraintKind::place) {
      const double weight = g.params->place_weight;
      w.residual.segment<3>(row) = weight * (t - kinematics::site_position(m, w.data, c.subject.site));
      if (with_jacobian) {
        kinematics::site_jacobian(m, w.data, c.subject.site, w.point_jacobian);
        w.full_jacobian.middleRows<3>(row) = w.point_jacobian;
        if (target_jacobian(m, w, c.target)) w.full_jacobian.middleRows<3>(row) -= w.point_jacobian;
        w.full_jacobian.middleRows<3>(row) *= weight;
      }
    } else {
      const Eigen::Vector3d v = kinematics::bone_vector(w.data, c.subject.bone, c.subject.local);
      const double n = t.norm();
      const Eigen::Vector3d dir = n > 0 ? Eigen::Vector3d(t / n) : Eigen::Vector3d::Zero();
      if (with_jacobian) kinematics::bone_vector_jacobian(m, w.data, c.subject.bone, c.subject.local, w.point_jacobian);
      if (c.kind == ConstraintKind::orient_along) {
        // A dead band of half the tolerance: an orientation that close to
        // its target no longer pulls, so where a Place and an orientation
        // cannot both be exact (a joint on its limit) the orientation gives
        // way first, within its tolerance, and the Place is met. The rows are
        // s e, s = max(0, |e| - slack) / |e|, with their exact derivative
        // (the radial part at full weight).
        const Eigen::Vector3d e = dir - v;
        const double len = e.norm();
        const double band = w.band ? orient_slack(*g.params) : 0.0;
        const double scale = band <= 0 ? 1.0 : (len > band ? (len - band) / len : 0.0);
        w.residual.segment<3>(row) = scale * e;
        if (with_jacobian) {
          w.full_jacobian.middleRows<3>(row) = w.point_jacobian;
          if (target_jacobian(m, w, c.target)) w.full_jacobian.middleRows<3>(row) -= w.point_jacobian;
          if (scale < 1) {
            auto rows = w.full_jacobian.middleRows<3>(row);
            if (scale <= 0 || len <= 0) {
              rows.setZero();
            } else {
              const Eigen::Vector3d u = e / len;
              const Eigen::RowVectorXd radial = u.transpose() * rows;
              rows *= scale;
              rows += (1 - scale) * u * radial;
            }
          }
        }
      } else {
        w.residual[row] = -v.dot(dir);
        if (with_jacobian) {
          w.full_jacobian.row(row) = dir.transpose() * w.point_jacobian;
          if (target_jacobian(m, w, c.target)) w.full_jacobian.row(row) += v.transpose() * w.point_jacobian;
        }
      }
    }
    row += rows_of(c.kind);
  }
  if (with_jacobian) {
    if (!m.distributions.empty()) apply_distribution_chain_rule(m, q, w.full_jacobian);
    for (std::size_t k = 0; k < g.stepped.size(); ++k) {
      // Per degree in the model; per radian here, so the damping is unit-free.
      w.jacobian.col(static_cast<Eigen::Index>(k)) = w.full_jacobian.col(g.stepped[k]) * kDegPerRad;
    }
  }
  return score;
}

// Moves the stepped DOFs by `dq` (radians), clamps the step, re-applies the
// dependencies.
Posture apply_step(const Group& g, const Posture& q, const Eigen::VectorXd& dq, const SolverParams& p) {
  const double largest = dq.cwiseAbs().maxCoeff() * kDegPerRad;
  const double scale = largest > p.max_step_deg ? p.max_step_deg / largest : 1.0;
  Posture next = q;
  for (std::size_t k = 0; k < g.stepped.size(); ++k) {
    next[g.stepped[k]] += scale * dq[static_cast<Eigen::Index>(k)] * kDegPerRad;
  }
  dependencies::apply_all_dependencies(*g.model, next);
  return next;
}

// Damped least squares with the DOFs that would leave their range locked on
// the bound (their share of the residual moved to the others).
Eigen::VectorXd dls_step(const Group& g, Workspace& w, const Posture& q, const Posture& anchor, double lambda,
                         double continuity, const SolverParams& p) {
  const auto n = static_cast<Eigen::Index>(g.stepped.size());
  Eigen::MatrixXd j = w.jacobian;
  Eigen::VectorXd r = w.residual;
  Eigen::VectorXd locked_move = Eigen::VectorXd::Zero(n);
  std::vector<char> locked(static_cast<std::size_t>(n), 0);
  Eigen::VectorXd dq(n);
  for (int pass = 0; pass < 4; ++pass) {
    const Eigen::MatrixXd a = j * j.transpose() + lambda * lambda * Eigen::MatrixXd::Identity(j.rows(), j.rows());
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(a);
    dq = j.transpose() * ldlt.solve(r);
    if (continuity > 0) {
      // Pull towards the anchor in the null space of the constraints.
      Eigen::VectorXd z(n);
      for (Eigen::Index k = 0; k < n; ++k) {
        const int dof = g.stepped[static_cast<std::size_t>(k)];
        z[k] = locked[static_cast<std::size_t>(k)] ? 0.0 : continuity * (anchor[dof] - q[dof]) * kRadPerDeg;
      }
      dq += z - j.transpose() * ldlt.solve(j * z);
    }
    dq *= p.step;
    bool more = false;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (locked[static_cast<std::size_t>(k)]) continue;
      const skeleton::DofId dof(g.stepped[static_cast<std::size_t>(k)]);
      const dependencies::DofBounds b = dependencies::dof_bounds(*g.model, q, dof);
      const double target = q[dof.value] + dq[k] * kDegPerRad;
      if (target > b.max || target < b.min) {
        locked[static_cast<std::size_t>(k)] = 1;
        locked_move[k] = (std::clamp(target, b.min, b.max) - q[dof.value]) * kRadPerDeg;
        r -= j.col(k) * locked_move[k];
        j.col(k).setZero();
        more = true;
      }
    }
    if (!more) break;
  }
  for (Eigen::Index k = 0; k < n; ++k) {
    if (locked[static_cast<std::size_t>(k)]) dq[k] = locked_move[k];
  }
  return dq;
}

// The Jacobian transpose step scaled by the error, with the length that
// minimises the linearised error along it (Buss 2004).
Eigen::VectorXd jt_step(const Workspace& w, const SolverParams& p) {
  const Eigen::VectorXd g = w.jacobian.transpose() * w.residual;
  const Eigen::VectorXd jg = w.jacobian * g;
  const double denom = jg.squaredNorm();
  const double alpha = denom > 0 ? w.residual.dot(jg) / denom : 0.0;
  return p.step * alpha * g;
}
}  // namespace

Group make_group(const Model& model, std::vector<const Constraint*> constraints, std::vector<int> movable,
                 const SolverParams& params) {
  Group g;
  g.model = &model;
  g.params = &params;
  g.constraints = std::move(constraints);
  g.movable = std::move(movable);
  g.stepped = stepped_dofs(model, g.movable);
  for (int k : g.movable) {
    const int bone = model.dofs[static_cast<std::size_t>(k)].bone.value;
    if (g.bones.empty() || g.bones.back() != bone) g.bones.push_back(bone);
  }
  std::sort(g.bones.begin(), g.bones.end());
  g.bones.erase(std::unique(g.bones.begin(), g.bones.end()), g.bones.end());
  for (const Constraint* c : g.constraints) g.rows += rows_of(c->kind);
  return g;
}

Workspace::Workspace(const Group& g)
    : data(*g.model),
      targets(g.constraints.size()),
      point_jacobian(3, g.model->dof_count()),
      full_jacobian(g.rows, g.model->dof_count()),
      jacobian(g.rows, static_cast<Eigen::Index>(g.stepped.size())),
      residual(g.rows) {}

double ik_score(const Group& group, Workspace& w, const Posture& posture) {
  return assemble(group, w, posture, false);
}

Refined refine(const Group& g, Workspace& w, Posture q, const Posture& anchor, const SolverParams& p) {
  Refined out;
  double score = assemble(g, w, q, true);
  double error = w.residual.squaredNorm();
  double lambda = p.damping;
  // The pull towards the anchor is only approximately in the null space (the
  // damping, the non-linearity): it is dropped at the first step it spoils,
  // so that it never keeps a candidate from converging.
  double continuity = p.method == Method::damped_least_squares ? p.continuity_pull : 0.0;
  int it = 0;
  // One descent phase, up to `limit` iterations in all; `until_met` also
  // stops it when every constraint is within its tolerance.
  auto descend = [&](int limit, bool until_met) {
  int stalled = 0;
  for (; it < limit && score < p.acceptance && !(until_met && w.all_met) && !g.stepped.empty(); ++it) {
    const Eigen::VectorXd dq = p.method == Method::damped_least_squares ? dls_step(g, w, q, anchor, lambda, continuity, p)
                                                                        : jt_step(w, p);
    Posture next = apply_step(g, q, dq, p);
    const double next_score = assemble(g, w, next, true);
    const double next_error = w.residual.squaredNorm();
    if (next_error < error) {
      if ((error - next_error) < 1e-3 * error) {
        // Barely better: the pull fights convergence; without it, a stall.
        if (continuity > 0) {
          continuity = 0;
        } else if ((error - next_error) < 1e-12 * (1 + error)) {
          ++stalled;
        }
      } else {
        stalled = 0;
      }
      q = std::move(next);
      score = next_score;
      error = next_error;
      lambda = std::max(lambda * 0.5, 1e-6);
    } else {
      // A worse posture: keep the old one, damp harder (LM) or shorten (JT).
      assemble(g, w, q, true);
      if (continuity > 0) {
        continuity = 0;
      } else {
        lambda = std::max(lambda * 4, 1e-3);
        ++stalled;
      }
      if (p.method == Method::jacobian_transpose) {
        const Eigen::VectorXd half = 0.25 * jt_step(w, p);
        Posture shorter = apply_step(g, q, half, p);
        const double s2 = assemble(g, w, shorter, true);
        if (w.residual.squaredNorm() < error) {
          q = std::move(shorter);
          score = s2;
          error = w.residual.squaredNorm();
          stalled = 0;
        } else {
          assemble(g, w, q, true);
        }
      }
    }
    if (stalled >= 4 || lambda > 1e4) {
      ++it;
      break;
    }
  }
  };
  // Phase 1: exact convergence (a feasible problem ends at the acceptance
  // score, as a round trip from the kinematics of a known posture must).
  w.band = false;
  descend(p.max_iterations, false);
  // Phase 2, only when phase 1 ended short with a constraint unmet: the
  // orientations' dead band (assemble), so that they give way within their
  // tolerance where a Place and an orientation cannot both be exact.
  assemble(g, w, q, false);
  if (score < p.acceptance && !w.all_met && orient_slack(p) > 0 && !g.stepped.empty()) {
    w.band = true;
    score = assemble(g, w, q, true);
    error = w.residual.squaredNorm();
    lambda = p.damping;
    continuity = 0;
    descend(it + std::max(1, p.max_iterations / 2), true);
    w.band = false;
  }
  out.posture = std::move(q);
  out.ik_score = score;
  out.iterations = it;
  assemble(g, w, out.posture, false);
  out.accepted = score >= p.acceptance || w.all_met;
  return out;
}

}  // namespace zebc::solver
