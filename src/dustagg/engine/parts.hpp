#pragma once
// Work split into contiguous parts, one per thread of a team, for the engine's loops. Whatever
// each part collects, concatenated in part order, comes out in ascending item order for any number
// of parts: the engine's results do not depend on the thread count because of this.
#include <omp.h>

#include <cstddef>
#include <vector>

namespace dustagg::engine_parts {

// [lo, hi) of part t of nparts over n items: contiguous, in part order, so that whatever each
// part collects, concatenated in part order, is in ascending item order for any number of parts.
inline std::size_t part(std::size_t n, int t, int nparts) {
  return n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nparts);
}

// Appends the lists (*list)(k) of the parts k = first .. nparts-1 to `into`, in part order.
template <class T, class List>
void append_parts(std::vector<T>& into, int first, int nparts, List list) {
  for (int k = first; k < nparts; ++k) {
    const std::vector<T>& more = list(k);
    into.insert(into.end(), more.begin(), more.end());
  }
}

// Runs body(k) for the parts k = 0 .. nparts-1 on a team of up to nparts threads (one part per
// thread when the team is complete; nparts = 1: inline, no parallel region).
template <class F>
void on_parts(int nparts, F&& body) {
  if (nparts <= 1) { body(0); return; }
#pragma omp parallel num_threads(nparts)
  {
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    for (int k = t; k < nparts; k += nt) body(k);
  }
}

}  // namespace dustagg::engine_parts
