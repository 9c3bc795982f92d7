// canonical_order against std::stable_sort by pair_order_key, on the inputs the engine produces
// (a sorted table with holes refilled from its end and contacts appended) and on arbitrary ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "dustagg/engine/contact_order.hpp"
#include "dustagg/engine/contact_table.hpp"

namespace dustagg {
namespace {

using Pairs = std::vector<std::array<int32_t, 2>>;

std::vector<uint32_t> reference_order(const Pairs& p) {
  std::vector<uint32_t> order(p.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return pair_order_key(p[a]) < pair_order_key(p[b]); });
  return order;
}

// A sorted table of distinct pairs, either side first.
Pairs sorted_table(std::size_t n, std::mt19937_64& rng) {
  Pairs p;
  for (int32_t i = 0; p.size() < n; ++i)
    for (int32_t j = i + 1; j < i + 6 && p.size() < n; ++j)
      if (rng() % 2) p.push_back(rng() % 2 ? std::array<int32_t, 2>{i, j} : std::array<int32_t, 2>{j, i});
  return p;
}

TEST(ContactOrder, SortedTableIsTheIdentity) {
  std::mt19937_64 rng(1);
  const Pairs p = sorted_table(1000, rng);
  const std::vector<uint32_t> order = canonical_order(p);
  for (std::size_t k = 0; k < order.size(); ++k) ASSERT_EQ(order[k], k);
}

TEST(ContactOrder, RemovalsAndAppendsAsTheEngineMakesThem) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    Pairs p = sorted_table(5000, rng);
    const int32_t top = p.back()[0] + p.back()[1];
    for (int e = 0; e < 300; ++e) {
      if (rng() % 2) {  // break: the last contact fills the hole
        const std::size_t c = rng() % p.size();
        p[c] = p.back();
        p.pop_back();
      } else {  // make: appended (a pair not in the table: beyond every index used)
        const int32_t i = static_cast<int32_t>(rng() % static_cast<uint64_t>(top)) + top;
        p.push_back({i, i + 1 + static_cast<int32_t>(e)});
      }
    }
    EXPECT_EQ(canonical_order(p), reference_order(p)) << "seed " << seed;
  }
}

TEST(ContactOrder, ArbitraryOrdersAndTies) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    Pairs p;
    const std::size_t n = 1 + rng() % 400;
    for (std::size_t k = 0; k < n; ++k)  // small index range: many equal keys, in both orientations
      p.push_back({static_cast<int32_t>(rng() % 12), static_cast<int32_t>(rng() % 12)});
    if (seed % 3 == 0) std::sort(p.begin(), p.end());
    if (seed % 3 == 1) std::reverse(p.begin(), p.end());
    EXPECT_EQ(canonical_order(p), reference_order(p)) << "seed " << seed;
  }
  EXPECT_TRUE(canonical_order({}).empty());
}

TEST(ContactOrder, BlockMovedAsAWholeStillSorts) {
  // Two sorted runs swapped: each is in order with its neighbours but one, so the set-aside pass
  // alone would keep an unsorted rest; the fallback must catch it.
  Pairs p;
  for (int32_t i = 50; i < 100; ++i) p.push_back({i, i + 1});
  for (int32_t i = 0; i < 50; ++i) p.push_back({i, i + 1});
  EXPECT_EQ(canonical_order(p), reference_order(p));
}

TEST(ContactOrder, PermuteMovesEveryColumnOfTheTable) {
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    std::mt19937_64 rng(seed);
    ContactTable t;
    const std::size_t n = 1 + rng() % 300;
    for (std::size_t c = 0; c < n; ++c) {
      ContactState s;
      s.n1 = {static_cast<double>(c), 1, 2};
      s.phi = 0.5 * static_cast<double>(c);
      t.add(static_cast<int32_t>(c), static_cast<int32_t>(c + 1), s, {static_cast<int32_t>(c % 3), 0, 1});
      t.dissipated.back().normal = static_cast<double>(3 * c);
    }
    std::vector<uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    if (seed % 2) std::shuffle(order.begin(), order.end(), rng);
    else for (int s = 0; s < 5; ++s) std::swap(order[rng() % n], order[rng() % n]);  // nearly the identity
    const ContactTable before = t;
    permute(t, order);
    ASSERT_EQ(t.size(), n);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t from = order[k];
      EXPECT_EQ(t.pair[k], before.pair[from]);
      EXPECT_EQ(t.state[k].n1.x, before.state[from].n1.x);
      EXPECT_EQ(t.state[k].phi, before.state[from].phi);
      EXPECT_EQ(t.shift[k], before.shift[from]);
      EXPECT_EQ(t.dissipated[k].normal, before.dissipated[from].normal);
    }
  }
}

}  // namespace
}  // namespace dustagg
