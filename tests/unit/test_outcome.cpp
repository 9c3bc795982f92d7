// The outcome of a collision (collide/outcome.cpp) against docs/physics.md 8.1 and A28 on contact
// graphs built by hand, where the clusters, and so the answer, are known before the code runs:
//   f_gro = (N_large - N_max) / N_min,
//   stick when f_gro >= 0.5 (the paper's threshold), fragment when N_large < N_max / 2, else bounce
// (the kinds of docs/collisions.md). Each cluster is a chain of monomers at the JKR equilibrium bond
// whose indices are shuffled, so that a cluster is not an index range, and clusters lie 6 r1 apart,
// so that the engine's set-up neither makes nor breaks a contact. The bodies enter only through
// their sizes: which body a monomer came from does not matter for the clusters (monomers may be
// transferred).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <random>
#include <vector>

#include "dustagg/collide/outcome.hpp"
#include "dustagg/engine/aggregate.hpp"
#include "dustagg/physics/material.hpp"

namespace {

using namespace dustagg;

const MaterialConstants& ice() {
  static const MaterialConstants c = derive_constants(Material::ice());
  return c;
}

// A state whose contact graph has one chain per entry of `clusters` (its number of monomers).
System clusters_of(const std::vector<std::size_t>& clusters, uint64_t seed = 1) {
  const double r1 = ice().r1, bond = 2 * r1 - ice().delta0;
  const std::size_t n = std::accumulate(clusters.begin(), clusters.end(), std::size_t{0});
  std::vector<int32_t> index(n);
  std::iota(index.begin(), index.end(), 0);
  std::shuffle(index.begin(), index.end(), std::mt19937_64(seed));
  std::vector<Vec3> x(n);
  Aggregate agg;
  std::size_t next = 0;
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    for (std::size_t j = 0; j < clusters[k]; ++j, ++next) {
      x[static_cast<std::size_t>(index[next])] = {static_cast<double>(j) * bond, 6.0 * r1 * static_cast<double>(k), 0};
      if (j > 0) agg.contacts.add(index[next - 1], index[next], new_contact_state({-1, 0, 0}));
    }
  }
  for (const Vec3& p : x) agg.particles.add(p);
  ContactParams params = ContactParams::from(ice());
  params.damping = 0;
  return make_system(std::move(agg), params, 0.1);
}

std::size_t contacts_wanted(const std::vector<std::size_t>& clusters) {
  std::size_t c = 0;
  for (std::size_t s : clusters) c += s - 1;
  return c;
}

// The oracle, from the clusters' sizes alone.
struct Expected {
  double f_gro;
  const char* kind;
};
Expected expected_of(const std::vector<std::size_t>& clusters, std::size_t n1, std::size_t n2) {
  const double n_large = static_cast<double>(*std::max_element(clusters.begin(), clusters.end()));
  const double n_max = static_cast<double>(std::max(n1, n2)), n_min = static_cast<double>(std::min(n1, n2));
  const double f = (n_large - n_max) / n_min;
  return {f, f >= 0.5 ? "stick" : (n_large < 0.5 * n_max ? "fragment" : "bounce")};
}

struct Case {
  const char* name;
  std::vector<std::size_t> clusters;
  std::size_t n1, n2;
  double f_gro;      // by hand, from 8.1
  const char* kind;  // by hand
};

