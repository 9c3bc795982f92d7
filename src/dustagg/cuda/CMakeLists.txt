# The CUDA backend: CudaStepper (cuda_stepper.hpp), the kernel stepper (engine/kernel_step.hpp) on
# the device. Double precision throughout; -fmad=false because the CPU build has -ffp-contract=off
# (no fused multiply-adds anywhere), so that both backends can give the same bits; the host half
# of each .cu is built the same way. Separable compilation: the JKR constants have one device
# definition (jkr_device.cu) that every CUDA file reads.
add_library(dustagg_cuda STATIC cuda_stepper.cu jkr_device.cu)
target_link_libraries(dustagg_cuda PUBLIC dustagg_core CUDA::cudart)
set_target_properties(dustagg_cuda PROPERTIES CUDA_ARCHITECTURES "${CMAKE_CUDA_ARCHITECTURES}"
                      POSITION_INDEPENDENT_CODE ON CUDA_SEPARABLE_COMPILATION ON CUDA_RESOLVE_DEVICE_SYMBOLS ON)
target_compile_options(dustagg_cuda PRIVATE
  $<$<COMPILE_LANGUAGE:CUDA>:-fmad=false --expt-relaxed-constexpr -Xcompiler=-ffp-contract=off -Xcompiler=-fno-math-errno>)
