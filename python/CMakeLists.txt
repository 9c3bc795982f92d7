# The dustagg Python package, put together in build/python so that
#   PYTHONPATH=build/python python3 -c 'import dustagg'
# works without installing anything: the package's modules and the .agg reader copied from
# python/, and the pybind11 bindings of the collision (dustagg/_core) built beside them.
set(DUSTAGG_PYTHON_OUT ${CMAKE_BINARY_DIR}/python)
file(GLOB _py_sources CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/dustagg/*.py ${CMAKE_CURRENT_SOURCE_DIR}/dustagg/report/*.py)
set(_py_outputs "")
foreach(rel ${_py_sources} dustagg_io.py)
  add_custom_command(OUTPUT ${DUSTAGG_PYTHON_OUT}/${rel}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${rel} ${DUSTAGG_PYTHON_OUT}/${rel}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${rel})
  list(APPEND _py_outputs ${DUSTAGG_PYTHON_OUT}/${rel})
endforeach()
# The report's 3-D viewer, bundled from web/ by `make deps` (npm) before CMake
# configures: copied beside the package's report modules, which look for it there. Without it the
# report says "No 3-D view" and still completes.
set(_viewer_bundle dustagg/report/web/dist/dustagg-viewer.js)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_viewer_bundle})
  add_custom_command(OUTPUT ${DUSTAGG_PYTHON_OUT}/${_viewer_bundle}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${_viewer_bundle} ${DUSTAGG_PYTHON_OUT}/${_viewer_bundle}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${_viewer_bundle})
  list(APPEND _py_outputs ${DUSTAGG_PYTHON_OUT}/${_viewer_bundle})
else()
  message(STATUS "dustagg: the report's 3-D viewer is not bundled (make deps runs npm for it)")
endif()
add_custom_target(dustagg_python ALL DEPENDS ${_py_outputs})

# The bindings link the core library into a shared module, so the core is compiled as
# position-independent code; -fno-semantic-interposition keeps GCC inlining across its
# functions as in an executable. Neither changes a floating-point operation (same bits: the
# bench state hash is unchanged). Set whether or not the bindings are built, so that the core's
# objects are the same in every build.
set_target_properties(dustagg_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(dustagg_core PRIVATE -fno-semantic-interposition)

# Debian's python3 (the one whose python3-numpy, -pandas, -matplotlib, -vtk9 the package uses),
# unless the build is given one (python/setup.py gives the interpreter pip runs). Optional (a collision run does not need it): without Python's headers or pybind11 the package
# has no _core module and its tests are not registered.
if(NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 QUIET COMPONENTS Interpreter Development.Module)
if(Python_Development.Module_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python_Development.Module_FOUND OR NOT pybind11_FOUND)
  message(STATUS "dustagg: not built, library absent: the Python bindings dustagg._core and their tests "
                 "(python3-dev, pybind11-dev)")
  return()
endif()
pybind11_add_module(dustagg_python_core MODULE bindings/core_module.cpp bindings/stats_bindings.cpp)
target_link_libraries(dustagg_python_core PRIVATE dustagg_core)
set_target_properties(dustagg_python_core PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${DUSTAGG_PYTHON_OUT}/dustagg)
add_dependencies(dustagg_python_core dustagg_python)

if(DUSTAGG_BUILD_TESTS)
  # pytest over tests/python (the package from build/python, the program from build/bin). Its
  # temporary folder is the build's own: pytest prunes the numbered ones under /tmp, so a second
  # pytest running at the same time (another checkout's) could delete this one's fixtures.
  add_test(NAME python.pytest
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${DUSTAGG_PYTHON_OUT} DUSTAGG_BIN=$<TARGET_FILE:dustagg>
                   DUSTAGG_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                   /usr/bin/python3 -m pytest -q -p no:cacheprovider --basetemp=${CMAKE_BINARY_DIR}/pytest-tmp
                   ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python.pytest PROPERTIES LABELS integration TIMEOUT 600)
endif()
