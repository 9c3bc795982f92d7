#include "dustagg/prepare/first_contact.hpp"

#include <cmath>
#include <unordered_map>

namespace dustagg {

std::optional<FirstContact> first_contact(std::span<const Vec3> xa, std::span<const Vec3> xb, const Vec3& e,
                                          double r1) {
  // Orthonormal basis (u, w) of the plane normal to e.
  const Vec3 helper = std::abs(e.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = normalized(cross(e, helper));
  const Vec3 w = cross(e, u);
  const double h = 2 * r1;
  auto cell = [&](const Vec3& p, long& cu, long& cw) {
    cu = static_cast<long>(std::floor(dot(p, u) / h));
    cw = static_cast<long>(std::floor(dot(p, w) / h));
  };
  auto key = [](long cu, long cw) { return (cu + (1L << 30)) * (1L << 31) + (cw + (1L << 30)); };
  std::unordered_multimap<long, int32_t> grid;
  grid.reserve(xa.size() * 2);
  for (std::size_t i = 0; i < xa.size(); ++i) {
    long cu, cw;
    cell(xa[i], cu, cw);
    grid.emplace(key(cu, cw), static_cast<int32_t>(i));
  }
  std::optional<FirstContact> best;
  const double four_r2 = 4 * r1 * r1;
  for (std::size_t j = 0; j < xb.size(); ++j) {
    long cu, cw;
    cell(xb[j], cu, cw);
    for (long du = -1; du <= 1; ++du)
      for (long dw = -1; dw <= 1; ++dw) {
        auto range = grid.equal_range(key(cu + du, cw + dw));
        for (auto it = range.first; it != range.second; ++it) {
          const Vec3 d = xb[j] - xa[static_cast<std::size_t>(it->second)];  // d_ij = x_j - x_i... B minus A
          const double p = dot(d, e), q = norm2(d) - four_r2;
          const double disc = p * p - q;
          if (disc < 0) continue;
          // Smallest root of |d + s e| = 2 r1, in the cancellation-safe form.
          const double sq = std::sqrt(disc);
          double s;
          if (p < 0) s = q / (-p + sq);
          else s = -p - sq;
          if (s < 0) continue;
          if (!best || s < best->s || (s == best->s && (it->second < best->a || (it->second == best->a && static_cast<int32_t>(j) < best->b))))
            best = FirstContact{s, it->second, static_cast<int32_t>(j)};
        }
      }
  }
  return best;
}

}  // namespace dustagg
