#include "dustagg/engine/spatial_sort.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace dustagg {

namespace {
// Spreads the low 21 bits of v so that there are two zero bits between consecutive ones.
uint64_t spread3(uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}
}  // namespace

std::vector<uint32_t> morton_order(std::span<const Vec3> x, double cell) {
  const std::size_t n = x.size();
  if (n > 0xFFFFFFFFull) throw std::length_error("morton_order: more than 2^32 particles");
  if (!(cell > 0)) throw std::invalid_argument("morton_order: cell side must be positive");
  std::vector<uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  if (n < 2) return order;
  Vec3 lo = x[0], hi = x[0];
  for (const Vec3& p : x)
    for (int k = 0; k < 3; ++k) { lo[k] = std::min(lo[k], p[k]); hi[k] = std::max(hi[k], p[k]); }
  // Coarsen the bins if the extent does not fit 21 bits per axis.
  double h = cell;
  for (int k = 0; k < 3; ++k) h = std::max(h, (hi[k] - lo[k]) / 2.0e6);
  std::vector<uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    uint64_t m = 0;
    for (int k = 0; k < 3; ++k) {
      const auto q = static_cast<uint64_t>(std::floor((x[i][k] - lo[k]) / h));
      m |= spread3(q) << k;
    }
    key[i] = m;
  }
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key[a] < key[b]; });
  return order;
}

void reorder_particles(Particles& p, ContactTable& c, const std::vector<uint32_t>& order,
                       std::vector<ChannelEnergy>* particle_books) {
  const std::size_t n = p.size();
  if (order.size() != n) throw std::invalid_argument("reorder_particles: order has the wrong length");
  std::vector<int32_t> new_index(n, -1);
  for (std::size_t k = 0; k < n; ++k) {
    if (order[k] >= n || new_index[order[k]] >= 0) throw std::invalid_argument("reorder_particles: not a permutation");
    new_index[order[k]] = static_cast<int32_t>(k);
  }
  auto permute = [&](auto& v) {
    if (v.size() != n) return;
    std::remove_reference_t<decltype(v)> out(n);
    for (std::size_t k = 0; k < n; ++k) out[k] = v[order[k]];
    v = std::move(out);
  };
  permute(p.x); permute(p.v); permute(p.omega); permute(p.force); permute(p.torque);
  permute(p.id); permute(p.body);
  if (particle_books) permute(*particle_books);

  const std::size_t nc = c.size();
  for (auto& pr : c.pair) pr = {new_index[static_cast<std::size_t>(pr[0])], new_index[static_cast<std::size_t>(pr[1])]};
  std::vector<uint32_t> corder(nc);
  std::iota(corder.begin(), corder.end(), 0u);
  std::stable_sort(corder.begin(), corder.end(),
                   [&](uint32_t a, uint32_t b) { return pair_order_key(c.pair[a]) < pair_order_key(c.pair[b]); });
  auto permute_c = [&](auto& v) {
    if (v.size() != nc) return;
    std::remove_reference_t<decltype(v)> out(nc);
    for (std::size_t k = 0; k < nc; ++k) out[k] = v[corder[k]];
    v = std::move(out);
  };
  permute_c(c.pair); permute_c(c.state); permute_c(c.shift); permute_c(c.dissipated);
}

void sort_spatially(Particles& p, ContactTable& c, double cell) {
  reorder_particles(p, c, morton_order(p.x, cell), nullptr);
}

}  // namespace dustagg
