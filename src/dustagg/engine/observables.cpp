// What is measured of a state: energy books, momenta, per-monomer dissipation, pressure, a
// contact's current load.
#include "dustagg/engine/system.hpp"

#include "dustagg/engine/deterministic_sum.hpp"
#include "dustagg/engine/observables.hpp"

namespace dustagg {

EnergyBooks energy_books(const Stepper& s) {
  EnergyBooks b;
  const Particles& p = s.particles();
  const ContactTable& contacts = s.contacts();
  const ContactParams& params = s.params();
  const Box& box = s.box();
  struct Pair2 {
    double a = 0, b = 0;
    Pair2& operator+=(const Pair2& o) { a += o.a; b += o.b; return *this; }
  };
  const Pair2 k = deterministic_sum<Pair2>(p.size(), [&](std::size_t i) {
    return Pair2{0.5 * norm2(p.v[i]), 0.5 * params.I1 * norm2(p.omega[i])};
  });
  b.kinetic_translation = k.a;
  b.kinetic_rotation = k.b;
  b.elastic = deterministic_sum<ChannelEnergy>(contacts.size(), [&](std::size_t c) {
    const auto [i, j] = contacts.pair[c];
    const ContactGeometry g = contact_geometry(box.minimum_image(p.x[i], p.x[j]), params.r1);
    return contact_energy(params, contacts.state[c], g);
  });
  b.dissipated = s.broken_books();
  b.dissipated += deterministic_sum<ChannelEnergy>(contacts.size(), [&](std::size_t c) { return contacts.dissipated[c]; });
  b.created = s.created_energy();
  return b;
}

std::vector<ChannelEnergy> monomer_dissipation(const Stepper& s) {
  const ContactTable& contacts = s.contacts();
  std::vector<ChannelEnergy> out = s.particle_books();
  out.resize(s.particles().size());
  // Serial over contacts in table order: deterministic, and only called for analyses.
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const ChannelEnergy half = contacts.dissipated[c].scaled(0.5);
    out[contacts.pair[c][0]] += half;
    out[contacts.pair[c][1]] += half;
  }
  return out;
}

Vec3 System::total_momentum() const {
  return deterministic_sum<Vec3>(particles_.size(), [&](std::size_t i) { return particles_.v[i]; });
}

Vec3 System::total_angular_momentum() const {
  return deterministic_sum<Vec3>(particles_.size(), [&](std::size_t i) {
    return cross(particles_.x[i], particles_.v[i]) + params_.I1 * particles_.omega[i];
  });
}

// The load of contact c at the current state, without changing it (a copy of the state goes
// through the law with no time advance; relaxation damping with the current velocities).
ContactLoad current_load(const Stepper& s, std::size_t c) {
  const Particles& p = s.particles();
  const Box& box = s.box();
  const auto [i, j] = s.contacts().pair[c];
  ImageShift sh;
  const Vec3 r12 = box.minimum_image(p.x[i], p.x[j], sh);
  const ContactGeometry g = contact_geometry(r12, s.params().r1);
  ContactState st = s.contacts().state[c];
  ChannelEnergy dis;
  ContactKinematics k;
  k.r12 = r12;
  k.v_rel_half = box.relative_velocity(p.v[i], p.v[j], sh);
  return ContactLaw::full<true>(s.params(), g, 1.0 / g.d, ContactLaw::normal_force(g.delta), k, 0.0, st, dis);
}

double virial_pressure(const Stepper& s) {
  const Box& box = s.box();
  if (!box.periodic) return 0.0;
  const Particles& p = s.particles();
  const ContactTable& contacts = s.contacts();
  const double kin = deterministic_sum<double>(p.size(), [&](std::size_t i) { return norm2(p.v[i]); });
  const double vir = deterministic_sum<double>(contacts.size(), [&](std::size_t c) {
    const auto [i, j] = contacts.pair[c];
    return dot(box.minimum_image(p.x[i], p.x[j]), current_load(s, c).force1);
  });
  return (kin + vir) / (3 * box.L * box.L * box.L);
}

}  // namespace dustagg
