#include "dustagg/prepare/sphere_cut.hpp"

#include <cmath>
#include <stdexcept>

#include "dustagg/engine/random.hpp"

namespace dustagg {

SphereCutResult cut_sphere(const Aggregate& cell, const SphereCutOptions& opt, double r1) {
  if (!cell.box.periodic) throw std::invalid_argument("cut_sphere needs a periodic cell");
  const double L = cell.box.L, R = opt.radius_r1 * r1;
  if (!(opt.radius_r1 > 0)) throw std::invalid_argument("sphere radius must be positive");
  if (R > opt.max_radius_cells * L) throw std::invalid_argument("sphere radius larger than the cell can tile");
  SphereCutResult res;
  if (opt.center_given) {
    res.center = opt.center;
  } else {
    Rng rng(opt.seed);  // A20: centre uniform in the central cell
    res.center = {L * rng.uniform(), L * rng.uniform(), L * rng.uniform()};
  }
  const Vec3 c = res.center;
  // Copies (i, k) at x_i + L k with |k_l| <= ceil(R/L) + 1 cover the sphere (6.5 step 2).
  const int kmax = static_cast<int>(std::ceil(R / L)) + 1, kr = 2 * kmax + 1;
  res.images_per_axis = static_cast<std::size_t>(kr);
  const std::size_t n = cell.size(), per = static_cast<std::size_t>(kr) * kr * kr;
  auto slot = [&](std::size_t i, int kx, int ky, int kz) -> int64_t {
    if (std::abs(kx) > kmax || std::abs(ky) > kmax || std::abs(kz) > kmax) return -1;
    return static_cast<int64_t>(i * per + (static_cast<std::size_t>(kx + kmax) * kr + (ky + kmax)) * kr + (kz + kmax));
  };
  std::vector<int32_t> copy_index(n * per, -1);
  Aggregate& out = res.agg;
  for (std::size_t i = 0; i < n; ++i)
    for (int kx = -kmax; kx <= kmax; ++kx)
      for (int ky = -kmax; ky <= kmax; ++ky)
        for (int kz = -kmax; kz <= kmax; ++kz) {
          const Vec3 p = cell.particles.x[i] + L * Vec3(kx, ky, kz);
          if (norm2(p - c) > R * R) continue;
          copy_index[static_cast<std::size_t>(slot(i, kx, ky, kz))] = static_cast<int32_t>(out.particles.add(p - c));
        }
  res.copies_in_sphere = out.size();
  // 6.5 step 3: contact (i, j, s) means r_ij = x_i - x_j - L s (Box::minimum_image), so copy
  // (i, k) at x_i + L k pairs with copy (j, k + s) at x_j + L (k + s): their difference is r_ij.
  // The shift is recomputed from the stored positions, so it matches them whatever wrote the file.
  for (std::size_t cc = 0; cc < cell.contacts.size(); ++cc) {
    const auto [i, j] = cell.contacts.pair[cc];
    ImageShift s;
    cell.box.minimum_image(cell.particles.x[i], cell.particles.x[j], s);
    for (int kx = -kmax; kx <= kmax; ++kx)
      for (int ky = -kmax; ky <= kmax; ++ky)
        for (int kz = -kmax; kz <= kmax; ++kz) {
          const int32_t a = copy_index[static_cast<std::size_t>(slot(i, kx, ky, kz))];
          if (a < 0) continue;
          const int64_t sb = slot(j, kx + s[0], ky + s[1], kz + s[2]);
          if (sb < 0) continue;
          const int32_t b = copy_index[static_cast<std::size_t>(sb)];
          if (b < 0) continue;
          out.contacts.add(a, b, cell.contacts.state[cc]);  // copies inherit i's and j's pointers (A26)
        }
  }
  // 6.5 steps 4-5: largest component, at rest, fresh ids; no energy booked (accounting restarts).
  keep_largest_component(out);
  for (std::size_t i = 0; i < out.size(); ++i) out.particles.id[i] = static_cast<int32_t>(i);
  out.box = Box{};
  return res;
}

}  // namespace dustagg
