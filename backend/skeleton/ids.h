// Typed indices into the skeleton model's flat arrays. An id is a small value,
// never a pointer: a model can be copied or shared across threads and its ids
// stay valid. `valid()` is false for a default-constructed id ("none").
#pragma once

#include <compare>
#include <cstdint>

#include "ir/kinds.h"

namespace zebc::skeleton {

template <class Tag>
struct Id {
  std::int32_t value = -1;

  constexpr Id() = default;
  constexpr explicit Id(std::int32_t v) : value(v) {}
  constexpr bool valid() const { return value >= 0; }
  constexpr std::size_t index() const { return static_cast<std::size_t>(value); }
  friend constexpr auto operator<=>(Id, Id) = default;
};

using BlockId = Id<struct BlockTag>;  // a block of the hierarchy (terminal or not)
using BoneId = Id<struct BoneTag>;    // a node of the bone tree (one per terminal block)
using DofId = Id<struct DofTag>;      // an entry of the posture vector
using SiteId = Id<struct SiteTag>;    // a body site

// Which side of the body an element belongs to (the language's sides).
using Side = ir::Side;

}  // namespace zebc::skeleton
