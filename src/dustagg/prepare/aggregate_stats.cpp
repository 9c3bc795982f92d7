#include "dustagg/prepare/aggregate_stats.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dustagg {

double cell_filling_factor(std::size_t n, double L, double r1) {
  return static_cast<double>(n) * (4 * std::numbers::pi / 3) * r1 * r1 * r1 / (L * L * L);
}

double cell_side_for(std::size_t n, double phi, double r1) {
  return r1 * std::cbrt(static_cast<double>(n) * (4 * std::numbers::pi / 3) / phi);
}

AggregateStats compute_stats(const Aggregate& agg, double r1) {
  AggregateStats s;
  const std::size_t n = agg.size();
  s.monomers = n;
  s.contacts = agg.contacts.size();
  s.periodic = agg.box.periodic;
  std::vector<std::size_t> z(n, 0);
  for (const auto& p : agg.contacts.pair) { ++z[p[0]]; ++z[p[1]]; }
  const std::size_t zmax = n ? *std::max_element(z.begin(), z.end()) : 0;
  s.coordination_histogram.assign(zmax + 1, 0);
  for (std::size_t zi : z) ++s.coordination_histogram[zi];
  s.mean_coordination = n ? 2.0 * static_cast<double>(s.contacts) / static_cast<double>(n) : 0.0;
  const auto label = component_labels(n, agg.contacts, &s.components);
  std::vector<std::size_t> size(s.components, 0);
  for (std::size_t l : label) ++size[l];
  s.largest_component = size.empty() ? 0 : *std::max_element(size.begin(), size.end());
  if (n == 0) return s;
  if (s.periodic) {
    s.cell_side = agg.box.L;
    s.filling_factor = cell_filling_factor(n, agg.box.L, r1);
    return s;
  }
  const Vec3 c = center_of_mass(agg.particles);
  double sum2 = 0, max2 = 0;
  for (const Vec3& x : agg.particles.x) {
    const double d2 = norm2(x - c);
    sum2 += d2;
    max2 = std::max(max2, d2);
  }
  s.radius_gyration = std::sqrt(sum2 / static_cast<double>(n));
  s.radius_outer = std::sqrt(max2) + r1;
  s.radius_characteristic = std::sqrt(5.0 / 3.0) * s.radius_gyration;
  const double nn = static_cast<double>(n);
  s.filling_factor_outer = nn * std::pow(r1 / s.radius_outer, 3);
  s.filling_factor = s.radius_characteristic > 0 ? nn * std::pow(r1 / s.radius_characteristic, 3) : s.filling_factor_outer;
  return s;
}

}  // namespace dustagg
