// The energy books per channel (docs/physics.md 2.9) through the engine's step, not through the
// contact law alone: a pair driven along a prescribed path, where the dissipation of each friction
// channel must be its saturated force or moment times the distance or angle slipped (2.5-2.7 and
// Section 10 items 8-10), in both booking modes (docs/physics-choices.md); a freely oscillating pair
// with relaxation damping (Section 4), whose booked damping is checked against the decay law and
// against the test's own integral of c v_n^2; and E_create against the JKR energy at the overlap a
// contact is made with (2.3, A31).
//
// The drive: before each step the test sets every velocity and spin so that velocity Verlet's
// predictor (3.1: dx = v dt + F dt^2 / 2m, theta = omega dt + M dt^2 / 2I) moves and turns each
// particle by exactly the prescribed increments. The engine then does everything else as in a
// collision: pointer rotation, contact evaluation, slips, the twist integrator, booking.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "helpers.hpp"

namespace {

using namespace dustagg;
using dustagg::tsupport::ice_params;
using dustagg::tsupport::ScopedThreads;

const Vec3 kX{1, 0, 0}, kZ{0, 0, 1};

// Section 1.2 values (code units), for the checks that do not need more than their digits.
constexpr double kSlidePlateau = 0.7274;  // k_s xi_s,crit |w.n_c| / d at d = 2 r1 - delta0 (item 9)
constexpr double kRollPlateau = 3.7993;   // k_r R xi_crit = M_roll (item 8)
constexpr double kTwistPlateau = 7.0862;  // k_t phi_crit = M_twist (item 10)

// Two monomers at rest at centre distance d on the x axis, particle 0 at +d x (n_c = +x), contact made.
System pair_at(double d, const ContactParams& p, double dt) {
  System sys(p, dt);
  sys.particles().add({d, 0, 0});
  sys.particles().add({0, 0, 0});
  sys.contacts().add(0, 1, new_contact_state(kX));
  sys.initialize();
  return sys;
}

double contact_distance() { return 2 * ice_params().r1 - jkr::kDelta0; }

// One step that moves particle i by dx[i] and turns it by dth[i] (the predictor's increments);
// returns the work the drive did on the pair over the step, by the trapezoid rule on the contact
// forces and torques at the two time levels (the drive supplies minus those).
double driven_step(System& sys, const std::array<Vec3, 2>& dx, const std::array<Vec3, 2>& dth) {
  const double dt = sys.dt(), inertia = sys.params().I1;  // m1 = 1
  std::array<Vec3, 2> f0, m0;
  {
    Particles& p = sys.particles();
    for (std::size_t i = 0; i < 2; ++i) {
      f0[i] = p.force[i];
      m0[i] = p.torque[i];
      p.v[i] = dx[i] / dt - (0.5 * dt) * p.force[i];
      p.omega[i] = dth[i] / dt - (0.5 * dt / inertia) * p.torque[i];
    }
  }
  sys.step();
  const Particles& p = std::as_const(sys).particles();
  double work = 0;
  for (std::size_t i = 0; i < 2; ++i) work -= 0.5 * (dot(f0[i] + p.force[i], dx[i]) + dot(m0[i] + p.torque[i], dth[i]));
  return work;
}

enum class Channel { Slide, Roll, Twist };
const char* name_of(Channel c) { return c == Channel::Slide ? "Slide" : (c == Channel::Roll ? "Roll" : "Twist"); }

struct DriveCase {
  Channel channel;
  bool books_work;  // ContactParams::slip_books_work
  double sign;      // direction of the drive
};

struct DriveResult {
  EnergyBooks books0, books;
  double work = 0;
  double k = 0, x_crit = 0, path = 0, per_step = 0;  // the channel's spring, threshold, driven path, its step
  Vec3 force0, torque0;                              // on particle 0 after the last step
  double phi = 0;
};

// Items 8-10 as drives: sliding, particle 0 orbits the fixed particle 1 by 0.2 rad without spin (the
// sliding displacement travels 2 r1 per radian); rolling, it orbits by 90 degrees while its body
// turns twice as fast (no slip; xi travels r1 per radian); twisting, body 0 turns by 0.2 rad about
// n_c. Each in n increments of one step (dt = 0.1).
DriveResult drive(const DriveCase& c, int n) {
  ScopedThreads one(1);
  ContactParams p = ice_params();
  p.slip_books_work = c.books_work;
  const double d = contact_distance();
  System sys = pair_at(d, p, 0.1);
  DriveResult r;
  r.books0 = sys.energy();
  const double total = c.channel == Channel::Roll ? 0.5 * std::numbers::pi : 0.2;
  const double step = c.sign * total / n;
  for (int k = 1; k <= n; ++k) {
    std::array<Vec3, 2> dx{}, dth{};
    if (c.channel == Channel::Twist) {
      dth[0] = step * kX;
    } else {
      dx[0] = d * rotate(kX, (k * step) * kZ) - std::as_const(sys).particles().x[0];
      if (c.channel == Channel::Roll) dth[0] = (2 * step) * kZ;
    }
    r.work += driven_step(sys, dx, dth);
  }
  r.books = sys.energy();
  const Particles& pp = std::as_const(sys).particles();
  r.force0 = pp.force[0];
  r.torque0 = pp.torque[0];
  r.phi = sys.contacts().state[0].phi;
  switch (c.channel) {
    case Channel::Slide: r.k = p.k_s; r.x_crit = p.xi_s_crit; r.path = 2 * p.r1 * total; r.per_step = 2 * p.r1 * total / n; break;
    case Channel::Roll: r.k = p.k_r; r.x_crit = p.xi_crit; r.path = p.r1 * total; r.per_step = p.r1 * total / n; break;
    case Channel::Twist: r.k = p.k_t; r.x_crit = p.phi_crit; r.path = total; r.per_step = total / n; break;
  }
  return r;
}

double channel_of(const ChannelEnergy& e, Channel c) {
  return c == Channel::Slide ? e.slide : (c == Channel::Roll ? e.roll : e.twist);
}

class DrivenPair : public ::testing::TestWithParam<DriveCase> {};

TEST_P(DrivenPair, DissipationIsThePlateauTimesThePathSlipped) {
  const DriveCase c = GetParam();
  const int n = 20000;
  const DriveResult r = drive(c, n);
  const double dis = channel_of(r.books.dissipated, c.channel);
  // Once saturated the spring holds k x_c; every further step slips by the step's increment s.
  // The work rule books k x_c s per slipping step: k x_c (path - x_c) in all. The exact drop books
  // k x_c s + k s^2 / 2: k (path - x_c)(x_c + s / 2).
  const double slipped = r.path - r.x_crit;
  const double expected = r.k * slipped * (r.x_crit + (c.books_work ? 0.0 : 0.5 * r.per_step));
  // Twisting is a scalar: the relation holds to round-off but for the one step that crosses the
  // threshold, which can differ from a full slip by at most k s^2 / 2. Sliding and rolling carry the
  // O((x_c / r1)^2) geometry of the pointer vectors (A23): measured 2.4e-6 (sliding) and 3.3e-5
  // (rolling) at these 2e4 steps, so 2e-4, ten times tighter than the 0.2% items 8 and 9 give for
  // the kinematic drive.
  const double tol = c.channel == Channel::Twist ? 0.5 * r.k * r.per_step * r.per_step + 1e-12 * expected : 2e-4 * expected;
  EXPECT_NEAR(dis, expected, tol);
  // The other channels: sliding and rolling change each other only at second order; twisting is
  // not driven by the orbits, and an orbit does not twist.
  for (Channel other : {Channel::Slide, Channel::Roll, Channel::Twist}) {
    if (other == c.channel) continue;
    EXPECT_LT(std::abs(channel_of(r.books.dissipated, other)), 1e-6 * dis) << name_of(other);
  }
  EXPECT_EQ(r.books.dissipated.normal, 0.0);
  EXPECT_EQ(r.books.dissipated.damp, 0.0);
}

TEST_P(DrivenPair, PlateauForceOrMomentOpposesTheDrive) {
  const DriveCase c = GetParam();
  const DriveResult r = drive(c, 20000);
  switch (c.channel) {
    case Channel::Slide: {
      // Item 9: tangential force 0.7274 F_c on the orbiting particle, against its motion.
      const double angle = c.sign * 0.2;
      const Vec3 n_now = rotate(kX, angle * kZ), motion = c.sign * cross(kZ, n_now);
      const Vec3 ft = r.force0 - dot(r.force0, n_now) * n_now;
      EXPECT_NEAR(norm(ft), kSlidePlateau, 1e-4 * kSlidePlateau);
      EXPECT_LT(dot(ft, motion), 0.0);
      break;
    }
    case Channel::Roll:
      // Item 8: rolling torque k_r R xi_crit, against the body's turn.
      EXPECT_NEAR(norm(r.torque0), kRollPlateau, 1e-3 * kRollPlateau);
      EXPECT_LT(c.sign * dot(r.torque0, kZ), 0.0);
      break;
    case Channel::Twist:
      // Item 10: twisting torque k_t phi_crit, against the turn; |phi| held at phi_crit.
      EXPECT_NEAR(c.sign * -dot(r.torque0, kX), kTwistPlateau, 1e-4 * kTwistPlateau);
      EXPECT_NEAR(std::abs(r.phi), 1.0 / (16 * std::numbers::pi), 1e-12);
      break;
  }
}

// The books close against the drive: the work the drive did (the test's own integral of the
// engine's forces and torques along the prescribed path) is what the contact stored plus what it
// dissipated. The work rule closes them to the integrator's O(s^2) per threshold crossing; the exact
// drop books k s^2 / 2 per slipping step more than the motion lost (docs/physics-choices.md), which
// the test adds to the work.
TEST_P(DrivenPair, TheDrivesWorkIsStoredOrDissipated) {
  const DriveCase c = GetParam();
  const DriveResult r = drive(c, 20000);
  const double stored = r.books.elastic.total() - r.books0.elastic.total();
  const double dissipated = r.books.dissipated.total() - r.books0.dissipated.total();
  const double extra = c.books_work ? 0.0 : 0.5 * r.k * r.per_step * (r.path - r.x_crit);
  EXPECT_NEAR(stored + dissipated, r.work + extra, 1e-5 * r.work);  // measured 1.2e-6 at worst (rolling)
}

std::string drive_name(const ::testing::TestParamInfo<DriveCase>& info) {
  return std::string(name_of(info.param.channel)) + (info.param.books_work ? "_Work" : "_ExactDrop") +
         (info.param.sign > 0 ? "" : "_Reversed");
}

INSTANTIATE_TEST_SUITE_P(BothBookings, DrivenPair,
                         ::testing::Values(DriveCase{Channel::Slide, true, 1}, DriveCase{Channel::Slide, false, 1},
                                           DriveCase{Channel::Roll, true, 1}, DriveCase{Channel::Roll, false, 1},
                                           DriveCase{Channel::Twist, true, 1}, DriveCase{Channel::Twist, false, 1},
                                           DriveCase{Channel::Twist, true, -1}, DriveCase{Channel::Slide, true, -1}),
                         drive_name);

// Section 4: F_damp = -k_n (m1 / t_c) [(v1 - v2).n_c] n_c with k_n = 0.01, booked as c v_n^2 dt. A
// pair oscillating about delta0 (amplitude 0.01 delta_c, reduced mass m1/2) is a damped oscillator
// whose excursion decays as exp(-gamma t), gamma = c / (2 mu) = 0.01 / t_c: fitted from the peaks
// over ten periods, within 1% (the anharmonicity of JKR at this amplitude and the peaks' sampling
// at dt = 0.02 are below 0.1%; a wrong coefficient, mass or projection is a factor). The damping
// booked must be the test's own trapezoid integral of c v_n^2 over the steps (O(dt^2) apart: 1e-3)
// and the books must close.
TEST(DampedPair, DecaysAtTheDampingRateAndBooksTheIntegralOfCvn2) {
  ScopedThreads one(1);
  ContactParams p = ice_params();
  p.damping = 0.01;
  const double c = 0.01, gamma = c / (2 * 0.5), dt = 0.02, period = 4.46396;
  System sys = pair_at(2 * p.r1 - (jkr::kDelta0 + 0.01), p, dt);
  const EnergyBooks b0 = sys.energy();
  auto state = [&] {
    const Particles& q = std::as_const(sys).particles();
    const Vec3 r = q.x[0] - q.x[1];
    return std::pair{2 * p.r1 - norm(r) - jkr::kDelta0, dot(q.v[0] - q.v[1], normalized(r))};
  };
  double integral = 0, vn2_prev = 0;
  std::vector<double> peak_t, peak_a;
  double y2 = state().first, y1 = y2;
  while (sys.time() < 10.5 * period) {
    sys.step();
    const auto [y0, vn] = state();
    integral += 0.5 * c * (vn2_prev + vn * vn) * dt;
    vn2_prev = vn * vn;
    if (y1 > y2 && y1 >= y0 && y1 > 0) {  // a peak at the previous step: parabola through three samples
      const double off = 0.5 * (y2 - y0) / (y2 - 2 * y1 + y0);
      peak_t.push_back(sys.time() - dt + off * dt);
      peak_a.push_back(y1 - 0.25 * (y2 - y0) * off);
    }
    y2 = y1;
    y1 = y0;
  }
  ASSERT_GE(peak_a.size(), 9u);
  const double fitted = std::log(peak_a.front() / peak_a.back()) / (peak_t.back() - peak_t.front());
  EXPECT_NEAR(fitted, gamma, 0.01 * gamma);  // measured 0.99972 gamma
  const EnergyBooks b = sys.energy();
  const double e_oscillation = b0.total() - jkr::energy(jkr::kDelta0);  // above the equilibrium's
  EXPECT_GT(b.dissipated.damp, 0.5 * e_oscillation) << "the oscillation was not damped much";
  EXPECT_NEAR(b.dissipated.damp, integral, 1e-3 * integral);  // measured 2e-4
  EXPECT_NEAR(b.total(), b0.total(), 1e-4 * b.dissipated.damp);  // measured 4e-7
  EXPECT_EQ(b.dissipated.normal + b.dissipated.slide + b.dissipated.roll + b.dissipated.twist, 0.0);
}

// U_n(delta) of docs/physics.md 2.3, zero at touching, by this test's own inversion of 2.1
// (bisection on 3 x^4 - 2 x = delta / delta0 on the physical branch x >= 6^(-1/3), x = sqrt(alpha)).
double normal_energy(double delta) {
  const long double delta0 = std::cbrt(16.0L / 9.0L), y = delta / delta0;
  auto alpha = [](long double yy) {
    long double lo = std::cbrt(1.0L / 6.0L), hi = 10;
    for (int k = 0; k < 200; ++k) {
      const long double mid = 0.5L * (lo + hi);
      (3 * mid * mid * mid * mid - 2 * mid < yy ? lo : hi) = mid;
    }
    const long double x = 0.5L * (lo + hi);
    return x * x;
  };
  auto wada = [](long double a) {
    return 4 * std::cbrt(6.0L) * (0.8L * std::pow(a, 5.0L) - 4.0L / 3 * std::pow(a, 3.5L) + a * a / 3);
  };
  return static_cast<double>(wada(alpha(y)) - wada(alpha(0)));
}

TEST(ContactCreation, TheOracleReproducesTheSpecialPoints) {
  EXPECT_NEAR(normal_energy(std::cbrt(16.0 / 9.0)), -0.607083, 1e-6);  // equilibrium (2.1 table)
  EXPECT_NEAR(normal_energy(-1.0), 0.935503, 1e-6);                    // break point
  EXPECT_NEAR(normal_energy(5.0), 9.148176, 1e-6);
}

// A31: a contact made at delta_new > 0 records E_create = -U_n(delta_new), and books it as normal
// dissipation only when ContactParams::creation_books_potential asks for it (then half to each
// monomer, 2.9). Two monomers approach head-on, 0.2 delta_c apart, and close the gap plus delta_new
// in the one step in which the contact is made (no force acts before).
class ContactCreation : public ::testing::TestWithParam<bool> {};

TEST_P(ContactCreation, ECreateIsMinusTheJkrEnergyAtTheOverlapOfCreation) {
  ScopedThreads one(1);
  for (const double delta_new : {0.3, 0.65}) {
    SCOPED_TRACE(delta_new);
    ContactParams p = ice_params();
    p.creation_books_potential = GetParam();
    const double dt = 0.1, gap = 0.2, u = (gap + delta_new) / dt;
    System sys(p, dt);
    sys.particles().add({0.5 * (2 * p.r1 + gap), 0, 0}, {-0.5 * u, 0, 0});
    sys.particles().add({-0.5 * (2 * p.r1 + gap), 0, 0}, {0.5 * u, 0, 0});
    sys.initialize();
    ASSERT_EQ(sys.contacts().size(), 0u);
    sys.step();
    ASSERT_EQ(sys.contacts().size(), 1u);
    const Particles& q = std::as_const(sys).particles();
    EXPECT_NEAR(2 * p.r1 - norm(q.x[0] - q.x[1]), delta_new, 1e-9);
    const double e_create = -normal_energy(delta_new);
    ASSERT_GT(e_create, 0.0);
    const EnergyBooks b = sys.energy();
    EXPECT_NEAR(sys.created_energy(), e_create, 1e-12 * e_create + 1e-14);
    EXPECT_NEAR(b.created, e_create, 1e-12 * e_create + 1e-14);
    const std::vector<ChannelEnergy> per_monomer = monomer_dissipation(sys);
    if (GetParam()) {
      EXPECT_NEAR(b.dissipated.normal, e_create, 1e-12 * e_create + 1e-14);
      EXPECT_NEAR(per_monomer[0].normal, 0.5 * e_create, 1e-12 * e_create + 1e-14);
      EXPECT_NEAR(per_monomer[1].normal, 0.5 * e_create, 1e-12 * e_create + 1e-14);
    } else {
      EXPECT_EQ(b.dissipated.normal, 0.0);
      EXPECT_EQ(per_monomer[0].normal + per_monomer[1].normal, 0.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BothBookings, ContactCreation, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return std::string(info.param ? "Booked" : "NotBooked");
                         });

}  // namespace
