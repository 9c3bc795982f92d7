#pragma once
// Moves per-particle data and contact states into the contact pass's lanes (structure of arrays,
// one lane per contact of a block) and the states back. Data movement plus elementwise
// arithmetic (differences, w + s M): each path does the same operations on the same doubles, so
// results do not depend on which runs.
//
// Why hand-written: done element by element, the gathers were a third of the contact pass's
// instructions (a load and a store per double). With AVX2, four particles' rows (or four
// consecutive contact states) are loaded as vectors and transposed in registers: about half the
// instructions. Where AVX2 is not available the portable loops below are the whole story.
#include <cstddef>
#include <cstdint>

#if defined(__AVX2__) || defined(__SSE2__)
#include <immintrin.h>
#endif

#include "dustagg/physics/contact_geometry.hpp"
#include "dustagg/physics/vec3.hpp"

namespace dustagg::lanes {

#if defined(__AVX2__)
namespace detail {
// 4x4 transpose: rows a, b, c, d -> columns.
[[gnu::always_inline]] inline void transpose4(__m256d a, __m256d b, __m256d c, __m256d d, __m256d& c0, __m256d& c1,
                                              __m256d& c2, __m256d& c3) {
  const __m256d t0 = _mm256_unpacklo_pd(a, b), t1 = _mm256_unpackhi_pd(a, b);
  const __m256d t2 = _mm256_unpacklo_pd(c, d), t3 = _mm256_unpackhi_pd(c, d);
  c0 = _mm256_permute2f128_pd(t0, t2, 0x20);
  c1 = _mm256_permute2f128_pd(t1, t3, 0x20);
  c2 = _mm256_permute2f128_pd(t0, t2, 0x31);
  c3 = _mm256_permute2f128_pd(t1, t3, 0x31);
}
// x, y, z of a Vec3; the fourth element is masked off, so the load never reads past the vector.
[[gnu::always_inline]] inline __m256d load3(const Vec3& v) {
  return _mm256_maskload_pd(&v.x, _mm256_setr_epi64x(-1, -1, -1, 0));
}
}  // namespace detail
#endif

// (x[i(b)] - x[j(b)]) into the lanes ox, oy, oz, for b in [0, nb).
template <std::size_t kBlock, class IndexI, class IndexJ>
[[gnu::always_inline]] inline void gather_difference(const Vec3* v, IndexI i, IndexJ j, std::size_t nb, double (&ox)[kBlock],
                                                     double (&oy)[kBlock], double (&oz)[kBlock]) {
  std::size_t b = 0;
#if defined(__AVX2__)
  for (; b + 4 <= nb; b += 4) {
    using detail::load3;
    const __m256d a = _mm256_sub_pd(load3(v[i(b)]), load3(v[j(b)]));
    const __m256d bb = _mm256_sub_pd(load3(v[i(b + 1)]), load3(v[j(b + 1)]));
    const __m256d c = _mm256_sub_pd(load3(v[i(b + 2)]), load3(v[j(b + 2)]));
    const __m256d d = _mm256_sub_pd(load3(v[i(b + 3)]), load3(v[j(b + 3)]));
    __m256d cx, cy, cz, unused;
    detail::transpose4(a, bb, c, d, cx, cy, cz, unused);
    _mm256_storeu_pd(&ox[b], cx);
    _mm256_storeu_pd(&oy[b], cy);
    _mm256_storeu_pd(&oz[b], cz);
  }
#endif
  for (; b < nb; ++b) {
    const Vec3 r = v[i(b)] - v[j(b)];
    ox[b] = r.x;
    oy[b] = r.y;
    oz[b] = r.z;
  }
}

// Per contact of the block, from the spins w and torques m (at t_n) of its particles i and j:
//   d_old  = w_i - w_j                                 the spins' difference,
//   d_pred = (w_i + s m_i) - (w_j + s m_j)             the predicted spins' (docs/physics.md 2.7),
//   th_i   = dt w_i + h m_i,  th_j = dt w_j + h m_j    this step's rotation vectors (2.4),
// each a lane triple (x, y, z). Formed per contact end rather than stored per particle: the
// predictor then streams two arrays fewer, and these loads are shared.
struct SpinLanes {
  double* d_old[3];
  double* d_pred[3];
  double* th_i[3];
  double* th_j[3];
};
template <class IndexI, class IndexJ>
[[gnu::always_inline]] inline void gather_spins(const Vec3* w, const Vec3* m, double s, double dt, double h, IndexI i,
                                                IndexJ j, std::size_t nb, const SpinLanes& out) {
  std::size_t b = 0;
#if defined(__AVX2__)
  const __m256d sv = _mm256_set1_pd(s), dtv = _mm256_set1_pd(dt), hv = _mm256_set1_pd(h);
  auto store3 = [](double* const (&o)[3], std::size_t at, const __m256d (&rows)[4]) {
    __m256d cx, cy, cz, unused;
    detail::transpose4(rows[0], rows[1], rows[2], rows[3], cx, cy, cz, unused);
    _mm256_storeu_pd(o[0] + at, cx);
    _mm256_storeu_pd(o[1] + at, cy);
    _mm256_storeu_pd(o[2] + at, cz);
  };
  for (; b + 4 <= nb; b += 4) {
    using detail::load3;
    __m256d d_old[4], d_pred[4], th_i[4], th_j[4];
    for (int q = 0; q < 4; ++q) {
      const __m256d wi = load3(w[i(b + q)]), wj = load3(w[j(b + q)]);
      const __m256d mi = load3(m[i(b + q)]), mj = load3(m[j(b + q)]);
      d_old[q] = _mm256_sub_pd(wi, wj);
      d_pred[q] = _mm256_sub_pd(_mm256_add_pd(wi, _mm256_mul_pd(sv, mi)), _mm256_add_pd(wj, _mm256_mul_pd(sv, mj)));
      th_i[q] = _mm256_add_pd(_mm256_mul_pd(dtv, wi), _mm256_mul_pd(hv, mi));
      th_j[q] = _mm256_add_pd(_mm256_mul_pd(dtv, wj), _mm256_mul_pd(hv, mj));
    }
    store3(out.d_old, b, d_old);
    store3(out.d_pred, b, d_pred);
    store3(out.th_i, b, th_i);
    store3(out.th_j, b, th_j);
  }
#endif
  auto put = [](double* const (&o)[3], std::size_t at, const Vec3& v) { o[0][at] = v.x; o[1][at] = v.y; o[2][at] = v.z; };
  for (; b < nb; ++b) {
    const Vec3 &wi = w[i(b)], &wj = w[j(b)], &mi = m[i(b)], &mj = m[j(b)];
    put(out.d_old, b, wi - wj);
    put(out.d_pred, b, (wi + s * mi) - (wj + s * mj));
    put(out.th_i, b, dt * wi + h * mi);
    put(out.th_j, b, dt * wj + h * mj);
  }
}

// The contact state as ten doubles in a row, n1, n2, nc_prev, phi: the vector paths below move it
// as 4 + 4 + 2 doubles.
static_assert(sizeof(ContactState) == 10 * sizeof(double) && alignof(ContactState) == alignof(double));

// Lanes of the contact states st[0 .. nb).
template <std::size_t kBlock>
[[gnu::always_inline]] inline void gather_state(const ContactState* st, std::size_t nb, double (&n1x)[kBlock],
                                                double (&n1y)[kBlock], double (&n1z)[kBlock], double (&n2x)[kBlock],
                                                double (&n2y)[kBlock], double (&n2z)[kBlock], double (&ncx)[kBlock],
                                                double (&ncy)[kBlock], double (&ncz)[kBlock], double (&phi)[kBlock]) {
  std::size_t b = 0;
#if defined(__AVX2__)
  for (; b + 4 <= nb; b += 4) {
    const double* s0 = &st[b].n1.x;
    const double* s1 = &st[b + 1].n1.x;
    const double* s2 = &st[b + 2].n1.x;
    const double* s3 = &st[b + 3].n1.x;
    __m256d c0, c1, c2, c3;
    detail::transpose4(_mm256_loadu_pd(s0), _mm256_loadu_pd(s1), _mm256_loadu_pd(s2), _mm256_loadu_pd(s3), c0, c1, c2, c3);
    _mm256_storeu_pd(&n1x[b], c0);
    _mm256_storeu_pd(&n1y[b], c1);
    _mm256_storeu_pd(&n1z[b], c2);
    _mm256_storeu_pd(&n2x[b], c3);
    detail::transpose4(_mm256_loadu_pd(s0 + 4), _mm256_loadu_pd(s1 + 4), _mm256_loadu_pd(s2 + 4), _mm256_loadu_pd(s3 + 4), c0, c1,
                       c2, c3);
    _mm256_storeu_pd(&n2y[b], c0);
    _mm256_storeu_pd(&n2z[b], c1);
    _mm256_storeu_pd(&ncx[b], c2);
    _mm256_storeu_pd(&ncy[b], c3);
    // (ncz, phi) of contacts 0 and 2, then of 1 and 3, as the halves of two vectors
    const __m256d e02 = _mm256_set_m128d(_mm_loadu_pd(s2 + 8), _mm_loadu_pd(s0 + 8));
    const __m256d e13 = _mm256_set_m128d(_mm_loadu_pd(s3 + 8), _mm_loadu_pd(s1 + 8));
    _mm256_storeu_pd(&ncz[b], _mm256_unpacklo_pd(e02, e13));
    _mm256_storeu_pd(&phi[b], _mm256_unpackhi_pd(e02, e13));
  }
#endif
  for (; b < nb; ++b) {
    const ContactState& s = st[b];
    n1x[b] = s.n1.x; n1y[b] = s.n1.y; n1z[b] = s.n1.z;
    n2x[b] = s.n2.x; n2y[b] = s.n2.y; n2z[b] = s.n2.z;
    ncx[b] = s.nc_prev.x; ncy[b] = s.nc_prev.y; ncz[b] = s.nc_prev.z;
    phi[b] = s.phi;
  }
}

// The inverse: st[0 .. nb) from lanes.
template <std::size_t kBlock>
[[gnu::always_inline]] inline void scatter_state(ContactState* st, std::size_t nb, const double (&n1x)[kBlock],
                                                 const double (&n1y)[kBlock], const double (&n1z)[kBlock],
                                                 const double (&n2x)[kBlock], const double (&n2y)[kBlock],
                                                 const double (&n2z)[kBlock], const double (&ncx)[kBlock],
                                                 const double (&ncy)[kBlock], const double (&ncz)[kBlock],
                                                 const double (&phi)[kBlock]) {
  std::size_t b = 0;
#if defined(__AVX2__)
  for (; b + 4 <= nb; b += 4) {
    double* s0 = &st[b].n1.x;
    double* s1 = &st[b + 1].n1.x;
    double* s2 = &st[b + 2].n1.x;
    double* s3 = &st[b + 3].n1.x;
    __m256d r0, r1, r2, r3;
    detail::transpose4(_mm256_loadu_pd(&n1x[b]), _mm256_loadu_pd(&n1y[b]), _mm256_loadu_pd(&n1z[b]), _mm256_loadu_pd(&n2x[b]),
                       r0, r1, r2, r3);
    _mm256_storeu_pd(s0, r0);
    _mm256_storeu_pd(s1, r1);
    _mm256_storeu_pd(s2, r2);
    _mm256_storeu_pd(s3, r3);
    detail::transpose4(_mm256_loadu_pd(&n2y[b]), _mm256_loadu_pd(&n2z[b]), _mm256_loadu_pd(&ncx[b]), _mm256_loadu_pd(&ncy[b]),
                       r0, r1, r2, r3);
    _mm256_storeu_pd(s0 + 4, r0);
    _mm256_storeu_pd(s1 + 4, r1);
    _mm256_storeu_pd(s2 + 4, r2);
    _mm256_storeu_pd(s3 + 4, r3);
    const __m256d z = _mm256_loadu_pd(&ncz[b]), f = _mm256_loadu_pd(&phi[b]);
    const __m256d e02 = _mm256_unpacklo_pd(z, f), e13 = _mm256_unpackhi_pd(z, f);  // (z0 f0 z2 f2), (z1 f1 z3 f3)
    _mm_storeu_pd(s0 + 8, _mm256_castpd256_pd128(e02));
    _mm_storeu_pd(s1 + 8, _mm256_castpd256_pd128(e13));
    _mm_storeu_pd(s2 + 8, _mm256_extractf128_pd(e02, 1));
    _mm_storeu_pd(s3 + 8, _mm256_extractf128_pd(e13, 1));
  }
#endif
  for (; b < nb; ++b) {
    ContactState& s = st[b];
    s.n1 = {n1x[b], n1y[b], n1z[b]};
    s.n2 = {n2x[b], n2y[b], n2z[b]};
    s.nc_prev = {ncx[b], ncy[b], ncz[b]};
    s.phi = phi[b];
  }
}

// out[2b], out[2b + 1] = x[b], y[b] for b in [0, nb): the (x, y) halves of lane vectors side by side,
// so that add_to / subtract_from move two components with one 128-bit access.
template <std::size_t kBlock>
[[gnu::always_inline]] inline void pair_xy(const double (&x)[kBlock], const double (&y)[kBlock], std::size_t nb,
                                           double (&out)[2 * kBlock]) {
  std::size_t b = 0;
#if defined(__AVX2__)
  for (; b + 4 <= nb; b += 4) {
    const __m256d vx = _mm256_loadu_pd(&x[b]), vy = _mm256_loadu_pd(&y[b]);
    const __m256d lo = _mm256_unpacklo_pd(vx, vy), hi = _mm256_unpackhi_pd(vx, vy);  // (x0 y0 x2 y2), (x1 y1 x3 y3)
    _mm256_storeu_pd(&out[2 * b], _mm256_permute2f128_pd(lo, hi, 0x20));
    _mm256_storeu_pd(&out[2 * b + 4], _mm256_permute2f128_pd(lo, hi, 0x31));
  }
#endif
  for (; b < nb; ++b) {
    out[2 * b] = x[b];
    out[2 * b + 1] = y[b];
  }
}

// t += (xy[0], xy[1], z) and t -= (xy[0], xy[1], z): the same sums as Vec3's += and -=.
[[gnu::always_inline]] inline void add_to(Vec3& t, const double* xy, double z) {
#if defined(__SSE2__)
  _mm_storeu_pd(&t.x, _mm_add_pd(_mm_loadu_pd(&t.x), _mm_loadu_pd(xy)));
#else
  t.x += xy[0];
  t.y += xy[1];
#endif
  t.z += z;
}
[[gnu::always_inline]] inline void subtract_from(Vec3& t, const double* xy, double z) {
#if defined(__SSE2__)
  _mm_storeu_pd(&t.x, _mm_sub_pd(_mm_loadu_pd(&t.x), _mm_loadu_pd(xy)));
#else
  t.x -= xy[0];
  t.y -= xy[1];
#endif
  t.z -= z;
}

}  // namespace dustagg::lanes
