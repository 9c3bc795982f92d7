#include "dustagg/engine/system.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "dustagg/engine/deterministic_sum.hpp"

namespace dustagg {

namespace {
// Contacts are made at touching, with a tolerance so that exactly touching bonds of a BCCA
// (d = 2 r1 up to round-off) count as in contact (PHYSICS.md 2.2).
constexpr double kTouchTolerance = 1e-10;
// Adjacency rows: at least this wide, and this much slack above the largest coordination when
// (re)built, so that rows overflow (and force a rebuild) only rarely.
constexpr std::size_t kMinAdjacencyWidth = 8;
constexpr std::size_t kAdjacencySlack = 4;

// [lo, hi) of thread t of nth over n items: contiguous, in thread order, so that whatever each
// thread collects, concatenated in thread order, is in ascending item order for any team size.
inline std::size_t part(std::size_t n, int t, int nth) {
  return n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nth);
}

// Runs body(t, nth) on a team of nth threads (nth = 1: inline, no parallel region).
template <class F>
void on_team(int nth, F&& body) {
  if (nth <= 1) { body(0, 1); return; }
#pragma omp parallel num_threads(nth)
  body(omp_get_thread_num(), omp_get_num_threads());
}
}  // namespace

System::System(const ContactParams& params, double dt, const Box& box) : params_(params), dt_(dt), box_(box) {
  // The list only has to find pairs closer than 2 r1; the skin trades rebuilds against list size.
  neighbors_.configure(2 * params_.r1, 0.1 * params_.r1);
}

void System::set_box(double L, double Ldot) {
  box_.L = L;
  box_.Ldot = Ldot;
}

// Small systems run on one thread: forking a team for a few hundred particles costs more than it
// saves (kParallelMin). The results do not depend on this choice.
int System::team_size() const {
  return particles_.size() > kParallelMin ? std::max(1, omp_get_max_threads()) : 1;
}

void System::prepare_scratch(int nth) {
  if (scratch_.size() < static_cast<std::size_t>(nth)) scratch_.resize(static_cast<std::size_t>(nth));
  for (ThreadScratch& s : scratch_) { s.broken.clear(); s.found.clear(); s.max_disp2 = 0; }
}

// Velocity-Verlet predictor (PHYSICS.md 3.1 step 1), the periodic wrap, and the largest
// displacement since the last neighbour-list build, in one pass over the particles.
void System::predict(int nth) {
  ScopedTimer t(timers_.integration);
  const std::size_t n = particles_.size();
  const double dt = dt_, inv_I = 1.0 / params_.I1;
  const double hdt = 0.5 * dt, rot_m = 0.5 * dt * dt * inv_I, spin_m = dt * inv_I;
  Vec3* x = particles_.x.data();
  Vec3* v = particles_.v.data();
  const Vec3* w = particles_.omega.data();
  const Vec3* f = particles_.force.data();
  const Vec3* m = particles_.torque.data();
  const std::vector<Vec3>& xref = neighbors_.reference_positions();
  const bool track = neighbors_.valid() && xref.size() == n;
  const Box box = box_;
  on_team(nth, [&](int tid, int nt) {
    const std::size_t lo = part(n, tid, nt), hi = part(n, tid + 1, nt);
    double max2 = 0;
    for (std::size_t i = lo; i < hi; ++i) {
      Vec3 vh = v[i] + hdt * f[i];
      Vec3 xi = x[i] + dt * vh;
      rotation_[i] = rotation_matrix_step(dt * w[i] + rot_m * m[i]);
      omega_pred_[i] = w[i] + spin_m * m[i];
      if (box.periodic) {
        for (int k = 0; k < 3; ++k) {
          const double s = std::floor(xi[k] / box.L);
          if (s != 0.0) {
            xi[k] -= s * box.L;
            v[i][k] -= s * box.Ldot;
            vh[k] -= s * box.Ldot;
          }
        }
      }
      x[i] = xi;
      v_half_[i] = vh;
      if (track) max2 = std::max(max2, norm2(box.minimum_image(xi, xref[i])));
    }
    scratch_[static_cast<std::size_t>(tid)].max_disp2 = max2;
  });
}

