# GoogleTest: the system's or third_party/googletest (cmake/dependencies.cmake).
include(GoogleTest)

# One executable per tier; CTest labels: unit, physics, integration (validation runs are separate).
function(dustagg_test_tier tier)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${tier}/*.cpp)
  if(sources)
    add_executable(test_${tier} ${sources})
    target_link_libraries(test_${tier} PRIVATE dustagg_core GTest::gtest GTest::gtest_main)
    target_compile_definitions(test_${tier} PRIVATE DUSTAGG_BINARY="$<TARGET_FILE:dustagg>"
                               DUSTAGG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(test_${tier} PROPERTIES LABELS ${tier} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

dustagg_test_tier(unit)
dustagg_test_tier(physics)
dustagg_test_tier(integration)
# The GPU path's kernels on the host (engine/host_kernel_stepper.hpp), in every build and run.
dustagg_test_tier(kernels)
target_link_libraries(test_kernels PRIVATE dustagg_backend)
# The CUDA backend against the CPU (label gpu: each test skips, saying why, where no CUDA device
# can be used; bench/gpu_check.sh runs them where one can).
if(DUSTAGG_CUDA)
  dustagg_test_tier(gpu)
  target_link_libraries(test_gpu PRIVATE dustagg_backend)
endif()

# Command-line behaviour (bad input, exit codes, outputs) as shell tests.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(t ${cli_tests})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${t} $<TARGET_FILE:dustagg> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES LABELS integration)
endforeach()

# Long physics runs (minutes), run on request: `make validation` (ctest -L validation).
file(GLOB validation_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.sh)
foreach(t ${validation_tests})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME validation.${name} COMMAND bash ${t} $<TARGET_FILE:dustagg> ${PROJECT_SOURCE_DIR})
  set_tests_properties(validation.${name} PROPERTIES LABELS validation TIMEOUT 3600)
endforeach()
