#pragma once
// A 3-vector value type for the hot loops: trivially copyable, all inline, no allocation.
#include <cmath>

namespace dustagg {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  constexpr Vec3() = default;
  constexpr Vec3(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}
  constexpr Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
  constexpr Vec3& operator-=(const Vec3& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  constexpr Vec3& operator*=(double s) { x *= s; y *= s; z *= s; return *this; }
  constexpr double operator[](int k) const { return k == 0 ? x : (k == 1 ? y : z); }
  constexpr double& operator[](int k) { return k == 0 ? x : (k == 1 ? y : z); }
  friend constexpr bool operator==(const Vec3&, const Vec3&) = default;
};

constexpr Vec3 operator+(Vec3 a, const Vec3& b) { return a += b; }
constexpr Vec3 operator-(Vec3 a, const Vec3& b) { return a -= b; }
constexpr Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(Vec3 a, double s) { return a *= s; }
constexpr Vec3 operator*(double s, Vec3 a) { return a *= s; }
constexpr Vec3 operator/(const Vec3& a, double s) { return {a.x / s, a.y / s, a.z / s}; }
constexpr double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
constexpr double norm2(const Vec3& a) { return dot(a, a); }
inline double norm(const Vec3& a) { return std::sqrt(norm2(a)); }
inline Vec3 normalized(const Vec3& a) { return a / norm(a); }

// Row-major 3x3 rotation matrix; applied to contact pointers once per particle per step.
struct Mat3 {
  double m[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  constexpr Vec3 operator*(const Vec3& v) const {
    return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
            m[6] * v.x + m[7] * v.y + m[8] * v.z};
  }
};

// Rotation by the rotation vector theta (axis theta/|theta|, angle |theta|), Rodrigues' formula.
inline Mat3 rotation_matrix(const Vec3& theta) {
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

inline Vec3 rotate(const Vec3& v, const Vec3& theta) { return rotation_matrix(theta) * v; }

}  // namespace dustagg
