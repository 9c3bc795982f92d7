#pragma once
// What is measured of any stepper's state (the CPU engine, the reference stepper, a GPU
// backend's state on the host): the energy books of docs/physics.md 2.9, each monomer's dissipation, a
// contact's current load, the virial pressure. Drivers measure every backend through these, so a
// run's measurements do not depend on where its steps ran.
#include <vector>

#include "dustagg/engine/stepper.hpp"
#include "dustagg/physics/contact_law.hpp"

namespace dustagg {

// Code units (F_c delta_c).
struct EnergyBooks {
  double kinetic_translation = 0, kinetic_rotation = 0;
  ChannelEnergy elastic;     // stored in live contacts (damp unused)
  ChannelEnergy dissipated;  // cumulative, per channel
  double created = 0;        // E_create diagnostic: -U_n(delta_new) summed over created contacts
  double kinetic() const { return kinetic_translation + kinetic_rotation; }
  double total() const { return kinetic() + elastic.total() + dissipated.total(); }
};

EnergyBooks energy_books(const Stepper& s);

// Each monomer's cumulative dissipation: its share of the books of broken and created contacts
// (Stepper::particle_books) plus half of each live contact's books.
std::vector<ChannelEnergy> monomer_dissipation(const Stepper& s);

// The force and torques of contact c at the current state (no time advance; relaxation damping
// with the current velocities).
ContactLoad current_load(const Stepper& s, std::size_t c);

// Virial pressure (docs/physics.md 6.4) of a periodic cell (0 for an open box); code units
// F_c / delta_c^2.
double virial_pressure(const Stepper& s);

}  // namespace dustagg
