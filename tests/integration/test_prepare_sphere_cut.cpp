// Tiling a periodic cell and cutting a sphere (docs/physics.md 6.5): contacts across the faces are
// carried to the right copies (sign of the image shift), their state travels with them, and the
// count of monomers matches phi (R/r1)^3.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dustagg/prepare/aggregate_stats.hpp"
#include "dustagg/prepare/sphere_cut.hpp"
#include "dustagg/physics/jkr.hpp"
#include "dustagg/physics/material.hpp"

using namespace dustagg;

namespace {

const double kR1 = derive_constants(Material::ice()).r1;

// A simple cubic lattice of m^3 monomers at spacing a in a periodic cell of side m a, bonded to
// its 3 forward neighbours, the bonds across the faces included. Each bond's twist angle encodes
// its source so copies can be traced; the cell is shifted by `offset` (then wrapped) so that the
// faces cut through the lattice at arbitrary places.
Aggregate lattice_cell(int m, double a, const Vec3& offset) {
  Aggregate cell;
  cell.box.periodic = true;
  cell.box.L = m * a;
  auto idx = [m](int i, int j, int k) { return static_cast<int32_t>(((i % m) * m + (j % m)) * m + (k % m)); };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) {
        Vec3 p = a * Vec3(i, j, k) + offset;
        for (int d = 0; d < 3; ++d) p[d] -= cell.box.L * std::floor(p[d] / cell.box.L);
        cell.particles.add(p);
      }
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) {
        const int32_t self = idx(i, j, k);
        for (const int32_t other : {idx(i + 1, j, k), idx(i, j + 1, k), idx(i, j, k + 1)}) {
          const Vec3 r12 = cell.box.minimum_image(cell.particles.x[self], cell.particles.x[other]);
          ContactState s = new_contact_state(normalized(r12));
          s.phi = 1e-3 * static_cast<double>(cell.contacts.size());  // a tag
          cell.contacts.add(self, other, s);
        }
      }
  return cell;
}

TEST(PrepareSphereCut, ContactsAcrossFacesJoinTheRightCopies) {
  const double a = 2 * kR1 - jkr::kDelta0;
  const int m = 5;
  const Aggregate cell = lattice_cell(m, a, Vec3(0.37 * a, 0.81 * a, 0.13 * a));
  SphereCutOptions opt;
  opt.radius_r1 = 9.5;
  opt.center_given = true;
  opt.center = {0.5 * m * a, 0.2 * m * a, 0.9 * m * a};
  const SphereCutResult r = cut_sphere(cell, opt, kR1);
  const Aggregate& s = r.agg;
  ASSERT_GT(s.size(), 300u);
  ASSERT_GT(s.contacts.size(), 600u);
  // Every contact joins lattice neighbours (distance a) and keeps the state of its source bond.
  for (std::size_t c = 0; c < s.contacts.size(); ++c) {
    const auto [i, j] = s.contacts.pair[c];
    const Vec3 r12 = s.particles.x[i] - s.particles.x[j];
    ASSERT_NEAR(norm(r12), a, 1e-9 * a) << "contact " << c << " joins copies that are not neighbours";
    const double tag = s.contacts.state[c].phi;
    ASSERT_NEAR(tag * 1e3, std::round(tag * 1e3), 1e-9);
  }
  // And every pair of neighbouring copies in the sphere is in contact: count lattice edges.
  std::size_t edges = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j)
      if (std::abs(norm(s.particles.x[i] - s.particles.x[j]) - a) < 1e-6 * a) ++edges;
  EXPECT_EQ(s.contacts.size(), edges);
  EXPECT_EQ(r.copies_in_sphere, s.size());  // a lattice ball is connected
  // Centred on the cut centre: all within R.
  for (const Vec3& x : s.particles.x) EXPECT_LE(norm(x), opt.radius_r1 * kR1 * (1 + 1e-12));
  for (const Vec3& v : s.particles.v) EXPECT_EQ(norm2(v), 0.0);
}

TEST(PrepareSphereCut, MonomerCountMatchesPhiRCubedOnAverage) {
  // Averaged over random centres, the number of copies within R is exactly n V = phi (R/r1)^3.
  const double a = 2 * kR1 - jkr::kDelta0;
  const int m = 6;
  const Aggregate cell = lattice_cell(m, a, Vec3(0, 0, 0));
  const double phi = cell_filling_factor(cell.size(), cell.box.L, kR1);
  const double R = 7.0;
  double sum = 0;
  const int draws = 40;
  for (int s = 1; s <= draws; ++s) {
    SphereCutOptions opt;
    opt.radius_r1 = R;
    opt.seed = static_cast<uint64_t>(s);
    sum += static_cast<double>(cut_sphere(cell, opt, kR1).copies_in_sphere);
  }
  EXPECT_NEAR(sum / draws / (phi * R * R * R), 1.0, 0.03);
}

TEST(PrepareSphereCut, RejectsOpenAggregatesAndHugeRadii) {
  Aggregate open;
  open.particles.add({0, 0, 0});
  SphereCutOptions opt;
  EXPECT_THROW(cut_sphere(open, opt, kR1), std::invalid_argument);
  const Aggregate cell = lattice_cell(3, 2 * kR1, Vec3(0, 0, 0));
  opt.radius_r1 = kMaxRadiusInCells * 6 + 0.1;  // cell side 6 r1
  EXPECT_THROW(cut_sphere(cell, opt, kR1), std::invalid_argument);
}

TEST(PrepareStats, FillingFactorsAndRadii) {
  Aggregate cell;
  cell.box.periodic = true;
  for (int i = 0; i < 10; ++i) cell.particles.add({0, 0, 2.0 * kR1 * i});
  cell.box.L = cell_side_for(10, 0.3, kR1);
  EXPECT_NEAR(cell_filling_factor(10, cell.box.L, kR1), 0.3, 1e-14);
  EXPECT_NEAR(compute_stats(cell, kR1).filling_factor, 0.3, 1e-14);
  // Open dimer: COM in the middle, outer radius 2 r1, R_g = r1.
  Aggregate dimer;
  dimer.particles.add({-kR1, 0, 0});
  dimer.particles.add({kR1, 0, 0});
  dimer.contacts.add(0, 1, new_contact_state({-1, 0, 0}));
  const AggregateStats s = compute_stats(dimer, kR1);
  EXPECT_NEAR(s.radius_outer, 2 * kR1, 1e-12);
  EXPECT_NEAR(s.radius_gyration, kR1, 1e-12);
  EXPECT_DOUBLE_EQ(s.mean_coordination, 1.0);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.coordination_histogram, (std::vector<std::size_t>{0, 2}));
  EXPECT_NEAR(s.filling_factor_outer, 2.0 / 8.0, 1e-12);
}

}  // namespace
