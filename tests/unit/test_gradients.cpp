// docs/physics.md Section 10 item 4 (and 2.8): forces and torques of the contact law are exact gradients
// of U = U_n + U_s + U_r + U_t, and the pair exerts no net torque.
//
// The torque on particle i is -dU/dtheta_i, theta_i a small rotation of particle i: it turns the
// body-fixed pointer n_i, and its component along n_c turns the twist angle (d phi = dtheta_1.n_c
// for particle 1, -dtheta_2.n_c for particle 2, from d phi/dt = (w1 - w2).n_c, 2.7).
// Friction thresholds are infinite (no inelastic corrections) and dt = 0 (phi does not advance),
// so evaluate_contact returns the bare elastic loads of the given state.
#include <gtest/gtest.h>

#include "dustagg/engine/random.hpp"
#include "dustagg/physics/contact_law.hpp"

namespace {

using namespace dustagg;

ContactParams elastic_params() {
  ContactParams p = ContactParams::from(derive_constants(Material::ice()));
  p.without_friction();
  return p;
}

struct Geometry {
  Vec3 x1, x2;
  ContactState s;
};

double total_energy(const ContactParams& p, const Geometry& c) {
  return contact_energy(p, c.s, contact_geometry(c.x1 - c.x2, p.r1)).total();
}

Geometry random_geometry(Rng& rng, const ContactParams& p) {
  Geometry c;
  c.x2 = 3 * p.r1 * Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
  const Vec3 nc = rng.unit_vector();
  const double delta = -0.9 + 5.9 * rng.uniform();
  c.x1 = c.x2 + (2 * p.r1 - delta) * nc;
  // Pointers tilted off +-n_c by up to 0.02 rad: |zeta|, |xi| up to a few delta_c, a finite twist.
  c.s = new_contact_state(nc);
  c.s.n1 = rotate(c.s.n1, 0.02 * rng.uniform() * rng.unit_vector());
  c.s.n2 = rotate(c.s.n2, 0.02 * rng.uniform() * rng.unit_vector());
  c.s.phi = 0.05 * (2 * rng.uniform() - 1);
  return c;
}

ContactLoad elastic_load(const ContactParams& p, const Geometry& c) {
  ContactState s = c.s;
  ChannelEnergy dis;
  const ContactLoad l = evaluate_contact(p, contact_geometry(c.x1 - c.x2, p.r1), ContactKinematics{}, 0.0, s, dis);
  EXPECT_EQ(s.n1, c.s.n1) << "no correction expected with infinite thresholds";
  EXPECT_EQ(s.n2, c.s.n2);
  EXPECT_EQ(s.phi, c.s.phi) << "dt = 0 must not advance the twist";
  EXPECT_EQ(dis.total(), 0.0);
  return l;
}

// -dU/dtheta_i by central differences, particle i = 1 or 2.
Vec3 numeric_torque(const ContactParams& p, const Geometry& c, int particle, double h) {
  const Vec3 nc = normalized(c.x1 - c.x2);
  Vec3 m;
  for (int a = 0; a < 3; ++a) {
    double u[2];
    for (int sgn = 0; sgn < 2; ++sgn) {
      Vec3 theta;
      theta[a] = sgn == 0 ? h : -h;
      Geometry g = c;
      if (particle == 1) { g.s.n1 = rotate(c.s.n1, theta); g.s.phi += dot(theta, nc); }
      else { g.s.n2 = rotate(c.s.n2, theta); g.s.phi -= dot(theta, nc); }
      u[sgn] = total_energy(p, g);
    }
    m[a] = -(u[0] - u[1]) / (2 * h);
  }
  return m;
}

Vec3 numeric_force(const ContactParams& p, const Geometry& c, double h) {
  Vec3 f;
  for (int a = 0; a < 3; ++a) {
    Geometry gp = c, gm = c;
    gp.x1[a] += h;
    gm.x1[a] -= h;
    f[a] = -(total_energy(p, gp) - total_energy(p, gm)) / (2 * h);
  }
  return f;
}

void expect_vec_rel(const Vec3& got, const Vec3& want, double rel, const char* what, int trial) {
  const double tol = rel * norm(want);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(got[a], want[a], tol) << what << " component " << a << " trial " << trial;
}

TEST(ContactGradients, ForceIsMinusGradientOfTotalEnergy) {
  const ContactParams p = elastic_params();
  Rng rng(20240601);
  for (int trial = 0; trial < 50; ++trial) {
    const Geometry c = random_geometry(rng, p);
    const ContactLoad l = elastic_load(p, c);
    expect_vec_rel(l.force1, numeric_force(p, c, 1e-4), 1e-6, "F1", trial);
  }
}

TEST(ContactGradients, TorquesAreMinusGradientsWrtPointerRotations) {
  const ContactParams p = elastic_params();
  Rng rng(777);
  for (int trial = 0; trial < 50; ++trial) {
    const Geometry c = random_geometry(rng, p);
    const ContactLoad l = elastic_load(p, c);
    expect_vec_rel(l.torque1, numeric_torque(p, c, 1, 1e-6), 1e-6, "M1", trial);
    expect_vec_rel(l.torque2, numeric_torque(p, c, 2, 1e-6), 1e-6, "M2", trial);
  }
}

TEST(ContactGradients, EachTangentialChannelContributes) {
  // Guards the test above against a geometry too tame to see a channel: every random state has
  // non-negligible sliding, rolling and twisting energy.
  const ContactParams p = elastic_params();
  Rng rng(20240601);
  for (int trial = 0; trial < 50; ++trial) {
    const Geometry c = random_geometry(rng, p);
    const ChannelEnergy e = contact_energy(p, c.s, contact_geometry(c.x1 - c.x2, p.r1));
    EXPECT_GT(e.slide, 1e-6);
    EXPECT_GT(e.roll, 1e-6);
    EXPECT_GT(e.twist, 0.0);
  }
}

TEST(ContactGradients, NoNetTorque) {
  // 2.8: x1 x F1 + x2 x F2 + M1 + M2 = 0 exactly (item 4: to 1e-12 of the force/torque scale).
  const ContactParams p = elastic_params();
  Rng rng(4242);
  for (int trial = 0; trial < 200; ++trial) {
    const Geometry c = random_geometry(rng, p);
    const ContactLoad l = elastic_load(p, c);
    const Vec3 total = cross(c.x1, l.force1) + cross(c.x2, -l.force1) + l.torque1 + l.torque2;
    const double scale = (norm(c.x1) + norm(c.x2)) * norm(l.force1) + norm(l.torque1) + norm(l.torque2);
    EXPECT_LT(norm(total), 1e-12 * scale) << "trial " << trial;
  }
}

}  // namespace

