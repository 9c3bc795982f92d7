#pragma once
// The one contact geometry all sub-models share (docs/physics.md 0.4): n_c points from 2 to 1,
// delta = 2 r1 - d > 0 is overlap.
#include "dustagg/physics/vec3.hpp"

namespace dustagg {

struct ContactGeometry {
  Vec3 nc;       // unit normal from particle 2 to particle 1
  double d;      // centre distance
  double delta;  // overlap, 2 r1 - d
};

// r12 = x1 - x2 (minimum image already applied when periodic).
DUSTAGG_HD inline ContactGeometry contact_geometry(const Vec3& r12, double r1) {
  const double d = norm(r12);
  return {r12 / d, d, 2 * r1 - d};
}

// A contact is made where two monomers touch, d^2 <= touch_distance2(r1), with a tolerance so that
// exactly touching bonds of a BCCA (d = 2 r1 up to round-off) count as in contact (docs/physics.md 2.2).
inline constexpr double kTouchTolerance = 1e-10;
DUSTAGG_HD inline double touch_distance2(double r1) { return 4 * r1 * r1 * (1 + kTouchTolerance); }

// The state a contact carries from step to step (docs/physics.md 2.4, 2.7; STYLE 4).
struct ContactState {
  Vec3 n1;       // contact pointer of particle 1, lab frame, unit
  Vec3 n2;       // contact pointer of particle 2, lab frame, unit
  Vec3 nc_prev;  // contact normal at the previous step (second-order twisting update)
  double phi = 0;  // twisting angle
};

// A new contact at touching (docs/physics.md 2.2): pointers face each other, no twist.
DUSTAGG_HD inline ContactState new_contact_state(const Vec3& nc) { return {-nc, nc, nc, 0.0}; }

// Energy per channel; used both for dissipation books and for stored elastic energy.
struct ChannelEnergy {
  double normal = 0, slide = 0, roll = 0, twist = 0, damp = 0;
  DUSTAGG_HD ChannelEnergy& operator+=(const ChannelEnergy& o) {
    normal += o.normal; slide += o.slide; roll += o.roll; twist += o.twist; damp += o.damp;
    return *this;
  }
  DUSTAGG_HD double total() const { return normal + slide + roll + twist + damp; }
  DUSTAGG_HD ChannelEnergy scaled(double f) const { return {normal * f, slide * f, roll * f, twist * f, damp * f}; }
};

}  // namespace dustagg
