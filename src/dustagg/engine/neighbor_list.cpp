#include "dustagg/engine/neighbor_list.hpp"

#include "dustagg/engine/deterministic_sum.hpp"
#include "dustagg/engine/thread_budget.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace dustagg {

bool NeighborList::needs_rebuild(std::span<const Vec3> x, const Box& box) const {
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
// The stable LSD radix sort of the binning on a team: digits of this many bits.
constexpr int kRadixBits = 11;
constexpr uint32_t kRadix = 1u << kRadixBits;

}  // namespace

void NeighborList::sort_by_cell_on_team(std::span<const Vec3> x, std::size_t ncells, int nparts) {
  // The particles in ascending (cell, index) order, as the counting sort gives them, by a stable
  // LSD radix sort of the cell keys: in each pass every thread counts the digits of its contiguous
  // slice, the slices' places follow from the counts in (digit, thread) order, and every thread
  // scatters its slice in order. The order is unique, so it does not depend on the team's size.
  const std::size_t n = cell_.size();
  int passes = 1;
  while (passes * kRadixBits < 32 && (static_cast<uint64_t>(ncells - 1) >> (passes * kRadixBits)) != 0) ++passes;
  key_a_.resize(n); key_b_.resize(n); members_.resize(n); idx_b_.resize(n); sorted_x_.resize(n);
  cell_start_.resize(ncells + 1);
#pragma omp parallel num_threads(nparts)
  {
    const auto threads = static_cast<std::size_t>(omp_get_num_threads());
    const auto k = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t lo = n * k / threads, hi = n * (k + 1) / threads;
#pragma omp single
    radix_counts_.assign(threads * kRadix, 0);
    uint32_t* key = key_a_.data();
    uint32_t* key_out = key_b_.data();
    int32_t* idx = members_.data();
    int32_t* idx_out = idx_b_.data();
    for (std::size_t i = lo; i < hi; ++i) { key[i] = cell_[i]; idx[i] = static_cast<int32_t>(i); }
    uint32_t* mine = radix_counts_.data() + k * kRadix;
    for (int pass = 0; pass < passes; ++pass) {
      const int shift = pass * kRadixBits;
      std::fill(mine, mine + kRadix, 0u);
#pragma omp barrier
      for (std::size_t i = lo; i < hi; ++i) ++mine[(key[i] >> shift) & (kRadix - 1)];
#pragma omp barrier
#pragma omp single
      {
        uint32_t at = 0;
        for (uint32_t d = 0; d < kRadix; ++d)
          for (std::size_t t = 0; t < threads; ++t) {
            uint32_t& c = radix_counts_[t * kRadix + d];
            const uint32_t count = c;
            c = at;
            at += count;
          }
      }
      for (std::size_t i = lo; i < hi; ++i) {
        const uint32_t m = mine[(key[i] >> shift) & (kRadix - 1)]++;
        key_out[m] = key[i];
        idx_out[m] = idx[i];
      }
#pragma omp barrier
      std::swap(key, key_out);
      std::swap(idx, idx_out);
    }
    // The sorted order is in key/idx (members_ itself after an even number of passes).
    for (std::size_t m = lo; m < hi; ++m) {
      if (idx != members_.data()) members_[m] = idx[m];
      sorted_x_[m] = x[static_cast<std::size_t>(idx[m])];
      // Each cell's start is the first sorted position at or above it: the cells in
      // (key[m - 1], key[m]] start at m, those after the last key at n.
      const std::size_t from = m == 0 ? 0 : static_cast<std::size_t>(key[m - 1]) + 1;
      for (std::size_t c = from; c <= key[m]; ++c) cell_start_[c] = static_cast<uint32_t>(m);
      if (m + 1 == n)
        for (std::size_t c = static_cast<std::size_t>(key[m]) + 1; c <= ncells; ++c) cell_start_[c] = static_cast<uint32_t>(n);
    }
  }
}

void NeighborList::build_brute_force(std::span<const Vec3> x, const Box& box) {
  const std::size_t n = x.size();
  const double rc2 = (cutoff_ + skin_) * (cutoff_ + skin_);
  start_.assign(n + 1, 0);
  index_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j)
      if (norm2(box.minimum_image(x[i], x[j])) < rc2) index_.push_back(static_cast<int32_t>(j));
    start_[i + 1] = static_cast<uint32_t>(index_.size());
  }
}

