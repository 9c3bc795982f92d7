// engine/first_touch.hpp: a FirstTouchVector's resize writes nothing (so the team's fill is the
// first write of new memory), and fill_on_parts gives the value everywhere for any partition.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "dustagg/engine/first_touch.hpp"
#include "dustagg/physics/vec3.hpp"

using namespace dustagg;

TEST(FirstTouch, ResizeLeavesTheBytesUnwritten) {
  FirstTouchVector<uint32_t> a;
  a.reserve(1000);
  a.resize(1000);
  for (std::size_t k = 0; k < a.size(); ++k) a[k] = static_cast<uint32_t>(0xA5000000u + k);
  a.resize(0);
  a.resize(1000);  // within the capacity: the same memory, constructed again without a value
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k], 0xA5000000u + k) << k;
  // Vec3's default member initialisers are not run either (std::vector would zero them).
  FirstTouchVector<Vec3> v;
  v.reserve(10);
  v.resize(10);
  for (auto& e : v) e = {1, 2, 3};
  v.resize(0);
  v.resize(10);
  for (const auto& e : v) ASSERT_EQ(e.y, 2.0);
  // With a value, elements are constructed from it as std::vector's are.
  FirstTouchVector<uint32_t> w(5, 7u);
  for (uint32_t e : w) EXPECT_EQ(e, 7u);
}

TEST(FirstTouch, FillOnPartsWritesEveryElementForAnyPartition) {
  for (int nparts : {1, 2, 3, 5}) {
    for (std::size_t width : {1u, 4u}) {
      const std::size_t items = 1001;
      std::vector<std::size_t> bounds(static_cast<std::size_t>(nparts) + 1);
      for (int k = 0; k <= nparts; ++k) bounds[static_cast<std::size_t>(k)] = engine_parts::part(items, k, nparts);
      FirstTouchVector<uint16_t> a(17, uint16_t{9});  // smaller than needed: fresh memory
      fill_on_parts(a, items * width, bounds, uint16_t{3}, width);
      ASSERT_EQ(a.size(), items * width);
      for (uint16_t e : a) ASSERT_EQ(e, 3);
      fill_on_parts(a, items / 2 * width, std::vector<std::size_t>{0, items / 2}, uint16_t{4}, width);  // reused memory
      ASSERT_EQ(a.size(), items / 2 * width);
      for (uint16_t e : a) ASSERT_EQ(e, 4);
    }
  }
}