namespace {

using namespace dustagg;

TEST(PointerCorrections, NothingToCorrectAtTheThresholdItself) {
  // A contact re-evaluated right after its correction can have |zeta|^2 above zeta_crit^2 by an
  // ulp while sqrt(|zeta|^2) rounds to zeta_crit: the excess is then exactly zero and its
  // direction 0/0. The corrections must leave the pointers alone (this made the virial pressure
  // of a compression NaN now and then).
  const Vec3 n1{0.6, 0.8, 0.0}, n2{-0.6, 0.8, 0.0}, v{1e-3, 0.0, 0.0};
  const double crit = 1e-3, r1 = 1.0;
  Vec3 a = n1, b = n2;
  sliding::correct(a, b, v, crit, crit, r1);
  EXPECT_TRUE(a == n1 && b == n2);
  rolling::correct(a, b, v, crit, crit, r1);
  EXPECT_TRUE(a == n1 && b == n2);
  // Just above the threshold they do move the pointers, and keep them finite and unit.
  sliding::correct(a, b, 1.5 * v, 1.5 * crit, crit, r1);
  EXPECT_FALSE(a == n1);
  EXPECT_NEAR(norm(a), 1.0, 1e-15);
  EXPECT_NEAR(norm(b), 1.0, 1e-15);
}

}  // namespace
