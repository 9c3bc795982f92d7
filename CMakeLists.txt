cmake_minimum_required(VERSION 3.25)
project(dustagg VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(DUSTAGG_BUILD_TESTS "Build the test suite" ON)
option(DUSTAGG_BUILD_BENCH "Build Google Benchmark microbenchmarks" ON)
option(DUSTAGG_FUZZ "Build the libFuzzer harness of the readers (clang; validation/fuzz/run.sh)" OFF)
# The CUDA backend (src/dustagg/cuda, docs/performance.md "For the GPU backend"): on where a CUDA
# compiler is found. The CPU code and its results are the same either way.
include(CheckLanguage)
check_language(CUDA)
if(CMAKE_CUDA_COMPILER)
  set(_dustagg_cuda_default ON)
else()
  set(_dustagg_cuda_default OFF)
endif()
option(DUSTAGG_CUDA "Build the CUDA backend (--device gpu)" ${_dustagg_cuda_default})
if(DUSTAGG_CUDA)
  if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
    set(CMAKE_CUDA_ARCHITECTURES 80 90)  # A100, H100/H200
  endif()
  enable_language(CUDA)
  # CMake 3.25 knows no CUDA20 dialect flag for nvcc (the physics headers are C++20): given here.
  set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION "-std=c++20")
  set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION "-std=c++20")
  set(CMAKE_CUDA_STANDARD 20)
  set(CMAKE_CUDA_STANDARD_REQUIRED ON)
  find_package(CUDAToolkit REQUIRED)
endif()

# The libraries: the system's, else the copies in third_party/ (DUSTAGG_BUNDLED_DEPS); MPI,
# SQLite, zlib and the Python bindings optional (cmake/dependencies.cmake).
include(cmake/dependencies.cmake)

# The code version recorded in every output file: regenerated at every build (cmake/version.cmake).
set(DUSTAGG_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/dustagg/version.hpp)
execute_process(COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${DUSTAGG_VERSION_HEADER}
                -DVERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake)
add_custom_target(dustagg_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${DUSTAGG_VERSION_HEADER}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${DUSTAGG_VERSION_HEADER}
  COMMENT "code version")

# (C++ only: the CUDA sources get their own options in src/dustagg/cuda/CMakeLists.txt.)
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra> $<$<COMPILE_LANGUAGE:CXX>:-Wpedantic>)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# Neither flag changes a result: std::sqrt without the errno branch, and selects that may be
# evaluated on all lanes. Together they let the contact loops vectorise (docs/performance.md).
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fno-math-errno> $<$<COMPILE_LANGUAGE:CXX>:-fno-trapping-math>)
# Vector units for the contact loops, chosen from the building machine's flags (auto):
#   AVX-512 (F, CD, BW, DQ, VL): x86-64-v4 with 512-bit vectors. GCC's default for v4 keeps loops at
#     256 bits (to spare Intel cores of 2017-2019 their AVX-512 clock drop); at 512 bits the contact
#     pass does 8 contacts per instruction instead of 4: 1.17x on this project's AMD EPYC host, one and
#     two threads (docs/performance.md). With 256-bit vectors v4 gained 1.02x over v3.
#   AVX2 + FMA + BMI2: x86-64-v3 (every x86 server since 2013-2017).
# -ffp-contract=off keeps every result bit-identical to a portable build (no fused multiply-adds;
# the vector width does not change an element-wise IEEE result), so pinned regression values and
# checkpoints stay valid across machines and across these choices. The binary runs only on
# machines with the builder's vector units: on a mixed cluster, build on the oldest node kind or
# give DUSTAGG_ARCH=x86-64-v3. valgrind (3.19) cannot execute AVX-512: DUSTAGG_ARCH=x86-64-v3 for
# memcheck runs. DUSTAGG_ARCH="" turns it all off; any -march value may be given instead.
set(DUSTAGG_ARCH "auto" CACHE STRING "-march for the build: auto (x86-64-v4 at 512 bits where the host has AVX-512, else x86-64-v3 where it has AVX2+FMA), empty for none, or a value")
set(_dustagg_march "")
set(_dustagg_vector_options "")
if(DUSTAGG_ARCH STREQUAL "auto")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND EXISTS /proc/cpuinfo)
    file(STRINGS /proc/cpuinfo _dustagg_flags REGEX "^flags" LIMIT_COUNT 1)
    set(_dustagg_flags "${_dustagg_flags} ")
    if(_dustagg_flags MATCHES " avx512f " AND _dustagg_flags MATCHES " avx512cd " AND _dustagg_flags MATCHES " avx512bw "
       AND _dustagg_flags MATCHES " avx512dq " AND _dustagg_flags MATCHES " avx512vl ")
      set(_dustagg_march "x86-64-v4")
      set(_dustagg_vector_options "-mprefer-vector-width=512")
    elseif(_dustagg_flags MATCHES " avx2 " AND _dustagg_flags MATCHES " fma " AND _dustagg_flags MATCHES " bmi2 ")
      set(_dustagg_march "x86-64-v3")
    endif()
  endif()
elseif(NOT DUSTAGG_ARCH STREQUAL "")
  set(_dustagg_march "${DUSTAGG_ARCH}")
endif()
if(_dustagg_march)
  message(STATUS "dustagg: -march=${_dustagg_march} ${_dustagg_vector_options} -ffp-contract=off")
  foreach(_o -march=${_dustagg_march} ${_dustagg_vector_options} -ffp-contract=off)
    add_compile_options($<$<COMPILE_LANGUAGE:CXX>:${_o}>)
  endforeach()
endif()

add_subdirectory(src/dustagg)
if(DUSTAGG_FUZZ)
  add_subdirectory(validation/fuzz)
endif()
if(DUSTAGG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DUSTAGG_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(python)  # the dustagg Python package in build/python (python/CMakeLists.txt)
