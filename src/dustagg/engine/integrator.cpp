// GCC's basic-block (SLP) vectoriser packs the Vec3 arithmetic of the contact loop into shuffles
// that cost more than they save (about 10% of the step on x86-64); the loop vectoriser stays on.
// (-fno-math-errno and -fno-trapping-math, which the lane loops need, are set for the whole
// project in CMakeLists.txt: here they did not reach the inlined header code.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC optimize("no-tree-slp-vectorize")
#endif
// The velocity-Verlet predictor and corrector (docs/physics.md 3.1 steps 1 and 4) over the particles.
#include "dustagg/engine/system.hpp"

#include <algorithm>
#include <cmath>

#include "dustagg/engine/parts.hpp"

namespace dustagg {

using engine_parts::on_parts;

namespace {
// The corrector for one coordinate: v^{n+1} = v^{n+1/2} + dt/2 F^{n+1},
// w^{n+1} = w^n + dt/(2 I1) (M^n + M^{n+1}). One function for correct() and the fused pass of
// predict<true>, so that both do the same operations in the same order (Vec3's operators act
// per component, so per coordinate is the same as per particle).
[[gnu::always_inline]] inline void correct_coordinate(double& v, double& w, double f, double m_old, double m_new,
                                                      double half_dt, double spin_c) {
  v += half_dt * f;
  w += spin_c * (m_old + m_new);
}
}  // namespace

// The predictor's update of ne coordinates (x, y and z alike, particle after particle): for each,
// kCorrectFirst: the corrector v += dt/2 F, w += dt/(2 I1) (M^n + M^{n+1}) (correct_coordinate);
// then v^{n+1/2} = v + dt/2 F, x += dt v^{n+1/2}, the periodic wrap (kPeriodic: v^{n+1/2} before
// the wrap kept in v_pre), and F and the new torque sums cleared. m_prev holds M^n (kCorrectFirst)
// and becomes the cleared sums. The same operations, in the same order, as on each particle's
// Vec3 (operator+ and * act per component), so the same bits; over the flat coordinates the loop
// vectorises, where the per-particle loop did not.
namespace {
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays as flat coordinates");
// Particles per chunk of the predictor: its seven streams' chunks stay within the first cache.
constexpr std::size_t kPredictChunk = 128;
template <bool kCorrectFirst, bool kPeriodic>
[[gnu::always_inline]] inline void advance_coordinates(std::size_t ne, double* __restrict x, double* __restrict v,
                                                       double* __restrict w, double* __restrict f,
                                                       const double* __restrict m, double* __restrict m_prev,
                                                       double* __restrict v_pre, double dt, double hdt, double spin_c,
                                                       const Box& box) {
  const double L = box.L, Ldot = box.Ldot;
  for (std::size_t e = 0; e < ne; ++e) {
    const double fe = f[e];
    double ve = v[e];
    if constexpr (kCorrectFirst) correct_coordinate(ve, w[e], fe, m_prev[e], m[e], hdt, spin_c);
    double vh = ve + hdt * fe;
    double xe = x[e] + dt * vh;
    if constexpr (kPeriodic) {
      v_pre[e] = vh;
      const double s = std::floor(xe / L);
      xe = s != 0.0 ? xe - s * L : xe;
      vh = s != 0.0 ? vh - s * Ldot : vh;
    }
    x[e] = xe;
    v[e] = vh;
    f[e] = 0;
    m_prev[e] = 0;
  }
}
}  // namespace

// Velocity-Verlet predictor (docs/physics.md 3.1 step 1), the periodic wrap, the largest displacement
// since the last neighbour-list build, and the border flags, in one pass over the particles.
// kCorrectFirst: the previous step's corrector (see correct()) runs on each particle just before,
// in the same pass, which reads and writes each particle's state once instead of twice. Per
// coordinate the operations and their order are those of correct() then predict(), so the results
// are the same bits.
template <bool kCorrectFirst>
void System::predict(int nparts) {
  ScopedTimer t(timers_.integration);
  if constexpr (kCorrectFirst) std::swap(particles_.torque, torque_new_);  // see correct()
  const std::size_t n = particles_.size();
  const double dt = dt_;
  const double hdt = 0.5 * dt, spin_c = hdt * (1.0 / params_.I1);  // as correct()
  Vec3* x = particles_.x.data();
  Vec3* v = particles_.v.data();
  Vec3* w = particles_.omega.data();
  Vec3* f = particles_.force.data();
  const Vec3* m = particles_.torque.data();
  Vec3* m_new = torque_new_.data();
  const std::vector<Vec3>& xref = neighbors_.reference_positions();
  const bool track = neighbors_.valid() && xref.size() == n;
  const Box box = box_;
  // The border flags change only with the table (or the team): most steps create and break no
  // contact, and re-deriving them read a row of the adjacency per particle in this memory-bound pass.
  const bool remark = border_parts_ != nparts;
  on_parts(nparts, [&](int k) {
    const std::size_t lo = particle_bounds_[static_cast<std::size_t>(k)], hi = particle_bounds_[static_cast<std::size_t>(k) + 1];
    double max2 = 0, speed2 = 0;
    // Chunks of particles: the update as one flat loop over their coordinates (vectorised), then
    // the per-particle maxima from what it has just written (still in the core's first cache).
    for (std::size_t c0 = lo; c0 < hi; c0 += kPredictChunk) {
      const std::size_t c1 = std::min(hi, c0 + kPredictChunk), ne = 3 * (c1 - c0);
      alignas(64) double v_pre[3 * kPredictChunk];  // v^{n+1/2} before the wrap (periodic only)
      double* const xs = &x[c0].x;
      double* const vs = &v[c0].x;
      if (box.periodic)
        advance_coordinates<kCorrectFirst, true>(ne, xs, vs, &w[c0].x, &f[c0].x, &m[c0].x, &m_new[c0].x, v_pre, dt, hdt, spin_c, box);
      else
        advance_coordinates<kCorrectFirst, false>(ne, xs, vs, &w[c0].x, &f[c0].x, &m[c0].x, &m_new[c0].x, v_pre, dt, hdt, spin_c, box);
      // before the wrap: the particle's own motion
      const double* const vh = box.periodic ? v_pre : vs;
      for (std::size_t q = 0; q < ne; q += 3)
        speed2 = std::max(speed2, vh[q] * vh[q] + vh[q + 1] * vh[q + 1] + vh[q + 2] * vh[q + 2]);
      if (track)
        for (std::size_t i = c0; i < c1; ++i) max2 = std::max(max2, norm2(box.minimum_image(x[i], xref[i])));
    }
    ThreadScratch& scratch = scratch_[static_cast<std::size_t>(k)];
    scratch.max_disp2 = max2;
    scratch.max_speed2 = speed2;
    if (remark) mark_border(lo, hi, nparts, scratch);
  });
  border_parts_ = nparts;
}

template void System::predict<false>(int);
template void System::predict<true>(int);

// Velocity-Verlet corrector (docs/physics.md 3.1 step 4) with the forces summed during the contact
// phase (correct_coordinate). M^{n+1} becomes the torque by swapping the two torque arrays rather
// than by a copy (one stream less); M^n, in torque_new_ afterwards, is read once more and then
// cleared by the next predict().
void System::correct(bool correct_velocities, int nparts) {
  ScopedTimer t(timers_.integration);
  std::swap(particles_.torque, torque_new_);
  if (!correct_velocities) return;
  const double half_dt = 0.5 * dt_, spin_c = half_dt * (1.0 / params_.I1);
  // As flat coordinates (an empty system has null data(): no member access through it).
  double* v = reinterpret_cast<double*>(particles_.v.data());
  double* w = reinterpret_cast<double*>(particles_.omega.data());
  const double* f = reinterpret_cast<const double*>(particles_.force.data());
  const double* m_old = reinterpret_cast<const double*>(torque_new_.data());
  const double* m_new = reinterpret_cast<const double*>(particles_.torque.data());
  on_parts(nparts, [&](int k) {
    const std::size_t lo = 3 * particle_bounds_[static_cast<std::size_t>(k)], hi = 3 * particle_bounds_[static_cast<std::size_t>(k) + 1];
    for (std::size_t e = lo; e < hi; ++e) correct_coordinate(v[e], w[e], f[e], m_old[e], m_new[e], half_dt, spin_c);
  });
}

}  // namespace dustagg
