#pragma once
// The contact table: every live contact with its full history (docs/physics.md 2.4-2.7), its periodic
// image shift and its own cumulative dissipation. Stored per quantity, indexed by contact, in
// arrays the engine can place on its threads (first_touch.hpp).
#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "dustagg/engine/box.hpp"
#include "dustagg/engine/first_touch.hpp"
#include "dustagg/physics/contact_law.hpp"

namespace dustagg {

// The order the tables are kept in: by first, then second, of the pair's two particles (either side).
inline std::pair<int32_t, int32_t> pair_order_key(const std::array<int32_t, 2>& p) {
  return {std::min(p[0], p[1]), std::max(p[0], p[1])};
}

struct ContactTable {
  FirstTouchVector<std::array<int32_t, 2>> pair;  // (i, j), i < j not required
  FirstTouchVector<ContactState> state;           // pointers, previous normal, twist angle
  FirstTouchVector<ImageShift> shift;             // r_ij = x_i - x_j - L s_ij
  FirstTouchVector<ChannelEnergy> dissipated;     // cumulative dissipation booked in this contact

  std::size_t size() const { return pair.size(); }
  void add(int32_t i, int32_t j, const ContactState& s, const ImageShift& sh = {0, 0, 0}) {
    pair.push_back({i, j}); state.push_back(s); shift.push_back(sh); dissipated.emplace_back();
  }
  void clear() { pair.clear(); state.clear(); shift.clear(); dissipated.clear(); }
};

}  // namespace dustagg
