#include "frontend/sigml/direction.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

namespace zebc::sigml {
namespace {

std::optional<Vec> letter_vector(char c) {
  switch (c) {
    case 'u': return Vec{0, 1, 0};
    case 'd': return Vec{0, -1, 0};
    case 'o': return Vec{0, 0, 1};
    case 'i': return Vec{0, 0, -1};
    case 'l': return Vec{1, 0, 0};
    case 'r': return Vec{-1, 0, 0};
    default: return std::nullopt;
  }
}

// One axis word with its whole-number weight, "" when the component is 0.
std::string axis_term(double c, const char* positive, const char* negative) {
  const long k = std::lround(std::fabs(c));
  if (k == 0) return "";
  const char* word = c > 0 ? positive : negative;
  return k == 1 ? std::string(word) : fmt::format("<{} | {}>", word, k);
}

}  // namespace

double Vec::norm() const { return std::sqrt(dot(*this)); }

Vec Vec::unit() const {
  const double n = norm();
  return n > 0 ? *this * (1 / n) : *this;
}

ParsedDirection parse_direction(std::string_view letters) {
  if (letters.empty()) return {std::nullopt, DirectionError::Empty};
  Vec sum;
  bool seen[6] = {};
  const std::string_view order = "udoilr";
  for (char c : letters) {
    auto v = letter_vector(c);
    if (!v) return {std::nullopt, DirectionError::UnknownLetter};
    seen[order.find(c)] = true;
    sum = sum + *v;
  }
  for (int axis = 0; axis < 3; ++axis)
    if (seen[2 * axis] && seen[2 * axis + 1]) return {std::nullopt, DirectionError::Opposed};
  return {sum, std::nullopt};
}

std::string number_text(double v) {
  std::string s = fmt::format("{:.2f}", std::fabs(v) < 0.005 ? 0.0 : v);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

std::string direction_text(Vec v) {
  // Scaled so that its largest component is 1: "DOWN + FWD", not <0, -0.5, 0.5>.
  const double largest = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  if (largest > 0) v = v * (1 / largest);
  const bool whole = std::fabs(v.x - std::round(v.x)) < 1e-6 && std::fabs(v.y - std::round(v.y)) < 1e-6 &&
                     std::fabs(v.z - std::round(v.z)) < 1e-6;
  if (!whole) {
    const Vec u = v.unit();
    return fmt::format("<{}, {}, {}>", number_text(u.x), number_text(u.y), number_text(u.z));
  }
  std::vector<std::string> terms;
  for (const std::string& t : {axis_term(v.y, "UP", "DOWN"), axis_term(v.z, "FWD", "BWD"),
                               axis_term(v.x, "LEFT", "RIGHT")})
    if (!t.empty()) terms.push_back(t);
  return fmt::format("{}", fmt::join(terms, " + "));
}

}  // namespace zebc::sigml
