// engine/first_touch.hpp: a FirstTouchVector is a std::vector except that inside the placing
// functions its resize writes nothing (so the team's writes are the first to new memory);
// fill_on_parts and place_on_parts give every element its value for any partition.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "dustagg/engine/first_touch.hpp"
#include "dustagg/physics/contact_geometry.hpp"
#include "dustagg/physics/vec3.hpp"

using namespace dustagg;

TEST(FirstTouch, OutsideThePlacingFunctionsItBehavesAsStdVector) {
  // Reused memory holding other values: resize and emplace_back value-initialise, as
  // std::vector's do, so the particle and contact arrays keep the semantics their users rely on.
  FirstTouchVector<uint32_t> a;
  a.reserve(1000);
  a.resize(1000);
  for (std::size_t k = 0; k < a.size(); ++k) a[k] = static_cast<uint32_t>(0xA5000000u + k);
  a.resize(0);
  a.resize(1000);
  for (uint32_t e : a) ASSERT_EQ(e, 0u);
  FirstTouchVector<ChannelEnergy> books;
  books.reserve(4);
  books.push_back({1, 2, 3, 4, 5});
  books.pop_back();
  books.emplace_back();  // members' defaults, not the 1..5 left in the memory
  EXPECT_EQ(books[0].total(), 0.0);
  FirstTouchVector<uint32_t> w(5, 7u);
  for (uint32_t e : w) EXPECT_EQ(e, 7u);
}

TEST(FirstTouch, InsideThePlacingScopeResizeWritesNothing) {
  // What lets the parts' writes be the first: the same reused memory keeps its bytes.
  FirstTouchVector<Vec3> v;
  v.reserve(10);
  v.resize(10);
  for (auto& e : v) e = {1, 2, 3};
  v.resize(0);
  {
    const first_touch_detail::LeaveUnwritten unwritten;
    v.resize(10);
  }
  for (const auto& e : v) ASSERT_EQ(e.y, 2.0);
  v.resize(0);
  v.resize(10);  // the scope has ended
  for (const auto& e : v) ASSERT_EQ(e.y, 0.0);
}

TEST(FirstTouch, PlaceOnPartsKeepsEveryElementForAnyPartition) {
  for (int nparts : {1, 2, 3, 5, 8}) {
    for (std::size_t width : {1u, 3u}) {
      const std::size_t items = 1001;
      std::vector<std::size_t> bounds(static_cast<std::size_t>(nparts) + 1);
      for (int k = 0; k <= nparts; ++k) bounds[static_cast<std::size_t>(k)] = engine_parts::part(items, k, nparts);
      FirstTouchVector<Vec3> a;
      for (std::size_t k = 0; k < items * width; ++k) a.push_back({double(k), -double(k), 0.5});
      const std::size_t capacity = a.capacity();
      const Vec3* before = a.data();
      place_on_parts(a, bounds, width);
      ASSERT_NE(a.data(), before);  // fresh memory, written first by the parts
      ASSERT_EQ(a.size(), items * width);
      EXPECT_EQ(a.capacity(), capacity);  // the headroom appends had
      for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k], (Vec3{double(k), -double(k), 0.5})) << k;
    }
  }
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
