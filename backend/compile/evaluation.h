// What the thesis' evaluation (docs/anatomy.md section 6) measures with, shared
// by `zebc eval` and the solver benches (bench/quality_bench, solve_bench):
// the seven signs it solves, and the statistics of a list of scores.
#pragma once

#include <string>
#include <vector>

namespace zebc::compile {

// The seven signs of the thesis' evaluation, as examples/NAME.zbd names them.
const std::vector<std::string>& thesis_evaluation_signs();

// The q-quantile (0 <= q <= 1) of `values`, interpolated linearly between
// ranks (q = 0 the minimum, 1 the maximum); 0 for no values.
double quantile(std::vector<double> values, double q);

// The share of `values` at least `threshold` (0 for no values).
double share_at_least(const std::vector<double>& values, double threshold);

}  // namespace zebc::compile
