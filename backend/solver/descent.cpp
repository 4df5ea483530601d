#include "backend/solver/descent.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <Eigen/Cholesky>

#include "backend/dependencies/joint_dependencies.h"
#include "backend/kinematics/forward_kinematics.h"
#include "backend/kinematics/jacobians.h"
#include "backend/solver/dependency_jacobian.h"

namespace zebc::solver {
namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

int rows_of(ConstraintKind k) { return k == ConstraintKind::OrientPerp ? 1 : 3; }

// The chord (|target - vector| for unit vectors) of half the OrientAlong
// tolerance: the dead band of an orientation's residual.
double orient_slack(const SolverParams& p) {
  return 2 * std::sin(0.25 * p.along_tolerance_deg * kRadPerDeg);
}

// The Jacobian of a site, bone-vector or differentiable expression target
// in the group's movable columns (w.compact); null for a fixed target or an
// expression without a Jacobian (held fixed within an iteration).
const Eigen::Matrix3Xd* target_jacobian(const Group& g, Workspace& w, const Target& t) {
  const Model& m = *g.model;
  if (t.source == Target::Source::site) {
    kinematics::site_jacobian(m, w.data, t.site, g.column_of, w.compact);
    return &w.compact;
  }
  if (t.source == Target::Source::bone_vector) {
    kinematics::bone_vector_jacobian(m, w.data, t.bone, t.local, g.column_of, w.compact);
    return &w.compact;
  }
  if (t.source == Target::Source::expression && t.jacobian) {
    // An expression's, over the model's columns (exact in the movable ones).
    t.jacobian(m, w.data, g.movable_columns, w.point_jacobian);
    for (std::size_t c = 0; c < g.movable.size(); ++c) {
      w.compact.col(static_cast<Eigen::Index>(c)) = w.point_jacobian.col(g.movable[c].index);
    }
    return &w.compact;
  }
  return nullptr;
}

// The scale of an OrientAlong's rows: a dead band of half the tolerance
// (w.band), so that an orientation that close to its target no longer
// pulls, and where a Place and an orientation cannot both be exact (a joint
// on its limit) the orientation gives way first, within its tolerance, and
// the Place is met. The rows are s e, s = max(0, |e| - slack) / |e|.
double band_scale(const Group& g, const Workspace& w, double len) {
  const double band = w.band ? orient_slack(*g.params) : 0.0;
  return band <= 0 ? 1.0 : (len > band ? (len - band) / len : 0.0);
}

// The direction an orientation's target gives (zero for a zero target).
Eigen::Vector3d unit_or_zero(const Eigen::Vector3d& t) {
  const double n = t.norm();
  return n > 0 ? Eigen::Vector3d(t / n) : Eigen::Vector3d::Zero();
}

// The reduced Jacobian at the posture in w.data, whose targets the last
// residual pass left in w.targets (live targets are held there within an
// iteration).
void assemble_jacobian(const Group& g, Workspace& w, const Posture& q) {
  const Model& m = *g.model;
  w.normal_kept = false;
  int row = 0;
  // Every constraint assigns its rows of w.full_jacobian whole: no zeroing.
  for (std::size_t i = 0; i < g.constraints.size(); ++i) {
    const Constraint& c = *g.constraints[i];
    if (c.kind == ConstraintKind::Place) {
      kinematics::site_jacobian(m, w.data, c.subject.site, g.column_of, w.compact);
      w.full_jacobian.middleRows<3>(row) = w.compact;
      if (const Eigen::Matrix3Xd* t = target_jacobian(g, w, c.target)) w.full_jacobian.middleRows<3>(row) -= *t;
      w.full_jacobian.middleRows<3>(row) *= g.params->place_weight;
    } else {
      const Eigen::Vector3d v = kinematics::bone_vector(w.data, c.subject.bone, c.subject.local);
      const Eigen::Vector3d dir = unit_or_zero(w.targets[i]);
      kinematics::bone_vector_jacobian(m, w.data, c.subject.bone, c.subject.local, g.column_of, w.compact);
      if (c.kind == ConstraintKind::OrientAlong) {
        // The exact derivative of the banded rows (the radial part at full weight).
        const Eigen::Vector3d e = dir - v;
        const double len = e.norm();
        const double scale = band_scale(g, w, len);
        w.full_jacobian.middleRows<3>(row) = w.compact;
        if (const Eigen::Matrix3Xd* t = target_jacobian(g, w, c.target)) w.full_jacobian.middleRows<3>(row) -= *t;
        if (scale < 1) {
          auto rows = w.full_jacobian.middleRows<3>(row);
          if (scale <= 0 || len <= 0) {
            rows.setZero();
          } else {
            const Eigen::Vector3d u = e / len;
            w.radial.noalias() = u.transpose() * rows;
            rows *= scale;
            rows += (1 - scale) * u * w.radial;
          }
        }
      } else {
        w.full_jacobian.row(row) = dir.transpose() * w.compact;
        if (const Eigen::Matrix3Xd* t = target_jacobian(g, w, c.target)) w.full_jacobian.row(row) += v.transpose() * *t;
      }
    }
    row += rows_of(c.kind);
  }
  // Only the distributions of the group's DOFs: the other columns are
  // never read.
  if (!g.distributions.empty()) apply_distribution_chain_rule(m, q, w.full_jacobian, &g.distributions, &g.column_of);
  for (std::size_t k = 0; k < g.stepped.size(); ++k) {
    // Per degree in the model; per radian here, so the damping is unit-free.
    w.jacobian.col(static_cast<Eigen::Index>(k)) =
        w.full_jacobian.col(g.column_of[g.stepped[k]]) * (kDegPerRad * column_scale(g, k));
  }
}

}  // namespace

