// A typed index into one of the flat arrays the AST and the IR are made of
// (docs/architecture.md, "Conventions"): a small value, never a pointer,
// and a type per array, so that an expression's index cannot address a
// statement. Default-constructed it is none, which is never a valid index
// (0 would be: the first element).
#pragma once

#include <compare>
#include <cstdint>
#include <functional>

namespace zebc {

template <class Tag>
struct Index {
  static constexpr std::uint32_t kNone = UINT32_MAX;
  std::uint32_t index = kNone;

  constexpr bool valid() const { return index != kNone; }
  friend constexpr bool operator==(Index, Index) = default;
  friend constexpr auto operator<=>(Index, Index) = default;
};

}  // namespace zebc

// Ids key hash maps as they key ordered ones (a pass's memo by ExprId).
template <class Tag>
struct std::hash<zebc::Index<Tag>> {
  std::size_t operator()(zebc::Index<Tag> id) const noexcept { return std::hash<std::uint32_t>{}(id.index); }
};
