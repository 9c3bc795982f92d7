// The search for new contacts: the neighbour list's rebuilds, the near list (the unbonded pairs
// that may touch soon) and its per-step scan, the bonded flags.
#include "dustagg/engine/system.hpp"

#include <algorithm>
#include <cmath>

#include "dustagg/engine/parts.hpp"

namespace dustagg {

using engine_parts::append_parts;
using engine_parts::on_parts;
using engine_parts::part;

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
  ScopedTimer serial(timers_.serial);  // the concatenation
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
  // Placed by the particles' parts, as the rows of the list are (first_touch.hpp).
  std::vector<std::size_t> rows = particle_parts();
  for (std::size_t& b : rows) b = b < particles_.size() ? neighbors_.begin(b) : neighbors_.pair_count();
  fill_on_parts(bonded_, neighbors_.pair_count(), rows, uint8_t{0});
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

}  // namespace dustagg