double assemble(const Group& g, Workspace& w, const Posture& q, bool with_jacobian, bool with_fk) {
  const Model& m = *g.model;
  if (with_fk) kinematics::forward_kinematics(m, w.data, q, w.fk_bones);
  w.normal_kept = false;  // a new residual (and maybe Jacobian)
  double score = 1;
  int row = 0;
  w.all_met = true;
  for (std::size_t i = 0; i < g.constraints.size(); ++i) {
    const Constraint& c = *g.constraints[i];
    const Eigen::Vector3d t = c.target.evaluate(m, w.data);
    w.targets[i] = t;
    const ConstraintValue value = evaluate(m, w.data, c, t);
    score *= value.score;
    w.all_met = w.all_met && within_tolerance(*g.params, c.kind,
                                              c.kind == ConstraintKind::Place ? value.residual * m.unit_cm : value.residual);
    if (c.kind == ConstraintKind::Place) {
      w.residual.segment<3>(row) = g.params->place_weight * (t - kinematics::site_position(m, w.data, c.subject.site));
    } else {
      const Eigen::Vector3d v = kinematics::bone_vector(w.data, c.subject.bone, c.subject.local);
      const Eigen::Vector3d dir = unit_or_zero(t);
      if (c.kind == ConstraintKind::OrientAlong) {
        const Eigen::Vector3d e = dir - v;
        w.residual.segment<3>(row) = band_scale(g, w, e.norm()) * e;
      } else {
        w.residual[row] = -v.dot(dir);
      }
    }
    row += rows_of(c.kind);
  }
  if (with_jacobian) assemble_jacobian(g, w, q);
  return score;
}

Posture apply_step(const Group& g, const Posture& q, const Eigen::VectorXd& dq, const SolverParams& p) {
  double largest = 0;
  for (std::size_t k = 0; k < g.stepped.size(); ++k) {
    largest = std::max(largest, std::abs(dq[static_cast<Eigen::Index>(k)] * column_scale(g, k)) * kDegPerRad);
  }
  const double scale = largest > p.max_step_deg ? p.max_step_deg / largest : 1.0;
  Posture next = q;
  for (std::size_t k = 0; k < g.stepped.size(); ++k) {
    next[g.stepped[k].index] += scale * dq[static_cast<Eigen::Index>(k)] * column_scale(g, k) * kDegPerRad;
  }
  dependencies::apply_all_dependencies(*g.model, next);
  return next;
}

