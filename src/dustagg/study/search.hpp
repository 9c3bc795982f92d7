#pragma once
// Threshold search (docs/studies.md, "Threshold search"): instead of the whole radius grid, each
// (phi, v) column climbs its radius ladder (the grid's radii, ascending, cheapest first) until the
// sample-mean growth efficiency falls below the threshold, then bisects between the last radius
// that stuck and the first that bounced, in log R, until the bracket is narrower than a relative
// tolerance. Pure: the caller says which radii have a complete sample mean.
#include <map>
#include <optional>
#include <vector>

namespace dustagg::study {

struct SearchOptions {
  double f_threshold = 0.5;
  double tolerance = 0.1;     // stop when R_hi / R_lo - 1 <= tolerance
  double resolution_r1 = 0.1; // bisection radii are rounded to this (sphere names and seeds use it)
};

// The next radius to run for one column, given the mean f_gro of every radius already complete
// (`known`, which may hold radii the search did not ask for: they are used, not required); nullopt
// when the column is settled: a bracket narrower than the tolerance, or no crossing inside the
// ladder (every rung sticks, or the first already bounces).
std::optional<double> next_search_radius(const std::vector<double>& ladder, const std::map<double, double>& known,
                                         const SearchOptions& opt = {});

}  // namespace dustagg::study
