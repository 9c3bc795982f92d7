file(GLOB DUSTAGG_CORE_SOURCES CONFIGURE_DEPENDS
     physics/*.cpp engine/*.cpp prepare/*.cpp collide/*.cpp study/*.cpp io/*.cpp tasks/*.cpp)
add_library(dustagg_core STATIC ${DUSTAGG_CORE_SOURCES})
# The vector units the build was made for, recorded in every output's "code" block (speed
# depends on them; results do not).
set_source_files_properties(io/manifest.cpp PROPERTIES COMPILE_DEFINITIONS
                            "DUSTAGG_BUILD_MARCH=\"${_dustagg_march}\";DUSTAGG_BUILD_VECTOR_OPTIONS=\"${_dustagg_vector_options}\"")
add_dependencies(dustagg_core dustagg_version)
target_include_directories(dustagg_core PUBLIC ${PROJECT_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(dustagg_core PUBLIC ${DUSTAGG_CORE_LIBS})  # cmake/dependencies.cmake

file(GLOB DUSTAGG_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(dustagg ${DUSTAGG_CLI_SOURCES})
add_dependencies(dustagg dustagg_version)
target_link_libraries(dustagg PRIVATE dustagg_backend dustagg_core CLI11::CLI11)
target_compile_definitions(dustagg PRIVATE DUSTAGG_PYTHON_DIR="${PROJECT_SOURCE_DIR}/python")

# The backends behind the step seam (backend/make_stepper.hpp): the CPU engine, and the CUDA
# stepper (cuda/) where the build has it.
if(DUSTAGG_CUDA)
  add_subdirectory(cuda)
endif()
add_library(dustagg_backend STATIC backend/make_stepper.cpp backend/stepper_state.cpp)
target_link_libraries(dustagg_backend PUBLIC dustagg_core)
if(DUSTAGG_CUDA)
  target_link_libraries(dustagg_backend PUBLIC dustagg_cuda)
  target_compile_definitions(dustagg_backend PRIVATE DUSTAGG_HAVE_CUDA=1)
endif()
