#include "dustagg/engine/neighbor_list.hpp"

#include "dustagg/engine/deterministic_sum.hpp"

#include <algorithm>
#include <cmath>

namespace dustagg {

bool NeighborList::needs_rebuild(const std::vector<Vec3>& x, const Box& box) const {
  if (!valid_ || x.size() != x_ref_.size()) return true;
  double max2 = 0;
  const std::size_t n = x.size();
#pragma omp parallel for schedule(static) reduction(max : max2) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) max2 = std::max(max2, norm2(box.minimum_image(x[i], x_ref_[i])));
  // A pair distance changes by at most the two displacements plus the change of the image lattice.
  const double lattice = box.periodic ? std::sqrt(3.0) * std::abs(box.L - L_ref_) : 0.0;
  return 2 * std::sqrt(max2) + lattice >= skin_;
}

bool NeighborList::needs_rebuild_after(double max_disp2, std::size_t n, const Box& box) const {
  if (!valid_ || n != x_ref_.size()) return true;
  const double lattice = box.periodic ? std::sqrt(3.0) * std::abs(box.L - L_ref_) : 0.0;
  return 2 * std::sqrt(max_disp2) + lattice >= skin_;
}

namespace {
struct Grid {
  int n[3] = {1, 1, 1};
  double lo[3] = {0, 0, 0};
  double h[3] = {1, 1, 1};
  int cell_of(const Vec3& p, int k) const {
    int c = static_cast<int>(std::floor((p[k] - lo[k]) / h[k]));
    return std::clamp(c, 0, n[k] - 1);
  }
};
}  // namespace

void NeighborList::build_brute_force(const std::vector<Vec3>& x, const Box& box) {
  const std::size_t n = x.size();
  const double rc2 = (cutoff_ + skin_) * (cutoff_ + skin_);
  start_.assign(n + 1, 0);
  index_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j)
      if (norm2(box.minimum_image(x[i], x[j])) < rc2) index_.push_back(static_cast<int32_t>(j));
    start_[i + 1] = index_.size();
  }
}

void NeighborList::build(const std::vector<Vec3>& x, const Box& box) {
  const std::size_t n = x.size();
  const double range = cutoff_ + skin_;
  const double rc2 = range * range;
  x_ref_ = x;
  L_ref_ = box.L;
  valid_ = true;
  ++builds_;

  Grid g;
  if (box.periodic) {
    // Cells never smaller than the range; and no more than ~8N of them, so that a large, nearly
    // empty box (a fluffy BCCA before compression) does not cost a grid far bigger than the data.
    const int cap = std::max(3, static_cast<int>(std::cbrt(8.0 * static_cast<double>(n) + 64)));
    const int nc = std::min(static_cast<int>(std::floor(box.L / range)), cap);
    if (nc < 3 || n < 64) { build_brute_force(x, box); return; }
    for (int k = 0; k < 3; ++k) { g.n[k] = nc; g.lo[k] = 0; g.h[k] = box.L / nc; }
  } else {
    if (n < 64) { build_brute_force(x, box); return; }
    Vec3 lo = x[0], hi = x[0];
    for (const Vec3& p : x)
      for (int k = 0; k < 3; ++k) { lo[k] = std::min(lo[k], p[k]); hi[k] = std::max(hi[k], p[k]); }
    double h = range;
    // Far-flung fragments must not blow up the grid: grow the cells until it holds <= 8N + 64.
    while (true) {
      double cells = 1;
      for (int k = 0; k < 3; ++k) cells *= std::floor((hi[k] - lo[k]) / h) + 1;
      if (cells <= 8.0 * n + 64) break;
      h *= 1.5;
    }
    for (int k = 0; k < 3; ++k) {
      g.lo[k] = lo[k];
      g.h[k] = h;
      g.n[k] = static_cast<int>(std::floor((hi[k] - lo[k]) / h)) + 1;
    }
  }

  const std::size_t ncells = static_cast<std::size_t>(g.n[0]) * g.n[1] * g.n[2];
  std::vector<uint32_t> cell(n);
  std::vector<std::size_t> cell_start(ncells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c = (static_cast<std::size_t>(g.cell_of(x[i], 2)) * g.n[1] + g.cell_of(x[i], 1)) * g.n[0] +
                          g.cell_of(x[i], 0);
    cell[i] = static_cast<uint32_t>(c);
    ++cell_start[c + 1];
  }
  for (std::size_t c = 0; c < ncells; ++c) cell_start[c + 1] += cell_start[c];
  std::vector<int32_t> members(n);
  {
    std::vector<std::size_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) members[fill[cell[i]]++] = static_cast<int32_t>(i);
  }

  // Two passes (count, then fill) so that the list is built in parallel without locks.
  count_.assign(n, 0);
  start_.assign(n + 1, 0);
  auto visit = [&](std::size_t i, auto&& emit) {
    const int c0 = cell[i] % g.n[0], c1 = (cell[i] / g.n[0]) % g.n[1], c2 = cell[i] / (g.n[0] * g.n[1]);
    for (int d2 = -1; d2 <= 1; ++d2)
      for (int d1 = -1; d1 <= 1; ++d1)
        for (int d0 = -1; d0 <= 1; ++d0) {
          int a = c0 + d0, b = c1 + d1, c = c2 + d2;
          if (box.periodic) {
            a = (a + g.n[0]) % g.n[0]; b = (b + g.n[1]) % g.n[1]; c = (c + g.n[2]) % g.n[2];
          } else if (a < 0 || b < 0 || c < 0 || a >= g.n[0] || b >= g.n[1] || c >= g.n[2]) {
            continue;
          }
          const std::size_t cc = (static_cast<std::size_t>(c) * g.n[1] + b) * g.n[0] + a;
          for (std::size_t m = cell_start[cc]; m < cell_start[cc + 1]; ++m) {
            const int32_t j = members[m];
            if (static_cast<std::size_t>(j) <= i) continue;
            if (norm2(box.minimum_image(x[i], x[j])) < rc2) emit(j);
          }
        }
  };
#pragma omp parallel for schedule(dynamic, 256) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t cnt = 0;
    visit(i, [&](int32_t) { ++cnt; });
    count_[i] = cnt;
  }
  for (std::size_t i = 0; i < n; ++i) start_[i + 1] = start_[i] + count_[i];
  index_.resize(start_[n]);
#pragma omp parallel for schedule(dynamic, 256) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t k = start_[i];
    visit(i, [&](int32_t j) { index_[k++] = j; });
    std::sort(index_.begin() + static_cast<std::ptrdiff_t>(start_[i]), index_.begin() + static_cast<std::ptrdiff_t>(k));
  }
}

}  // namespace dustagg
