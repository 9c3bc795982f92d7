#include "dustagg/collide/bench_scenario.hpp"

#include <cmath>

#include "dustagg/prepare/cpe.hpp"
#include "dustagg/engine/random.hpp"
#include "dustagg/collide/two_body.hpp"

namespace dustagg {

Aggregate make_bench_collision(const BenchScenario& sc, const MaterialConstants& mc) {
  CpeOptions opt;
  opt.phi = sc.phi;
  opt.radius_r1 = std::cbrt(static_cast<double>(sc.monomers_per_body) / sc.phi);
  opt.seed = 20260001;
  Aggregate a = build_cpe(opt, mc);
  opt.seed = 20260002;
  Aggregate b = build_cpe(opt, mc);
  Rng rng(20260003);
  rotate_rigidly(b, random_rotation(rng));
  if (sc.spatial_sort) {  // as `dustagg collide` does
    sort_for_locality(a, mc.r1);
    sort_for_locality(b, mc.r1);
  }
  TwoBodyOptions tb;
  tb.v_rel = sc.v_rel_m_s / mc.v_unit_m_s;
  tb.gap = sc.gap_r1 * mc.r1;
  Aggregate both = place_two_bodies(std::move(a), std::move(b), tb, mc.r1);
  return both;
}

}  // namespace dustagg
