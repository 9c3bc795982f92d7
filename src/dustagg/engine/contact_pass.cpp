// GCC's basic-block (SLP) vectoriser packs the Vec3 arithmetic of the contact loop into shuffles
// that cost more than they save (about 10% of the step on x86-64); the loop vectoriser stays on.
// (-fno-math-errno and -fno-trapping-math, which the lane loops need, are set for the whole
// project in CMakeLists.txt: here they did not reach the inlined header code.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC optimize("no-tree-slp-vectorize")
#endif
// The pass over the contacts: rotate the pointers, break, evaluate the contact law (templated on
// the law type, contact_law.hpp), add the loads to the particles; the border sums.
#include "dustagg/engine/system.hpp"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "dustagg/engine/lane_gather.hpp"
#include "dustagg/engine/lane_jkr.hpp"
#include "dustagg/engine/parts.hpp"

namespace dustagg {

using engine_parts::on_parts;
using engine_parts::part;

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
// (Law::elastic, the law's fast path); (D) scatter the states, the law's velocity terms, and its
// full path (Law::full) for the few contacts that slip or twist beyond the limit; breaking. B and C are plain loops over the lanes that
// the compiler vectorises; every lane's result is that of the scalar code, bit for bit.
template <class Law, bool kPeriodic, bool kDamping>
void System::evaluate_range(std::size_t lo, std::size_t hi, double dt_twist, ThreadScratch& scratch) {
  using jkr::detail::InverseTable;
  const double kBelowTMax = std::nextafter(InverseTable::kTMax, 0.0);
  const ContactParams& p = params_;
  const double break_d = Law::break_distance(p), two_r1 = 2 * p.r1;
  const Vec3* x = particles_.x.data();
  const Vec3* w = particles_.omega.data();
  const Vec3* torque = particles_.torque.data();  // M^n, for the predicted spins
  const double spin_m = dt_ / p.I1;
  const Vec3* vh = particles_.v.data();
  const uint8_t* border = border_.data();
  // The rotation vectors dt w + (dt^2 / 2 I1) M of docs/physics.md 2.4, as the predictor formed them;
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
      blk.slow[b] += Law::beyond_elastic(p, zeta, xi, phi) ? 1.0 : 0.0;
      const ContactLoad l = Law::elastic(p, nc, blk.inv_d[b], blk.fn[b], n1, n2, wv, zeta, phi);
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
    const bool damp = kDamping && Law::has_velocity_terms(p);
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
            // Energies stored at the moment of breaking go to their own channels (docs/physics.md 2.9, A10).
            dis[c] += contact_energy(p, st, g);
            scratch.broken.push_back(static_cast<uint32_t>(c));
            blk.slow[b] = -1;
            continue;
          }
          ContactKinematics k;
          k.dw_old = blk.dw_old.get(b);
          k.dw_pred = blk.dw_pred.get(b);
          if constexpr (kDamping) {
            k.v_rel_half = box.relative_velocity(vh[i], vh[j], shift[c]);
          }
          l = Law::template full<kDamping>(p, g, blk.inv_d[b], Law::normal_force(g.delta), k, dt_twist, st, dis[c]);
        } else {
          if constexpr (!kDamping) continue;  // (damp is false then)
          l = {blk.f1.get(b), blk.t1.get(b), blk.t2.get(b)};
          Law::template add_velocity_terms<kDamping>(p, box.relative_velocity(vh[i], vh[j], shift[c]), blk.nc.get(b), dt_twist, l, dis[c]);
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
    if (record_loads_) [[unlikely]] {
      for (std::size_t b = 0; b < nb; ++b)
        if (blk.slow[b] >= 0) recorded_loads_[base + b] = {blk.f1.get(b), blk.t1.get(b), blk.t2.get(b)};
    }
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

// Sums the loads of the border particles in ascending contact order, on the team: (1) each part's
// listed loads are copied into one array at the part's offset, and each contact's slot in it noted
// (O(1) lookups); (2) each part sums its own border particles (distinct particles, so distinct
// writes); (3) the slots are reset. Same sums in the same order as a serial pass.
void System::sum_border_loads(int nparts) {
  if (nparts <= 1) return;
  {
    ScopedTimer serial(timers_.serial);  // the offsets; the rest runs on the team
    border_offsets_.assign(static_cast<std::size_t>(nparts) + 1, 0);
    for (int k = 0; k < nparts; ++k)
      border_offsets_[static_cast<std::size_t>(k) + 1] =
          border_offsets_[static_cast<std::size_t>(k)] + scratch_[static_cast<std::size_t>(k)].border_loads.size();
    border_all_.resize(border_offsets_.back());
    if (border_slot_.size() < contacts_.size()) border_slot_.resize(contacts_.size(), kNoSlot);
  }
  const BorderLoad* all = border_all_.data();
  auto find = [&](uint32_t c) -> const ContactLoad* {
    const uint32_t k = border_slot_[c];
    return k != kNoSlot ? &all[k].load : nullptr;
  };
#pragma omp parallel num_threads(nparts)
  {
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    for (int k = t; k < nparts; k += nt) {
      const std::vector<BorderLoad>& mine = scratch_[static_cast<std::size_t>(k)].border_loads;
      const std::size_t at = border_offsets_[static_cast<std::size_t>(k)];
      for (std::size_t q = 0; q < mine.size(); ++q) {
        border_all_[at + q] = mine[q];
        border_slot_[mine[q].contact] = static_cast<uint32_t>(at + q);
      }
    }
#pragma omp barrier
    for (int k = t; k < nparts; k += nt)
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
#pragma omp barrier
    for (int k = t; k < nparts; k += nt)
      for (const BorderLoad& b : scratch_[static_cast<std::size_t>(k)].border_loads) border_slot_[b.contact] = kNoSlot;
  }
}

// Evaluates all contacts and finds new ones (one parallel region), then completes the sums and
// applies the events.
void System::contact_phase(double dt_twist, int nparts) {
  ScopedTimer t(timers_.contacts);
  const bool periodic = box_.periodic, damping = ContactLaw::has_velocity_terms(params_);
  if (record_loads_) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    recorded_loads_.assign(contacts_.size(), ContactLoad{{nan, nan, nan}, {nan, nan, nan}, {nan, nan, nan}});
  }
  on_parts(nparts, [&](int k) {
    ThreadScratch& scratch = scratch_[static_cast<std::size_t>(k)];
    const double start = nparts > 1 ? omp_get_wtime() : 0.0;
    const std::size_t lo = contact_bounds_[static_cast<std::size_t>(k)], hi = contact_bounds_[static_cast<std::size_t>(k) + 1];
    if (periodic) {
      if (damping) evaluate_range<ContactLaw, true, true>(lo, hi, dt_twist, scratch);
      else evaluate_range<ContactLaw, true, false>(lo, hi, dt_twist, scratch);
    } else {
      if (damping) evaluate_range<ContactLaw, false, true>(lo, hi, dt_twist, scratch);
      else evaluate_range<ContactLaw, false, false>(lo, hi, dt_twist, scratch);
    }
    scan_range(part(near_.size(), k, nparts), part(near_.size(), k + 1, nparts), scratch);
    if (nparts > 1) scratch.busy = omp_get_wtime() - start;
  });
  if (nparts > 1) {
    ScopedTimer serial(timers_.serial);
    balance_parts(nparts);
  }
  sum_border_loads(nparts);
  ScopedTimer serial(timers_.serial);
  apply_events(dt_twist, nparts);
}

}  // namespace dustagg
