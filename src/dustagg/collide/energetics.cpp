#include "dustagg/collide/energetics.hpp"

#include <cmath>

#include "dustagg/engine/deterministic_sum.hpp"

namespace dustagg {

BodyMasses body_masses(const Stepper& sys, double R_agg) {
  BodyMasses bm;
  bm.R_agg = R_agg;
  for (uint8_t b : sys.particles().body) (b == 1 ? bm.m1 : bm.m2) += 1;
  return bm;
}

namespace {
struct BodySums {
  Vec3 x1, v1, x2, v2;
  BodySums& operator+=(const BodySums& o) { x1 += o.x1; v1 += o.v1; x2 += o.x2; v2 += o.v2; return *this; }
};
}  // namespace

EnergySample sample_energetics(const Stepper& sys, const BodyMasses& bm) {
  const Particles& p = sys.particles();
  EnergySample s;
  s.t = sys.time();
  // Body COMs over all monomers of each origin, attached or not (paper footnote).
  const BodySums b = deterministic_sum<BodySums>(p.size(), [&](std::size_t i) {
    BodySums r;
    if (p.body[i] == 1) { r.x1 = p.x[i]; r.v1 = p.v[i]; } else { r.x2 = p.x[i]; r.v2 = p.v[i]; }
    return r;
  });
  const double dx = b.x1.x / bm.m1 - b.x2.x / bm.m2;
  const double dvx = b.v1.x / bm.m1 - b.v2.x / bm.m2;
  s.delta_agg = 2 * bm.R_agg - std::abs(dx);
  s.ddelta_agg = -(dx > 0 ? 1.0 : -1.0) * dvx;
  const double mu = bm.m1 * bm.m2 / (bm.m1 + bm.m2);
  s.K_agg = 0.5 * mu * s.ddelta_agg * s.ddelta_agg;
  s.books = energy_books(sys);
  s.U_normal = s.books.elastic.normal;
  const ContactTable& c = sys.contacts();
  s.contacts = static_cast<int64_t>(c.size());
  s.contacts_between = deterministic_sum<int64_t>(c.size(), [&](std::size_t k) {
    return static_cast<int64_t>(p.body[c.pair[k][0]] != p.body[c.pair[k][1]]);
  });
  return s;
}

}  // namespace dustagg
