// docs/physics.md Section 10 item 14: rigid-motion invariance. Rigidly translating, rotating, boosting or
// spinning a pair (pointers co-rotating, 2.4) leaves delta, |zeta|, |xi|, phi_t and the energies
// unchanged, to 1e-10 (code units) over 1000 steps.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"

namespace {

using namespace dustagg;
using dustagg::tsupport::ice_params;
using dustagg::tsupport::ScopedThreads;

constexpr double kTol = 1e-10;

struct Invariants {
  double delta, zeta, xi, phi;
  ChannelEnergy stored;
};

Invariants invariants(const ContactParams& p, const Vec3& x1, const Vec3& x2, const ContactState& s) {
  const ContactGeometry g = contact_geometry(x1 - x2, p.r1);
  return {g.delta, norm(sliding::displacement(sliding::w_vector(s.n1, s.n2, p.r1), g.nc)),
          norm(rolling::displacement(s.n1, s.n2, p.R)), s.phi, contact_energy(p, s, g)};
}

Invariants invariants(const System& sys) {
  const auto [i, j] = sys.contacts().pair.at(0);
  return invariants(sys.params(), sys.particles().x[i], sys.particles().x[j], sys.contacts().state[0]);
}

void expect_same(const Invariants& a, const Invariants& b, const std::string& where) {
  EXPECT_NEAR(a.delta, b.delta, kTol) << where;
  EXPECT_NEAR(a.zeta, b.zeta, kTol) << where;
  EXPECT_NEAR(a.xi, b.xi, kTol) << where;
  EXPECT_NEAR(a.phi, b.phi, kTol) << where;
  EXPECT_NEAR(a.stored.normal, b.stored.normal, kTol) << where;
  EXPECT_NEAR(a.stored.slide, b.stored.slide, kTol) << where;
  EXPECT_NEAR(a.stored.roll, b.stored.roll, kTol) << where;
  EXPECT_NEAR(a.stored.twist, b.stored.twist, kTol) << where;
}

// A pair near equilibrium with a finite tangential state below every threshold.
struct PairState {
  Vec3 x1, x2;
  ContactState s;
};
PairState tilted_pair(const ContactParams& p) {
  const Vec3 nc = normalized(Vec3{1, 0.3, -0.2});
  PairState ps;
  ps.x2 = {0, 0, 0};
  ps.x1 = (2 * p.r1 - jkr::kDelta0 - 0.05) * nc;
  ps.s = new_contact_state(nc);
  ps.s.n1 = rotate(ps.s.n1, {0.0011, -0.0007, 0.0009});
  ps.s.n2 = rotate(ps.s.n2, {-0.0005, 0.0012, 0.0004});
  ps.s.phi = 0.004;
  return ps;
}

const Vec3 kRotation{0.7, -1.9, 0.4};  // about 2.1 rad about a skew axis
const Vec3 kShift{1234.5, -678.9, 2500.25};

TEST(RigidMotion, StaticRotationAndTranslationAreSymmetries) {
  // Invariants unchanged and loads covariant (F' = Q F, M' = Q M) under x -> Q x + T, n -> Q n.
  const ContactParams p = ice_params();
  const PairState a = tilted_pair(p);
  const Mat3 q = rotation_matrix(kRotation);
  PairState b = a;
  b.x1 = q * a.x1 + kShift;
  b.x2 = q * a.x2 + kShift;
  b.s.n1 = q * a.s.n1;
  b.s.n2 = q * a.s.n2;
  b.s.nc_prev = q * a.s.nc_prev;
  const Invariants ia = invariants(p, a.x1, a.x2, a.s), ib = invariants(p, b.x1, b.x2, b.s);
  ASSERT_GT(ia.zeta, 0.05);
  ASSERT_GT(ia.xi, 0.05);
  expect_same(ia, ib, "static");
  ContactState sa = a.s, sb = b.s;
  ChannelEnergy da, db;
  const ContactLoad la = evaluate_contact(p, contact_geometry(a.x1 - a.x2, p.r1), ContactKinematics{}, 0.0, sa, da);
  const ContactLoad lb = evaluate_contact(p, contact_geometry(b.x1 - b.x2, p.r1), ContactKinematics{}, 0.0, sb, db);
  const double fs = norm(la.force1), ms = norm(la.torque1) + norm(la.torque2);
  EXPECT_LT(norm(q * la.force1 - lb.force1), 1e-10 * fs);
  EXPECT_LT(norm(q * la.torque1 - lb.torque1), 1e-10 * ms);
  EXPECT_LT(norm(q * la.torque2 - lb.torque2), 1e-10 * ms);
}

System make_pair(const PairState& ps, const Vec3& v, const Vec3& omega, double dt) {
  ContactParams p = ice_params();
  p.without_friction();  // purely elastic: no threshold decision that round-off could flip
  System sys(p, dt);
  sys.particles().add(ps.x1, v, omega);
  sys.particles().add(ps.x2, v, omega);
  sys.contacts().add(0, 1, ps.s);
  sys.initialize();
  return sys;
}

TEST(RigidMotion, RotatedTranslatedBoostedPairEvolvesIdentically) {
  // The same oscillating pair, and a copy rotated by Q, shifted by T and given a uniform velocity
  // V: 1000 steps of dt = 0.1 give the same invariants at every step.
  ScopedThreads one(1);
  const ContactParams p = ice_params();
  const PairState a = tilted_pair(p);
  const Mat3 q = rotation_matrix(kRotation);
  PairState b = a;
  b.x1 = q * a.x1 + kShift;
  b.x2 = q * a.x2 + kShift;
  b.s.n1 = q * a.s.n1;
  b.s.n2 = q * a.s.n2;
  b.s.nc_prev = q * a.s.nc_prev;
  System ref = make_pair(a, {}, {}, 0.1);
  System moved = make_pair(b, {0.3, -0.2, 0.45}, {}, 0.1);
  double swing = 0;  // how much the pair actually moves internally
  const Invariants start = invariants(ref);
  for (int k = 1; k <= 1000; ++k) {
    ref.step();
    moved.step();
    const Invariants ir = invariants(ref);
    swing = std::max(swing, std::abs(ir.zeta - start.zeta) + std::abs(ir.phi - start.phi));
    expect_same(ir, invariants(moved), "step " + std::to_string(k));
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(swing, 0.01) << "the reference pair should oscillate";
}

TEST(RigidMotion, FreeSpinAboutThePairAxis) {
  // An equilibrated pair (delta0, pointers along -+n_c, no twist) in free rigid spin about its axis,
  // translating uniformly: nothing changes. (A rigid spin about any other axis needs a centripetal
  // JKR force, which stretches delta at O(Omega^2); that is physics, not a broken symmetry.)
  ScopedThreads one(1);
  const ContactParams p = ice_params();
  const Vec3 nc = normalized(Vec3{-0.4, 0.8, 0.45});
  PairState ps;
  ps.x2 = kShift;
  ps.x1 = kShift + (2 * p.r1 - jkr::kDelta0) * nc;
  ps.s = new_contact_state(nc);
  const double spin = 0.01;  // 10 rad over the run
  System sys = make_pair(ps, {0.1, 0.05, -0.2}, spin * nc, 0.1);
  const Invariants start = invariants(sys);
  const double e0 = sys.energy().total();
  for (int k = 1; k <= 1000; ++k) {
    sys.step();
    expect_same(start, invariants(sys), "step " + std::to_string(k));
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_NEAR(sys.energy().total(), e0, kTol);
  // The spin is still there.
  EXPECT_NEAR(dot(sys.particles().omega[0], nc), spin, kTol);
  EXPECT_NEAR(dot(sys.particles().omega[1], nc), spin, kTol);
}

TEST(RigidMotion, FreeSpinAboutAPerpendicularAxis) {
  // The pair tumbling end over end with angular velocity Omega about an axis a perpendicular to n_c,
  // bodies spinning with Omega too (pointers co-rotating): an exact steady state once the JKR
  // attraction supplies the centripetal force, F_n(delta) = -Omega^2 d/2 (m1 = 1). Then delta stays
  // put and zeta = xi = phi = 0. Omega = 1e-4 keeps Verlet's O((Omega dt)^3) phase error per step far
  // below 1e-10 over 1000 steps, while the bodies turn by 0.01 rad: pointers that did not follow
  // their body would show |zeta| ~ 2 r1 x 0.01 ~ 2.4.
  ScopedThreads one(1);
  const ContactParams p = ice_params();
  const double omega = 1e-4;
  const Vec3 nc = normalized(Vec3{0.3, -0.5, 0.8});
  const Vec3 axis = normalized(cross(nc, Vec3{1, 0, 0}));
  double lo = 0, hi = jkr::kDelta0;  // F_n increases with delta on the physical branch
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (jkr::force(mid) < -omega * omega * 0.5 * (2 * p.r1 - mid) ? lo : hi) = mid;
  }
  const double d = 2 * p.r1 - 0.5 * (lo + hi);
  const Vec3 v_com{0.02, -0.01, 0.03};
  PairState ps;
  ps.x1 = kShift + 0.5 * d * nc;
  ps.x2 = kShift - 0.5 * d * nc;
  ps.s = new_contact_state(nc);
  ContactParams pf = p;
  pf.without_friction();
  System sys(pf, 0.1);
  sys.particles().add(ps.x1, v_com + omega * cross(axis, 0.5 * d * nc), omega * axis);
  sys.particles().add(ps.x2, v_com - omega * cross(axis, 0.5 * d * nc), omega * axis);
  sys.contacts().add(0, 1, ps.s);
  sys.initialize();
  const Invariants start = invariants(sys);
  EXPECT_LT(start.delta, jkr::kDelta0);  // stretched a little by the centrifugal pull
  for (int k = 1; k <= 1000; ++k) {
    sys.step();
    expect_same(start, invariants(sys), "step " + std::to_string(k));
    if (::testing::Test::HasFailure()) break;
  }
  // The pair did turn: n_c moved by Omega t = 0.01 rad.
  const Vec3 nc_end = normalized(sys.particles().x[0] - sys.particles().x[1]);
  EXPECT_NEAR(std::acos(dot(nc, nc_end)), omega * sys.time(), 1e-9);
}

}  // namespace
