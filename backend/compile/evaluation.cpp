#include "backend/compile/evaluation.h"

#include <algorithm>

namespace zebc::compile {

const std::vector<std::string>& thesis_evaluation_signs() {
  static const std::vector<std::string> names = {"table", "miroir", "appartement", "froid", "arbre", "a_moi", "vingt"};
  return names;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double pos = q * static_cast<double>(values.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < values.size() ? values[i] * (1 - f) + values[i + 1] * f : values[i];
}

double share_at_least(const std::vector<double>& values, double threshold) {
  if (values.empty()) return 0;
  const auto n = std::count_if(values.begin(), values.end(), [&](double v) { return v >= threshold; });
  return static_cast<double>(n) / static_cast<double>(values.size());
}

}  // namespace zebc::compile