void System::update_neighbors(int nth) {
  ScopedTimer t(timers_.neighbor);
  double max2 = 0;
  for (int k = 0; k < nth; ++k) max2 = std::max(max2, scratch_[static_cast<std::size_t>(k)].max_disp2);
  if (!neighbors_.needs_rebuild_after(max2, particles_.size(), box_)) return;
  neighbors_.build(particles_.x, box_);
  mark_bonded();
}

// Sets the bonded flag of the pair (i, j) in the half neighbour list (if the list holds it).
void System::set_bonded(int32_t i, int32_t j, uint8_t value) {
  const int32_t a = std::min(i, j), b = std::max(i, j);
  const std::size_t end = neighbors_.end(static_cast<std::size_t>(a));
  for (std::size_t k = neighbors_.begin(static_cast<std::size_t>(a)); k < end; ++k)
    if (neighbors_.neighbor(k) == b) { bonded_[k] = value; return; }
}

void System::mark_bonded() {
  bonded_.assign(neighbors_.pair_count(), 0);
  for (const auto& p : contacts_.pair) set_bonded(p[0], p[1], 1);
}

// Rotates the pointers, breaks over-stretched contacts and evaluates the rest, for contacts
// [lo, hi). Broken contacts are listed (ascending) in the scratch; their loads are zeroed.
// Blocks of kBlock contacts go through three short loops (pointers and separations; distances
// and JKR forces; the rest of the law) instead of one long body: the out-of-order core then
// overlaps the long root/division/table chains of neighbouring contacts.
template <bool kPeriodic, bool kDamping>
void System::evaluate_range(std::size_t lo, std::size_t hi, double dt_twist, ThreadScratch& scratch) {
  constexpr std::size_t kBlock = 64;
  const ContactParams& p = params_;
  const double break_d = 2 * p.r1 - p.delta_break, two_r1 = 2 * p.r1;
  const Vec3* x = particles_.x.data();
  const Vec3* w = particles_.omega.data();
  const Vec3* wp = omega_pred_.data();
  const Vec3* vh = v_half_.data();
  const Mat3* rot = rotation_.data();
  const Box& box = box_;
  const auto* pair = contacts_.pair.data();
  ContactState* state = contacts_.state.data();
  ImageShift* shift = contacts_.shift.data();
  ChannelEnergy* dis = contacts_.dissipated.data();
  ContactLoad* load = contacts_.load.data();
  Vec3 r12[kBlock];
  double dist[kBlock], fn[kBlock];
  for (std::size_t base = lo; base < hi; base += kBlock) {
    const std::size_t nb = std::min(kBlock, hi - base);
    for (std::size_t b = 0; b < nb; ++b) {
      const std::size_t c = base + b;
      const auto [i, j] = pair[c];
      ContactState& s = state[c];
      s.n1 = renormalized(rot[i] * s.n1);
      s.n2 = renormalized(rot[j] * s.n2);
      if constexpr (kPeriodic) {
        ImageShift sh;
        r12[b] = box.minimum_image(x[i], x[j], sh);
        shift[c] = sh;
      } else {
        r12[b] = x[i] - x[j];
        ImageShift& sh = shift[c];
        if ((sh[0] | sh[1] | sh[2]) != 0) [[unlikely]] sh = {0, 0, 0};
      }
    }
    for (std::size_t b = 0; b < nb; ++b) {
      const double d = norm(r12[b]);
      dist[b] = d;
      fn[b] = jkr::force_of_sqrt_alpha(jkr::sqrt_alpha_of_delta(two_r1 - d));
    }
    for (std::size_t b = 0; b < nb; ++b) {
      const std::size_t c = base + b;
      const auto [i, j] = pair[c];
      ContactState& s = state[c];
      // n_c = r12 / d by division, not by 1/d: exact for axis-aligned pairs, so that a head-on
      // collision keeps its tangential books exactly zero.
      const double d = dist[b];
      const ContactGeometry g{r12[b] / d, d, two_r1 - d};
      if (d > break_d) [[unlikely]] {
        // Energies stored at the moment of breaking go to their own channels (PHYSICS.md 2.9, A10).
        dis[c] += contact_energy(p, s, g);
        load[c] = ContactLoad{};
        scratch.broken.push_back(static_cast<uint32_t>(c));
        continue;
      }
      ContactKinematics k;
      k.dw_old = w[i] - w[j];
      k.dw_pred = wp[i] - wp[j];
      if constexpr (kDamping) {
        k.v_rel_half = vh[i] - vh[j];
        if constexpr (kPeriodic) {
          const ImageShift& sh = shift[c];
          k.v_rel_half -= box.Ldot * Vec3(sh[0], sh[1], sh[2]);
        }
      }
      load[c] = evaluate_contact_kernel<kDamping>(p, g, 1.0 / d, fn[b], k, dt_twist, s, dis[c]);
    }
  }
}

