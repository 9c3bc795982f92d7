#include "dustagg/engine/contact_order.hpp"

#include <algorithm>
#include <numeric>

#include "dustagg/engine/contact_table.hpp"

namespace dustagg {

// The table the engine sorts is almost in order: between two sorts a few hundred contacts break
// (each hole filled by the last contact) or are made (appended) among 10^4-10^6. A comparison
// sort of the whole table was the engine's largest serial cost (15-27 ms per sort in the bench,
// 3% of a two-thread run). Here: the contacts out of order with a neighbour are set aside, the
// rest checked to be in order, the few sorted and merged back, O(n + k log k). Any input is
// handled: if the rest is not in order after all, everything is sorted.
std::vector<uint32_t> canonical_order(std::span<const std::array<int32_t, 2>> pairs) {
  const std::size_t n = pairs.size();
  std::vector<uint64_t> key(n);
  for (std::size_t c = 0; c < n; ++c) {
    const auto [a, b] = pair_order_key(pairs[c]);
    key[c] = (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
  }
  const auto by_key = [&](uint32_t a, uint32_t b) { return key[a] < key[b]; };
  std::vector<uint32_t> kept, moved;
  kept.reserve(n);
  for (std::size_t c = 0; c < n; ++c) {
    const bool out = (c > 0 && key[c] < key[c - 1]) || (c + 1 < n && key[c] > key[c + 1]);
    (out ? moved : kept).push_back(static_cast<uint32_t>(c));
  }
  if (!std::is_sorted(kept.begin(), kept.end(), by_key)) {
    kept.resize(n);
    std::iota(kept.begin(), kept.end(), 0u);
    std::stable_sort(kept.begin(), kept.end(), by_key);
    return kept;
  }
  std::stable_sort(moved.begin(), moved.end(), by_key);
  // Ties (none in a table) keep the table's order: both lists are in index order within a key,
  // and a tie across the lists is resolved by index.
  std::vector<uint32_t> order(n);
  std::merge(kept.begin(), kept.end(), moved.begin(), moved.end(), order.begin(),
             [&](uint32_t a, uint32_t b) { return key[a] != key[b] ? key[a] < key[b] : a < b; });
  return order;
}

// Cycle by cycle, holding one entry aside: no second table. Building a sorted copy instead cost
// 8-22 ms per sort in the bench (3x the sort itself): the copy's fresh pages faulted in, and on
// a 10^6-monomer table it doubled the contacts' share of the peak memory. The fixed points, nearly
// all entries, cost one comparison each.
void permute(ContactTable& table, const std::vector<uint32_t>& order) {
  const std::size_t n = table.size();
  std::vector<bool> done(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    if (done[k] || order[k] == k) continue;
    const std::array<int32_t, 2> pair = table.pair[k];
    const ContactState state = table.state[k];
    const ImageShift shift = table.shift[k];
    const ChannelEnergy dissipated = table.dissipated[k];
    std::size_t j = k;
    while (true) {
      done[j] = true;
      const std::size_t from = order[j];
      if (from == k) {
        table.pair[j] = pair;
        table.state[j] = state;
        table.shift[j] = shift;
        table.dissipated[j] = dissipated;
        break;
      }
      table.pair[j] = table.pair[from];
      table.state[j] = table.state[from];
      table.shift[j] = table.shift[from];
      table.dissipated[j] = table.dissipated[from];
      j = from;
    }
  }
}

}  // namespace dustagg
