#pragma once
// Label `gpu`: these tests need a CUDA device. Where none can be used they skip, saying why
// (CTest shows them as skipped), so that a CUDA build's plain `ctest` passes on a machine without
// one; bench/gpu_check.sh fails if they skip where a GPU is present.
#include <gtest/gtest.h>

#include <string>

#include "dustagg/cuda/cuda_stepper.hpp"

#define DUSTAGG_SKIP_WITHOUT_GPU()                                                     \
  do {                                                                                 \
    if (const std::string problem_ = ::dustagg::cuda_device_problem(); !problem_.empty()) \
      GTEST_SKIP() << problem_;                                                        \
  } while (0)
