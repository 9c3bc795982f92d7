#include "dustagg/collide/outcome.hpp"

#include <algorithm>
#include <map>

#include "dustagg/engine/aggregate.hpp"

namespace dustagg {

Outcome measure_outcome(const Stepper& sys, std::size_t n_body1, std::size_t n_body2) {
  Outcome o;
  const std::size_t n = sys.particles().size();
  const auto label = component_labels(n, sys.contacts(), &o.n_clusters);
  std::vector<std::size_t> size(o.n_clusters, 0);
  for (std::size_t l : label) ++size[l];
  std::sort(size.begin(), size.end(), std::greater<>());
  o.n_largest = size.empty() ? 0 : size[0];
  o.n_second = size.size() > 1 ? size[1] : 0;
  std::map<std::size_t, std::size_t> hist;
  for (std::size_t s : size) ++hist[s];
  o.size_histogram.assign(hist.begin(), hist.end());
  const double n_max = static_cast<double>(std::max(n_body1, n_body2));
  const double n_min = static_cast<double>(std::min(n_body1, n_body2));
  o.f_gro = (static_cast<double>(o.n_largest) - n_max) / n_min;
  // Growth when the largest cluster gained at least half of the smaller body (the paper's 0.5
  // threshold); fragmentation when it lost more than half of the larger body; bounce otherwise.
  if (o.f_gro >= 0.5) o.kind = "stick";
  else if (static_cast<double>(o.n_largest) < 0.5 * n_max) o.kind = "fragment";
  else o.kind = "bounce";
  return o;
}

}  // namespace dustagg
