// The contact pass's gathers (engine/lane_gather.hpp) are pure data movement and elementwise
// arithmetic: every lane must hold exactly what the scalar expressions give, for every block length (the vector path takes
// four lanes at a time, the rest go element by element) and for gathers from the last element of
// an array (the vector loads must not read past it).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "dustagg/engine/lane_gather.hpp"

namespace {

using dustagg::Vec3;
constexpr std::size_t kBlock = 16;

struct Data {
  std::vector<Vec3> v;
  std::vector<int32_t> i, j;
};

Data make(std::size_t n, std::size_t nb, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Data d;
  d.v.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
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

TEST(LaneGather, SpinLanesAreTheScalarExpressionsBitForBit) {
  constexpr double s = 0.37, dt = 0.1, h = 0.021;
  for (std::size_t nb = 0; nb <= kBlock; ++nb) {
    const Data w = make(29, nb, 301 + nb), m = make(29, nb, 401 + nb);
    double l[12][kBlock] = {};
    const dustagg::lanes::SpinLanes out{{l[0], l[1], l[2]}, {l[3], l[4], l[5]}, {l[6], l[7], l[8]}, {l[9], l[10], l[11]}};
    dustagg::lanes::gather_spins(w.v.data(), m.v.data(), s, dt, h, [&](std::size_t b) { return w.i[b]; },
                                 [&](std::size_t b) { return w.j[b]; }, nb, out);
    for (std::size_t b = 0; b < nb; ++b) {
      const auto i = static_cast<std::size_t>(w.i[b]), j = static_cast<std::size_t>(w.j[b]);
      const Vec3 want[4] = {w.v[i] - w.v[j], (w.v[i] + s * m.v[i]) - (w.v[j] + s * m.v[j]), dt * w.v[i] + h * m.v[i],
                            dt * w.v[j] + h * m.v[j]};
      for (int q = 0; q < 4; ++q) {
        ASSERT_EQ(l[3 * q][b], want[q].x) << "nb " << nb << " lane " << b << " quantity " << q;
        ASSERT_EQ(l[3 * q + 1][b], want[q].y) << "nb " << nb << " lane " << b << " quantity " << q;
        ASSERT_EQ(l[3 * q + 2][b], want[q].z) << "nb " << nb << " lane " << b << " quantity " << q;
      }
    }
  }
}

}  // namespace

namespace {

TEST(LaneGather, ContactStatesRoundTripThroughLanesBitForBit) {
  constexpr std::size_t kBlock = 16;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t nb = 0; nb <= kBlock; ++nb) {
    std::vector<dustagg::ContactState> st(nb), back(nb);
    for (auto& s : st) s = {{u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, u(rng)};
    double l[10][kBlock] = {};
    dustagg::lanes::gather_state(st.data(), nb, l[0], l[1], l[2], l[3], l[4], l[5], l[6], l[7], l[8], l[9]);
    for (std::size_t b = 0; b < nb; ++b) {
      const double want[10] = {st[b].n1.x, st[b].n1.y, st[b].n1.z, st[b].n2.x, st[b].n2.y,
                               st[b].n2.z, st[b].nc_prev.x, st[b].nc_prev.y, st[b].nc_prev.z, st[b].phi};
      for (int e = 0; e < 10; ++e) ASSERT_EQ(l[e][b], want[e]) << "nb " << nb << " lane " << b << " field " << e;
    }
    dustagg::lanes::scatter_state(back.data(), nb, l[0], l[1], l[2], l[3], l[4], l[5], l[6], l[7], l[8], l[9]);
    for (std::size_t b = 0; b < nb; ++b) {
      ASSERT_EQ(back[b].n1.x, st[b].n1.x); ASSERT_EQ(back[b].n1.y, st[b].n1.y); ASSERT_EQ(back[b].n1.z, st[b].n1.z);
      ASSERT_EQ(back[b].n2.x, st[b].n2.x); ASSERT_EQ(back[b].n2.y, st[b].n2.y); ASSERT_EQ(back[b].n2.z, st[b].n2.z);
      ASSERT_EQ(back[b].nc_prev.x, st[b].nc_prev.x); ASSERT_EQ(back[b].nc_prev.y, st[b].nc_prev.y);
      ASSERT_EQ(back[b].nc_prev.z, st[b].nc_prev.z); ASSERT_EQ(back[b].phi, st[b].phi);
    }
  }
}

}  // namespace

// The loads' (x, y) pairs and the two-component sums: the same doubles and the same sums as
// Vec3's += and -= (signed zeros included), for every block length.
TEST(LaneGather, LoadPairsAndSumsAreTheScalarOnesBitForBit) {
  for (std::size_t nb = 0; nb <= kBlock; ++nb) {
    const Data d = make(nb + 1, nb, 701 + nb);
    double x[kBlock] = {}, y[kBlock] = {}, xy[2 * kBlock] = {};
    for (std::size_t b = 0; b < nb; ++b) {
      x[b] = d.v[b].x;
      y[b] = b % 5 == 3 ? -0.0 : d.v[b].y;
    }
    dustagg::lanes::pair_xy(x, y, nb, xy);
    for (std::size_t b = 0; b < nb; ++b) {
      ASSERT_EQ(std::memcmp(&xy[2 * b], &x[b], sizeof(double)), 0) << "nb " << nb << " lane " << b;
      ASSERT_EQ(std::memcmp(&xy[2 * b + 1], &y[b], sizeof(double)), 0) << "nb " << nb << " lane " << b;
      const Vec3 load{x[b], y[b], 0.25 * x[b]};
      Vec3 sum{0.0, -0.0, d.v[b].z}, diff{-0.0, 0.0, d.v[b].z};
      Vec3 want_sum = sum, want_diff = diff;
      want_sum += load;
      want_diff -= load;
      dustagg::lanes::add_to(sum, &xy[2 * b], load.z);
      dustagg::lanes::subtract_from(diff, &xy[2 * b], load.z);
      ASSERT_EQ(std::memcmp(&sum, &want_sum, sizeof(Vec3)), 0) << "nb " << nb << " lane " << b;
      ASSERT_EQ(std::memcmp(&diff, &want_diff, sizeof(Vec3)), 0) << "nb " << nb << " lane " << b;
    }
  }
}
