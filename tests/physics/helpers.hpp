#pragma once
// Shared set-up for the physics tests: ice coefficients and a small BCCA built by hand (docs/physics.md
// 5.1; the library has no BCCA builder yet), hierarchical doubling with the ballistic first-contact
// solver of 5.2.
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <vector>

#include "dustagg/engine/aggregate.hpp"
#include "dustagg/prepare/first_contact.hpp"
#include "dustagg/engine/random.hpp"
#include "dustagg/prepare/compress.hpp"
#include "dustagg/collide/two_body.hpp"
#include "dustagg/engine/system.hpp"
#include "dustagg/physics/contact_law.hpp"
#include "dustagg/physics/material.hpp"

namespace dustagg::tsupport {

inline const MaterialConstants& ice_constants() {
  static const MaterialConstants c = derive_constants(Material::ice());
  return c;
}
inline ContactParams ice_params() { return ContactParams::from(ice_constants()); }

// BCCA of 2^levels monomers (5.1): two randomly rotated copies, random direction and impact
// parameter, moved together until the first touch at centre distance `bond`. With bond = 2 r1 -
// delta0 every bond starts at the JKR equilibrium. Returns an empty aggregate if some non-bonded
// pair ends up closer than 2 r1 + margin (callers then try another seed), so that no contact can
// form or be mistaken for a bond in a test that wants a fixed contact set.
inline Aggregate make_bcca(int levels, uint64_t seed, double bond, double margin) {
  const double r1 = ice_constants().r1;
  Rng rng(seed);
  std::vector<Vec3> x{Vec3{}};
  std::vector<std::array<int32_t, 2>> bonds;
  for (int level = 0; level < levels; ++level) {
    std::vector<Vec3> a = x, b = x;
    const Mat3 ra = rotation_matrix(random_rotation(rng)), rb = rotation_matrix(random_rotation(rng));
    for (Vec3& p : a) p = ra * p;
    for (Vec3& p : b) p = rb * p;
    double extent = 0;
    for (const Vec3& p : x) extent = std::max(extent, norm(p));
    const double reach = 2 * (extent + r1);  // R_A + R_B
    std::optional<FirstContact> hit;
    Vec3 e;
    std::vector<Vec3> placed;
    do {
      e = rng.unit_vector();
      const Vec3 helper = std::abs(e.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
      const Vec3 u = normalized(cross(e, helper)), w = cross(e, u);
      const double rad = reach * std::sqrt(rng.uniform()), az = 2 * std::numbers::pi * rng.uniform();
      const Vec3 offset = rad * (std::cos(az) * u + std::sin(az) * w) - (reach + 2 * r1) * e;
      placed = b;
      for (Vec3& p : placed) p += offset;
      hit = first_contact(a, placed, e, 0.5 * bond);
    } while (!hit);
    const auto n = static_cast<int32_t>(x.size());
    std::vector<std::array<int32_t, 2>> merged = bonds;
    for (const auto& bd : bonds) merged.push_back({bd[0] + n, bd[1] + n});
    merged.push_back({hit->a, hit->b + n});
    bonds = std::move(merged);
    x = a;
    for (const Vec3& p : placed) x.push_back(p + hit->s * e);
    Vec3 com;
    for (const Vec3& p : x) com += p;
    com = com / static_cast<double>(x.size());
    for (Vec3& p : x) p -= com;
  }
  // Reject near misses between non-bonded monomers.
  std::vector<std::vector<int32_t>> nb(x.size());
  for (const auto& bd : bonds) { nb[bd[0]].push_back(bd[1]); nb[bd[1]].push_back(bd[0]); }
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      if (std::find(nb[i].begin(), nb[i].end(), static_cast<int32_t>(j)) != nb[i].end()) continue;
      if (norm(x[i] - x[j]) < 2 * r1 + margin) return {};
    }
  Aggregate agg;
  for (const Vec3& p : x) agg.particles.add(p);
  for (const auto& bd : bonds)
    agg.contacts.add(bd[0], bd[1], new_contact_state(normalized(x[bd[0]] - x[bd[1]])));
  return agg;
}

// The first seed from `seed` on whose BCCA has no near misses.
inline Aggregate clean_bcca(int levels, uint64_t seed, double bond, double margin) {
  for (;; ++seed) {
    Aggregate a = make_bcca(levels, seed, bond, margin);
    if (a.size() > 0) return a;
  }
}

// Equilibrium bond length 2 r1 - delta0.
inline double equilibrium_bond() { return 2 * ice_constants().r1 - ice_constants().delta0; }


// Runs a scope with a fixed OpenMP thread count and restores the previous one. Few-particle tests
// use one thread: there is nothing to parallelise, and on a loaded machine every barrier of a
// 2-thread team can cost a scheduler time slice. Thread-count independence of the results is
// tested on its own (test_restart_threads.cpp).
// Two BCCAs of 2^levels monomers (seeds 11 and 23), randomly rotated, approaching head-on at v_m_s
// and touching within a few steps: contacts are made, slip and (fast enough) break.
inline System bcca_collision(int levels, double v_m_s, double dt = 0.1) {
  const auto& mc = ice_constants();
  Aggregate a = clean_bcca(levels, 11, equilibrium_bond(), 3.0);
  Aggregate b = clean_bcca(levels, 23, equilibrium_bond(), 3.0);
  Rng rng(8);
  rotate_rigidly(a, random_rotation(rng));
  rotate_rigidly(b, random_rotation(rng));
  TwoBodyOptions opt;
  opt.v_rel = v_m_s / mc.v_unit_m_s;
  opt.gap = 2.0;
  return make_system(place_two_bodies(std::move(a), std::move(b), opt, mc.r1), ice_params(), dt);
}

// A 128-monomer BCCA in the periodic cell in which it first touches its own images (positions
// wrapped into the cell), with relaxation damping 0.01: the compression path's ingredients.
inline System damped_periodic_cell() {
  const auto& mc = ice_constants();
  Aggregate cell = make_initial_cell(clean_bcca(7, 5, equilibrium_bond(), 3.0), mc.r1);
  const double L1 = first_image_contact_side(cell, mc.r1);
  cell.box.L = L1;
  for (Vec3& p : cell.particles.x)
    for (int k = 0; k < 3; ++k) p[k] -= L1 * std::floor(p[k] / L1);
  ContactParams p = ice_params();
  p.damping = 0.01;
  return make_system(std::move(cell), p, 0.1);
}

class ScopedThreads {
 public:
  explicit ScopedThreads(int n) : saved_(omp_get_max_threads()) { omp_set_num_threads(n); }
  ~ScopedThreads() { omp_set_num_threads(saved_); }
  ScopedThreads(const ScopedThreads&) = delete;
  ScopedThreads& operator=(const ScopedThreads&) = delete;

 private:
  int saved_;
};

}  // namespace dustagg::tsupport