namespace {

// The lower Cholesky factor of a symmetric positive definite matrix, in
// place (the strict upper triangle is left as it was); false if a pivot is
// not positive. Right-looking: each column, once final, updates the
// columns after it by contiguous multiply-adds (at 10-50 DOFs, faster than
// a matrix-vector product per column).
bool cholesky_in_place(Eigen::MatrixXd& a) {
  const Eigen::Index n = a.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    const double d = a(j, j);
    if (!(d > 0) || !std::isfinite(d)) return false;
    const double root = std::sqrt(d);
    a(j, j) = root;
    const Eigen::Index below = n - j - 1;
    if (below <= 0) continue;
    a.col(j).tail(below) /= root;
    for (Eigen::Index k = j + 1; k < n; ++k) {
      const double l = a(k, j);
      if (l != 0) a.col(k).segment(k, n - k) -= l * a.col(j).segment(k, n - k);
    }
  }
  return true;
}

// J^T J column pair by column pair, each dot product over the rows where
// both columns can be non-zero (a DOF moves only the constraints on its
// chain: a hand's rows do not read the other arm). At 20-50 columns
// Eigen's blocked rank update spent more on packing than on products.
// J^T J and J^T r depend on the Jacobian and the residual only: after a
// rejected trial (same posture, harder damping) they are those of the
// last call, kept in w.jtj and w.jtr_kept.
void build_normal_equations(Workspace& w, Eigen::Index n) {
  if (w.normal_kept) return;
  const Eigen::MatrixXd& j = w.jacobian;
  const Eigen::Index rows = j.rows();
  for (Eigen::Index a = 0; a < n; ++a) {
    Eigen::Index first = 0, last = rows;
    while (first < last && j(first, a) == 0) ++first;
    while (last > first && j(last - 1, a) == 0) --last;
    w.column_rows.col(a) << first, last;
  }
  for (Eigen::Index a = 0; a < n; ++a) {
    const Eigen::Index fa = w.column_rows(0, a), la = w.column_rows(1, a);
    for (Eigen::Index b = 0; b <= a; ++b) {
      const Eigen::Index fb = w.column_rows(0, b), lb = w.column_rows(1, b);
      const Eigen::Index f = std::max(fa, fb), l = std::min(la, lb);
      const double v = l > f ? j.col(a).segment(f, l - f).dot(j.col(b).segment(f, l - f)) : 0.0;
      w.jtj(a, b) = v;
      w.jtj(b, a) = v;
    }
  }
  for (Eigen::Index a = 0; a < n; ++a) {
    const Eigen::Index f = w.column_rows(0, a), l = w.column_rows(1, a);
    w.jtr_kept[a] = l > f ? j.col(a).segment(f, l - f).dot(w.residual.segment(f, l - f)) : 0.0;
  }
  w.normal_kept = true;
}

// (normal + l^2 I) factored in w.factor: Cholesky, unblocked (at 20-60
// DOFs Eigen's blocked LLT and its LDLT spent about ten times the n^3/6
// multiply-adds); the damping makes the system positive definite, and LDLT
// takes over where rounding says not.
class DampedFactor {
 public:
  DampedFactor(Workspace& w, const Eigen::MatrixXd& normal, double lambda) : a_(w.factor) {
    a_ = normal;
    a_.diagonal().array() += lambda * lambda;
    if (cholesky_in_place(a_)) return;
    a_ = normal;
    a_.diagonal().array() += lambda * lambda;
    ldlt_.emplace(a_);
  }
  void solve_in_place(Eigen::VectorXd& b) const {
    if (ldlt_) {
      b = ldlt_->solve(b);
      return;
    }
    a_.triangularView<Eigen::Lower>().solveInPlace(b);
    a_.triangularView<Eigen::Lower>().transpose().solveInPlace(b);
  }

 private:
  Eigen::MatrixXd& a_;
  std::optional<Eigen::LDLT<Eigen::MatrixXd>> ldlt_;
};

