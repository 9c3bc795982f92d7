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

}  // namespace dustagg::lanes
