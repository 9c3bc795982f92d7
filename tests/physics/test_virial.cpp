// The virial pressure (docs/physics.md 6.4) of periodic lattices whose every bond sits at one known
// overlap, against its closed form. With n_b bonds per monomer at centre distance d, each carrying
// the JKR force F_n(delta) along the bond (2.1; no tangential load: the pointers are those of a new
// contact), and every monomer moving at speed u,
//   P = [N m1 u^2 + N n_b d F_n(delta) / 2] / (3 L^3),
// which is F_n / d^2 for a simple cubic lattice (n_b = 6, N d^3 = L^3) and 2 sqrt(2) F_n / d^2 for a
// face-centred cubic one (n_b = 12, N d^3 = L^3 / sqrt(2)) at rest. F_n from the table of 2.1 (six
// digits: the tolerance). Positive is compressive: a lattice of stretched bonds pulls.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "helpers.hpp"
#include "dustagg/engine/observables.hpp"

namespace {

using namespace dustagg;
using dustagg::tsupport::ice_params;

struct Lattice {
  std::vector<Vec3> sites;  // in the unit cell, units of the cell side
  int bonds_per_monomer;
  double cell_side_over_d;  // cell side / nearest-neighbour distance
};
const Lattice kSimpleCubic{{{0, 0, 0}}, 6, 1.0};
const Lattice kFaceCentred{{{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}}, 12, std::sqrt(2.0)};

// cells^3 unit cells at nearest-neighbour distance d = 2 r1 - delta, every nearest-neighbour pair in
// contact through the periodic faces (listed here: a stretched bond would not be made by the
// engine), each monomer moving at speed u along one of +-x, +-y, +-z.
System lattice_state(const Lattice& lat, int cells, double delta, double u) {
  const ContactParams p = ice_params();
  const double d = 2 * p.r1 - delta, side = lat.cell_side_over_d * d, L = cells * side;
  Box box;
  box.periodic = true;
  box.L = L;
  System sys(p, 0.1, box);
  int k = 0;
  for (int a = 0; a < cells; ++a)
    for (int b = 0; b < cells; ++b)
      for (int c = 0; c < cells; ++c)
        for (const Vec3& s : lat.sites) {
          Vec3 v;
          v[k % 3] = (k % 2 ? -u : u);
          ++k;
          sys.particles().add({(a + s.x + 0.25) * side, (b + s.y + 0.25) * side, (c + s.z + 0.25) * side}, v);
        }
  const Particles& q = std::as_const(sys).particles();
  for (std::size_t i = 0; i < q.size(); ++i)
    for (std::size_t j = i + 1; j < q.size(); ++j) {
      ImageShift shift;
      const Vec3 r = box.minimum_image(q.x[i], q.x[j], shift);
      if (std::abs(norm(r) - d) < 1e-6 * d)
        sys.contacts().add(static_cast<int32_t>(i), static_cast<int32_t>(j), new_contact_state(normalized(r)), shift);
    }
  sys.initialize();
  return sys;
}

struct Case {
  double delta, force;  // a row of the table of 2.1: F_n(delta) / F_c
};

TEST(VirialPressure, LatticesAtAKnownOverlapGiveTheClosedForm) {
  const double r1 = ice_params().r1;
  // Compressed (delta = 2, 5 delta_c) and stretched to the maximum attraction (delta = -3^(-2/3)).
  for (const Case c : {Case{2.0, 0.885107}, Case{5.0, 5.740016}, Case{-std::pow(3.0, -2.0 / 3.0), -1.0}}) {
    for (const Lattice* lat : {&kSimpleCubic, &kFaceCentred}) {
      for (const double u : {0.0, 0.3}) {
        SCOPED_TRACE(::testing::Message() << "delta " << c.delta << ", " << lat->bonds_per_monomer << " bonds, u " << u);
        const int cells = lat == &kSimpleCubic ? 4 : 3;
        const System sys = lattice_state(*lat, cells, c.delta, u);
        const double n = static_cast<double>(sys.particles().size());
        ASSERT_EQ(sys.contacts().size(), static_cast<std::size_t>(n * lat->bonds_per_monomer / 2)) << "a bond is missing";
        const double d = 2 * r1 - c.delta, L = sys.box().L;
        const double expected = (n * u * u + n * lat->bonds_per_monomer * d * c.force / 2) / (3 * L * L * L);
        EXPECT_NEAR(virial_pressure(sys), expected, 2e-6 * std::abs(expected));
        if (u == 0) {
          const double closed = (lat == &kSimpleCubic ? 1.0 : 2 * std::sqrt(2.0)) * c.force / (d * d);
          EXPECT_NEAR(virial_pressure(sys), closed, 2e-6 * std::abs(closed));
        }
      }
    }
  }
}

// An open box has no pressure (6.4 is defined for the periodic cell only).
TEST(VirialPressure, OpenBoxHasNone) {
  System sys(ice_params(), 0.1);
  sys.particles().add({0, 0, 0});
  sys.particles().add({2 * ice_params().r1 - 2.0, 0, 0});
  sys.initialize();
  ASSERT_EQ(sys.contacts().size(), 1u);
  EXPECT_EQ(virial_pressure(sys), 0.0);
}

}  // namespace
