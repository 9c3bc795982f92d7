// The neighbour list's build on a team (issue 14, many cores): from kBinOnTeamMinThreads threads
// on, the binning is a radix sort on the team instead of the serial counting sort. The list must
// be the same: every pair closer than cutoff + skin exactly once, each row ascending, whatever the
// team (1 to 8 threads, oversubscribing the machine is fine), for open and periodic boxes, dense
// and with far-flung fragments (which grow the cells).
#include <gtest/gtest.h>

#include <omp.h>

#include <random>
#include <vector>

#include "dustagg/engine/neighbor_list.hpp"

namespace {

using namespace dustagg;

std::vector<std::vector<int32_t>> rows_of(const NeighborList& nl, std::size_t n) {
  std::vector<std::vector<int32_t>> rows(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) rows[i].push_back(nl.neighbor(k));
  return rows;
}

std::vector<std::vector<int32_t>> all_pairs(const std::vector<Vec3>& x, const Box& box, double range) {
  std::vector<std::vector<int32_t>> rows(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j)
      if (norm2(box.minimum_image(x[i], x[j])) < range * range) rows[i].push_back(static_cast<int32_t>(j));
  return rows;
}

std::vector<std::vector<int32_t>> built_with(int threads, const std::vector<Vec3>& x, const Box& box) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  NeighborList nl;
  nl.configure(2.0, 0.8);
  nl.set_parallel_min(0);
  nl.build(x, box);
  omp_set_num_threads(saved);
  return rows_of(nl, x.size());
}

void expect_same_list_on_every_team(const std::vector<Vec3>& x, const Box& box, const char* what) {
  const auto want = all_pairs(x, box, 2.8);
  std::size_t pairs = 0;
  for (const auto& r : want) pairs += r.size();
  ASSERT_GT(pairs, x.size()) << what << ": too sparse to test anything";
  for (int threads : {1, 2, 3, 5, 8}) EXPECT_EQ(built_with(threads, x, box), want) << what << ", " << threads << " threads";
}

}  // namespace

TEST(NeighborList, SameListOnEveryTeamOpenBox) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 30.0);
  std::vector<Vec3> x(3000);
  for (auto& p : x) p = {u(rng), u(rng), u(rng)};
  expect_same_list_on_every_team(x, Box{}, "dense open box");
  // Far-flung fragments: the cells grow until the grid holds <= 8N + 64 of them.
  for (std::size_t i = 0; i < 40; ++i) x[i] = x[i] + Vec3{1e4 * static_cast<double>(i % 3), -3e3, 5e3 * static_cast<double>(i % 2)};
  expect_same_list_on_every_team(x, Box{}, "open box with far-flung fragments");
}

TEST(NeighborList, SameListOnEveryTeamPeriodicBox) {
  std::mt19937_64 rng(11);
  const double L = 40.0;
  std::uniform_real_distribution<double> u(0.0, L);
  std::vector<Vec3> x(4000);
  for (auto& p : x) p = {u(rng), u(rng), u(rng)};
  Box box;
  box.periodic = true;
  box.L = L;
  expect_same_list_on_every_team(x, box, "periodic box");
}
