#pragma once
// Reductions whose result does not depend on the thread count: fixed blocks summed in parallel,
// then the block sums added in order.
#include <cstddef>
#include <vector>

namespace dustagg {

inline constexpr std::size_t kSumBlock = 2048;
// Loops shorter than this run on one thread: forking a team for a few hundred particles costs
// more than it saves, and on an oversubscribed machine spinning threads stall small runs badly.
inline constexpr std::size_t kParallelMin = 2048;

template <class T, class F>
T deterministic_sum(std::size_t n, F&& term) {
  const std::size_t nblocks = (n + kSumBlock - 1) / kSumBlock;
  std::vector<T> partial(nblocks, T{});
#pragma omp parallel for schedule(static) if (nblocks > 1)
  for (std::size_t b = 0; b < nblocks; ++b) {
    T acc{};
    const std::size_t end = (b + 1) * kSumBlock < n ? (b + 1) * kSumBlock : n;
    for (std::size_t k = b * kSumBlock; k < end; ++k) acc += term(k);
    partial[b] = acc;
  }
  T total{};
  for (const T& p : partial) total += p;
  return total;
}

}  // namespace dustagg