// Pairs of the neighbour list rows [lo, hi) that are not in contact but touch now, in the canonical
// order (i ascending, j ascending).
void System::scan_range(std::size_t lo, std::size_t hi, ThreadScratch& scratch) const {
  const double touch2 = 4 * params_.r1 * params_.r1 * (1 + kTouchTolerance);
  const Vec3* x = particles_.x.data();
  const uint8_t* bonded = bonded_.data();
  for (std::size_t i = lo; i < hi; ++i) {
    const std::size_t end = neighbors_.end(i);
    for (std::size_t k = neighbors_.begin(i); k < end; ++k) {
      if (bonded[k]) continue;
      const int32_t j = neighbors_.neighbor(k);
      ImageShift s;
      const Vec3 r = box_.minimum_image(x[i], x[j], s);
      if (norm2(r) <= touch2)
        scratch.found.push_back({static_cast<int32_t>(i), j, static_cast<uint32_t>(k), r, s});
    }
  }
}

ContactLoad System::evaluate_new(const Candidate& cand, double dt_twist, ContactState& s, ChannelEnergy& dis) const {
  const ContactGeometry g = contact_geometry(cand.r12, params_.r1);
  s = new_contact_state(g.nc);
  ContactKinematics k;
  k.r12 = cand.r12;
  k.dw_old = particles_.omega[cand.i] - particles_.omega[cand.j];
  k.dw_pred = omega_pred_[cand.i] - omega_pred_[cand.j];
  k.v_rel_half = v_half_[cand.i] - v_half_[cand.j];
  if (box_.periodic) k.v_rel_half -= box_.Ldot * Vec3(cand.s[0], cand.s[1], cand.s[2]);
  const double fn = jkr::force_of_sqrt_alpha(jkr::sqrt_alpha_of_delta(g.delta));
  return evaluate_contact_kernel<true>(params_, g, 1.0 / g.d, fn, k, dt_twist, s, dis);
}

// Evaluates all contacts and finds new ones (one parallel region), then applies the events.
void System::contact_phase(double dt_twist, int nth) {
  ScopedTimer t(timers_.contacts);
  const std::size_t nc = contacts_.size(), n = particles_.size();
  const bool periodic = box_.periodic, damping = params_.damping > 0;
  on_team(nth, [&](int tid, int nt) {
    ThreadScratch& scratch = scratch_[static_cast<std::size_t>(tid)];
    const std::size_t lo = part(nc, tid, nt), hi = part(nc, tid + 1, nt);
    if (periodic) {
      if (damping) evaluate_range<true, true>(lo, hi, dt_twist, scratch);
      else evaluate_range<true, false>(lo, hi, dt_twist, scratch);
    } else {
      if (damping) evaluate_range<false, true>(lo, hi, dt_twist, scratch);
      else evaluate_range<false, false>(lo, hi, dt_twist, scratch);
    }
    scan_range(part(n, tid, nt), part(n, tid + 1, nt), scratch);
  });
  apply_events(dt_twist, nth);
}

