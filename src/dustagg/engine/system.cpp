// GCC's basic-block (SLP) vectoriser packs the Vec3 arithmetic of the contact loop into shuffles
// that cost more than they save (about 10% of the step on x86-64); the loop vectoriser stays on.
// (-fno-math-errno and -fno-trapping-math, which the lane loops need, are set for the whole
// project in CMakeLists.txt: here they did not reach the inlined header code.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC optimize("no-tree-slp-vectorize")
#endif
#include "dustagg/engine/system.hpp"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

#include "dustagg/engine/contact_order.hpp"
#include "dustagg/engine/deterministic_sum.hpp"
#include "dustagg/engine/lane_gather.hpp"
#include "dustagg/engine/lane_jkr.hpp"

namespace dustagg {

namespace {
// Contacts are made at touching, with a tolerance so that exactly touching bonds of a BCCA
// (d = 2 r1 up to round-off) count as in contact (PHYSICS.md 2.2).
constexpr double kTouchTolerance = 1e-10;
inline double touch_distance2(double r1) { return 4 * r1 * r1 * (1 + kTouchTolerance); }
// Adjacency rows: at least this wide, and this much slack above the largest coordination when
// (re)built, so that rows overflow (and force a rebuild) only rarely.
constexpr std::size_t kMinAdjacencyWidth = 8;
constexpr std::size_t kAdjacencySlack = 2;

// [lo, hi) of part t of nparts over n items: contiguous, in part order, so that whatever each
// part collects, concatenated in part order, is in ascending item order for any number of parts.
inline std::size_t part(std::size_t n, int t, int nparts) {
  return n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nparts);
}

// Appends the lists (*list)(k) of the parts k = first .. nparts-1 to `into`, in part order.
template <class T, class List>
void append_parts(std::vector<T>& into, int first, int nparts, List list) {
  for (int k = first; k < nparts; ++k) {
    const std::vector<T>& more = list(k);
    into.insert(into.end(), more.begin(), more.end());
  }
}

// Runs body(k) for the parts k = 0 .. nparts-1 on a team of up to nparts threads (one part per
// thread when the team is complete; nparts = 1: inline, no parallel region).
template <class F>
void on_parts(int nparts, F&& body) {
  if (nparts <= 1) { body(0); return; }
#pragma omp parallel num_threads(nparts)
  {
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    for (int k = t; k < nparts; k += nt) body(k);
  }
}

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

System::System(const ContactParams& params, double dt, const Box& box) : params_(params), dt_(dt), box_(box) {
  // The list only has to find pairs closer than 2 r1; the skin trades rebuilds against list size
  // and results do not depend on it. 0.8 r1: the bench collision at 10 m/s rebuilds 9 times in
  // 2000 steps (29 with 0.3 r1) and the longer rows cost the per-step scan less than the builds
  // saved (~5% of the step on two threads, docs/performance.md).
  neighbors_.configure(2 * params_.r1, 0.8 * params_.r1);
  // The near list's skin: rebuilt when some particle may have moved 0.1 r1 (every ~50 steps of the
  // bench collision); results do not depend on it either.
  near_skin_ = 0.2 * params_.r1;
}

void System::set_box(double L, double Ldot) {
  box_.L = L;
  box_.Ldot = Ldot;
}

// Small systems run on one thread: forking a team for a few hundred particles costs more than it
// saves (kParallelMin). The results do not depend on this choice.
int System::team_size() const {
  return particles_.size() > parallel_min_ ? std::max(1, omp_get_max_threads()) : 1;
}

// Per-part scratch and this step's partition of the contacts among the parts.
void System::prepare_scratch(int nparts) {
  if (scratch_.size() < static_cast<std::size_t>(nparts)) scratch_.resize(static_cast<std::size_t>(nparts));
  for (ThreadScratch& s : scratch_) {
    s.broken.clear(); s.found.clear(); s.border_loads.clear();
    if (border_parts_ != nparts) s.border.clear();
    s.max_disp2 = 0;
    s.max_speed2 = 0;
  }
  const std::size_t nc = contacts_.size(), n = particles_.size();
  contact_bounds_.resize(static_cast<std::size_t>(nparts) + 1);
  if (balance_.busy.size() != static_cast<std::size_t>(nparts)) {
    split_.clear();  // equal shares until the first measurement (balance_parts)
    balance_ = {};
    balance_.busy.assign(static_cast<std::size_t>(nparts), 0.0);
    balance_.contacts.assign(static_cast<std::size_t>(nparts), 0.0);
  }
  for (int k = 0; k <= nparts; ++k) {
    std::size_t b = part(nc, k, nparts);
    if (!split_.empty() && k > 0 && k < nparts) b = std::min(nc, static_cast<std::size_t>(split_[static_cast<std::size_t>(k)] * static_cast<double>(nc)));
    contact_bounds_[static_cast<std::size_t>(k)] = b;
  }
  // The particles' parts (predictor, corrector, border flags) follow the contacts' parts: part k
  // starts at the first particle of its first contact (the table is in particle order, up to the
  // drift between sorts). Each thread then integrates the particles whose contact data it has
  // just touched, still in its core's cache; with equal halves instead, the particles between the
  // two bounds came from the other core, and the thread with the larger share of them ran its
  // integration up to twice as long. It also gives a slower core fewer particles, as it has fewer
  // contacts (balance_parts). Any contiguous ascending partition gives the same results.
  particle_bounds_.resize(static_cast<std::size_t>(nparts) + 1);
  particle_bounds_[0] = 0;
  for (int k = 1; k < nparts; ++k) {
    const std::size_t c = contact_bounds_[static_cast<std::size_t>(k)];
    std::size_t b = c < nc ? static_cast<std::size_t>(std::min(contacts_.pair[c][0], contacts_.pair[c][1])) : n;
    b = std::clamp(b, particle_bounds_[static_cast<std::size_t>(k) - 1], n);
    particle_bounds_[static_cast<std::size_t>(k)] = b;
  }
  particle_bounds_[static_cast<std::size_t>(nparts)] = n;
  if (border_.size() != n) border_.assign(n, 0);
  if (torque_new_.size() != n) torque_new_.assign(n, Vec3{});
}

// Flags the particles [lo, hi) whose contacts fall into two parts' contact ranges: their loads are
// summed after the parallel loop (sum_border_loads), all others' as the loop goes. Either way each
// particle's loads are added in ascending contact order, so the sums do not depend on the split.
void System::mark_border(std::size_t lo, std::size_t hi, int nparts, ThreadScratch& scratch) {
  uint8_t* border = border_.data();
  if (nparts <= 1) {
    std::fill(border + lo, border + hi, uint8_t{0});
    return;
  }
  const std::size_t* bounds = contact_bounds_.data();
  auto part_of = [&](std::size_t c) {
    int k = 0;
    while (c >= bounds[k + 1]) ++k;
    return k;
  };
  for (std::size_t i = lo; i < hi; ++i) {
    const std::size_t cnt = adj_count_[i];
    uint8_t b = 0;
    if (cnt > 1) {
      const uint32_t* row = adj_.data() + i * adj_width_;
      b = part_of(row[0] >> 1) != part_of(row[cnt - 1] >> 1);
    }
    border[i] = b;
    if (b) scratch.border.push_back(static_cast<uint32_t>(i));
  }
}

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

// Velocity-Verlet predictor (PHYSICS.md 3.1 step 1), the periodic wrap, the largest displacement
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

void System::update_neighbors(int nparts) {
  ScopedTimer t(timers_.neighbor);
  double max2 = 0;
  for (int k = 0; k < nparts; ++k) max2 = std::max(max2, scratch_[static_cast<std::size_t>(k)].max_disp2);
  const bool rebuild = neighbors_.needs_rebuild_after(max2, particles_.size(), box_);
  if (rebuild) {
    neighbors_.build(particles_.x, box_);
    mark_bonded();
  }
  update_near(rebuild, nparts);
}

// Travel: each step moves every particle by dt |v^{n+1/2}| at most, so the sum of the steps'
// largest such moves bounds every particle's displacement since the build; a pair's distance
// changes by at most twice that plus the change of the image lattice (moving periodic walls).
void System::update_near(bool list_rebuilt, int nparts) {
  double speed2 = 0;
  for (int k = 0; k < nparts; ++k) speed2 = std::max(speed2, scratch_[static_cast<std::size_t>(k)].max_speed2);
  near_travel_ += dt_ * std::sqrt(speed2);
  const double lattice = box_.periodic ? std::sqrt(3.0) * std::abs(box_.L - near_L_) : 0.0;
  if (list_rebuilt || !near_valid_ || 2 * near_travel_ + lattice >= near_skin_) build_near();
}

// Unbonded pairs of the list closer than touching + near_skin_ (with a margin far above round-off):
// any other unbonded pair of the list stays apart until the travel bound reaches half the skin.
// In canonical order (i ascending, j ascending); pairs unbonded later are appended (unbond).
void System::build_near() {
  const double reach = std::sqrt(touch_distance2(params_.r1)) + near_skin_ * (1 + 1e-6);
  const double reach2 = reach * reach;
  const Vec3* x = particles_.x.data();
  uint8_t* bonded = bonded_.data();
  const std::size_t n = particles_.size();
  const int nparts = team_size();
  if (near_parts_.size() < static_cast<std::size_t>(nparts)) near_parts_.resize(static_cast<std::size_t>(nparts));
  // Parts of contiguous rows, concatenated in part order: the canonical order for any team.
  on_parts(nparts, [&](int part_k) {
    std::vector<NearPair>& out = near_parts_[static_cast<std::size_t>(part_k)];
    out.clear();
    for (std::size_t i = part(n, part_k, nparts), hi = part(n, part_k + 1, nparts); i < hi; ++i) {
      const std::size_t end = neighbors_.end(i);
      for (std::size_t k = neighbors_.begin(i); k < end; ++k) {
        bonded[k] = static_cast<uint8_t>(bonded[k] & ~kNear);
        if (bonded[k] & kBonded) continue;
        const int32_t j = neighbors_.neighbor(k);
        if (norm2(box_.minimum_image(x[i], x[j])) <= reach2) {
          out.push_back({static_cast<int32_t>(i), j, static_cast<uint32_t>(k)});
          bonded[k] = static_cast<uint8_t>(bonded[k] | kNear);
        }
      }
    }
  });
  near_.clear();
  append_parts(near_, 0, nparts, [&](int k) -> const auto& { return near_parts_[static_cast<std::size_t>(k)]; });
  near_travel_ = 0;
  near_L_ = box_.L;
  near_valid_ = true;
  ++counters_.near_builds;
}

// The pair (i, j) is no longer in contact: it may touch anew, so it joins the near list (if the
// neighbour list holds it; if not, it is beyond the list's reach until the next build).
void System::unbond(int32_t i, int32_t j) {
  const std::size_t k = list_entry(i, j);
  if (k == kNoEntry) return;
  bonded_[k] = static_cast<uint8_t>(bonded_[k] & ~kBonded);
  if (!(bonded_[k] & kNear)) {
    near_.push_back({std::min(i, j), std::max(i, j), static_cast<uint32_t>(k)});
    bonded_[k] = static_cast<uint8_t>(bonded_[k] | kNear);
  }
}

// The neighbour-list entry of the pair (i, j) (its row is the smaller index), or kNoEntry.
std::size_t System::list_entry(int32_t i, int32_t j) const {
  const int32_t a = std::min(i, j), b = std::max(i, j);
  const std::size_t end = neighbors_.end(static_cast<std::size_t>(a));
  for (std::size_t k = neighbors_.begin(static_cast<std::size_t>(a)); k < end; ++k)
    if (neighbors_.neighbor(k) == b) return k;
  return kNoEntry;
}

// The bonded flags of the list's pairs that are in the contact table (the near list follows).
// Each contact sets its own entry: the parts write distinct bytes.
void System::mark_bonded() {
  bonded_.assign(neighbors_.pair_count(), 0);
  const auto* pair = contacts_.pair.data();
  const std::size_t nc = contacts_.size();
  const int nparts = team_size();
  on_parts(nparts, [&](int part_k) {
    for (std::size_t c = part(nc, part_k, nparts), hi = part(nc, part_k + 1, nparts); c < hi; ++c) {
      const std::size_t k = list_entry(pair[c][0], pair[c][1]);
      if (k != kNoEntry) bonded_[k] = kBonded;
    }
  });
  near_valid_ = false;
}

namespace {
// One block of contacts in structure-of-arrays form (engine-internal scratch, on the stack).
constexpr std::size_t kBlock = 16;
struct Lanes3 {
  double x[kBlock], y[kBlock], z[kBlock];
  Vec3 get(std::size_t b) const { return {x[b], y[b], z[b]}; }
  void set(std::size_t b, const Vec3& v) { x[b] = v.x; y[b] = v.y; z[b] = v.z; }
};
struct alignas(64) ContactBlock {
  Lanes3 n1, n2, r, dw_old, dw_pred, nc_prev, nc, f1, t1, t2;
  Lanes3 th1, th2;                           // this step's rotation vectors of particles i and j
  double redo[kBlock];                       // nonzero: renormalise this lane exactly
  double phi[kBlock], phi_new[kBlock], d[kBlock], inv_d[kBlock], t[kBlock], pos[kBlock], fn[kBlock];
  double f1xy[2 * kBlock], t1xy[2 * kBlock], t2xy[2 * kBlock];  // (x, y) of the loads, lane by lane
  // Nonzero: broken, beyond the elastic limits or beyond the JKR table: the scalar path. A double,
  // not a bool: with SSE2 the compiler vectorises masks only at the width of the data.
  double slow[kBlock];
};

// Whether any of the lanes' flags [0, nb) is nonzero. The flags are sums of 0.0 and 1.0, never
// -0.0, so a bit is set exactly where a flag is nonzero; an integer OR vectorises, where a floating
// max or sum does not without reassociating (GCC left both scalar).
[[gnu::always_inline]] inline bool any_nonzero(const double (&flags)[kBlock], std::size_t nb) {
  uint64_t bits = 0;
  for (std::size_t b = 0; b < nb; ++b) bits |= std::bit_cast<uint64_t>(flags[b]);
  return bits != 0;
}

// Lane b of n <- R n with R = rotation_matrix_step(theta) of the lane's theta (vec3.hpp; the same
// operations in the same order), renormalised by the Newton step of renormalized(). Returns 1
// where that is not what the scalar code does (the caller redoes the block exactly): theta beyond
// the series branch (a step turning a particle by more than 0.01 rad), or |R n|^2 - 1 beyond the
// Newton step's range; else 0. Branch-free so that the loop over lanes vectorises.
[[gnu::always_inline]] inline double rotate_lane(const Lanes3& th, Lanes3& n, std::size_t b) {
  const Vec3 theta = th.get(b);
  const double a2 = norm2(theta);
  double c, sp, tp;
  rotation_series(a2, c, sp, tp);
  const Mat3 m = rotation_from(theta, c, sp, tp);
  const Vec3 r = m * n.get(b);
  const double n2 = norm2(r);
  const double e = n2 - 1;
  const double g = 1.5 - 0.5 * n2;
  n.x[b] = g * r.x;
  n.y[b] = g * r.y;
  n.z[b] = g * r.z;
  return static_cast<double>((e > 1e-6) | (e < -1e-6) | !(a2 < 1e-4));
}
}  // namespace

// Rotates the pointers, breaks over-stretched contacts, evaluates the rest and adds their loads to
// the particles (those not on the border), for contacts [lo, hi). Broken contacts are listed
// (ascending) in the scratch and contribute nothing.
//
// Blocks of kBlock contacts: (A) gather the particles' data, rotate and renormalise the pointers,
// into lanes (structure of arrays); (B) distances, normals and the JKR force; (C) the elastic law
// (contact_law.hpp elastic_loads); (D) scatter the loads, and take the scalar kernel for the few
// contacts that break, slip or twist beyond the limit. B and C are plain loops over the lanes that
// the compiler vectorises; every lane's result is that of the scalar code, bit for bit.
template <bool kPeriodic, bool kDamping>
void System::evaluate_range(std::size_t lo, std::size_t hi, double dt_twist, ThreadScratch& scratch) {
  using jkr::detail::InverseTable;
  const double kBelowTMax = std::nextafter(InverseTable::kTMax, 0.0);
  const ContactParams& p = params_;
  const double break_d = 2 * p.r1 - p.delta_break, two_r1 = 2 * p.r1;
  const Vec3* x = particles_.x.data();
  const Vec3* w = particles_.omega.data();
  const Vec3* torque = particles_.torque.data();  // M^n, for the predicted spins
  const double spin_m = dt_ / p.I1;
  const Vec3* vh = particles_.v.data();
  const uint8_t* border = border_.data();
  // The rotation vectors dt w + (dt^2 / 2 I1) M of PHYSICS.md 2.4, as the predictor formed them;
  // none in the initial contact phase (dt_twist = 0), which leaves the pointers where they are.
  const bool rotate = dt_twist != 0;
  const double rot_dt = dt_, rot_m = 0.5 * rot_dt * rot_dt * (1.0 / p.I1);
  Vec3* f_new = particles_.force.data();
  Vec3* m_new = torque_new_.data();
  const Box& box = box_;
  const auto* pair = contacts_.pair.data();
  ContactState* state = contacts_.state.data();
  ImageShift* shift = contacts_.shift.data();
  ChannelEnergy* dis = contacts_.dissipated.data();
  ContactBlock blk;
  for (std::size_t base = lo; base < hi; base += kBlock) {
    const std::size_t nb = std::min(kBlock, hi - base);
    // Prefetch the particle data of the block after next (gathers by index miss the cache otherwise).
    for (std::size_t c = base + 2 * kBlock, e = std::min(base + 3 * kBlock, hi); c < e; ++c) {
      const int32_t j = pair[c][1];
      __builtin_prefetch(&x[j]);
      __builtin_prefetch(&w[j]);
      __builtin_prefetch(&torque[j]);
      __builtin_prefetch(&f_new[j], 1);
      __builtin_prefetch(&m_new[j], 1);
    }
    // (A) gather into the lanes, then rotate and renormalise the pointers (vectorised; the rare
    // lane turning too far for the series or whose norm has drifted beyond the Newton step's range
    // is redone exactly, as rotation_matrix_step and renormalized do).
    const auto first = [&](std::size_t b) { return pair[base + b][0]; };
    const auto second = [&](std::size_t b) { return pair[base + b][1]; };
    lanes::gather_spins(w, torque, spin_m, rot_dt, rot_m, first, second, nb,
                        {{blk.dw_old.x, blk.dw_old.y, blk.dw_old.z}, {blk.dw_pred.x, blk.dw_pred.y, blk.dw_pred.z},
                         {blk.th1.x, blk.th1.y, blk.th1.z}, {blk.th2.x, blk.th2.y, blk.th2.z}});
    if (!rotate) [[unlikely]] {
      for (Lanes3* th : {&blk.th1, &blk.th2})
        for (double* lane : {th->x, th->y, th->z}) std::fill(lane, lane + nb, 0.0);  // R = I exactly
    }
    if constexpr (kPeriodic) {
      for (std::size_t b = 0; b < nb; ++b) {
        const std::size_t c = base + b;
        ImageShift sh;
        blk.r.set(b, box.minimum_image(x[pair[c][0]], x[pair[c][1]], sh));
        shift[c] = sh;
      }
    } else {
      lanes::gather_difference(x, first, second, nb, blk.r.x, blk.r.y, blk.r.z);  // shifts are zero (clear_shifts)
    }
    lanes::gather_state(state + base, nb, blk.n1.x, blk.n1.y, blk.n1.z, blk.n2.x, blk.n2.y, blk.n2.z, blk.nc_prev.x,
                        blk.nc_prev.y, blk.nc_prev.z, blk.phi);
    // (B) distance, normal (r12 / d by division, not by 1/d: exact for axis-aligned pairs, so that
    // a head-on collision keeps its tangential books exactly zero), position in the JKR table; in
    // the same loop as the rotations, so that the divisions and roots overlap their arithmetic
    // (in a loop of their own they kept the divider busy and the rest of the core idle).
    for (std::size_t b = 0; b < nb; ++b) {
      const double d = std::sqrt(blk.r.x[b] * blk.r.x[b] + blk.r.y[b] * blk.r.y[b] + blk.r.z[b] * blk.r.z[b]);
      blk.d[b] = d;
      blk.inv_d[b] = 1.0 / d;
      blk.nc.x[b] = blk.r.x[b] / d;
      blk.nc.y[b] = blk.r.y[b] / d;
      blk.nc.z[b] = blk.r.z[b] / d;
      const double t = std::sqrt(jkr::detail::overlap_excess(two_r1 - d));
      blk.t[b] = t;
      blk.pos[b] = std::min(t, kBelowTMax) * InverseTable::kInvWidth;  // = t * kInvWidth in the table
      blk.slow[b] = static_cast<double>(d > break_d) + static_cast<double>(!(t < InverseTable::kTMax));
      blk.redo[b] = rotate_lane(blk.th1, blk.n1, b) + rotate_lane(blk.th2, blk.n2, b);
    }
    if (any_nonzero(blk.redo, nb)) [[unlikely]] {
      for (std::size_t b = 0; b < nb; ++b) {
        const std::size_t c = base + b;
        blk.n1.set(b, renormalized(rotation_matrix_step(blk.th1.get(b)) * state[c].n1));
        blk.n2.set(b, renormalized(rotation_matrix_step(blk.th2.get(b)) * state[c].n2));
      }
    }
    lanes::jkr_force_lanes(blk.t, blk.pos, nb, blk.fn);
    // (C) the elastic law
    for (std::size_t b = 0; b < nb; ++b) {
      const Vec3 n1 = blk.n1.get(b), n2 = blk.n2.get(b), nc = blk.nc.get(b);
      const Vec3 wv = sliding::w_vector(n1, n2, p.r1);
      const Vec3 zeta = sliding::displacement(wv, nc);
      const Vec3 xi = rolling::displacement(n1, n2, p.R);
      const double phi = twisting::advance(blk.phi[b], dt_twist, blk.dw_old.get(b), blk.nc_prev.get(b), blk.dw_pred.get(b), nc);
      blk.slow[b] += beyond_elastic(p, zeta, xi, phi) ? 1.0 : 0.0;
      const ContactLoad l = elastic_loads(p, nc, blk.inv_d[b], blk.fn[b], n1, n2, wv, zeta, phi);
      blk.phi_new[b] = phi;
      blk.f1.set(b, l.force1);
      blk.t1.set(b, l.torque1);
      blk.t2.set(b, l.torque2);
    }
    // (D) the new states of all lanes (rotated pointers, this step's normal and twist); the scalar
    // kernel, from the old normal and twist, for the lanes that need it, and the damping force:
    // their loads go back into the lanes (a broken lane is marked slow = -1 and has none).
    lanes::scatter_state(state + base, nb, blk.n1.x, blk.n1.y, blk.n1.z, blk.n2.x, blk.n2.y, blk.n2.z, blk.nc.x, blk.nc.y,
                         blk.nc.z, blk.phi_new);
    const bool damp = kDamping && p.damping > 0;
    if (any_nonzero(blk.slow, nb) || damp) [[unlikely]] {
      for (std::size_t b = 0; b < nb; ++b) {
        const std::size_t c = base + b;
        const auto [i, j] = pair[c];
        ContactState& st = state[c];
        const double d = blk.d[b];
        ContactLoad l;
        if (blk.slow[b] != 0) {
          st.nc_prev = blk.nc_prev.get(b);
          st.phi = blk.phi[b];
          const ContactGeometry g{blk.nc.get(b), d, two_r1 - d};
          if (d > break_d) {
            // Energies stored at the moment of breaking go to their own channels (PHYSICS.md 2.9, A10).
            dis[c] += contact_energy(p, st, g);
            scratch.broken.push_back(static_cast<uint32_t>(c));
            blk.slow[b] = -1;
            continue;
          }
          ContactKinematics k;
          k.dw_old = blk.dw_old.get(b);
          k.dw_pred = blk.dw_pred.get(b);
          if constexpr (kDamping) {
            k.v_rel_half = vh[i] - vh[j];
            if constexpr (kPeriodic) k.v_rel_half -= box.Ldot * Vec3(shift[c][0], shift[c][1], shift[c][2]);
          }
          const double fn = jkr::force_of_sqrt_alpha(jkr::sqrt_alpha_of_delta(g.delta));
          l = evaluate_contact_kernel<kDamping>(p, g, blk.inv_d[b], fn, k, dt_twist, st, dis[c]);
        } else {
          if constexpr (!kDamping) continue;  // (damp is false then)
          l = {blk.f1.get(b), blk.t1.get(b), blk.t2.get(b)};
          Vec3 vrel = vh[i] - vh[j];
          if constexpr (kPeriodic) vrel -= box.Ldot * Vec3(shift[c][0], shift[c][1], shift[c][2]);
          const damping::Result dr = damping::normal(p.damping, vrel, st.nc_prev);
          l.force1 += dr.force1;
          dis[c].damp += dr.power * dt_twist;
        }
        blk.f1.set(b, l.force1);
        blk.t1.set(b, l.torque1);
        blk.t2.set(b, l.torque2);
      }
    }
    // (E) the loads into the particles' sums (those on the border: listed, summed afterwards)
    lanes::pair_xy(blk.f1.x, blk.f1.y, nb, blk.f1xy);
    lanes::pair_xy(blk.t1.x, blk.t1.y, nb, blk.t1xy);
    lanes::pair_xy(blk.t2.x, blk.t2.y, nb, blk.t2xy);
    for (std::size_t b = 0; b < nb; ++b) {
      if (blk.slow[b] < 0) [[unlikely]] continue;  // broken
      const std::size_t c = base + b;
      const auto [i, j] = pair[c];
      const uint8_t bi = border[i], bj = border[j];
      if (!bi) {
        lanes::add_to(f_new[i], &blk.f1xy[2 * b], blk.f1.z[b]);
        lanes::add_to(m_new[i], &blk.t1xy[2 * b], blk.t1.z[b]);
      }
      if (!bj) {
        lanes::subtract_from(f_new[j], &blk.f1xy[2 * b], blk.f1.z[b]);
        lanes::add_to(m_new[j], &blk.t2xy[2 * b], blk.t2.z[b]);
      }
      if (bi | bj) [[unlikely]]
        scratch.border_loads.push_back({static_cast<uint32_t>(c), {blk.f1.get(b), blk.t1.get(b), blk.t2.get(b)}});
    }
  }
}

// Pairs of the near list [lo, hi) that are not in contact but touch now, in near-list order.
void System::scan_range(std::size_t lo, std::size_t hi, ThreadScratch& scratch) const {
  const double touch2 = touch_distance2(params_.r1);
  const Vec3* x = particles_.x.data();
  const uint8_t* bonded = bonded_.data();
  const NearPair* near = near_.data();
  for (std::size_t q = lo; q < hi; ++q) {
    const NearPair& p = near[q];
    if (bonded[p.entry] & kBonded) continue;
    ImageShift s;
    const Vec3 r = box_.minimum_image(x[p.i], x[p.j], s);
    if (norm2(r) <= touch2) scratch.found.push_back({p.i, p.j, p.entry, r, s});
  }
}

// Sums the loads of the border particles in ascending contact order (serial; there are few).
void System::sum_border_loads(int nparts) {
  if (nparts <= 1) return;
  std::vector<BorderLoad>& all = scratch_[0].border_loads;
  append_parts(all, 1, nparts, [&](int k) -> const auto& { return scratch_[static_cast<std::size_t>(k)].border_loads; });
  // Slot of each contact's load in `all`, for O(1) lookups (a binary search per adjacency entry
  // was the serial bottleneck when many particles are border ones); reset to kNoSlot afterwards.
  if (border_slot_.size() < contacts_.size()) border_slot_.resize(contacts_.size(), kNoSlot);
  for (std::size_t k = 0; k < all.size(); ++k) border_slot_[all[k].contact] = static_cast<uint32_t>(k);
  auto find = [&](uint32_t c) -> const ContactLoad* {
    const uint32_t k = border_slot_[c];
    return k != kNoSlot ? &all[k].load : nullptr;
  };
  for (int k = 0; k < nparts; ++k)
    for (const uint32_t i : scratch_[static_cast<std::size_t>(k)].border) {
      Vec3 f, m;
      const uint32_t* row = adj_.data() + static_cast<std::size_t>(i) * adj_width_;
      for (std::size_t e = 0, cnt = adj_count_[i]; e < cnt; ++e) {
        const ContactLoad* l = find(row[e] >> 1);
        if (!l) continue;  // broken this step
        if (row[e] & 1u) { f -= l->force1; m += l->torque2; }
        else { f += l->force1; m += l->torque1; }
      }
      particles_.force[i] = f;
      torque_new_[i] = m;
    }
  for (const BorderLoad& b : all) border_slot_[b.contact] = kNoSlot;
}

void System::add_load(std::size_t i, std::size_t j, const ContactLoad& l) {
  particles_.force[i] += l.force1;
  torque_new_[i] += l.torque1;
  particles_.force[j] -= l.force1;
  torque_new_[j] += l.torque2;
}

ContactLoad System::evaluate_new(const Candidate& cand, double dt_twist, ContactState& s, ChannelEnergy& dis) const {
  const ContactGeometry g = contact_geometry(cand.r12, params_.r1);
  s = new_contact_state(g.nc);
  const Vec3* w = particles_.omega.data();
  const Vec3* m0 = particles_.torque.data();
  const double spin_m = dt_ / params_.I1;
  ContactKinematics k;
  k.r12 = cand.r12;
  k.dw_old = w[cand.i] - w[cand.j];
  k.dw_pred = (w[cand.i] + spin_m * m0[cand.i]) - (w[cand.j] + spin_m * m0[cand.j]);
  k.v_rel_half = particles_.v[cand.i] - particles_.v[cand.j];
  if (box_.periodic) k.v_rel_half -= box_.Ldot * Vec3(cand.s[0], cand.s[1], cand.s[2]);
  const double fn = jkr::force_of_sqrt_alpha(jkr::sqrt_alpha_of_delta(g.delta));
  return evaluate_contact_kernel<true>(params_, g, 1.0 / g.d, fn, k, dt_twist, s, dis);
}

// Evaluates all contacts and finds new ones (one parallel region), then completes the sums and
// applies the events.
void System::contact_phase(double dt_twist, int nparts) {
  ScopedTimer t(timers_.contacts);
  const bool periodic = box_.periodic, damping = params_.damping > 0;
  on_parts(nparts, [&](int k) {
    ThreadScratch& scratch = scratch_[static_cast<std::size_t>(k)];
    const double start = nparts > 1 ? omp_get_wtime() : 0.0;
    const std::size_t lo = contact_bounds_[static_cast<std::size_t>(k)], hi = contact_bounds_[static_cast<std::size_t>(k) + 1];
    if (periodic) {
      if (damping) evaluate_range<true, true>(lo, hi, dt_twist, scratch);
      else evaluate_range<true, false>(lo, hi, dt_twist, scratch);
    } else {
      if (damping) evaluate_range<false, true>(lo, hi, dt_twist, scratch);
      else evaluate_range<false, false>(lo, hi, dt_twist, scratch);
    }
    scan_range(part(near_.size(), k, nparts), part(near_.size(), k + 1, nparts), scratch);
    if (nparts > 1) scratch.busy = omp_get_wtime() - start;
  });
  if (nparts > 1) balance_parts(nparts);
  sum_border_loads(nparts);
  apply_events(dt_twist, nparts);
}

// Shares of the contact table per part in proportion to each part's measured speed (contacts per
// second of its evaluation), remeasured every kBalanceSteps steps. The parts' costs differ with
// where the slipping and breaking contacts lie, and this machine's cores do not always run at
// the same speed; with equal shares the slower part set the pace. Only the partition follows the
// clock: the border sums make every particle's sum independent of it, so the results do not.
void System::balance_parts(int nparts) {
  for (int k = 0; k < nparts; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    balance_.busy[uk] += scratch_[uk].busy;
    balance_.contacts[uk] += static_cast<double>(contact_bounds_[uk + 1] - contact_bounds_[uk]);
  }
  if (++balance_.steps < kBalanceSteps) return;
  std::vector<double> rate(static_cast<std::size_t>(nparts));
  double total = 0;
  for (std::size_t k = 0; k < rate.size(); ++k) {
    rate[k] = balance_.busy[k] > 0 ? balance_.contacts[k] / balance_.busy[k] : 0.0;
    total += rate[k];
  }
  const std::vector<double> old = split_;
  bool usable = total > 0;
  for (const double r : rate) usable = usable && r > 0;
  if (usable) {
    split_.assign(rate.size() + 1, 0.0);
    // Halfway to the measured balance each time: damps the noise of one window's clock.
    for (std::size_t k = 1; k < rate.size(); ++k) {
      const double target = split_[k - 1] + rate[k - 1] / total;
      const double was = old.empty() ? static_cast<double>(k) / static_cast<double>(nparts) : old[k];
      split_[k] = was + 0.5 * (target - was);
    }
    split_.back() = 1.0;
    // Moving a bound re-derives the border flags (one pass over the adjacency): not for less than
    // 0.2% of the table.
    bool moved = old.empty();
    for (std::size_t k = 1; !moved && k < rate.size(); ++k) moved = std::abs(split_[k] - old[k]) > 2e-3;
    if (moved) border_parts_ = 0;
    else split_ = old;
  }
  balance_.steps = 0;
  std::fill(balance_.busy.begin(), balance_.busy.end(), 0.0);
  std::fill(balance_.contacts.begin(), balance_.contacts.end(), 0.0);
}

// Creation (canonical order) and removal of contacts found in the contact phase; serial, O(events).
void System::apply_events(double dt_twist, int nparts) {
  bool any = false;
  for (int k = 0; k < nparts; ++k) {
    const ThreadScratch& s = scratch_[static_cast<std::size_t>(k)];
    any = any || !s.broken.empty() || !s.found.empty();
  }
  if (!any) return;
  ++counters_.event_steps;
  border_parts_ = 0;
  // New contacts for touching pairs, in the canonical (i ascending, j ascending) order, whatever the
  // near list's order and partition. Their loads come after all others (highest indices).
  std::vector<Candidate>& found = scratch_[0].found;
  append_parts(found, 1, nparts, [&](int k) -> const auto& { return scratch_[static_cast<std::size_t>(k)].found; });
  std::sort(found.begin(), found.end(), [](const Candidate& a, const Candidate& b) {
    return a.i != b.i ? a.i < b.i : a.j < b.j;
  });
  for (const Candidate& cand : found) {
    ContactState s;
    ChannelEnergy dis;
    const ContactLoad load = evaluate_new(cand, dt_twist, s, dis);
    // A contact made inside a step starts at delta > 0; what the potential skipped is E_create
    // (PHYSICS.md 2.9, A31), booked as dissipation only if asked (see ContactParams).
    const double u0 = jkr::energy(2 * params_.r1 - norm(cand.r12));
    created_ -= u0;
    if (params_.creation_books_potential) {
      broken_dissipated_.normal -= u0;
      particle_books_[cand.i].normal -= 0.5 * u0;
      particle_books_[cand.j].normal -= 0.5 * u0;
    }
    const auto c = static_cast<uint32_t>(contacts_.size());
    contacts_.add(cand.i, cand.j, s, cand.s);
    contacts_.dissipated.back() = dis;
    add_load(static_cast<std::size_t>(cand.i), static_cast<std::size_t>(cand.j), load);
    bonded_[cand.entry] = static_cast<uint8_t>(bonded_[cand.entry] | kBonded);
    if (adj_count_[static_cast<std::size_t>(cand.i)] == adj_width_ || adj_count_[static_cast<std::size_t>(cand.j)] == adj_width_) {
      rebuild_adjacency();  // a row is full: rebuild wider (the new contact is already in the table)
    } else {
      adjacency_append(cand.i, c << 1);
      adjacency_append(cand.j, (c << 1) | 1u);
    }
    ++counters_.contacts_made;
  }
  // Broken contacts: books in ascending order, then removal from the highest index down, each hole
  // filled by the last contact (every removal O(1); a contact moved into a hole is never removed
  // later in the same pass, as all broken ones above it are gone already).
  std::vector<uint32_t>& all = scratch_[0].broken;
  append_parts(all, 1, nparts, [&](int k) -> const auto& { return scratch_[static_cast<std::size_t>(k)].broken; });
  for (const uint32_t c : all) {
    broken_dissipated_ += contacts_.dissipated[c];
    const ChannelEnergy half = contacts_.dissipated[c].scaled(0.5);
    particle_books_[contacts_.pair[c][0]] += half;
    particle_books_[contacts_.pair[c][1]] += half;
    unbond(contacts_.pair[c][0], contacts_.pair[c][1]);
  }
  for (auto it = all.rbegin(); it != all.rend(); ++it) remove_contact(*it);
  counters_.contacts_broken += static_cast<int64_t>(all.size());
}

void System::remove_contact(std::size_t c) {
  const std::size_t last = contacts_.size() - 1;
  const auto cc = static_cast<uint32_t>(c), cl = static_cast<uint32_t>(last);
  adjacency_erase(contacts_.pair[c][0], cc << 1);
  adjacency_erase(contacts_.pair[c][1], (cc << 1) | 1u);
  if (c != last) {
    contacts_.pair[c] = contacts_.pair[last];
    contacts_.state[c] = contacts_.state[last];
    contacts_.shift[c] = contacts_.shift[last];
    contacts_.dissipated[c] = contacts_.dissipated[last];
    adjacency_renumber(contacts_.pair[c][0], cl << 1, cc << 1);
    adjacency_renumber(contacts_.pair[c][1], (cl << 1) | 1u, (cc << 1) | 1u);
  }
  contacts_.pair.pop_back(); contacts_.state.pop_back(); contacts_.shift.pop_back();
  contacts_.dissipated.pop_back();
}

// Appends to a row that has room (the caller checks); entries arrive in ascending order.
void System::adjacency_append(int32_t particle, uint32_t entry) {
  const auto i = static_cast<std::size_t>(particle);
  adj_[i * adj_width_ + adj_count_[i]++] = entry;
}

void System::adjacency_erase(int32_t particle, uint32_t entry) {
  const auto i = static_cast<std::size_t>(particle);
  uint32_t* row = adj_.data() + i * adj_width_;
  uint32_t* end = row + adj_count_[i];
  uint32_t* at = std::find(row, end, entry);
  if (at == end) return;
  std::copy(at + 1, end, at);
  --adj_count_[i];
}

// Replaces `from` by the smaller `to` and moves it back into ascending order.
void System::adjacency_renumber(int32_t particle, uint32_t from, uint32_t to) {
  const auto i = static_cast<std::size_t>(particle);
  uint32_t* row = adj_.data() + i * adj_width_;
  uint32_t* end = row + adj_count_[i];
  uint32_t* at = std::find(row, end, from);
  if (at == end) return;
  while (at > row && at[-1] > to) { at[0] = at[-1]; --at; }
  *at = to;
}

void System::rebuild_adjacency() {
  border_parts_ = 0;
  const std::size_t n = particles_.size(), nc = contacts_.size();
  ++counters_.adjacency_rebuilds;
  adj_count_.assign(n, 0);
  for (const auto& p : contacts_.pair) { ++adj_count_[static_cast<std::size_t>(p[0])]; ++adj_count_[static_cast<std::size_t>(p[1])]; }
  const std::size_t most = n ? *std::max_element(adj_count_.begin(), adj_count_.end()) : 0;
  adj_width_ = std::max<std::size_t>(kMinAdjacencyWidth, most + kAdjacencySlack);
  if (adj_width_ > 0xFFFF) throw std::length_error("a monomer with more than 65535 contacts");
  std::fill(adj_count_.begin(), adj_count_.end(), uint16_t{0});
  adj_.assign(n * adj_width_, 0);
  adj_.shrink_to_fit();
  for (std::size_t c = 0; c < nc; ++c) {
    const auto i = static_cast<std::size_t>(contacts_.pair[c][0]), j = static_cast<std::size_t>(contacts_.pair[c][1]);
    adj_[i * adj_width_ + adj_count_[i]++] = static_cast<uint32_t>(c << 1);
    adj_[j * adj_width_ + adj_count_[j]++] = static_cast<uint32_t>((c << 1) | 1u);
  }
}

void System::sort_contacts() {
  permute(contacts_, canonical_order(contacts_.pair));
  if (particles_.size() > 0) rebuild_adjacency();
}

// Velocity-Verlet corrector (PHYSICS.md 3.1 step 4) with the forces summed during the contact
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

// Without a periodic box no contact has an image shift; a table carried over from a periodic cell
// may still hold some. Cleared here once, so that the contact pass need not look at them.
void System::clear_shifts_if_open() {
  if (box_.periodic) return;
  std::fill(contacts_.shift.begin(), contacts_.shift.end(), ImageShift{0, 0, 0});
}

void System::initialize() {
  const std::size_t n = particles_.size();
  clear_shifts_if_open();
  particle_books_.resize(n);
  torque_new_.assign(n, Vec3{});
  border_.assign(n, 0);
  const int nparts = team_size();
  {
    ScopedTimer t(timers_.neighbor);
    neighbors_.invalidate();
    neighbors_.build(particles_.x, box_);
  }
  rebuild_adjacency();
  mark_bonded();
  build_near();
  prepare_scratch(nparts);
  on_parts(nparts, [&](int k) {
    const std::size_t lo = particle_bounds_[static_cast<std::size_t>(k)], hi = particle_bounds_[static_cast<std::size_t>(k) + 1];
    std::fill(particles_.force.begin() + static_cast<std::ptrdiff_t>(lo), particles_.force.begin() + static_cast<std::ptrdiff_t>(hi), Vec3{});
    mark_border(lo, hi, nparts, scratch_[static_cast<std::size_t>(k)]);
  });
  contact_phase(0.0, nparts);
  correct(false, nparts);
}

void System::resume() {
  const std::size_t n = particles_.size();
  clear_shifts_if_open();
  particle_books_.resize(n);
  torque_new_.assign(n, Vec3{});
  border_.assign(n, 0);
  neighbors_.invalidate();
  rebuild_adjacency();
}

void System::step() { run(1); }

// Steps of run(): predict, contacts, [correct + predict fused], contacts, ..., correct. The
// contact-order restoration between the contact phase and the corrector touches no particle data,
// so the sequence is step() repeated, bit for bit.
void System::run(int64_t nsteps) {
  if (nsteps <= 0) return;
  const std::size_t n = particles_.size();
  if (torque_new_.size() != n) throw std::logic_error("System::step before initialize");
  const int nparts = team_size();
  prepare_scratch(nparts);
  predict<false>(nparts);
  for (int64_t k = 0; k < nsteps; ++k) {
    update_neighbors(nparts);
    contact_phase(dt_, nparts);
    ++step_;
    time_ += dt_;
    // Each removal fills its hole with the last contact, and new contacts are appended, so the
    // table drifts out of particle order; its threads' ranges then share more and more particles,
    // whose loads are summed serially (sum_border_loads). Restoring the order on a fixed step
    // schedule keeps the results independent of the thread count and a resumed run identical to an
    // uninterrupted one.
    if (step_ % kContactSortInterval == 0 && !contacts_sorted()) sort_contacts();
    if (k + 1 < nsteps) {
      prepare_scratch(nparts);
      predict<true>(nparts);
    } else {
      correct(true, nparts);
    }
  }
}

bool System::contacts_sorted() const {
  return std::is_sorted(contacts_.pair.begin(), contacts_.pair.end(),
                        [](const auto& a, const auto& b) { return pair_order_key(a) < pair_order_key(b); });
}

EnergyBooks System::energy() const {
  EnergyBooks b;
  const Particles& p = particles_;
  struct Pair2 {
    double a = 0, b = 0;
    Pair2& operator+=(const Pair2& o) { a += o.a; b += o.b; return *this; }
  };
  const Pair2 k = deterministic_sum<Pair2>(p.size(), [&](std::size_t i) {
    return Pair2{0.5 * norm2(p.v[i]), 0.5 * params_.I1 * norm2(p.omega[i])};
  });
  b.kinetic_translation = k.a;
  b.kinetic_rotation = k.b;
  b.elastic = deterministic_sum<ChannelEnergy>(contacts_.size(), [&](std::size_t c) {
    const auto [i, j] = contacts_.pair[c];
    const ContactGeometry g = contact_geometry(box_.minimum_image(p.x[i], p.x[j]), params_.r1);
    return contact_energy(params_, contacts_.state[c], g);
  });
  b.dissipated = broken_dissipated_;
  b.dissipated += deterministic_sum<ChannelEnergy>(contacts_.size(), [&](std::size_t c) { return contacts_.dissipated[c]; });
  b.created = created_;
  return b;
}

std::vector<ChannelEnergy> System::particle_dissipation() const {
  std::vector<ChannelEnergy> out = particle_books_;
  out.resize(particles_.size());
  // Serial over contacts in table order: deterministic, and only called for analyses.
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const ChannelEnergy half = contacts_.dissipated[c].scaled(0.5);
    out[contacts_.pair[c][0]] += half;
    out[contacts_.pair[c][1]] += half;
  }
  return out;
}

