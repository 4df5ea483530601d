// Local optimisation of one candidate posture (thesis III.3.3): gradient
// descent on the residual vector of every constraint of a group, either the
// Jacobian transpose scaled by the error (Heloir 2008; the step length is
// Buss' optimal one for J^T) or damped least squares with an adaptive damping
// (Levenberg-Marquardt) and joint-limit locking. After every step the joint
// dependencies are re-applied (ranges, dynamic ranges, distributions).
//
// Residual rows: Place, 3 (place_weight x (target - site), thesis units); OrientAlong, 3
// (target - vector, unit vectors: about the angle in radians); OrientPerp, 1
// (-(vector . target)). Columns: the stepped DOFs, per radian. Live targets
// are re-evaluated at every iteration and held fixed within one.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "backend/kinematics/data.h"
#include "backend/solver/params.h"
#include "backend/solver/problem.h"

namespace zebc::solver {

// One independent group of constraints and the DOFs it moves (read-only,
// shared by the threads).
struct Group {
  const Model* model = nullptr;
  std::vector<const Constraint*> constraints;
  DofList movable;  // drawn in exploration, sorted
  DofList stepped;  // moved by a descent step (movable minus dependent DOFs)
  std::vector<int> movable_columns;  // `movable` as the posture's indices (a live target's Jacobian columns)
  std::vector<skeleton::BoneId> bones;  // bones owning a movable DOF (the posture distance)
  std::vector<skeleton::DistributionId> distributions;  // the model's distributions holding a movable DOF
  skeleton::PerDof<int> column_of;  // per model DOF: its column among `movable`, or -1
  int rows = 0;              // residual rows
  // Per stepped DOF, the scale of its Jacobian column (1 when empty): a DOF
  // scaled by s < 1 is stiff, its move costing 1/s^2 as much in the
  // least-squares step (the weighted least-norm solution), so the trunk
  // moves only as far as the arms cannot (SolverParams::natural).
  std::vector<double> scale;
  const SolverParams* params = nullptr;  // the tolerances that make a constraint met
};

Group make_group(const Model& model, std::vector<const Constraint*> constraints, DofList movable,
                 const SolverParams& params);

// The true move (radians) of stepped DOF k for a step component x in the
// group's scaled coordinates (Group::scale).
inline double column_scale(const Group& g, std::size_t k) { return g.scale.empty() ? 1.0 : g.scale[k]; }

// The per-thread scratch space: kinematics and matrices, allocated once.
struct Workspace {
  explicit Workspace(const Group& group);
  kinematics::Data data;
  std::vector<Eigen::Vector3d> targets;
  Eigen::Matrix3Xd point_jacobian;  // 3 x dof_count
  Eigen::Matrix3Xd compact;         // 3 x movable: point_jacobian's group columns
  Eigen::MatrixXd full_jacobian;    // rows x movable
  Eigen::RowVectorXd radial;        // scratch of the dead band's derivative
  Eigen::MatrixXd jacobian;       // rows x stepped
  Eigen::VectorXd residual;
  Eigen::VectorXd saved_residual;  // the kept posture's, while a trial step is judged
  // The damped least squares step's scratch (stepped x stepped, stepped).
  Eigen::MatrixXd normal, jtj, factor;
  Eigen::VectorXd jtr, dq, locked_move, pull, pull_image;
  // J^T J (jtj) and J^T r of the current Jacobian and residual, while
  // normal_kept: a rejected trial's next step reuses them.
  Eigen::VectorXd jtr_kept;
  bool normal_kept = false;
  Eigen::Array<char, Eigen::Dynamic, 1> locked;  // per stepped DOF: held at a limit this step
  // Per Jacobian column, its non-zero rows' span: the first, one past the last.
  Eigen::Matrix<Eigen::Index, 2, Eigen::Dynamic> column_rows;
  // The bones forward kinematics computes (forward_kinematics' `bones`):
  // the group's reads (bones_read); empty, every bone.
  skeleton::PerBone<char> fk_bones;
  bool all_met = false;  // every constraint within its tolerance at the last assembled posture
  bool band = false;     // OrientAlong residuals with their dead band (refine's second phase)
};

// Adds to `bones` (sized bone_count) every bone that `c` reads (its subject's
// and its target's), with their ancestors: what forward kinematics must
// compute for the constraint to be evaluated and differentiated.
void add_bones_read(const Model& model, const Constraint& c, skeleton::PerBone<char>& bones);
// Adds `bone` and its ancestors.
void add_bone_chain(const Model& model, skeleton::BoneId bone, skeleton::PerBone<char>& bones);

// Forward kinematics of `posture` and the IK score (product of the scores);
// sets w.all_met.
double ik_score(const Group& group, Workspace& w, const Posture& posture);

// FK (unless w.data already holds q's), targets, residual and (optionally)
// the reduced Jacobian (w.jacobian: rows x stepped, per radian). Returns the
// IK score; sets w.all_met.
double assemble(const Group& g, Workspace& w, const Posture& q, bool with_jacobian, bool with_fk = true);
// Moves the stepped DOFs by `dq` (radians), the largest change capped at
// p.max_step_deg, and re-applies the dependencies.
Posture apply_step(const Group& g, const Posture& q, const Eigen::VectorXd& dq, const SolverParams& p);

struct Refined {
  Posture posture;
  double ik_score = 0;
  int iterations = 0;
  bool accepted = false;
};

// The refinement of one candidate, resumable: `run` advances it by a budget
// of iterations, so that several candidates can be refined in rounds and the
// hopeless ones dropped between rounds (solve.cpp). Two phases: the exact
// descent to the acceptance score, then, if a constraint is still unmet, a
// descent with the orientations' dead band (descent.cpp). `anchor` is the
// posture continuity pulls towards (DLS only, in the constraints' null space).
// The workspace is the candidate's own for its whole life.
class Refinement {
 public:
  Refinement(const Group& group, Workspace& w, Posture posture, const Posture& anchor, const SolverParams& params);
  // Up to `budget` more iterations; true once the refinement has finished.
  bool run(int budget);
  bool finished() const { return phase_ == Phase::done; }
  // Ends an unfinished refinement where it is (judged as if finished there).
  void stop();
  double ik_score() const { return score_; }
  int iterations() const { return it_; }
  // Valid once finished; before, the posture and score reached so far.
  Refined result() const;

 private:
  enum class Phase : std::uint8_t { exact, banded, done };
  bool phase_goes_on() const;
  void end_phase();
  bool iterate();
  void keep(Posture next, double next_score, double next_error);
  void reject();
  bool creeping();

  const Group& g_;
  Workspace& w_;
  const Posture& anchor_;
  const SolverParams& p_;
  Posture q_;
  double score_ = 0, error_ = 0, lambda_ = 0, continuity_ = 0;
  int it_ = 0, stalled_ = 0, limit_ = 0;
  static constexpr int kCreepWindow = 10;
  static constexpr double kCreep = 1e-3;
  int checkpoint_it_ = 0;
  double checkpoint_score_ = 0;
  Phase phase_ = Phase::exact;
  bool accepted_ = false;
};


}  // namespace zebc::solver
