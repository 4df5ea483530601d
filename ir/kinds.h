// The two small vocabularies every stage shares, defined once: which side
// of the body a site or bone is on, and what a constraint asks. The IR
// (ir.h), the skeleton model (backend/skeleton/ids.h) and the solver
// (backend/solver/problem.h) use these very types.
#pragma once

#include <cstdint>
#include <string_view>

namespace zebc::ir {

// None: on the midline, or an unsided site or bone.
enum class Side : std::uint8_t { None, Left, Right };

// How a side is spelled: as the language writes it (`l`, `r`, or nothing),
// and as the JSON outputs name it.
constexpr std::string_view side_letter(Side s) { return s == Side::Left ? "l" : s == Side::Right ? "r" : ""; }
constexpr std::string_view side_word(Side s) {
  return s == Side::Left ? "left" : s == Side::Right ? "right" : "none";
}

// Place: a site at a point. OrientAlong / OrientPerp: a bone vector along,
// or perpendicular to, a direction.
enum class ConstraintKind : std::uint8_t { Place, OrientAlong, OrientPerp };

}  // namespace zebc::ir
