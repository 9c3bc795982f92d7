// The contact pass's gathers (engine/lane_gather.hpp) are pure data movement: every lane must hold
// exactly what the element-by-element copy gives, for every block length (the vector path takes
// four lanes at a time, the rest go element by element) and for gathers from the last element of
// an array (the vector loads must not read past it).
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "dustagg/engine/lane_gather.hpp"

namespace {

using dustagg::Mat3;
using dustagg::Vec3;
constexpr std::size_t kBlock = 16;

struct Data {
  std::vector<Mat3> rot;
  std::vector<Vec3> v;
  std::vector<int32_t> i, j;
};

Data make(std::size_t n, std::size_t nb, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Data d;
  d.rot.resize(n);
  d.v.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    for (double& m : d.rot[k].m) m = u(rng);
    d.v[k] = {u(rng), u(rng), u(rng)};
  }
  std::uniform_int_distribution<int32_t> pick(0, static_cast<int32_t>(n) - 1);
  for (std::size_t b = 0; b < nb; ++b) {
    d.i.push_back(pick(rng));
    d.j.push_back(pick(rng));
  }
  // The last element, on either side, so that a load past the end would show (under ASan/valgrind).
  if (nb > 0) d.j[nb - 1] = static_cast<int32_t>(n) - 1;
  if (nb > 1) d.i[nb - 2] = static_cast<int32_t>(n) - 1;
  return d;
}

TEST(LaneGather, RotationLanesAreTheEntriesBitForBit) {
  for (std::size_t nb = 0; nb <= kBlock; ++nb) {
    const Data d = make(37, nb, 11 + nb);
    double out[9][kBlock] = {};
    dustagg::lanes::gather_mat3(d.rot.data(), [&](std::size_t b) { return d.i[b]; }, nb, out);
    for (std::size_t b = 0; b < nb; ++b)
      for (int e = 0; e < 9; ++e) ASSERT_EQ(out[e][b], d.rot[static_cast<std::size_t>(d.i[b])].m[e]) << "nb " << nb << " lane " << b << " entry " << e;
  }
}

TEST(LaneGather, DifferenceLanesAreTheScalarDifferencesBitForBit) {
  for (std::size_t nb = 0; nb <= kBlock; ++nb) {
    const Data d = make(23, nb, 97 + nb);
    double ox[kBlock] = {}, oy[kBlock] = {}, oz[kBlock] = {};
    dustagg::lanes::gather_difference(d.v.data(), [&](std::size_t b) { return d.i[b]; },
                                      [&](std::size_t b) { return d.j[b]; }, nb, ox, oy, oz);
    for (std::size_t b = 0; b < nb; ++b) {
      const Vec3 r = d.v[static_cast<std::size_t>(d.i[b])] - d.v[static_cast<std::size_t>(d.j[b])];
      ASSERT_EQ(ox[b], r.x) << "nb " << nb << " lane " << b;
      ASSERT_EQ(oy[b], r.y) << "nb " << nb << " lane " << b;
      ASSERT_EQ(oz[b], r.z) << "nb " << nb << " lane " << b;
    }
  }
}

}  // namespace
