#include "dustagg/collide/two_body.hpp"

#include <algorithm>
#include <stdexcept>

#include "dustagg/prepare/first_contact.hpp"

namespace dustagg {

Aggregate place_two_bodies(Aggregate a, Aggregate b, const TwoBodyOptions& opt, double r1) {
  translate(a, -center_of_mass(a.particles));
  translate(b, -center_of_mass(b.particles));
  double extent_a = 0, extent_b = 0;
  for (const Vec3& x : a.particles.x) extent_a = std::max(extent_a, norm(x));
  for (const Vec3& x : b.particles.x) extent_b = std::max(extent_b, norm(x));
  // Start B well clear on +x (offset in y), then find where it would first touch moving along -x.
  const double clear = extent_a + extent_b + 4 * r1;
  translate(b, {clear, opt.impact_parameter, 0});
  const auto hit = first_contact(a.particles.x, b.particles.x, {-1, 0, 0}, r1);
  const double travel = hit ? hit->s - opt.gap : clear - extent_a - extent_b - 2 * r1 - opt.gap;
  translate(b, {-travel, 0, 0});
  // Centre of mass of the pair at the origin, velocities in the COM frame.
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  for (auto& v : a.particles.v) v = {0.5 * opt.v_rel, 0, 0};
  for (auto& v : b.particles.v) v = {-0.5 * opt.v_rel, 0, 0};
  Aggregate out;
  out.particles.reserve(a.size() + b.size());
  // Each monomer keeps its id from its input body, so (body, id) names it in that file whatever
  // order the bodies were put in (collisions sort them for locality).
  for (std::size_t i = 0; i < a.size(); ++i)
    out.particles.id[out.particles.add(a.particles.x[i], a.particles.v[i], a.particles.omega[i], 1)] = a.particles.id[i];
  for (std::size_t i = 0; i < b.size(); ++i)
    out.particles.id[out.particles.add(b.particles.x[i], b.particles.v[i], b.particles.omega[i], 2)] = b.particles.id[i];
  out.contacts = a.contacts;
  const auto shift = static_cast<int32_t>(a.size());
  for (std::size_t c = 0; c < b.contacts.size(); ++c) {
    out.contacts.add(b.contacts.pair[c][0] + shift, b.contacts.pair[c][1] + shift, b.contacts.state[c], b.contacts.shift[c]);
  }
  // Unequal bodies: shift to the COM frame of positions and velocities.
  Vec3 com = center_of_mass(out.particles), vcm;
  for (const Vec3& v : out.particles.v) vcm += v;
  vcm = vcm / (na + nb);
  for (std::size_t i = 0; i < out.size(); ++i) { out.particles.x[i] -= com; out.particles.v[i] -= vcm; }
  return out;
}

}  // namespace dustagg
