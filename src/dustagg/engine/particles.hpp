#pragma once
// Particle state as structure of arrays: one contiguous array per quantity, streamed by the
// integrator and gathered by index in the contact loop. Code units throughout. The arrays are
// std::vectors whose pages the engine can place on its threads (first_touch.hpp).
#include <cstdint>
#include <vector>

#include "dustagg/engine/first_touch.hpp"
#include "dustagg/physics/vec3.hpp"

namespace dustagg {

struct Particles {
  FirstTouchVector<Vec3> x;       // position
  FirstTouchVector<Vec3> v;       // velocity
  FirstTouchVector<Vec3> omega;   // angular velocity
  FirstTouchVector<Vec3> force;   // force at the current time level
  FirstTouchVector<Vec3> torque;  // torque at the current time level
  FirstTouchVector<int32_t> id;   // stable identity, survives reordering and cutting
  FirstTouchVector<uint8_t> body; // body of origin (1, 2 in collisions; 0 when unused)

  std::size_t size() const { return x.size(); }
  void reserve(std::size_t n);
  std::size_t add(const Vec3& pos, const Vec3& vel = {}, const Vec3& spin = {}, uint8_t body_id = 0);
  void resize(std::size_t n);
};

}  // namespace dustagg
