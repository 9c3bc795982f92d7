#include "dustagg/study/search.hpp"

#include <algorithm>
#include <cmath>

namespace dustagg::study {

std::optional<double> next_search_radius(const std::vector<double>& ladder_in, const std::map<double, double>& known,
                                         const SearchOptions& opt) {
  std::vector<double> ladder = ladder_in;
  std::sort(ladder.begin(), ladder.end());
  // Climb: the first rung that bounces closes the bracket from above.
  double lo = -1, hi = -1;
  for (double R : ladder) {
    const auto it = known.find(R);
    if (it == known.end()) return R;
    if (it->second < opt.f_threshold) { hi = R; break; }
    lo = R;
  }
  if (hi < 0 || lo < 0) return std::nullopt;  // no crossing inside the ladder: the bounds say it
  // Bisect: the first downward crossing among what is known inside the bracket, scanning upward
  // (the same reading as the threshold interpolation, study/thresholds.hpp critical_mass).
  for (auto it = known.upper_bound(lo); it != known.end() && it->first < hi; ++it) {
    if (it->second < opt.f_threshold) { hi = it->first; break; }
    lo = it->first;
  }
  if (hi / lo - 1 <= opt.tolerance) return std::nullopt;
  // Divided, not multiplied, by the integer count per r1: 13.4, not 13.400000000000002.
  const double per_r1 = std::round(1.0 / opt.resolution_r1);
  const double mid = std::round(std::sqrt(lo * hi) * per_r1) / per_r1;
  if (!(mid > lo && mid < hi)) return std::nullopt;  // the resolution is the limit
  return mid;
}

}  // namespace dustagg::study
