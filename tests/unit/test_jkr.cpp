// docs/physics.md Section 10 item 2 (JKR inversion) and the special-point table of Section 2.1.
// Code units: F_c = delta_c = 1.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dustagg/physics/jkr.hpp"

namespace {

namespace jkr = dustagg::jkr;

// y = delta/delta0 on [-0.8254, 50], the range of item 2, finely sampled.
constexpr int kSamples = 200000;
double delta_at(int k) {
  const double y = -0.8254 + (50.0 + 0.8254) * k / kSamples;
  return y * jkr::kDelta0;
}

TEST(JkrInversion, ClosedFormMatchesNewton) {
  // Item 2: |alpha_closed - alpha_newton| < 1e-12 on y in [-0.8254, 50].
  double worst = 0, worst_delta = 0;
  for (int k = 0; k <= kSamples; ++k) {
    const double d = delta_at(k);
    const double err = std::abs(jkr::alpha_of_delta(d) - jkr::alpha_of_delta_newton(d));
    if (err > worst) { worst = err; worst_delta = d; }
  }
  EXPECT_LT(worst, 1e-12) << "at delta = " << worst_delta;
}

TEST(JkrInversion, NewtonSolvesTheQuartic) {
  // The reference itself: x = sqrt(alpha) solves 3x^4 - 2x - y = 0 (2.1).
  for (int k = 0; k <= kSamples; k += 97) {
    const double d = delta_at(k), y = d / jkr::kDelta0;
    const double x = std::sqrt(jkr::alpha_of_delta_newton(d));
    EXPECT_NEAR(3 * x * x * x * x - 2 * x - y, 0.0, 1e-12 * (1 + std::abs(y))) << "delta = " << d;
  }
}

TEST(JkrInversion, RoundTrip) {
  // Item 2: delta(alpha(delta)) = delta to 1e-12 delta_c, including the break point itself.
  double worst = 0, worst_delta = 0;
  auto check = [&](double d) {
    const double err = std::abs(jkr::delta_of_alpha(jkr::alpha_of_delta(d)) - d);
    if (err > worst) { worst = err; worst_delta = d; }
  };
  for (int k = 0; k <= kSamples; ++k) check(delta_at(k));
  check(-1.0);
  check(0.0);
  check(jkr::kDelta0);
  EXPECT_LT(worst, 1e-12) << "at delta = " << worst_delta;
}

TEST(JkrInversion, PhysicalBranchIsMonotonic) {
  // 2.1: alpha(delta) increases on delta >= -delta_c, and alpha >= 6^(-2/3) there.
  double prev = jkr::alpha_of_delta(-1.0);
  EXPECT_GE(prev, std::pow(6.0, -2.0 / 3.0) * (1 - 1e-9));
  for (int k = 1; k <= kSamples; ++k) {
    const double a = jkr::alpha_of_delta(delta_at(k));
    ASSERT_GT(a, prev) << "delta = " << delta_at(k);
    prev = a;
  }
}

TEST(JkrSpecialPoints, Item2) {
  // Item 2, rel 1e-9.
  const double rel = 1e-9;
  EXPECT_NEAR(jkr::force(jkr::kDelta0), 0.0, rel) << "F(delta0) = 0 (absolute, F_c units)";
  EXPECT_NEAR(jkr::force(0.0), -8.0 / 9.0, rel * 8.0 / 9.0);
  const double d_min = -std::pow(3.0, -2.0 / 3.0);
  EXPECT_NEAR(d_min, -0.480750, 0.5e-6);
  EXPECT_NEAR(jkr::force(d_min), -1.0, rel);
  EXPECT_NEAR(jkr::force(-1.0), -5.0 / 9.0, rel * 5.0 / 9.0);
  EXPECT_NEAR(jkr::alpha_of_delta(-1.0), std::pow(6.0, -2.0 / 3.0), rel * std::pow(6.0, -2.0 / 3.0));
}

TEST(JkrSpecialPoints, MaximumAttractionIsTheMinimumOfF) {
  // min F = -1 is attained at delta = -3^(-2/3): F is larger on either side, and a fine scan of the
  // whole physical range finds nothing below -1.
  const double d_min = -std::pow(3.0, -2.0 / 3.0);
  EXPECT_GT(jkr::force(d_min - 1e-3), jkr::force(d_min));
  EXPECT_GT(jkr::force(d_min + 1e-3), jkr::force(d_min));
  double lowest = 0;
  for (int k = 0; k <= 100000; ++k) lowest = std::min(lowest, jkr::force(-1.0 + 3.0 * k / 100000));
  EXPECT_GE(lowest, -1.0 - 1e-9);
  EXPECT_LT(lowest, -1.0 + 1e-6);
}

TEST(JkrSpecialPoints, Table21) {
  // The special-point table of 2.1 (printed to six or seven digits): delta -> alpha, F, U_n.
  struct Row { double delta; const char *alpha, *force, *energy; };
  const Row rows[] = {
      {-1.0, "0.302853", "-0.555556", "0.935503"},
      {-std::pow(3.0, -2.0 / 3.0), "0.629961", "-1", "0.462014"},
      {0.0, "0.763143", "-0.888889", "0"},
      {std::cbrt(16.0 / 9.0), "1", "0", "-0.607083"},
      {2.0, "1.120755", "0.885107", "-0.271278"},
      {5.0, "1.478673", "5.740016", "9.148176"},
      {10.0, "1.916932", "17.559825", "65.744121"},
      {20.0, "2.563312", "50.953864", "398.925910"},
  };
  // The table's last digit is the precision of the oracle; entries like "1" and "0" are exact values,
  // checked to 1e-9.
  auto tol = [](const char* s) {
    const std::string t(s);
    const auto dot = t.find('.');
    return dot == std::string::npos ? 1e-9 : 0.5 * std::pow(10.0, -static_cast<double>(t.size() - dot - 1));
  };
  for (const Row& r : rows) {
    const double a = jkr::alpha_of_delta(r.delta);
    EXPECT_NEAR(a, std::stod(r.alpha), tol(r.alpha)) << "alpha at delta = " << r.delta;
    EXPECT_NEAR(jkr::force_of_alpha(a), std::stod(r.force), tol(r.force)) << "F at delta = " << r.delta;
    EXPECT_NEAR(jkr::energy_of_alpha(a), std::stod(r.energy), tol(r.energy)) << "U_n at delta = " << r.delta;
  }
}

TEST(JkrSpecialPoints, TangentStiffness) {
  // 2.1: dF/ddelta = 0.420 at 0, 0.9906 at delta0 (= k_n), 1.94 at 5, 2.74 at 10, 3.87 at 20.
  auto stiffness = [](double d) {
    const double h = 1e-5;
    return (jkr::force(d + h) - jkr::force(d - h)) / (2 * h);
  };
  EXPECT_NEAR(stiffness(0.0), 0.420, 0.0005);
  EXPECT_NEAR(stiffness(jkr::kDelta0), 0.9906, 0.00005);
  EXPECT_NEAR(stiffness(5.0), 1.94, 0.005);
  EXPECT_NEAR(stiffness(10.0), 2.74, 0.005);
  EXPECT_NEAR(stiffness(20.0), 3.87, 0.005);
}

}  // namespace
