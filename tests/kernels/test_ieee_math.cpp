// The step's own sin, cos and cbrt (physics/ieee_math.hpp), which every backend calls so that the
// host and a GPU give the same bits: within 2 ulps (sin, cos) and 3 ulps (cbrt) of the C library
// over the ranges the step reaches, exact where the answer is representable.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "dustagg/physics/ieee_math.hpp"

namespace {

using namespace dustagg;

int64_t ulps_between(double a, double b) {
  int64_t ia = 0, ib = 0;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  return ia > ib ? ia - ib : ib - ia;
}

TEST(IeeeMath, SinCosWithinTwoUlpsOfTheLibraryFromTheStepsSmallAngleBranchUp) {
  // From the rotation's series branch (|theta| >= 0.01) to 1e4 rad, log-uniform, both signs.
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(0, 1);
  int64_t worst_s = 0, worst_c = 0;
  for (int k = 0; k < 200000; ++k) {
    const double a = (k % 2 ? -1 : 1) * std::pow(10.0, -2 + 6 * u(gen));
    double s = 0, c = 0;
    ieee::sin_cos(a, s, c);
    worst_s = std::max(worst_s, ulps_between(s, std::sin(a)));
    worst_c = std::max(worst_c, ulps_between(c, std::cos(a)));
  }
  EXPECT_LE(worst_s, 2);
  EXPECT_LE(worst_c, 2);
  double s = 1, c = 0;
  ieee::sin_cos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
}

TEST(IeeeMath, CbrtWithinThreeUlpsOfTheLibraryAndExactOnCubes) {
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> u(0, 1);
  int64_t worst = 0;
  for (int k = 0; k < 200000; ++k) {
    const double x = (k % 2 ? -1 : 1) * std::pow(10.0, -300 + 600 * u(gen));
    worst = std::max(worst, ulps_between(ieee::cbrt(x), std::cbrt(x)));
  }
  EXPECT_LE(worst, 3);
  for (const double r : {1.0, 2.0, 3.0, 0.5, 10.0, 1e-5, 1024.0}) {
    EXPECT_EQ(ieee::cbrt(r * r * r), r) << r;
    EXPECT_EQ(ieee::cbrt(-(r * r * r)), -r) << r;
  }
  EXPECT_EQ(ieee::cbrt(0.0), 0.0);
  EXPECT_TRUE(std::signbit(ieee::cbrt(-0.0)));
  EXPECT_EQ(ieee::cbrt(std::numeric_limits<double>::infinity()), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(ieee::cbrt(std::numeric_limits<double>::quiet_NaN())));
}

}  // namespace
