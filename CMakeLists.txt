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

find_package(OpenMP REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

# The code version recorded in every output file: regenerated at every build (cmake/version.cmake).
set(DUSTAGG_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/dustagg/version.hpp)
execute_process(COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${DUSTAGG_VERSION_HEADER}
                -DVERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake)
add_custom_target(dustagg_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${DUSTAGG_VERSION_HEADER}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${DUSTAGG_VERSION_HEADER}
  COMMENT "code version")

add_compile_options(-Wall -Wextra -Wpedantic)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# Neither flag changes a result: std::sqrt without the errno branch, and selects that may be
# evaluated on all lanes. Together they let the contact loops vectorise (docs/performance.md).
add_compile_options(-fno-math-errno -fno-trapping-math)
# Vector units for the contact loops: x86-64-v3 (AVX2, FMA; every x86 server since 2013-2017) when
# the building machine has them. Not -march=native: AVX-512 code gains little over AVX2 in these
# loops, runs on fewer nodes of a mixed cluster, and valgrind cannot execute it. -ffp-contract=off
# keeps every result bit-identical to a portable build (no fused multiply-adds), so pinned
# regression values and checkpoints stay valid across machines. DUSTAGG_ARCH="" turns it off;
# any -march value may be given instead.
set(DUSTAGG_ARCH "auto" CACHE STRING "-march for the build: auto (x86-64-v3 where the host has AVX2+FMA), empty for none, or a value")
set(_dustagg_march "")
if(DUSTAGG_ARCH STREQUAL "auto")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND EXISTS /proc/cpuinfo)
    file(STRINGS /proc/cpuinfo _dustagg_flags REGEX "^flags" LIMIT_COUNT 1)
    if(_dustagg_flags MATCHES " avx2" AND _dustagg_flags MATCHES " fma" AND _dustagg_flags MATCHES " bmi2")
      set(_dustagg_march "x86-64-v3")
    endif()
  endif()
elseif(NOT DUSTAGG_ARCH STREQUAL "")
  set(_dustagg_march "${DUSTAGG_ARCH}")
endif()
if(_dustagg_march)
  message(STATUS "dustagg: -march=${_dustagg_march} -ffp-contract=off")
  add_compile_options(-march=${_dustagg_march} -ffp-contract=off)
endif()

add_subdirectory(src/dustagg)
if(DUSTAGG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DUSTAGG_BUILD_BENCH)
  add_subdirectory(bench)
endif()
