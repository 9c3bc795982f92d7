#pragma once
// Arrays whose pages land where the team first writes them. On a NUMA node the kernel places a
// page on the node of the thread that first writes it; std::vector value-initialises new
// elements on the thread that resizes it, so all of a big array's pages would sit on that one
// thread's node and the other sockets' threads would reach them over the interconnect at every
// step. FirstTouchVector's allocator leaves new elements unwritten (its element types are plain
// data), and fill_on_parts has each part of the team write its own range first: the same parts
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
  // resize() of a vector constructs its new elements with no value: nothing is written.
  template <class U>
  void construct(U*) noexcept {}
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  friend bool operator==(const FirstTouchAllocator&, const FirstTouchAllocator&) { return true; }
};

template <class T>
using FirstTouchVector = std::vector<T, FirstTouchAllocator<T>>;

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
  a.resize(n);  // writes nothing (FirstTouchAllocator)
  T* data = a.data();
  const int nparts = static_cast<int>(bounds.size()) - 1;
  engine_parts::on_parts(nparts, [&](int k) {
    const std::size_t lo = bounds[static_cast<std::size_t>(k)] * width, hi = bounds[static_cast<std::size_t>(k) + 1] * width;
    std::fill(data + lo, data + hi, value);
  });
}

}  // namespace dustagg