Vec3 System::total_momentum() const {
  return deterministic_sum<Vec3>(particles_.size(), [&](std::size_t i) { return particles_.v[i]; });
}

Vec3 System::total_angular_momentum() const {
  return deterministic_sum<Vec3>(particles_.size(), [&](std::size_t i) {
    return cross(particles_.x[i], particles_.v[i]) + params_.I1 * particles_.omega[i];
  });
}

// The load of contact c at the current state, without changing it (a copy of the state goes
// through the law with no time advance; relaxation damping with the current velocities).
ContactLoad System::current_load(std::size_t c) const {
  const auto [i, j] = contacts_.pair[c];
  ImageShift sh;
  const Vec3 r12 = box_.minimum_image(particles_.x[i], particles_.x[j], sh);
  const ContactGeometry g = contact_geometry(r12, params_.r1);
  ContactState s = contacts_.state[c];
  ChannelEnergy dis;
  ContactKinematics k;
  k.r12 = r12;
  k.v_rel_half = particles_.v[i] - particles_.v[j];
  if (box_.periodic) k.v_rel_half -= box_.Ldot * Vec3(sh[0], sh[1], sh[2]);
  const double fn = jkr::force_of_sqrt_alpha(jkr::sqrt_alpha_of_delta(g.delta));
  return evaluate_contact_kernel<true>(params_, g, 1.0 / g.d, fn, k, 0.0, s, dis);
}

double System::virial_pressure() const {
  if (!box_.periodic) return 0.0;
  const double kin = deterministic_sum<double>(particles_.size(), [&](std::size_t i) { return norm2(particles_.v[i]); });
  const double vir = deterministic_sum<double>(contacts_.size(), [&](std::size_t c) {
    const auto [i, j] = contacts_.pair[c];
    return dot(box_.minimum_image(particles_.x[i], particles_.x[j]), current_load(c).force1);
  });
  return (kin + vir) / (3 * box_.L * box_.L * box_.L);
}

}  // namespace dustagg
