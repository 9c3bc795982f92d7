#pragma once
// The kernel stepper's one integer atomic (engine/kernel_step.hpp): atomicAdd in device code,
// std::atomic_ref on the host (its OpenMP loops run the same functors). Only integers: floating-
// point sums are never made by atomics, so no result depends on the order threads meet.
#include <atomic>

#include "dustagg/physics/host_device.hpp"

namespace dustagg {

// *p += v, returning the value before.
DUSTAGG_HD inline int atomic_fetch_add(int* p, int v) {
#if defined(__CUDA_ARCH__)
  return atomicAdd(p, v);
#else
  return std::atomic_ref<int>(*p).fetch_add(v, std::memory_order_relaxed);
#endif
}

}  // namespace dustagg