// Pull towards the anchor in the null space of the constraints:
// z - J^T (J J^T + l^2 I)^-1 J z = z - (J^T J + l^2 I)^-1 J^T J z.
void add_continuity_pull(const Group& g, Workspace& w, const Posture& q, const Posture& anchor, double continuity,
                         const Eigen::MatrixXd& normal, const DampedFactor& factor) {
  const auto n = static_cast<Eigen::Index>(g.stepped.size());
  Eigen::VectorXd& z = w.pull;
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::uint32_t dof = g.stepped[static_cast<std::size_t>(k)].index;
    z[k] = w.locked[k] ? 0.0
                       : continuity * (anchor[dof] - q[dof]) * kRadPerDeg / column_scale(g, static_cast<std::size_t>(k));
  }
  Eigen::VectorXd& nz = w.pull_image;
  nz.noalias() = normal * z;
  factor.solve_in_place(nz);
  w.dq += z - nz;
}

// Locks every DOF the step w.dq takes past a limit at the limit: its move
// goes to the residual side and its row and column out of `normal`. True
// when one was locked (the step is then solved again).
bool lock_at_limits(const Group& g, Workspace& w, const Posture& q, Eigen::MatrixXd& normal) {
  const auto n = static_cast<Eigen::Index>(g.stepped.size());
  bool more = false;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (w.locked[k]) continue;
    const skeleton::DofId dof = g.stepped[static_cast<std::size_t>(k)];
    const dependencies::DofBounds b = dependencies::dof_bounds(*g.model, q, dof);
    const double s = column_scale(g, static_cast<std::size_t>(k));
    const double target = q[dof.index] + w.dq[k] * s * kDegPerRad;
    if (target > b.max || target < b.min) {
      w.locked[k] = 1;
      w.locked_move[k] = (std::clamp(target, b.min, b.max) - q[dof.index]) * kRadPerDeg / s;
      w.jtr -= w.jtj.col(k) * w.locked_move[k];
      normal.row(k).setZero();
      normal.col(k).setZero();
      w.jtr[k] = 0;
      more = true;
    }
  }
  return more;
}

// Damped least squares with the DOFs that would leave their range locked on
// the bound (their share of the residual moved to the others).
//
// dq = J^T (J J^T + l^2 I)^-1 r = (J^T J + l^2 I)^-1 J^T r: the same step,
// solved in the DOFs' space (n x n) rather than the residual rows' (m x m).
// A group of 20-30 constraints has 60-90 rows for 20-40 stepped DOFs, and the
// m x m product and factorisation were three quarters of the solving time.
// Locking DOF k moves its share to the residual (J^T r -= (J^T J) e_k
// move_k) and takes its row and column out of the system.
// The step into w.dq.
void dls_step(const Group& g, Workspace& w, const Posture& q, const Posture& anchor, double lambda,
              double continuity, const SolverParams& p) {
  // Every matrix lives in the workspace, sized once per group: an
  // iteration allocates nothing (the LDLT fallback aside).
  const auto n = static_cast<Eigen::Index>(g.stepped.size());
  build_normal_equations(w, n);
  Eigen::MatrixXd& normal = w.normal;
  normal = w.jtj;  // w.jtj stays as before locking: the locked moves' effect on the others
  w.jtr = w.jtr_kept;
  w.locked_move.setZero();
  w.locked.setZero();
  for (int pass = 0; pass < 4; ++pass) {
    const DampedFactor factor(w, normal, lambda);
    w.dq = w.jtr;
    factor.solve_in_place(w.dq);
    if (continuity > 0) add_continuity_pull(g, w, q, anchor, continuity, normal, factor);
    w.dq *= p.step;
    if (!lock_at_limits(g, w, q, normal)) break;
  }
  for (Eigen::Index k = 0; k < n; ++k) {
    if (w.locked[k]) w.dq[k] = w.locked_move[k];
  }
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
// The part of the workspace a rejected trial overwrites (the residual and
// whether every constraint was met); the Jacobian is left as it was.
struct Trial {
  bool all_met = false;
  bool normal_kept = false;
};
Trial save_trial(Workspace& w) {
  w.saved_residual = w.residual;
  return Trial{w.all_met, w.normal_kept};
}
void restore_trial(Workspace& w, const Trial& t) {
  w.residual.swap(w.saved_residual);
  w.all_met = t.all_met;
  w.normal_kept = t.normal_kept;  // the same Jacobian and residual again
}
}  // namespace

