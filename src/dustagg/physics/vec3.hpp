#pragma once
// A 3-vector value type for the hot loops: trivially copyable, all inline, no allocation.
#include <cmath>

#include "dustagg/physics/host_device.hpp"

namespace dustagg {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  constexpr Vec3() = default;
  DUSTAGG_HD constexpr Vec3(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}
  DUSTAGG_HD constexpr Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
  DUSTAGG_HD constexpr Vec3& operator-=(const Vec3& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  DUSTAGG_HD constexpr Vec3& operator*=(double s) { x *= s; y *= s; z *= s; return *this; }
  DUSTAGG_HD constexpr double operator[](int k) const { return k == 0 ? x : (k == 1 ? y : z); }
  DUSTAGG_HD constexpr double& operator[](int k) { return k == 0 ? x : (k == 1 ? y : z); }
  friend constexpr bool operator==(const Vec3&, const Vec3&) = default;
};

DUSTAGG_HD constexpr Vec3 operator+(Vec3 a, const Vec3& b) { return a += b; }
DUSTAGG_HD constexpr Vec3 operator-(Vec3 a, const Vec3& b) { return a -= b; }
DUSTAGG_HD constexpr Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
DUSTAGG_HD constexpr Vec3 operator*(Vec3 a, double s) { return a *= s; }
DUSTAGG_HD constexpr Vec3 operator*(double s, Vec3 a) { return a *= s; }
DUSTAGG_HD constexpr Vec3 operator/(const Vec3& a, double s) { return {a.x / s, a.y / s, a.z / s}; }
DUSTAGG_HD constexpr double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
DUSTAGG_HD constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
DUSTAGG_HD constexpr double norm2(const Vec3& a) { return dot(a, a); }
DUSTAGG_HD inline double norm(const Vec3& a) { return std::sqrt(norm2(a)); }
DUSTAGG_HD inline Vec3 normalized(const Vec3& a) { return a / norm(a); }

// Row-major 3x3 rotation matrix; applied to contact pointers once per particle per step.
struct Mat3 {
  double m[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  DUSTAGG_HD constexpr Vec3 operator*(const Vec3& v) const {
    return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
            m[6] * v.x + m[7] * v.y + m[8] * v.z};
  }
};

// Rotation by the rotation vector theta (axis theta/|theta|, angle |theta|), Rodrigues' formula.
DUSTAGG_HD inline Mat3 rotation_matrix(const Vec3& theta) {
  const double angle = norm(theta);
  Mat3 r;
  if (angle == 0.0) return r;
  const Vec3 k = theta / angle;
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  r.m[0] = c + t * k.x * k.x;       r.m[1] = t * k.x * k.y - s * k.z; r.m[2] = t * k.x * k.z + s * k.y;
  r.m[3] = t * k.y * k.x + s * k.z; r.m[4] = c + t * k.y * k.y;       r.m[5] = t * k.y * k.z - s * k.x;
  r.m[6] = t * k.z * k.x - s * k.y; r.m[7] = t * k.z * k.y + s * k.x; r.m[8] = c + t * k.z * k.z;
  return r;
}

DUSTAGG_HD inline Vec3 rotate(const Vec3& v, const Vec3& theta) { return rotation_matrix(theta) * v; }

// The coefficients of rotation_matrix_step on its series branch (a2 = |theta|^2 < 1e-4):
// R = c I + sp [theta]x + tp theta theta^T. Separate so that the engine's vectorised contact pass
// forms the very same matrix lane by lane.
[[gnu::always_inline]] DUSTAGG_HD inline void rotation_series(double a2, double& c, double& sp, double& tp) {
  c = 1 - a2 * (1.0 / 2 - a2 * (1.0 / 24 - a2 * (1.0 / 720 - a2 * (1.0 / 40320))));
  sp = 1 - a2 * (1.0 / 6 - a2 * (1.0 / 120 - a2 * (1.0 / 5040 - a2 * (1.0 / 362880))));
  tp = 0.5 - a2 * (1.0 / 24 - a2 * (1.0 / 720 - a2 * (1.0 / 40320 - a2 * (1.0 / 3628800))));
}
[[gnu::always_inline]] DUSTAGG_HD inline Mat3 rotation_from(const Vec3& theta, double c, double sp, double tp) {
  const double x = theta.x, y = theta.y, z = theta.z;
  const double sx = sp * x, sy = sp * y, sz = sp * z, tx = tp * x, ty = tp * y, tz = tp * z;
  Mat3 r;
  r.m[0] = c + tx * x;  r.m[1] = tx * y - sz; r.m[2] = tx * z + sy;
  r.m[3] = ty * x + sz; r.m[4] = c + ty * y;  r.m[5] = ty * z - sx;
  r.m[6] = tz * x - sy; r.m[7] = tz * y + sx; r.m[8] = c + tz * z;
  return r;
}
// The same rotation for the small per-step increments of the integrator (docs/physics.md 2.4): written
// as R = c I + s' [theta]x + t' theta theta^T with c = cos|theta|, s' = sin|theta|/|theta|,
// t' = (1 - cos|theta|)/|theta|^2, whose Taylor series (to theta^8, truncation below 1e-21 for
// |theta| < 0.01) needs no root, division or trigonometric call. Larger angles use sin/cos.
DUSTAGG_HD inline Mat3 rotation_matrix_step(const Vec3& theta) {
  const double a2 = norm2(theta);
  double c, sp, tp;
  if (a2 < 1e-4) {
    rotation_series(a2, c, sp, tp);
  } else {
    const double a = std::sqrt(a2);
    c = std::cos(a);
    sp = std::sin(a) / a;
    tp = (1 - c) / a2;
  }
  return rotation_from(theta, c, sp, tp);
}

// v / |v| with one division.
DUSTAGG_HD inline Vec3 unit(const Vec3& v) { return (1.0 / norm(v)) * v; }

// Renormalises a vector that is already unit to round-off (a rotated pointer): one Newton step
// of 1/sqrt about 1, v (3 - |v|^2)/2, leaves |v| - 1 = O((|v|^2 - 1)^2), i.e. exact in double.
// Falls back to the exact normalisation when |v| is not that close to 1.
DUSTAGG_HD inline Vec3 renormalized(const Vec3& v) {
  const double n2 = norm2(v);
  const double e = n2 - 1;
  if (e > 1e-6 || e < -1e-6) return unit(v);
  return (1.5 - 0.5 * n2) * v;
}

}  // namespace dustagg
