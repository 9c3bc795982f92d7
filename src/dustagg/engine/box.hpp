#pragma once
// Simulation box: open, or a cubic periodic cell [0, L)^3 whose side may change with time
// (moving periodic boundaries of Kataoka et al. 2013, docs/physics.md 6.1-6.3). DUSTAGG_HD: the CUDA
// backend's kernels call these very functions (physics/host_device.hpp).
#include <array>
#include <cmath>
#include <cstdint>

#include "dustagg/physics/host_device.hpp"
#include "dustagg/physics/vec3.hpp"

namespace dustagg {

using ImageShift = std::array<int32_t, 3>;

struct Box {
  bool periodic = false;
  double L = 0;     // side of the periodic cell (code units)
  double Ldot = 0;  // its rate of change; image j + L s moves with v_j + Ldot s

  // Minimum-image vector r = a - b - L s and the shift s that realises it.
  DUSTAGG_HD Vec3 minimum_image(const Vec3& a, const Vec3& b, ImageShift& s) const {
    Vec3 r = a - b;
    if (!periodic) { s = {0, 0, 0}; return r; }
    for (int k = 0; k < 3; ++k) {
      const double n = std::nearbyint(r[k] / L);
      s[k] = static_cast<int32_t>(n);
      r[k] -= n * L;
    }
    return r;
  }
  DUSTAGG_HD Vec3 minimum_image(const Vec3& a, const Vec3& b) const { ImageShift s; return minimum_image(a, b, s); }
  DUSTAGG_HD Vec3 shift_vector(const ImageShift& s) const { return {s[0] * L, s[1] * L, s[2] * L}; }
  // v_a - v_b of a pair whose b is seen through the image shift s (the image b + L s moves with
  // v_b + Ldot s).
  DUSTAGG_HD Vec3 relative_velocity(const Vec3& va, const Vec3& vb, const ImageShift& s) const {
    Vec3 r = va - vb;
    if (periodic) r -= Ldot * Vec3(s[0], s[1], s[2]);
    return r;
  }
};

}  // namespace dustagg
