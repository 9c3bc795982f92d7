#include "dustagg/prepare/bcca.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dustagg/prepare/first_contact.hpp"
#include "dustagg/engine/random.hpp"

namespace dustagg {

namespace {

// Monomer centres relative to the centre of mass, and bonds as index pairs. The contact state of
// a fresh bond is fully determined by its direction (new_contact_state), and rotations carry the
// pointers with the bond, so the states are made once at the end from the final geometry.
struct Cluster {
  std::vector<Vec3> x;
  std::vector<std::array<int32_t, 2>> bonds;
};

Vec3 mean(const std::vector<Vec3>& x) {
  Vec3 s;
  for (const Vec3& p : x) s += p;
  return s / static_cast<double>(x.size());
}

double enclosing_radius(const std::vector<Vec3>& x, double r1) {  // R_X of docs/physics.md 5.1 step 3
  double m2 = 0;
  for (const Vec3& p : x) m2 = std::fmax(m2, norm2(p));
  return std::sqrt(m2) + r1;
}

double gyration_radius(const std::vector<Vec3>& x) {
  double s = 0;
  for (const Vec3& p : x) s += norm2(p);
  return std::sqrt(s / static_cast<double>(x.size()));
}

std::vector<Vec3> rotated(const std::vector<Vec3>& x, const Mat3& r) {
  std::vector<Vec3> out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) out[i] = r * x[i];
  return out;
}

// One doubling: A and B are rotated copies of c (centred at the origin); B approaches A.
Cluster double_cluster(const Cluster& c, double r1, Rng& rng, std::size_t& misses) {
  const std::vector<Vec3> xa = rotated(c.x, rotation_matrix(random_rotation(rng)));
  const std::vector<Vec3> xb0 = rotated(c.x, rotation_matrix(random_rotation(rng)));
  const double reach = 2 * enclosing_radius(c.x, r1);  // R_A + R_B (identical copies)
  while (true) {
    const Vec3 e = rng.unit_vector();
    const Vec3 helper = std::abs(e.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const Vec3 u = normalized(cross(e, helper)), w = cross(e, u);
    // Impact vector uniform over the disc: |b| = (R_A + R_B) sqrt(U), uniform azimuth.
    const double rb = reach * std::sqrt(rng.uniform()), az = 2 * std::numbers::pi * rng.uniform();
    const Vec3 start = rb * (std::cos(az) * u + std::sin(az) * w) - (reach + 2 * r1) * e;
    std::vector<Vec3> xb(xb0.size());
    for (std::size_t i = 0; i < xb.size(); ++i) xb[i] = xb0[i] + start;
    const auto hit = first_contact(xa, xb, e, r1);
    if (!hit) { ++misses; continue; }  // 5.1 step 4: redraw e and b, keep the rotations
    Cluster out;
    const std::size_t n = xa.size();
    out.x = xa;
    out.x.reserve(2 * n);
    for (const Vec3& p : xb) out.x.push_back(p + hit->s * e);
    out.bonds = c.bonds;
    out.bonds.reserve(2 * c.bonds.size() + 1);
    const auto off = static_cast<int32_t>(n);
    for (const auto& b : c.bonds) out.bonds.push_back({b[0] + off, b[1] + off});
    out.bonds.push_back({hit->a, hit->b + off});
    const Vec3 cm = mean(out.x);
    for (Vec3& p : out.x) p -= cm;
    return out;
  }
}

}  // namespace

bool is_power_of_two(std::size_t n) { return n > 0 && (n & (n - 1)) == 0; }

BccaResult build_bcca(const BccaOptions& opt, double r1) {
  if (!is_power_of_two(opt.monomers)) throw std::invalid_argument("BCCA needs a power-of-two number of monomers");
  Rng rng(opt.seed);
  Cluster c;
  c.x.push_back({0, 0, 0});
  BccaResult res;
  res.level_n.push_back(1);
  res.level_rg.push_back(0.0);
  while (c.x.size() < opt.monomers) {
    c = double_cluster(c, r1, rng, res.misses);
    res.level_n.push_back(c.x.size());
    res.level_rg.push_back(gyration_radius(c.x));
  }
  for (const Vec3& p : c.x) res.agg.particles.add(p);
  for (const auto& b : c.bonds) {
    const Vec3 nc = normalized(c.x[b[0]] - c.x[b[1]]);
    res.agg.contacts.add(b[0], b[1], new_contact_state(nc));
  }
  return res;
}

double fractal_dimension(const std::vector<std::size_t>& level_n, const std::vector<double>& level_rg,
                         std::size_t n_min) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int m = 0;
  for (std::size_t k = 0; k < level_n.size(); ++k) {
    if (level_n[k] < n_min || !(level_rg[k] > 0)) continue;
    const double x = std::log(level_rg[k]), y = std::log(static_cast<double>(level_n[k]));
    sx += x; sy += y; sxx += x * x; sxy += x * y; ++m;
  }
  if (m < 2) return std::nan("");
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

}  // namespace dustagg
