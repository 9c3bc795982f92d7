// The contacts' and particles' partition among the threads of a team, the border flags of the
// particles whose contacts span two parts, and the measured balance of the parts.
#include "dustagg/engine/system.hpp"

#include <algorithm>
#include <cmath>

#include "dustagg/engine/parts.hpp"

namespace dustagg {

using engine_parts::part;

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
  if (border_.size() != n) fill_on_parts(border_, n, particle_bounds_, uint8_t{0});
  if (torque_new_.size() != n) torque_new_.assign(n, Vec3{});
}

std::vector<std::size_t> System::particle_parts() const {
  const std::size_t n = particles_.size();
  if (particle_bounds_.size() >= 2 && particle_bounds_.back() == n) return particle_bounds_;
  const int nparts = team_size();
  std::vector<std::size_t> b(static_cast<std::size_t>(nparts) + 1);
  for (int k = 0; k <= nparts; ++k) b[static_cast<std::size_t>(k)] = part(n, k, nparts);
  return b;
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
  // O(log parts) per lookup: the re-marking after an event step is O(N log parts) on the team.
  auto part_of = [&](std::size_t c) {
    return static_cast<int>(std::upper_bound(bounds + 1, bounds + nparts, c) - (bounds + 1));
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

// On one thread everything already lies where that thread wrote it. Each array moves by part k
// copying its own range, so that on a NUMA node its pages sit with the thread that streams them
// at every step. Contents and order are unchanged: results do not depend on this.
void System::place_on_team(int nparts) {
  if (nparts <= 1) return;
  const std::size_t n = particles_.size();
  for (auto* a : {&particles_.x, &particles_.v, &particles_.omega, &particles_.force, &particles_.torque})
    place_on_parts(*a, particle_bounds_);
  place_on_parts(particles_.id, particle_bounds_);
  place_on_parts(particles_.body, particle_bounds_);
  fill_on_parts(torque_new_, n, particle_bounds_, Vec3{});
  place_contacts_on_team(nparts);
}

// Equal shares of the table, near enough to the step's balanced parts for the pages' placement.
void System::place_contacts_on_team(int nparts) {
  if (nparts > 1) {
    const std::size_t nc = contacts_.size();
    std::vector<std::size_t> bounds(static_cast<std::size_t>(nparts) + 1);
    for (int k = 0; k <= nparts; ++k) bounds[static_cast<std::size_t>(k)] = part(nc, k, nparts);
    place_on_parts(contacts_.pair, bounds);
    place_on_parts(contacts_.state, bounds);
    place_on_parts(contacts_.shift, bounds);
    place_on_parts(contacts_.dissipated, bounds);
  }
  placed_contact_capacity_ = contacts_.pair.capacity();
}

}  // namespace dustagg