void check(const Case& c) {
  SCOPED_TRACE(c.name);
  ASSERT_EQ(std::accumulate(c.clusters.begin(), c.clusters.end(), std::size_t{0}), c.n1 + c.n2) << "test set-up";
  const System sys = clusters_of(c.clusters);
  ASSERT_EQ(sys.contacts().size(), contacts_wanted(c.clusters)) << "the set-up made or broke a contact";
  const Expected e = expected_of(c.clusters, c.n1, c.n2);
  ASSERT_DOUBLE_EQ(e.f_gro, c.f_gro) << "the hand value disagrees with the formula";
  ASSERT_STREQ(e.kind, c.kind) << "the hand value disagrees with the rule";
  const Outcome o = measure_outcome(sys, c.n1, c.n2);
  EXPECT_DOUBLE_EQ(o.f_gro, c.f_gro);
  EXPECT_EQ(o.kind, c.kind);
  std::vector<std::size_t> sorted = c.clusters;
  std::sort(sorted.begin(), sorted.end(), std::greater<>());
  EXPECT_EQ(o.n_clusters, sorted.size());
  EXPECT_EQ(o.n_largest, sorted[0]);
  EXPECT_EQ(o.n_second, sorted.size() > 1 ? sorted[1] : 0u);
  std::map<std::size_t, std::size_t> hist;
  for (std::size_t s : c.clusters) ++hist[s];
  EXPECT_EQ(o.size_histogram, (std::vector<std::pair<std::size_t, std::size_t>>(hist.begin(), hist.end())));
}

TEST(GrowthEfficiency, EqualBodiesJoinedOrApart) {
  check({"joined", {40}, 20, 20, 1.0, "stick"});
  check({"apart", {20, 20}, 20, 20, 0.0, "bounce"});
  check({"apart, one monomer chipped off", {20, 19, 1}, 20, 20, 0.0, "bounce"});
  check({"a monomer lost: f_gro slightly negative", {19, 19, 1, 1}, 20, 20, -0.05, "bounce"});
}

TEST(GrowthEfficiency, MonomersTransferredBetweenBodies) {
  // 8.1: the clusters count, not the body labels: 26 + 14 of two 20-monomer bodies grew by 6.
  check({"six transferred", {26, 14}, 20, 20, 0.3, "bounce"});
  check({"most of the smaller body transferred", {38, 2}, 20, 20, 0.9, "stick"});
}

TEST(GrowthEfficiency, TheHalfBoundaryIsAStick) {
  // f_gro = 0.5 exactly is growth (">= 0.5"); one monomer less is not.
  check({"at 0.5", {30, 10}, 20, 20, 0.5, "stick"});
  check({"just below", {29, 11}, 20, 20, 0.45, "bounce"});
  check({"at 0.5 of a 400-monomer body", {600, 200}, 400, 400, 0.5, "stick"});
  check({"one monomer short", {599, 201}, 400, 400, 0.4975, "bounce"});
}

TEST(GrowthEfficiency, UnequalBodiesUseTheLargerAndTheSmaller) {
  // A28: (N_large - N_max) / N_min. The larger body keeping its own monomers has not grown, in
  // either order of the bodies; half the smaller one joining it is growth.
  for (const auto& [n1, n2] : {std::pair<std::size_t, std::size_t>{30, 10}, {10, 30}}) {
    check({"all joined", {40}, n1, n2, 1.0, "stick"});
    check({"apart", {30, 10}, n1, n2, 0.0, "bounce"});
    check({"half of the smaller one joined", {35, 5}, n1, n2, 0.5, "stick"});
    check({"less than half joined", {34, 6}, n1, n2, 0.4, "bounce"});
  }
}

TEST(Outcome, FragmentsWhenTheLargestClusterLostHalfTheLargerBody) {
  // Fragmentation: N_large < N_max / 2. At exactly half it is a (negative f_gro) bounce.
  check({"five equal fragments", {8, 8, 8, 8, 8}, 20, 20, -0.6, "fragment"});
  check({"largest exactly half", {10, 10, 10, 10}, 20, 20, -0.5, "bounce"});
  check({"largest one less than half", {9, 9, 9, 9, 4}, 20, 20, -0.55, "fragment"});
  check({"unequal: half of the larger body", {15, 15, 10}, 30, 10, -1.5, "bounce"});
  check({"unequal: less than half", {14, 14, 12}, 30, 10, -1.6, "fragment"});
}

TEST(Outcome, FragmentMassDistributionCountsEveryCluster) {
  check({"mixed sizes", {4, 2, 3, 4, 3, 4, 1, 1, 1, 1}, 12, 12, (4.0 - 12.0) / 12.0, "fragment"});
  check({"all monomers", std::vector<std::size_t>(16, 1), 8, 8, (1.0 - 8.0) / 8.0, "fragment"});
}

}  // namespace
