#pragma once
// Bit-for-bit comparison of two steppers' states (any backends): the engine's determinism and
// backend tests assert with these.
#include <gtest/gtest.h>

#include <cstring>
#include <span>
#include <vector>

#include "dustagg/engine/stepper.hpp"

namespace dustagg::tsupport {

template <class T, class A, class B>
bool same_bits(const std::vector<T, A>& a, const std::vector<T, B>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
inline bool same_bits(const ChannelEnergy& a, const ChannelEnergy& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
inline bool same_bits(const ContactLoad& a, const ContactLoad& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The index of the first particle whose entry of `a` and `b` differ, or -1.
inline long first_difference(std::span<const Vec3> a, std::span<const Vec3> b) {
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(Vec3)) != 0) return static_cast<long>(i);
  return a.size() == b.size() ? -1 : static_cast<long>(std::min(a.size(), b.size()));
}

inline void expect_same_state(const Stepper& a, const Stepper& b) {
  EXPECT_EQ(a.step_count(), b.step_count());
  // Field by field: the struct's padding is not state (a checkpoint stores the fields by name).
  const ContactParams &ca = a.params(), &cb = b.params();
  const double da[] = {ca.r1, ca.R, ca.I1, ca.k_s, ca.k_r, ca.k_t, ca.xi_s_crit, ca.xi_crit, ca.phi_crit, ca.delta_break, ca.damping};
  const double db[] = {cb.r1, cb.R, cb.I1, cb.k_s, cb.k_r, cb.k_t, cb.xi_s_crit, cb.xi_crit, cb.phi_crit, cb.delta_break, cb.damping};
  EXPECT_EQ(std::memcmp(da, db, sizeof da), 0) << "contact-law coefficients";
  EXPECT_EQ(ca.slip_books_work, cb.slip_books_work);
  EXPECT_EQ(ca.creation_books_potential, cb.creation_books_potential);
  EXPECT_TRUE(same_bits(a.time(), b.time())) << a.time() << " vs " << b.time();
  const Particles &pa = a.particles(), &pb = b.particles();
  EXPECT_EQ(first_difference(pa.x, pb.x), -1) << "positions";
  EXPECT_EQ(first_difference(pa.v, pb.v), -1) << "velocities";
  EXPECT_EQ(first_difference(pa.omega, pb.omega), -1) << "spins";
  EXPECT_EQ(first_difference(pa.force, pb.force), -1) << "forces";
  EXPECT_EQ(first_difference(pa.torque, pb.torque), -1) << "torques";
  EXPECT_TRUE(same_bits(a.contacts().pair, b.contacts().pair)) << "contact pairs";
  ASSERT_EQ(a.contacts().size(), b.contacts().size());
  for (std::size_t c = 0; c < a.contacts().size(); ++c) {
    const ContactState &sa = a.contacts().state[c], &sb = b.contacts().state[c];
    ASSERT_TRUE(sa.n1 == sb.n1 && sa.n2 == sb.n2 && sa.nc_prev == sb.nc_prev && same_bits(sa.phi, sb.phi))
        << "contact state " << c;
    ASSERT_TRUE(same_bits(a.contacts().dissipated[c], b.contacts().dissipated[c])) << "contact books " << c;
    ASSERT_TRUE(a.contacts().shift[c] == b.contacts().shift[c]) << "contact image shift " << c;
  }
  EXPECT_TRUE(same_bits(a.broken_books(), b.broken_books())) << "books of broken contacts";
  EXPECT_TRUE(same_bits(a.created_energy(), b.created_energy())) << "E_create";
  EXPECT_TRUE(same_bits(a.particle_books(), b.particle_books())) << "monomer books";
}

}  // namespace dustagg::tsupport
