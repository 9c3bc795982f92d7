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

TEST(LaneGather, SpinDifferencesAreTheScalarOnesBitForBit) {
  constexpr double s = 0.37;
  for (std::size_t nb = 0; nb <= kBlock; ++nb) {
    const Data w = make(29, nb, 301 + nb), m = make(29, nb, 401 + nb);
    double o[3][kBlock] = {}, q[3][kBlock] = {};
    dustagg::lanes::gather_spin_differences(w.v.data(), m.v.data(), s, [&](std::size_t b) { return w.i[b]; },
                                            [&](std::size_t b) { return w.j[b]; }, nb, o[0], o[1], o[2], q[0], q[1], q[2]);
    for (std::size_t b = 0; b < nb; ++b) {
      const auto i = static_cast<std::size_t>(w.i[b]), j = static_cast<std::size_t>(w.j[b]);
      const Vec3 d = w.v[i] - w.v[j];
      const Vec3 p = (w.v[i] + s * m.v[i]) - (w.v[j] + s * m.v[j]);
      ASSERT_EQ(o[0][b], d.x); ASSERT_EQ(o[1][b], d.y); ASSERT_EQ(o[2][b], d.z);
      ASSERT_EQ(q[0][b], p.x) << "nb " << nb << " lane " << b;
      ASSERT_EQ(q[1][b], p.y); ASSERT_EQ(q[2][b], p.z);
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
