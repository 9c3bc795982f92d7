#pragma once
// Ballistic first contact (docs/physics.md 5.2): body B moves along e; the smallest s >= 0 at which a
// monomer of B touches one of A (centre distance 2 r1). O(N) with a 2-D grid on the plane normal
// to e. Used by BCCA and to place colliding bodies.
#include <optional>
#include <span>
#include <vector>

#include "dustagg/physics/vec3.hpp"

namespace dustagg {

struct FirstContact {
  double s;     // travel distance along e
  int32_t a;    // touching monomer of A
  int32_t b;    // touching monomer of B
};

std::optional<FirstContact> first_contact(std::span<const Vec3> xa, std::span<const Vec3> xb, const Vec3& e,
                                          double r1);

}  // namespace dustagg
