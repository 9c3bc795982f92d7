#pragma once
// The canonical order of a contact table: by first, then second, of each pair's two particles
// (pair_order_key), as a permutation of the table's indices.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace dustagg {

struct ContactTable;

// order[k] = index of the k-th contact in canonical order; for equal keys (which a table never
// holds) the table's own order, as std::stable_sort would give.
std::vector<uint32_t> canonical_order(std::span<const std::array<int32_t, 2>> pairs);

// Entry k of the table becomes its former entry order[k] (order a permutation), in place.
void permute(ContactTable& table, const std::vector<uint32_t>& order);

}  // namespace dustagg
