#pragma once
// Arrays whose pages land where the team first writes them. On a NUMA node the kernel places a
// page on the node of the thread that first writes it; std::vector value-initialises new
// elements on the thread that resizes it, so all of a big array's pages would sit on that one
// thread's node and the other sockets' threads would reach them over the interconnect at every
// step. FirstTouchVector behaves as std::vector everywhere except inside fill_on_parts and
// place_on_parts: there its allocator leaves the new elements unwritten (its element types are
// plain data) and each part of the team writes its own range first, the same parts
// (engine/parts.hpp on_parts, part k on thread k) as the step's loops over those elements.
#include <algorithm>
#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#include "dustagg/engine/parts.hpp"

namespace dustagg {

namespace first_touch_detail {
// Set on the thread that resizes inside fill_on_parts/place_on_parts, and only there: every other
// resize and emplace_back value-initialises, as std::vector's would, so code that relies on new
// elements being zero (or their members' defaults) is unaffected by the array's type.
inline thread_local bool leave_unwritten = false;
struct LeaveUnwritten {
  LeaveUnwritten() { leave_unwritten = true; }
  ~LeaveUnwritten() { leave_unwritten = false; }
  LeaveUnwritten(const LeaveUnwritten&) = delete;
  LeaveUnwritten& operator=(const LeaveUnwritten&) = delete;
};
}  // namespace first_touch_detail

template <class T>
struct FirstTouchAllocator : std::allocator<T> {
  // Plain data only: an element left unwritten by construct() is a valid object of such a type
  // (memory from allocate() holds objects of implicit-lifetime types), its value set by the fill.
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);
  using value_type = T;
  FirstTouchAllocator() = default;
  template <class U>
  FirstTouchAllocator(const FirstTouchAllocator<U>&) noexcept {}
  template <class U>
  struct rebind {
    using other = FirstTouchAllocator<U>;
  };
  // resize() and emplace_back() construct new elements with no value: inside the placing
  // functions nothing is written, elsewhere the element is value-initialised.
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    if (!first_touch_detail::leave_unwritten) ::new (static_cast<void*>(p)) U();
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  friend bool operator==(const FirstTouchAllocator&, const FirstTouchAllocator&) { return true; }
};

template <class T>
using FirstTouchVector = std::vector<T, FirstTouchAllocator<T>>;

namespace first_touch_detail {
// Resizes `a` to n elements without writing any (memory it allocates stays untouched).
template <class T>
void resize_unwritten(FirstTouchVector<T>& a, std::size_t n) {
  const LeaveUnwritten unwritten;
  a.resize(n);
}

// body(lo, hi) for part k's elements [width bounds[k], width bounds[k+1]), on part k's thread.
template <class F>
void on_part_ranges(const std::vector<std::size_t>& bounds, std::size_t width, F&& body) {
  engine_parts::on_parts(static_cast<int>(bounds.size()) - 1, [&](int k) {
    body(bounds[static_cast<std::size_t>(k)] * width, bounds[static_cast<std::size_t>(k) + 1] * width);
  });
}
}  // namespace first_touch_detail

// Makes `a` n elements equal to `value`, part k of the team writing elements
// [width bounds[k], width bounds[k+1]) (bounds: a partition of n / width items, ascending, from 0).
// Memory it allocates (more than `a` holds) is first written by those parts; memory it reuses
// keeps the placement of its first writes.
template <class T>
void fill_on_parts(FirstTouchVector<T>& a, std::size_t n, const std::vector<std::size_t>& bounds, const T& value,
                   std::size_t width = 1) {
  if (n > a.capacity()) {
    FirstTouchVector<T> fresh;
    fresh.reserve(n);
    a.swap(fresh);
  }
  first_touch_detail::resize_unwritten(a, n);
  T* data = a.data();
  first_touch_detail::on_part_ranges(bounds, width, [&](std::size_t lo, std::size_t hi) { std::fill(data + lo, data + hi, value); });
}

// Moves the contents of `a` into memory first written by the parts: part k copies elements
// [width bounds[k], width bounds[k+1]) (bounds as for fill_on_parts, ending at a.size() / width).
// For arrays filled in one thread (a reader, a builder), before the step's parts stream over them.
template <class T>
void place_on_parts(FirstTouchVector<T>& a, const std::vector<std::size_t>& bounds, std::size_t width = 1) {
  FirstTouchVector<T> placed;
  placed.reserve(a.capacity());
  first_touch_detail::resize_unwritten(placed, a.size());
  const T* from = a.data();
  T* to = placed.data();
  first_touch_detail::on_part_ranges(bounds, width, [&](std::size_t lo, std::size_t hi) { std::copy(from + lo, from + hi, to + lo); });
  a.swap(placed);
}

}  // namespace dustagg