// Creation (canonical order) and removal of contacts found in the contact phase; serial, O(events).
void System::apply_events(double dt_twist, int nth) {
  bool any = false;
  for (int k = 0; k < nth; ++k) {
    const ThreadScratch& s = scratch_[static_cast<std::size_t>(k)];
    any = any || !s.broken.empty() || !s.found.empty();
  }
  if (!any) return;
  ++counters_.event_steps;
  // New contacts for touching pairs, in the canonical (i ascending, j ascending) order: threads
  // scanned ascending contiguous ranges.
  for (int k = 0; k < nth; ++k)
    for (const Candidate& cand : scratch_[static_cast<std::size_t>(k)].found) {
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
      contacts_.load.back() = load;
      contacts_.dissipated.back() = dis;
      bonded_[cand.entry] = 1;
      if (adj_count_[static_cast<std::size_t>(cand.i)] == adj_width_ || adj_count_[static_cast<std::size_t>(cand.j)] == adj_width_) {
        rebuild_adjacency();  // a row is full: rebuild wider (the new contact is already in the table)
      } else {
        adjacency_append(cand.i, c << 1);
        adjacency_append(cand.j, (c << 1) | 1u);
      }
      ++counters_.contacts_made;
    }
  // Broken contacts: books in ascending order, then removal from the highest index down, each hole
  // filled by the last contact (so every removal is O(1) and no live contact is ever moved twice
  // into a slot that is removed later).
  std::vector<uint32_t>& all = scratch_[0].broken;
  for (int k = 1; k < nth; ++k) {
    const auto& more = scratch_[static_cast<std::size_t>(k)].broken;
    all.insert(all.end(), more.begin(), more.end());
  }
  for (const uint32_t c : all) {
    broken_dissipated_ += contacts_.dissipated[c];
    const ChannelEnergy half = contacts_.dissipated[c].scaled(0.5);
    particle_books_[contacts_.pair[c][0]] += half;
    particle_books_[contacts_.pair[c][1]] += half;
    set_bonded(contacts_.pair[c][0], contacts_.pair[c][1], 0);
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
    contacts_.load[c] = contacts_.load[last];
    adjacency_renumber(contacts_.pair[c][0], cl << 1, cc << 1);
    adjacency_renumber(contacts_.pair[c][1], (cl << 1) | 1u, (cc << 1) | 1u);
  }
  contacts_.pair.pop_back(); contacts_.state.pop_back(); contacts_.shift.pop_back();
  contacts_.dissipated.pop_back(); contacts_.load.pop_back();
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
  const std::size_t n = particles_.size(), nc = contacts_.size();
  ++counters_.adjacency_rebuilds;
  std::vector<uint32_t> count(n, 0);
  for (const auto& p : contacts_.pair) { ++count[static_cast<std::size_t>(p[0])]; ++count[static_cast<std::size_t>(p[1])]; }
  const uint32_t most = n ? *std::max_element(count.begin(), count.end()) : 0;
  adj_width_ = std::max<std::size_t>(kMinAdjacencyWidth, most + kAdjacencySlack);
  if (adj_width_ > 0xFFFF) throw std::length_error("a monomer with more than 65535 contacts");
  adj_count_.assign(n, 0);
  adj_.assign(n * adj_width_, 0);
  for (std::size_t c = 0; c < nc; ++c) {
    const auto i = static_cast<std::size_t>(contacts_.pair[c][0]), j = static_cast<std::size_t>(contacts_.pair[c][1]);
    adj_[i * adj_width_ + adj_count_[i]++] = static_cast<uint32_t>(c << 1);
    adj_[j * adj_width_ + adj_count_[j]++] = static_cast<uint32_t>((c << 1) | 1u);
  }
}

