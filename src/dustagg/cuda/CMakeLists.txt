# The CUDA backend: CudaStepper (cuda_stepper.hpp) and its kernels. Double precision throughout;
# -fmad=false because the CPU build has -ffp-contract=off (no fused multiply-adds anywhere), so that
# both backends can give the same bits; the host half of each .cu is built the same way.
add_library(dustagg_cuda STATIC cuda_stepper.cu sort_schedule.cpp)
target_link_libraries(dustagg_cuda PUBLIC dustagg_core CUDA::cudart)
set_target_properties(dustagg_cuda PROPERTIES CUDA_ARCHITECTURES "${CMAKE_CUDA_ARCHITECTURES}"
                      POSITION_INDEPENDENT_CODE ON)
target_compile_options(dustagg_cuda PRIVATE
  $<$<COMPILE_LANGUAGE:CUDA>:-fmad=false --expt-relaxed-constexpr -Xcompiler=-ffp-contract=off -Xcompiler=-fno-math-errno>)
