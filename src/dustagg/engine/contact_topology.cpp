// Contact creation and removal (events of a step, in canonical order), the adjacency of each
// particle's contacts, and the contact table's order.
#include "dustagg/engine/system.hpp"

#include <algorithm>
#include <stdexcept>

#include "dustagg/engine/contact_order.hpp"
#include "dustagg/engine/parts.hpp"

namespace dustagg {

using engine_parts::append_parts;

namespace {
// Adjacency rows: at least this wide, and this much slack above the largest coordination when
// (re)built, so that rows overflow (and force a rebuild) only rarely.
constexpr std::size_t kMinAdjacencyWidth = 8;
constexpr std::size_t kAdjacencySlack = 2;
}  // namespace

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
  k.v_rel_half = box_.relative_velocity(particles_.v[cand.i], particles_.v[cand.j], cand.s);
  return ContactLaw::full<true>(params_, g, 1.0 / g.d, ContactLaw::normal_force(g.delta), k, dt_twist, s, dis);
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
    // (docs/physics.md 2.9, A31), booked as dissipation only if asked (see ContactParams).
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
    if (record_loads_) recorded_loads_.push_back(load);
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
  const std::vector<std::size_t> parts = particle_parts();
  fill_on_parts(adj_count_, n, parts, uint16_t{0});
  for (const auto& p : contacts_.pair) { ++adj_count_[static_cast<std::size_t>(p[0])]; ++adj_count_[static_cast<std::size_t>(p[1])]; }
  const std::size_t most = n ? *std::max_element(adj_count_.begin(), adj_count_.end()) : 0;
  adj_width_ = std::max<std::size_t>(kMinAdjacencyWidth, most + kAdjacencySlack);
  if (adj_width_ > 0xFFFF) throw std::length_error("a monomer with more than 65535 contacts");
  std::fill(adj_count_.begin(), adj_count_.end(), uint16_t{0});
  if (adj_.size() != n * adj_width_) adj_ = FirstTouchVector<uint32_t>();  // no more memory than the rows need
  fill_on_parts(adj_, n * adj_width_, parts, uint32_t{0}, adj_width_);
  for (std::size_t c = 0; c < nc; ++c) {
    const auto i = static_cast<std::size_t>(contacts_.pair[c][0]), j = static_cast<std::size_t>(contacts_.pair[c][1]);
    adj_[i * adj_width_ + adj_count_[i]++] = static_cast<uint32_t>(c << 1);
    adj_[j * adj_width_ + adj_count_[j]++] = static_cast<uint32_t>((c << 1) | 1u);
  }
}

void System::sort_contacts() {
  ScopedTimer serial(timers_.serial);
  permute(contacts_, canonical_order(contacts_.pair));
  if (particles_.size() > 0) rebuild_adjacency();
}

bool System::contacts_sorted() const {
  return std::is_sorted(contacts_.pair.begin(), contacts_.pair.end(),
                        [](const auto& a, const auto& b) { return pair_order_key(a) < pair_order_key(b); });
}

}  // namespace dustagg
