// The device's one copy of the JKR constants and inversion table (physics/jkr.hpp): defined here
// once for every CUDA file (separable compilation), filled from the host's values, so that both
// backends compute with the same bits.
#include <stdexcept>
#include <string>

#include "dustagg/physics/jkr.hpp"

namespace dustagg::jkr {

__device__ ScalarConstants g_device_scalars;
__device__ detail::InverseTable g_device_inverse;

void upload_device_constants() {
  const ScalarConstants constants = scalar_constants_from_host();
  cudaError_t e = cudaMemcpyToSymbol(g_device_scalars, &constants, sizeof constants);
  if (e == cudaSuccess) e = cudaMemcpyToSymbol(g_device_inverse, &detail::kInverse, sizeof detail::kInverse);
  if (e != cudaSuccess) throw std::runtime_error(std::string("CUDA backend: JKR constants: ") + cudaGetErrorString(e));
}

}  // namespace dustagg::jkr
