#include "dustagg/cli/state_hash.hpp"

#include <fmt/core.h>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace dustagg::cli {

namespace {
template <class T>
void hash_bytes(uint64_t& h, std::span<const T> v) {
  const auto* p = reinterpret_cast<const unsigned char*>(v.data());
  for (std::size_t k = 0; k < v.size() * sizeof(T); ++k) { h ^= p[k]; h *= 1099511628211ull; }
}
}  // namespace

std::string state_hash(const Stepper& s) {
  uint64_t h = 1469598103934665603ull;
  const Particles& p = s.particles();
  hash_bytes<Vec3>(h, p.x); hash_bytes<Vec3>(h, p.v); hash_bytes<Vec3>(h, p.omega); hash_bytes<Vec3>(h, p.force); hash_bytes<Vec3>(h, p.torque);
  hash_bytes<std::array<int32_t, 2>>(h, s.contacts().pair); hash_bytes<ContactState>(h, s.contacts().state);
  return fmt::format("{:016x}", h);
}

}  // namespace dustagg::cli
