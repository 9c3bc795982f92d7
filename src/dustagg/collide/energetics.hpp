#pragma once
// Collision energetics of docs/physics.md 8.6 at one instant: body COMs, delta_agg, K_agg, normal
// elastic energy, dissipation per channel, inter-body contacts. Code units.
#include <cstdint>

#include "dustagg/engine/observables.hpp"
#include "dustagg/engine/stepper.hpp"

namespace dustagg {

struct EnergySample {
  double t = 0;
  double delta_agg = 0, ddelta_agg = 0, K_agg = 0;
  double U_normal = 0;  // sum of U_n over contacts (paper zero point); Delta U is relative to t = 0
  EnergyBooks books;
  int64_t contacts = 0, contacts_between = 0;  // all contacts; contacts between monomers of different bodies
};

struct BodyMasses {
  double m1 = 0, m2 = 0;  // monomer counts of bodies 1 and 2 (m_1 = 1)
  double R_agg = 0;       // nominal radius used in delta_agg (A27)
};

BodyMasses body_masses(const Stepper& sys, double R_agg);
EnergySample sample_energetics(const Stepper& sys, const BodyMasses& bm);

}  // namespace dustagg
