#pragma once
// The outcome of docs/physics.md 8.1 and A28, computed by the tests themselves (their own union-find
// over a state's contacts), to check the driver's outcome against: f_gro = (N_large - N_max) / N_min;
// stick when f_gro >= 0.5, fragment when N_large < N_max / 2, bounce otherwise (docs/collisions.md).
#include <algorithm>
#include <cstddef>
#include <numeric>
#include <string>
#include <vector>

#include "dustagg/engine/stepper.hpp"

namespace dustagg::tsupport {

struct OracleOutcome {
  std::size_t n_large = 0;
  double f_gro = 0;
  std::string kind;
};

inline OracleOutcome oracle_outcome(std::size_t n_large, std::size_t n1, std::size_t n2) {
  const double n_max = static_cast<double>(std::max(n1, n2)), n_min = static_cast<double>(std::min(n1, n2));
  OracleOutcome o;
  o.n_large = n_large;
  o.f_gro = (static_cast<double>(n_large) - n_max) / n_min;
  o.kind = o.f_gro >= 0.5 ? "stick" : (static_cast<double>(n_large) < 0.5 * n_max ? "fragment" : "bounce");
  return o;
}

inline OracleOutcome oracle_outcome(const Stepper& s, std::size_t n1, std::size_t n2) {
  const std::size_t n = s.particles().size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto root = [&](std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (const auto& [i, j] : s.contacts().pair) parent[root(static_cast<std::size_t>(i))] = root(static_cast<std::size_t>(j));
  std::vector<std::size_t> size(n, 0);
  for (std::size_t i = 0; i < n; ++i) ++size[root(i)];
  return oracle_outcome(n ? *std::max_element(size.begin(), size.end()) : 0, n1, n2);
}

}  // namespace dustagg::tsupport
