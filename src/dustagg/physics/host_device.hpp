#pragma once
// DUSTAGG_HD marks the inline physics functions the CUDA backend's kernels call (src/dustagg/cuda/),
// so that both backends run one definition of the contact law. For the C++ compiler it is empty:
// the CPU build compiles exactly what it did before the mark.
#if defined(__CUDACC__)
#define DUSTAGG_HD __host__ __device__
#else
#define DUSTAGG_HD
#endif
