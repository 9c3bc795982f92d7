#pragma once
// Gathers of per-particle data into the contact pass's lanes (structure of arrays, one lane per
// contact of a block). Pure data movement: the lanes receive the very same doubles (and the very
// same differences) whichever path runs, so results do not depend on it.
//
// Why hand-written: done element by element, the gathers were a third of the contact pass's
// instructions (a load and a store per double, 18 doubles of rotation per contact alone). With
// AVX2, four particles' rows are loaded as vectors and transposed in registers: about half the
// instructions. Where AVX2 is not available the portable loops below are the whole story.
#include <cstddef>
#include <cstdint>

#if defined(__AVX2__)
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

// out[e][b] = rot[idx(b)].m[e] for b in [0, nb).
template <std::size_t kBlock, class Index>
[[gnu::always_inline]] inline void gather_mat3(const Mat3* rot, Index idx, std::size_t nb, double (&out)[9][kBlock]) {
  std::size_t b = 0;
#if defined(__AVX2__)
  for (; b + 4 <= nb; b += 4) {
    const double* A = rot[idx(b)].m;
    const double* B = rot[idx(b + 1)].m;
    const double* C = rot[idx(b + 2)].m;
    const double* D = rot[idx(b + 3)].m;
    for (int h = 0; h < 8; h += 4) {
      __m256d c0, c1, c2, c3;
      detail::transpose4(_mm256_loadu_pd(A + h), _mm256_loadu_pd(B + h), _mm256_loadu_pd(C + h), _mm256_loadu_pd(D + h),
                         c0, c1, c2, c3);
      _mm256_storeu_pd(&out[h][b], c0);
      _mm256_storeu_pd(&out[h + 1][b], c1);
      _mm256_storeu_pd(&out[h + 2][b], c2);
      _mm256_storeu_pd(&out[h + 3][b], c3);
    }
    _mm256_storeu_pd(&out[8][b], _mm256_setr_pd(A[8], B[8], C[8], D[8]));
  }
#endif
  for (; b < nb; ++b) {
    const double* m = rot[idx(b)].m;
    for (int e = 0; e < 9; ++e) out[e][b] = m[e];
  }
}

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

// (w[i(b)] - w[j(b)]) into the lanes of d_old and ((w[i] + s m[i]) - (w[j] + s m[j])) into those of
// d_pred: the spins at t_n and the predicted spins w + dt M / I1 of the twist update (PHYSICS.md
// 2.7), formed per contact end from the spins and torques rather than stored per particle.
template <std::size_t kBlock, class IndexI, class IndexJ>
[[gnu::always_inline]] inline void gather_spin_differences(const Vec3* w, const Vec3* m, double s, IndexI i, IndexJ j,
                                                           std::size_t nb, double (&ox)[kBlock], double (&oy)[kBlock],
                                                           double (&oz)[kBlock], double (&px)[kBlock],
                                                           double (&py)[kBlock], double (&pz)[kBlock]) {
  std::size_t b = 0;
#if defined(__AVX2__)
  const __m256d sv = _mm256_set1_pd(s);
  for (; b + 4 <= nb; b += 4) {
    using detail::load3;
    __m256d d_old[4], d_pred[4];
    for (int q = 0; q < 4; ++q) {
      const __m256d wi = load3(w[i(b + q)]), wj = load3(w[j(b + q)]);
      const __m256d pi = _mm256_add_pd(wi, _mm256_mul_pd(sv, load3(m[i(b + q)])));
      const __m256d pj = _mm256_add_pd(wj, _mm256_mul_pd(sv, load3(m[j(b + q)])));
      d_old[q] = _mm256_sub_pd(wi, wj);
      d_pred[q] = _mm256_sub_pd(pi, pj);
    }
    __m256d cx, cy, cz, unused;
    detail::transpose4(d_old[0], d_old[1], d_old[2], d_old[3], cx, cy, cz, unused);
    _mm256_storeu_pd(&ox[b], cx);
    _mm256_storeu_pd(&oy[b], cy);
    _mm256_storeu_pd(&oz[b], cz);
    detail::transpose4(d_pred[0], d_pred[1], d_pred[2], d_pred[3], cx, cy, cz, unused);
    _mm256_storeu_pd(&px[b], cx);
    _mm256_storeu_pd(&py[b], cy);
    _mm256_storeu_pd(&pz[b], cz);
  }
#endif
  for (; b < nb; ++b) {
    const Vec3 d = w[i(b)] - w[j(b)];
    const Vec3 p = (w[i(b)] + s * m[i(b)]) - (w[j(b)] + s * m[j(b)]);
    ox[b] = d.x; oy[b] = d.y; oz[b] = d.z;
    px[b] = p.x; py[b] = p.y; pz[b] = p.z;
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

}  // namespace dustagg::lanes
