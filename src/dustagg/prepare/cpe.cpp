#include "dustagg/prepare/cpe.hpp"

#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "dustagg/engine/random.hpp"
#include "dustagg/physics/jkr.hpp"

namespace dustagg {

Aggregate build_cpe(const CpeOptions& opt, const MaterialConstants& mc) {
  if (!(opt.radius_r1 > 1)) throw std::invalid_argument("CPE radius must exceed 1 r1");
  if (!(opt.phi > 0 && opt.phi < 0.7404)) throw std::invalid_argument("CPE filling factor must lie in (0, 0.74)");
  const double r1 = mc.r1;
  const double nn = 2 * r1 - jkr::kDelta0;  // equilibrium centre distance
  const double a = nn * std::sqrt(2.0);     // fcc cubic lattice constant
  const double R = opt.radius_r1 * r1;
  const int kmax = static_cast<int>(std::ceil(R / a)) + 1;
  const Vec3 basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};

  Aggregate agg;
  // Site key -> index, for bonding nearest neighbours by lattice arithmetic (no distance search).
  auto key = [](long i, long j, long k) { return (i + 4096) * 8192L * 8192L + (j + 4096) * 8192L + (k + 4096); };
  std::unordered_map<long, int32_t> site;
  for (int i = -kmax; i <= kmax; ++i)
    for (int j = -kmax; j <= kmax; ++j)
      for (int k = -kmax; k <= kmax; ++k)
        for (const Vec3& b : basis) {
          const Vec3 p = a * Vec3(i + b.x, j + b.y, k + b.z);
          if (norm(p) > R) continue;  // centres inside R: then N = phi (R/r1)^3 matches the volume
          const long hi = 2 * i + static_cast<long>(2 * b.x), hj = 2 * j + static_cast<long>(2 * b.y),
                     hk = 2 * k + static_cast<long>(2 * b.z);
          site[key(hi, hj, hk)] = static_cast<int32_t>(agg.particles.add(p));
        }
  // Thin at random to N = phi (R/r1)^3 with a seeded partial Fisher-Yates shuffle.
  const std::size_t n_all = agg.size();
  const auto n_keep = static_cast<std::size_t>(std::llround(opt.phi * std::pow(opt.radius_r1, 3)));
  if (n_keep > n_all) throw std::invalid_argument("CPE filling factor too high for this radius");
  std::vector<std::size_t> order(n_all);
  for (std::size_t i = 0; i < n_all; ++i) order[i] = i;
  Rng rng(opt.seed);
  for (std::size_t i = 0; i < n_keep; ++i) std::swap(order[i], order[i + rng.below(n_all - i)]);
  std::vector<char> kept(n_all, 0);
  for (std::size_t i = 0; i < n_keep; ++i) kept[order[i]] = 1;

  // Bond all kept nearest neighbours (12 fcc offsets, half of them to avoid duplicates).
  const int off[6][3] = {{1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1}, {0, 1, -1}};
  std::vector<std::array<long, 3>> coords(n_all);
  for (const auto& [kk, idx] : site) {
    const long k3 = kk % 8192 - 4096, j3 = (kk / 8192) % 8192 - 4096, i3 = kk / (8192L * 8192L) - 4096;
    coords[static_cast<std::size_t>(idx)] = {i3, j3, k3};
  }
  for (std::size_t p = 0; p < n_all; ++p) {
    if (!kept[p]) continue;
    for (const auto& o : off) {
      auto it = site.find(key(coords[p][0] + o[0], coords[p][1] + o[1], coords[p][2] + o[2]));
      if (it == site.end() || !kept[static_cast<std::size_t>(it->second)]) continue;
      const auto q = static_cast<std::size_t>(it->second);
      const Vec3 nc = normalized(agg.particles.x[p] - agg.particles.x[q]);
      agg.contacts.add(static_cast<int32_t>(p), static_cast<int32_t>(q), new_contact_state(nc));
    }
  }
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < n_all; ++i) if (kept[i]) keep.push_back(i);
  keep_particles(agg, keep);
  keep_largest_component(agg);
  for (std::size_t i = 0; i < agg.size(); ++i) agg.particles.id[i] = static_cast<int32_t>(i);
  const Vec3 c = center_of_mass(agg.particles);
  translate(agg, -c);
  return agg;
}

}  // namespace dustagg