void NeighborList::build(std::span<const Vec3> x, const Box& box) {
  const std::size_t n = x.size();
  const double range = cutoff_ + skin_;
  const double rc2 = range * range;
  x_ref_.assign(x.begin(), x.end());
  L_ref_ = box.L;
  valid_ = true;
  ++builds_;

  // The System's team for this step (it also reads grants only between steps); alone, the threads now.
  const int nparts = n > parallel_min_ ? (team_limit_ > 0 ? team_limit_ : engine_threads()) : 1;
  const bool bin_on_team = nparts >= kBinOnTeamMinThreads;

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
    double lx = x[0].x, ly = x[0].y, lz = x[0].z, hx = lx, hy = ly, hz = lz;
#pragma omp parallel for schedule(static) num_threads(nparts) if (bin_on_team) \
    reduction(min : lx, ly, lz) reduction(max : hx, hy, hz)
    for (std::size_t i = 0; i < n; ++i) {
      lx = std::min(lx, x[i].x); ly = std::min(ly, x[i].y); lz = std::min(lz, x[i].z);
      hx = std::max(hx, x[i].x); hy = std::max(hy, x[i].y); hz = std::max(hz, x[i].z);
    }
    const Vec3 lo{lx, ly, lz}, hi{hx, hy, hz};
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
  auto cell_of = [&](const Vec3& p) {
    return static_cast<uint32_t>((static_cast<std::size_t>(g.cell_of(p, 2)) * g.n[1] + g.cell_of(p, 1)) * g.n[0] +
                                 g.cell_of(p, 0));
  };
  // The particles sorted by cell (ascending index within a cell), positions copied in that order
  // for the inner loop: a counting sort on one or two threads, a radix sort on a larger team.
  cell_.resize(n);
  if (bin_on_team) {
#pragma omp parallel for schedule(static) num_threads(nparts)
    for (std::size_t i = 0; i < n; ++i) cell_[i] = cell_of(x[i]);
    sort_by_cell_on_team(x, ncells, nparts);
  } else {
    const auto serial_start = std::chrono::steady_clock::now();
    cell_start_.assign(ncells + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      cell_[i] = cell_of(x[i]);
      ++cell_start_[cell_[i] + 1];
    }
    for (std::size_t c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
    members_.resize(n);
    sorted_x_.resize(n);
    std::vector<uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      const uint32_t m = fill[cell_[i]]++;
      members_[m] = static_cast<int32_t>(i);
      sorted_x_[m] = x[i];
    }
    serial_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - serial_start).count();
  }

  // One pass: each part appends the rows of its particles (ascending i) to its own buffer; the
  // buffers are then concatenated in part order.
  if (parts_.size() < static_cast<std::size_t>(nparts)) parts_.resize(static_cast<std::size_t>(nparts));
  start_.assign(n + 1, 0);
  auto build_rows = [&](int k) {
    std::vector<int32_t>& out = parts_[static_cast<std::size_t>(k)];
    out.clear();
    const std::size_t lo = n * static_cast<std::size_t>(k) / nparts, hi = n * static_cast<std::size_t>(k + 1) / nparts;
    for (std::size_t i = lo; i < hi; ++i) {
      const std::size_t row0 = out.size();
      const Vec3 xi = x[i];
      const uint32_t ci = cell_[i];
      const int c0 = static_cast<int>(ci % g.n[0]), c1 = static_cast<int>((ci / g.n[0]) % g.n[1]),
                c2 = static_cast<int>(ci / (static_cast<uint32_t>(g.n[0]) * g.n[1]));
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
            // A cell's members are in ascending index order (the counting sort keeps it): from
            // its last member down to the first one not above i. The particles are in spatial
            // order, so many stencil cells hold only lower indices and cost one comparison.
            for (uint32_t m = cell_start_[cc + 1], s = cell_start_[cc]; m-- > s;) {
              const int32_t j = members_[m];
              if (static_cast<std::size_t>(j) <= i) break;
              const Vec3 r = box.periodic ? box.minimum_image(xi, sorted_x_[m]) : xi - sorted_x_[m];
              if (norm2(r) < rc2) out.push_back(j);
            }
          }
      std::sort(out.begin() + static_cast<std::ptrdiff_t>(row0), out.end());
      start_[i + 1] = static_cast<uint32_t>(out.size() - row0);
    }
  };
  if (nparts <= 1) {
    build_rows(0);
  } else {
#pragma omp parallel for schedule(static, 1) num_threads(nparts)
    for (int k = 0; k < nparts; ++k) build_rows(k);
  }
  // Rows into one index: each part's offset from the parts' sizes, then each part's row starts and
  // its copy on the team (the rows of part k follow those of part k - 1, as in a serial pass).
  part_base_.assign(static_cast<std::size_t>(nparts) + 1, 0);
  for (int k = 0; k < nparts; ++k)
    part_base_[static_cast<std::size_t>(k) + 1] = part_base_[static_cast<std::size_t>(k)] + parts_[static_cast<std::size_t>(k)].size();
  if (part_base_.back() > 0xFFFFFFFFull) throw std::length_error("neighbour list with more than 2^32 pairs");
  index_.resize(part_base_.back());
  auto place_rows = [&](int k) {
    const std::size_t lo = n * static_cast<std::size_t>(k) / nparts, hi = n * static_cast<std::size_t>(k + 1) / nparts;
    std::size_t at = part_base_[static_cast<std::size_t>(k)];
    for (std::size_t i = lo; i < hi; ++i) {
      at += start_[i + 1];
      start_[i + 1] = static_cast<uint32_t>(at);
    }
    const std::vector<int32_t>& part = parts_[static_cast<std::size_t>(k)];
    std::copy(part.begin(), part.end(), index_.begin() + static_cast<std::ptrdiff_t>(part_base_[static_cast<std::size_t>(k)]));
  };
  if (nparts <= 1) {
    place_rows(0);
  } else {
#pragma omp parallel for schedule(static, 1) num_threads(nparts)
    for (int k = 0; k < nparts; ++k) place_rows(k);
  }
}

}  // namespace dustagg
