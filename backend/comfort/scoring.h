// Scoring the comfort of a posture (docs/anatomy.md section 5): per DOF
// c_i = p_i(angle) / max p_i in [0, 1]; the posture's comfort is the
// geometric mean exp(mean(log c_i)); the thesis' raw product prod(c_i) is
// reported beside it. Everything comes from tables of log(max(c, floor))
// built once, so a posture costs one interpolated lookup per DOF and one
// exp: no kernel sums at solve time.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "backend/comfort/comfort_model.h"

namespace zebc::comfort {

struct PostureComfort {
  double geometric_mean = 1.0;  // exp(mean(log c_i)), in (0, 1]; 1 with no DOF
  double raw_product = 1.0;     // prod(c_i), the thesis' score; shrinks with the DOF count
  double log_sum = 0.0;         // sum(log c_i)
  std::size_t dofs = 0;         // DOFs that were scored
};

// One DOF's table: log comfort at the bin centres, linearly interpolated,
// clamped to the ends (where the density is ~0, i.e. the floor).
class ComfortTable {
 public:
  explicit ComfortTable(const DofDensity& d);
  double log_comfort(double angle_deg) const;
  double comfort(double angle_deg) const;

 private:
  double first_centre_ = 0;
  double inv_step_ = 1;
  std::vector<double> log_c_;
};

class ComfortScorer {
 public:
  // Binds the model to a posture layout: angles[i] is the value of DOF
  // `layout[i]`. A DOF the model does not know (a hand, the neck) is not
  // scored; `scored(i)` says which are.
  ComfortScorer(const ComfortModel& model, std::span<const std::string> layout);

  std::size_t size() const { return slots_.size(); }
  bool scored(std::size_t i) const { return slots_[i].has_value(); }
  std::size_t scored_count() const { return scored_count_; }

  // c_i of slot i at `angle_deg`; 1 for a slot that is not scored.
  double dof_comfort(std::size_t i, double angle_deg) const;

  // angles_deg.size() must equal size().
  PostureComfort score(std::span<const double> angles_deg) const;

 private:
  std::vector<ComfortTable> tables_;
  std::vector<std::optional<std::size_t>> slots_;  // layout slot -> table
  std::size_t scored_count_ = 0;
};

}  // namespace zebc::comfort
