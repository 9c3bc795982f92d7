#pragma once
// The JKR normal force of a block of contacts from their positions in the inverse table
// (physics/jkr.hpp): F_n = force_of_sqrt_alpha(sqrt_alpha_from_piece(t, s, row k)) per lane.
//
// Why hand-written: each lane reads its own table row (eight coefficients), which the compiler
// cannot vectorise, so the loop ran lane by lane. With AVX2, four lanes' rows are loaded as
// vectors and transposed in registers (the coefficients of four lanes side by side), and the
// polynomial and the force run four lanes at a time. The operations and their order are those
// of the scalar expressions (no fused multiply-add: the build sets -ffp-contract=off), so every
// lane gets the same bits either way.
#include <cstddef>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "dustagg/engine/lane_gather.hpp"
#include "dustagg/physics/jkr.hpp"

namespace dustagg::lanes {

// Lane b of the block, scalar: pos = min(t, just below kTMax) * kInvWidth, as the caller formed
// it. The piece index of a lane outside the table (NaN, a contact the scalar path redoes anyway)
// is taken as 0 so that nothing is read out of bounds.
[[gnu::always_inline]] inline double jkr_force_lane(double t, double pos) {
  using jkr::detail::InverseTable;
  int k = static_cast<int>(pos);
  k = (k >= 0 && k < InverseTable::kIntervals) ? k : 0;
  const double* c = jkr::detail::kInverse.c[k];
  const double sq = jkr::detail::sqrt_alpha_from_piece(t, 2 * (pos - k) - 1, c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]);
  return jkr::force_of_sqrt_alpha(sq);
}

// fn[b] = jkr_force_lane(t[b], pos[b]) for b in [0, nb).
inline void jkr_force_lanes(const double* t, const double* pos, std::size_t nb, double* fn) {
  std::size_t b = 0;
#if defined(__AVX2__)
  using jkr::detail::InverseTable;
  const double* rows = &jkr::detail::kInverse.c[0][0];
  const __m256d one = _mm256_set1_pd(1.0), two = _mm256_set1_pd(2.0), four = _mm256_set1_pd(4.0);
  const __m256d xb = _mm256_set1_pd(jkr::detail::kXBreak);
  const __m128i top = _mm_set1_epi32(InverseTable::kIntervals), zero = _mm_setzero_si128();
  for (; b + 4 <= nb; b += 4) {
    const __m256d p = _mm256_loadu_pd(pos + b), tv = _mm256_loadu_pd(t + b);
    // Truncation as static_cast<int>; out-of-range and NaN lanes (0x80000000) become piece 0.
    __m128i k = _mm256_cvttpd_epi32(p);
    const __m128i ok = _mm_and_si128(_mm_cmpgt_epi32(k, _mm_set1_epi32(-1)), _mm_cmplt_epi32(k, top));
    k = _mm_blendv_epi8(zero, k, ok);
    const __m256d s = _mm256_sub_pd(_mm256_mul_pd(two, _mm256_sub_pd(p, _mm256_cvtepi32_pd(k))), one);
    alignas(16) int idx[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(idx), k);
    const double* r0 = rows + 8 * idx[0];
    const double* r1 = rows + 8 * idx[1];
    const double* r2 = rows + 8 * idx[2];
    const double* r3 = rows + 8 * idx[3];
    __m256d c0, c1, c2, c3, c4, c5, c6, c7;
    detail::transpose4(_mm256_loadu_pd(r0), _mm256_loadu_pd(r1), _mm256_loadu_pd(r2), _mm256_loadu_pd(r3), c0, c1, c2, c3);
    detail::transpose4(_mm256_loadu_pd(r0 + 4), _mm256_loadu_pd(r1 + 4), _mm256_loadu_pd(r2 + 4), _mm256_loadu_pd(r3 + 4), c4,
                       c5, c6, c7);
    // sqrt_alpha_from_piece, operation by operation
    const __m256d s2 = _mm256_mul_pd(s, s), s4 = _mm256_mul_pd(s2, s2);
    const __m256d lo = _mm256_add_pd(_mm256_add_pd(c0, _mm256_mul_pd(s, c1)),
                                     _mm256_mul_pd(s2, _mm256_add_pd(c2, _mm256_mul_pd(s, c3))));
    const __m256d hi = _mm256_add_pd(_mm256_add_pd(c4, _mm256_mul_pd(s, c5)),
                                     _mm256_mul_pd(s2, _mm256_add_pd(c6, _mm256_mul_pd(s, c7))));
    const __m256d g = _mm256_add_pd(lo, _mm256_mul_pd(s4, hi));
    const __m256d x = _mm256_add_pd(xb, _mm256_mul_pd(tv, g));
    // force_of_sqrt_alpha: x3 = x x x; 4 x3 (x3 - 1)
    const __m256d x3 = _mm256_mul_pd(_mm256_mul_pd(x, x), x);
    _mm256_storeu_pd(fn + b, _mm256_mul_pd(_mm256_mul_pd(four, x3), _mm256_sub_pd(x3, one)));
  }
#endif
  for (; b < nb; ++b) fn[b] = jkr_force_lane(t[b], pos[b]);
}

}  // namespace dustagg::lanes
