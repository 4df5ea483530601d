// A flat array addressed by its own typed index (docs/architecture.md,
// "Conventions"): `bones[bone]` takes a BoneId, never a bare integer, so a
// DOF's id cannot read a bone's table and no call site converts an int to
// std::size_t. `push_back` answers the new element's id; `ids()` enumerates
// the valid ids, in order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <utility>
#include <vector>

#include "frontend/source/index.h"

namespace zebc {

// The ids [first, last) of one kind, in order: every id of a table
// (IndexedVector::ids) or a slice of it (a bone's DOFs).
template <class Tag>
class IndexRange {
 public:
  using Id = Index<Tag>;

  class iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = Id;
    using difference_type = std::ptrdiff_t;
    using pointer = const Id*;
    using reference = Id;

    constexpr iterator() = default;
    constexpr explicit iterator(std::uint32_t at) : at_(at) {}
    constexpr Id operator*() const { return Id{at_}; }
    constexpr iterator& operator++() { ++at_; return *this; }
    constexpr iterator operator++(int) { iterator was = *this; ++at_; return was; }
    friend constexpr bool operator==(iterator, iterator) = default;

   private:
    std::uint32_t at_ = 0;
  };

  constexpr IndexRange() = default;
  constexpr IndexRange(Id first, Id last) : first_(first.index), last_(last.index) {}

  constexpr iterator begin() const { return iterator(first_); }
  constexpr iterator end() const { return iterator(last_); }
  constexpr std::uint32_t size() const { return last_ - first_; }
  constexpr bool empty() const { return first_ == last_; }
  // The i-th id of the range (i < size()).
  constexpr Id operator[](std::uint32_t i) const { return Id{first_ + i}; }
  constexpr bool contains(Id id) const { return id.index >= first_ && id.index < last_; }
  friend constexpr bool operator==(IndexRange, IndexRange) = default;

 private:
  std::uint32_t first_ = 0, last_ = 0;
};

template <class Tag, class T>
class IndexedVector {
  using Items = std::vector<T>;

 public:
  using Id = Index<Tag>;
  using value_type = T;
  using iterator = typename Items::iterator;
  using const_iterator = typename Items::const_iterator;

  IndexedVector() = default;
  explicit IndexedVector(std::size_t count) : items_(count) {}
  IndexedVector(std::size_t count, const T& value) : items_(count, value) {}

  typename Items::reference operator[](Id id) { return items_[id.index]; }
  typename Items::const_reference operator[](Id id) const { return items_[id.index]; }

  std::size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }
  // True for the id of an element; none is never one.
  bool contains(Id id) const { return id.index < items_.size(); }
  IndexRange<Tag> ids() const { return {Id{0}, Id{static_cast<std::uint32_t>(items_.size())}}; }

  Id push_back(T value) {
    items_.push_back(std::move(value));
    return last_id();
  }
  template <class... Args>
  Id emplace_back(Args&&... args) {
    items_.emplace_back(std::forward<Args>(args)...);
    return last_id();
  }
  void assign(std::size_t count, const T& value) { items_.assign(count, value); }
  void reserve(std::size_t count) { items_.reserve(count); }
  void clear() { items_.clear(); }

  iterator begin() { return items_.begin(); }
  iterator end() { return items_.end(); }
  const_iterator begin() const { return items_.begin(); }
  const_iterator end() const { return items_.end(); }
  typename Items::reference back() { return items_.back(); }
  typename Items::const_reference back() const { return items_.back(); }

  // The elements as a plain vector, for what is not addressed by id (sorting, bulk copies).
  const Items& items() const { return items_; }

  friend bool operator==(const IndexedVector&, const IndexedVector&) = default;

 private:
  Id last_id() const { return Id{static_cast<std::uint32_t>(items_.size() - 1)}; }

  Items items_;
};

}  // namespace zebc
