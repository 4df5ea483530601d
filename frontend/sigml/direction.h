// HamNoSys directions (docs/sigml.md, "Directions"): the six letters u d o i
// l r (up, down, out = away from the body, in, the signer's left and right)
// and their combinations, read as the sum of one unit vector per letter
// ("uol" is up, out and left at once; "uuo" leans twice as far up as out).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace zebc::sigml {

// A vector in Zebedee's signer frame: +x the signer's left, +y up, +z forward.
struct Vec {
  double x = 0, y = 0, z = 0;
  Vec operator+(Vec o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec operator-(Vec o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec operator*(double k) const { return {x * k, y * k, z * k}; }
  double dot(Vec o) const { return x * o.x + y * o.y + z * o.z; }
  Vec cross(Vec o) const { return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x}; }
  double norm() const;
  Vec unit() const;
  // The same direction seen in a mirror through the body's midline.
  Vec mirrored() const { return {-x, y, z}; }
  bool zero() const { return norm() < 1e-9; }
};

// Why a direction string was refused.
enum class DirectionError { Empty, UnknownLetter, Opposed };

struct ParsedDirection {
  std::optional<Vec> vec;  // not normalised: one unit per letter
  std::optional<DirectionError> error;
};

ParsedDirection parse_direction(std::string_view letters);

// The direction as Zebedee writes it: "UP + LEFT" (scaled first so that its
// largest component is 1), or a literal `<x, y, z>` when it is then no sum
// of whole axis words.
std::string direction_text(Vec v);

// A length as Zebedee writes it: at most 2 decimals, no trailing zeros.
std::string number_text(double v);

}  // namespace zebc::sigml