void System::sort_contacts() {
  const std::size_t nc = contacts_.size();
  std::vector<uint32_t> order(nc);
  std::iota(order.begin(), order.end(), 0u);
  auto key = [&](uint32_t c) {
    const auto& p = contacts_.pair[c];
    return std::pair<int32_t, int32_t>(std::min(p[0], p[1]), std::max(p[0], p[1]));
  };
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key(a) < key(b); });
  ContactTable sorted;
  sorted.pair.reserve(nc); sorted.state.reserve(nc); sorted.shift.reserve(nc);
  sorted.dissipated.reserve(nc); sorted.load.reserve(nc);
  for (const uint32_t c : order) {
    sorted.pair.push_back(contacts_.pair[c]);
    sorted.state.push_back(contacts_.state[c]);
    sorted.shift.push_back(contacts_.shift[c]);
    sorted.dissipated.push_back(contacts_.dissipated[c]);
    sorted.load.push_back(contacts_.load[c]);
  }
  contacts_ = std::move(sorted);
  if (particles_.size() > 0) rebuild_adjacency();
}

// Sums the contact loads per particle in a fixed order (ascending contact index; thread-count
// independent) and applies the velocity-Verlet correction.
void System::gather_and_correct(bool correct_velocities, int nth) {
  ScopedTimer t(timers_.integration);
  const std::size_t n = particles_.size(), width = adj_width_;
  const double half_dt = 0.5 * dt_, inv_I = 1.0 / params_.I1, spin_c = half_dt * inv_I;
  const ContactLoad* load = contacts_.load.data();
  const uint32_t* adj = adj_.data();
  const uint16_t* count = adj_count_.data();
  Vec3* v = particles_.v.data();
  Vec3* w = particles_.omega.data();
  Vec3* force = particles_.force.data();
  Vec3* torque = particles_.torque.data();
  const Vec3* vh = v_half_.data();
  on_team(nth, [&](int tid, int nt) {
    const std::size_t lo = part(n, tid, nt), hi = part(n, tid + 1, nt);
    for (std::size_t i = lo; i < hi; ++i) {
      Vec3 f, m;
      const uint32_t* row = adj + i * width;
      for (std::size_t k = 0, e = count[i]; k < e; ++k) {
        const uint32_t entry = row[k];
        const ContactLoad& l = load[entry >> 1];
        if (entry & 1u) { f -= l.force1; m += l.torque2; }
        else { f += l.force1; m += l.torque1; }
      }
      if (correct_velocities) {
        v[i] = vh[i] + half_dt * f;
        w[i] += spin_c * (torque[i] + m);
      }
      force[i] = f;
      torque[i] = m;
    }
  });
}

void System::initialize() {
  const std::size_t n = particles_.size();
  particle_books_.resize(n);
  rotation_.assign(n, Mat3{});
  omega_pred_ = particles_.omega;
  v_half_ = particles_.v;
  const int nth = team_size();
  prepare_scratch(nth);
  neighbors_.invalidate();
  {
    ScopedTimer t(timers_.neighbor);
    neighbors_.build(particles_.x, box_);
  }
  rebuild_adjacency();
  mark_bonded();
  contact_phase(0.0, nth);
  gather_and_correct(false, nth);
}

void System::resume() {
  const std::size_t n = particles_.size();
  particle_books_.resize(n);
  rotation_.assign(n, Mat3{});
  omega_pred_.assign(n, Vec3{});
  v_half_.assign(n, Vec3{});
  neighbors_.invalidate();
  rebuild_adjacency();
}

void System::step() {
  const std::size_t n = particles_.size();
  if (rotation_.size() != n) throw std::logic_error("System::step before initialize");
  const int nth = team_size();
  prepare_scratch(nth);
  predict(nth);
  update_neighbors(nth);
  contact_phase(dt_, nth);
  gather_and_correct(true, nth);
  ++step_;
  time_ += dt_;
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

double System::virial_pressure() const {
  if (!box_.periodic) return 0.0;
  const double kin = deterministic_sum<double>(particles_.size(), [&](std::size_t i) { return norm2(particles_.v[i]); });
  const double vir = deterministic_sum<double>(contacts_.size(), [&](std::size_t c) {
    const auto [i, j] = contacts_.pair[c];
    return dot(box_.minimum_image(particles_.x[i], particles_.x[j]), contacts_.load[c].force1);
  });
  return (kin + vir) / (3 * box_.L * box_.L * box_.L);
}

}  // namespace dustagg
