// docs/physics.md Section 10 items 8-10: quasi-static rolling, sliding and twisting. Kinematic tests:
// positions and body rotations are prescribed increment by increment (partner 2 fixed at the
// origin), and the contact law is driven directly through evaluate_contact, which applies the
// inelastic pointer corrections and books the exact dissipation (2.5-2.7, 2.9).
//
// Tolerances: item 8 states 0.2% for the rolling dissipation; items 9 and 10 state the expected
// values (and measured convergence ratios) but no tolerance, so the same 0.2% is used for their
// dissipation. The plateau force/torques are printed to 4-5 digits and carry an O((xi/r1)^2)
// geometric difference from the full 3-D pointer vectors (A23); they are checked to rel 1e-4.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "helpers.hpp"

namespace {

using namespace dustagg;
using dustagg::tsupport::ice_params;

constexpr double kPlateauRel = 1e-4;
const Vec3 kZ{0, 0, 1};
const Vec3 kX{1, 0, 0};

double contact_distance() { return 2 * ice_params().r1 - jkr::kDelta0; }

TEST(QuasiStaticRolling, NinetyDegreeRollCostsERoll) {
  // Item 8: particle 1 rolls without slip 90 degrees about the fixed particle 2 at d = 2 r1 - delta0.
  // "Without slip" in the pointer model means zeta = 0: when the centre of 1 orbits by theta about
  // z, body 1 turns by 2 theta (then n1 - n2 stays parallel to n_c) and |xi| grows by r1 dtheta,
  // which makes the saturated dissipation k_r xi_crit (pi r1/2 - xi_crit) = 11.8752 = 0.99491 E_roll.
  const ContactParams p = ice_params();
  const double d = contact_distance();
  const int n = 100000;
  const double dtheta = 0.5 * std::numbers::pi / n;
  ContactState s = new_contact_state(kX);
  ChannelEnergy dis;
  ContactLoad load;
  Vec3 nc = kX;
  for (int k = 1; k <= n; ++k) {
    nc = rotate(kX, (k * dtheta) * kZ);
    s.n1 = normalized(rotate(s.n1, (2 * dtheta) * kZ));  // body 1 turns; body 2 is at rest
    load = evaluate_contact(p, contact_geometry(d * nc, p.r1), ContactKinematics{}, 0.0, s, dis);
  }
  const double e_roll = dustagg::tsupport::ice_constants().E_roll;
  EXPECT_NEAR(dis.roll, 11.8752, 0.002 * 11.8752);
  EXPECT_NEAR(dis.roll / e_roll, 0.99491, 0.002 * 0.99491);
  // No slip: no sliding dissipation (only round-off from the second-order effects of the rolling
  // correction on n1 - n2).
  EXPECT_LT(std::abs(dis.slide), 1e-6 * dis.roll);
  EXPECT_EQ(dis.twist, 0.0);
  // Saturated rolling torque k_r R xi_crit = 3.7993 (= M_roll), opposing the roll (about -z).
  EXPECT_NEAR(norm(load.torque1), 3.7993, kPlateauRel * 3.7993);
  EXPECT_LT(dot(load.torque1, kZ), 0.0);
  EXPECT_NEAR(norm(rolling::displacement(s.n1, s.n2, p.R)), p.xi_crit, 1e-6 * p.xi_crit);
  // The partner feels the opposite rolling torque; no net force from rolling.
  EXPECT_NEAR(norm(load.torque1 + load.torque2), 0.0, 1e-3 * norm(load.torque1));
}

TEST(QuasiStaticRolling, ElasticBelowThreshold) {
  // Below xi_crit the roll is elastic: rolling back returns to the initial state without loss.
  const ContactParams p = ice_params();
  const double d = contact_distance();
  const int n = 1000;
  const double total = 0.5 * p.xi_crit / p.r1;  // orbit angle that makes |xi| = xi_crit / 2
  ContactState s = new_contact_state(kX);
  ChannelEnergy dis;
  for (int k = 1; k <= 2 * n; ++k) {
    const int j = k <= n ? k : 2 * n - k;
    const double sgn = k <= n ? 1.0 : -1.0;
    s.n1 = normalized(rotate(s.n1, (sgn * 2 * total / n) * kZ));
    evaluate_contact(p, contact_geometry(d * rotate(kX, (j * total / n) * kZ), p.r1), ContactKinematics{}, 0.0, s, dis);
  }
  EXPECT_EQ(dis.roll, 0.0);
  EXPECT_EQ(dis.slide, 0.0);
  EXPECT_NEAR(norm(s.n1 + kX), 0.0, 1e-12);
}

TEST(QuasiStaticSliding, PlateauAndDissipation) {
  // Item 9: particle 1 translated tangentially on the sphere d = const without spin, orbit angle
  // theta = 0.2 rad in 2e5 increments. Plateau force k_s xi_s,crit |w.n_c|/d = 0.7274 F_c; dissipation
  // k_s xi_s,crit (2 r1 theta - xi_s,crit) = 33.998 (spec: ratio 1.0002 with 2e5 increments).
  const ContactParams p = ice_params();
  const double d = contact_distance();
  const double theta = 0.2;
  const int n = 200000;
  ContactState s = new_contact_state(kX);
  ChannelEnergy dis;
  ContactLoad load;
  Vec3 nc = kX;
  for (int k = 1; k <= n; ++k) {
    nc = rotate(kX, (theta * k / n) * kZ);
    load = evaluate_contact(p, contact_geometry(d * nc, p.r1), ContactKinematics{}, 0.0, s, dis);
  }
  const double expected = p.k_s * p.xi_s_crit * (2 * p.r1 * theta - p.xi_s_crit);
  EXPECT_NEAR(expected, 33.998, 0.0005);  // the spec's number, as a check of the formula used
  EXPECT_NEAR(dis.slide, expected, 0.002 * expected);
  // Tangential force on 1 at the plateau, opposing the motion (direction z x n_c).
  const Vec3 ft = load.force1 - dot(load.force1, nc) * nc;
  EXPECT_NEAR(norm(ft), 0.7274, kPlateauRel * 0.7274);
  EXPECT_LT(dot(ft, cross(kZ, nc)), 0.0);
  EXPECT_NEAR(norm(sliding::displacement(sliding::w_vector(s.n1, s.n2, p.r1), nc)), p.xi_s_crit, 1e-4 * p.xi_s_crit);
  // No rolling dissipation: the sliding correction leaves n1 + n2 alone to first order.
  EXPECT_LT(std::abs(dis.roll), 1e-6 * dis.slide);
  EXPECT_EQ(dis.twist, 0.0);
}

class QuasiStaticTwisting : public ::testing::TestWithParam<double> {};

TEST_P(QuasiStaticTwisting, PlateauAndDissipation) {
  // Item 10: rotate 1 about n_c by Phi (both signs): torque plateau k_t phi_crit = 7.0862, opposing
  // the twist; E_dis,t = k_t phi_crit (|Phi| - phi_crit). Driven through the twist integrator with
  // dt = 1 and (w1 - w2) = dPhi n_c per increment, 1e5 increments.
  const double big_phi = GetParam();
  const ContactParams p = ice_params();
  const double d = contact_distance();
  const int n = 100000;
  const double dphi = big_phi / n;
  ContactState s = new_contact_state(kX);
  ChannelEnergy dis;
  ContactLoad load;
  ContactKinematics kin;
  kin.dw_old = kin.dw_pred = dphi * kX;
  for (int k = 1; k <= n; ++k) {
    s.n1 = normalized(rotate(s.n1, dphi * kX));
    load = evaluate_contact(p, contact_geometry(d * kX, p.r1), kin, 1.0, s, dis);
  }
  const double expected = 7.0862 * (std::abs(big_phi) - 0.0198944);
  EXPECT_NEAR(dis.twist, expected, 0.002 * expected);
  EXPECT_NEAR(std::abs(s.phi), p.phi_crit, 1e-12);
  EXPECT_NEAR(-dot(load.torque1, kX), std::copysign(7.0862, big_phi), kPlateauRel * 7.0862);
  EXPECT_NEAR(dot(load.torque2, kX), std::copysign(7.0862, big_phi), kPlateauRel * 7.0862);
  EXPECT_EQ(dis.slide, 0.0);
  EXPECT_EQ(dis.roll, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Item10, QuasiStaticTwisting, ::testing::Values(0.2, -0.2),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return std::string(info.param > 0 ? "Positive" : "Negative");
                         });

}  // namespace