Group make_group(const Model& model, std::vector<const Constraint*> constraints, DofList movable,
                 const SolverParams& params) {
  Group g;
  g.model = &model;
  g.params = &params;
  g.constraints = std::move(constraints);
  g.movable = std::move(movable);
  g.stepped = stepped_dofs(model, g.movable);
  g.distributions = distributions_moving(model, g.movable);
  g.column_of.assign(model.dofs.size(), -1);
  for (std::size_t c = 0; c < g.movable.size(); ++c) g.column_of[g.movable[c]] = static_cast<int>(c);
  for (skeleton::DofId k : g.movable) {
    g.movable_columns.push_back(static_cast<int>(k.index));
    const skeleton::BoneId bone = model.dofs[k].bone;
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
      point_jacobian(Eigen::Matrix3Xd::Zero(3, g.model->dof_count())),
      compact(3, static_cast<Eigen::Index>(g.movable.size())),
      full_jacobian(g.rows, static_cast<Eigen::Index>(g.movable.size())),
      radial(static_cast<Eigen::Index>(g.movable.size())),
      jacobian(g.rows, static_cast<Eigen::Index>(g.stepped.size())),
      residual(g.rows),
      normal(static_cast<Eigen::Index>(g.stepped.size()), static_cast<Eigen::Index>(g.stepped.size())),
      jtj(normal.rows(), normal.cols()),
      factor(normal.rows(), normal.cols()),
      jtr(normal.rows()),
      dq(normal.rows()),
      locked_move(normal.rows()),
      pull(normal.rows()),
      pull_image(normal.rows()),
      jtr_kept(normal.rows()),
      locked(Eigen::Array<char, Eigen::Dynamic, 1>::Zero(normal.rows())),
      column_rows(2, normal.rows()) {}

void add_bone_chain(const Model& model, skeleton::BoneId bone, skeleton::PerBone<char>& bones) {
  // A marked bone's ancestors are marked already: every mark comes from here.
  for (skeleton::BoneId b = bone; b.valid() && !bones[b]; b = model.parent(b)) bones[b] = 1;
}

void add_bones_read(const Model& model, const Constraint& c, skeleton::PerBone<char>& bones) {
  add_bone_chain(model, c.subject.bone, bones);
  for (skeleton::BoneId b : c.target.reads) add_bone_chain(model, b, bones);
}

double ik_score(const Group& group, Workspace& w, const Posture& posture) {
  return assemble(group, w, posture, false);
}

Refinement::Refinement(const Group& g, Workspace& w, Posture start, const Posture& anchor, const SolverParams& p)
    : g_(g), w_(w), anchor_(anchor), p_(p), q_(std::move(start)) {
  score_ = assemble(g_, w_, q_, true);
  error_ = w_.residual.squaredNorm();
  lambda_ = p_.damping;
  // The pull towards the anchor is only approximately in the null space (the
  // damping, the non-linearity): it is dropped at the first step it spoils,
  // so that it never keeps a candidate from converging.
  continuity_ = p_.method == Method::damped_least_squares ? p_.continuity_pull : 0.0;
  // Phase 1: exact convergence (a feasible problem ends at the acceptance
  // score, as a round trip from the kinematics of a known posture must).
  w_.band = false;
  phase_ = Phase::exact;
  limit_ = p_.max_iterations;
  checkpoint_score_ = score_;
}

bool Refinement::phase_goes_on() const {
  return it_ < limit_ && score_ < p_.acceptance && !(phase_ == Phase::banded && w_.all_met) && !g_.stepped.empty();
}

void Refinement::end_phase() {
  if (phase_ == Phase::exact) {
    // Phase 2, only when phase 1 ended short with a constraint unmet: the
    // orientations' dead band (assemble), so that they give way within their
    // tolerance where a Place and an orientation cannot both be exact.
    assemble(g_, w_, q_, false);
    if (score_ < p_.acceptance && !w_.all_met && orient_slack(p_) > 0 && !g_.stepped.empty()) {
      w_.band = true;
      score_ = assemble(g_, w_, q_, true);
      error_ = w_.residual.squaredNorm();
      lambda_ = p_.damping;
      continuity_ = 0;
      stalled_ = 0;
      limit_ = it_ + std::max(1, p_.max_iterations / 2);
      phase_ = Phase::banded;
      checkpoint_it_ = it_;
      checkpoint_score_ = score_;
      return;
    }
  }
  w_.band = false;
  phase_ = Phase::done;
  assemble(g_, w_, q_, false);
  accepted_ = score_ >= p_.acceptance || w_.all_met;
}

// A better posture kept: its Jacobian computed, the damping halved.
void Refinement::keep(Posture next, double next_score, double next_error) {
  assemble_jacobian(g_, w_, next);
  if ((error_ - next_error) < 1e-3 * error_) {
    // Barely better: the pull fights convergence; without it, a stall.
    if (continuity_ > 0) {
      continuity_ = 0;
    } else if ((error_ - next_error) < 1e-12 * (1 + error_)) {
      ++stalled_;
    }
  } else {
    stalled_ = 0;
  }
  q_ = std::move(next);
  score_ = next_score;
  error_ = next_error;
  lambda_ = std::max(lambda_ * 0.5, 1e-6);
}

// A worse posture (its trial already taken back): keep the old one, damp
// harder (LM) or shorten (JT).
void Refinement::reject() {
  if (continuity_ > 0) {
    continuity_ = 0;
  } else {
    lambda_ = std::max(lambda_ * 4, 1e-3);
    ++stalled_;
  }
  if (p_.method != Method::jacobian_transpose) return;
  const Eigen::VectorXd half = 0.25 * jt_step(w_, p_);
  Posture shorter = apply_step(g_, q_, half, p_);
  const Trial before = save_trial(w_);
  const double s2 = assemble(g_, w_, shorter, false);
  if (w_.residual.squaredNorm() < error_) {
    assemble_jacobian(g_, w_, shorter);
    q_ = std::move(shorter);
    score_ = s2;
    error_ = w_.residual.squaredNorm();
    stalled_ = 0;
  } else {
    restore_trial(w_, before);
  }
}

// A slow creep is a stall too: the IK score gained less than kCreep
// (relative) over the last kCreepWindow iterations, or fell (the dead
// band's phase trades score for its banded residual). Measured: the same
// constraints met, fewer iterations spent on candidates that never converge.
bool Refinement::creeping() {
  if (it_ - checkpoint_it_ < kCreepWindow) return false;
  const bool creeping = score_ > 0 && checkpoint_score_ > 0 && std::log(score_ / checkpoint_score_) < kCreep;
  checkpoint_it_ = it_;
  checkpoint_score_ = score_;
  return creeping;
}

// One descent iteration; false when the phase must end (a stall).
bool Refinement::iterate() {
  if (p_.method == Method::damped_least_squares) {
    dls_step(g_, w_, q_, anchor_, lambda_, continuity_, p_);
  } else {
    w_.dq = jt_step(w_, p_);
  }
  Posture next = apply_step(g_, q_, w_.dq, p_);
  // A trial is judged on its residual alone; its Jacobian is computed only
  // once it is kept, and a rejected trial restores q's residual (the
  // Jacobian in w is still q's).
  const Trial kept = save_trial(w_);
  const double next_score = assemble(g_, w_, next, false);
  const double next_error = w_.residual.squaredNorm();
  if (next_error < error_) {
    keep(std::move(next), next_score, next_error);
  } else {
    restore_trial(w_, kept);
    reject();
  }
  ++it_;
  if (creeping()) return false;
  return stalled_ < 4 && lambda_ <= 1e4;
}

bool Refinement::run(int budget) {
  for (int spent = 0; phase_ != Phase::done && spent < budget;) {
    if (!phase_goes_on()) {
      end_phase();
      continue;
    }
    ++spent;
    if (!iterate()) end_phase();
  }
  // A phase that ends exactly on the budget is closed now, so that a
  // finished refinement reads as finished.
  while (phase_ != Phase::done && !phase_goes_on()) end_phase();
  return phase_ == Phase::done;
}

void Refinement::stop() {
  if (phase_ == Phase::done) return;
  phase_ = Phase::banded;  // ends for good
  end_phase();
}

Refined Refinement::result() const {
  return Refined{q_, score_, it_, accepted_};
}

}  // namespace zebc::solver
