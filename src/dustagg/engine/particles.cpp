#include "dustagg/engine/particles.hpp"

namespace dustagg {

void Particles::reserve(std::size_t n) {
  x.reserve(n); v.reserve(n); omega.reserve(n); force.reserve(n); torque.reserve(n);
  id.reserve(n); body.reserve(n);
}

void Particles::resize(std::size_t n) {
  x.resize(n); v.resize(n); omega.resize(n); force.resize(n); torque.resize(n);
  id.resize(n); body.resize(n);
}

std::size_t Particles::add(const Vec3& pos, const Vec3& vel, const Vec3& spin, uint8_t body_id) {
  const std::size_t i = x.size();
  x.push_back(pos); v.push_back(vel); omega.push_back(spin);
  force.emplace_back(); torque.emplace_back();
  id.push_back(static_cast<int32_t>(i));
  body.push_back(body_id);
  return i;
}

}  // namespace dustagg
