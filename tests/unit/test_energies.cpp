// docs/physics.md Section 10 item 3: normal elastic energy in the paper's zero point (2.3), and
// dU_n/ddelta = F_n. Code units.
#include <gtest/gtest.h>

#include <cmath>

#include "dustagg/physics/jkr.hpp"

namespace {

namespace jkr = dustagg::jkr;

// The item-3 values are printed to 7 decimals: matched to half a unit of the last digit.
constexpr double kPrinted7 = 0.5e-7;

TEST(NormalEnergy, PaperZeroPoint) {
  EXPECT_NEAR(jkr::energy(jkr::kDelta0), -0.6070826, kPrinted7);
  EXPECT_NEAR(jkr::energy(0.0), 0.0, 1e-12);
  EXPECT_NEAR(jkr::energy(-1.0), 0.9355028, kPrinted7);
}

TEST(NormalEnergy, BreakEnergy) {
  // E_break = U_n(-delta_c) - U_n(delta0) = 1.5425854 = 4/5 6^(1/3) + 4/45 (1.2).
  const double e_break = jkr::energy(-1.0) - jkr::energy(jkr::kDelta0);
  EXPECT_NEAR(e_break, 1.5425854, kPrinted7);
  EXPECT_NEAR(e_break, 0.8 * std::cbrt(6.0) + 4.0 / 45.0, 1e-9);
}

TEST(NormalEnergy, WadaFormZeroAtAlphaZero) {
  // U_n^W(delta = 0) = -0.8466139; U_n^W(alpha = 0) = 0; U_n^W(alpha = 1) = -4/5 6^(1/3); U^W(-delta_c) = 4/45.
  EXPECT_NEAR(jkr::energy_wada_of_alpha(jkr::alpha_of_delta(0.0)), -0.8466139, kPrinted7);
  EXPECT_EQ(jkr::energy_wada_of_alpha(0.0), 0.0);
  EXPECT_NEAR(jkr::energy_wada_of_alpha(1.0), -0.8 * std::cbrt(6.0), 1e-12);
  EXPECT_NEAR(jkr::energy_wada_of_alpha(jkr::alpha_of_delta(-1.0)), 4.0 / 45.0, 1e-9);
}

TEST(NormalEnergy, GradientIsTheForce) {
  // Item 3: dU_n/ddelta = F_n by central differences with h = 1e-6, rel 1e-6. Near the zero of F
  // (delta0) a relative test is meaningless, so the scale is max(|F|, F_c). The range stops short
  // of the break point, where the stiffness dF/ddelta is infinite (dDelta/dalpha = 0).
  const double h = 1e-6;
  double worst = 0, worst_delta = 0;
  for (int k = 0; k <= 20000; ++k) {
    const double d = -0.99 + 20.99 * k / 20000.0;
    const double numeric = (jkr::energy(d + h) - jkr::energy(d - h)) / (2 * h);
    const double err = std::abs(numeric - jkr::force(d)) / std::max(std::abs(jkr::force(d)), 1.0);
    if (err > worst) { worst = err; worst_delta = d; }
  }
  EXPECT_LT(worst, 1e-6) << "at delta = " << worst_delta;
}

}  // namespace
