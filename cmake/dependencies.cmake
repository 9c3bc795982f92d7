# The libraries dustagg builds against, found on the system or taken from third_party/.
#
# A collision run needs CLI11, toml++, nlohmann-json, fmt, xxHash and OpenMP, and the tests
# GoogleTest. Where the system lacks one of these (a bare CUDA machine has only a compiler, CMake
# and nvcc), the copy in third_party/ is used instead: tools/gather_third_party.sh takes each from
# the Debian 12 package the system build uses, so both are the same version.
#   DUSTAGG_BUNDLED_DEPS=AUTO  the system's where found, else the bundled one (default)
#   DUSTAGG_BUNDLED_DEPS=ON    always the bundled ones
#   DUSTAGG_BUNDLED_DEPS=OFF   only the system's: a missing one stops the configure step
# Everything else is optional: found -> built; absent -> said here, and the feature's command says
# it is not in this build (MPI: `study run --mpi`; SQLite: results.sqlite of `study collect`;
# zlib: `export --encoding zlib`; the Python bindings and their tests: python/CMakeLists.txt).
#
# Sets DUSTAGG_CORE_LIBS (what dustagg_core links, in the order the system build has always
# used, so that its compile lines, and so its objects, stay the same) and writes
# generated/dustagg/build_features.hpp (DUSTAGG_HAVE_MPI, _SQLITE, _ZLIB as 0 or 1), which only
# the files with an optional feature include.

set(DUSTAGG_BUNDLED_DEPS AUTO CACHE STRING "Use the libraries in third_party/: AUTO (where the system's is absent), ON (always) or OFF (never)")
set_property(CACHE DUSTAGG_BUNDLED_DEPS PROPERTY STRINGS AUTO ON OFF)
if(NOT DUSTAGG_BUNDLED_DEPS MATCHES "^(AUTO|ON|OFF)$")
  message(FATAL_ERROR "DUSTAGG_BUNDLED_DEPS must be AUTO, ON or OFF, not '${DUSTAGG_BUNDLED_DEPS}'")
endif()
set(DUSTAGG_THIRD_PARTY ${PROJECT_SOURCE_DIR}/third_party)
set(_dustagg_bundled "")
set(_dustagg_system "")

# A required library `name` (its Debian package `deb`): the system's unless DUSTAGG_BUNDLED_DEPS
# is ON; then the bundled one unless it is OFF. `found` is the variable the system search set.
macro(_dustagg_pick name deb found)
  if(${found})
    list(APPEND _dustagg_system ${name})
    set(_dustagg_use_bundled OFF)
  elseif(DUSTAGG_BUNDLED_DEPS STREQUAL "OFF")
    message(FATAL_ERROR "${name} not found (apt-get install ${deb}; `make deps` installs all), and "
                        "DUSTAGG_BUNDLED_DEPS=OFF forbids the copy in third_party/")
  elseif(NOT EXISTS ${DUSTAGG_THIRD_PARTY}/${name})
    message(FATAL_ERROR "${name} not found (apt-get install ${deb}) and no third_party/${name} "
                        "(tools/gather_third_party.sh makes it)")
  else()
    list(APPEND _dustagg_bundled ${name})
    set(_dustagg_use_bundled ON)
  endif()
endmacro()

# A header-only library from third_party/NAME/include as the target the system's package defines.
function(_dustagg_header_target target name)
  add_library(${target} INTERFACE IMPORTED GLOBAL)
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${DUSTAGG_THIRD_PARTY}/${name}/include)
  if(ARGN)
    set_target_properties(${target} PROPERTIES INTERFACE_COMPILE_DEFINITIONS "${ARGN}")
  endif()
endfunction()

set(_dustagg_look ON)
if(DUSTAGG_BUNDLED_DEPS STREQUAL "ON")
  set(_dustagg_look OFF)
endif()

find_package(OpenMP REQUIRED)  # GCC's own (libgomp ships with g++)
find_package(PkgConfig QUIET)  # toml++ and xxHash are found through it on Debian

if(_dustagg_look)
  find_package(CLI11 CONFIG QUIET)
endif()
_dustagg_pick(cli11 libcli11-dev CLI11_FOUND)
if(_dustagg_use_bundled)
  _dustagg_header_target(CLI11::CLI11 cli11)
endif()

if(_dustagg_look)
  find_package(nlohmann_json 3 QUIET)
endif()
_dustagg_pick(nlohmann_json nlohmann-json3-dev nlohmann_json_FOUND)
if(_dustagg_use_bundled)
  _dustagg_header_target(nlohmann_json::nlohmann_json nlohmann_json)
endif()

if(_dustagg_look)
  find_package(fmt QUIET)
endif()
_dustagg_pick(fmt libfmt-dev fmt_FOUND)
if(_dustagg_use_bundled)
  # fmt's header-only mode: the same library compiled into each user instead of libfmt.so.
  _dustagg_header_target(fmt::fmt fmt FMT_HEADER_ONLY=1)
endif()

set(TOMLPP_FOUND OFF)
if(_dustagg_look AND PKG_CONFIG_FOUND)
  pkg_check_modules(TOMLPP QUIET IMPORTED_TARGET tomlplusplus)
endif()
_dustagg_pick(tomlplusplus libtomlplusplus-dev TOMLPP_FOUND)
if(_dustagg_use_bundled)
  _dustagg_header_target(PkgConfig::TOMLPP tomlplusplus TOML_HEADER_ONLY=1)  # toml++'s default mode
endif()

# XXH64 checksums of every binary file (io/record.cpp).
set(XXHASH_FOUND OFF)
if(_dustagg_look AND PKG_CONFIG_FOUND)
  pkg_check_modules(XXHASH QUIET IMPORTED_TARGET libxxhash)
endif()
_dustagg_pick(xxhash libxxhash-dev XXHASH_FOUND)
if(_dustagg_use_bundled)
  _dustagg_header_target(PkgConfig::XXHASH xxhash XXH_INLINE_ALL=1)  # xxhash.h holds the whole library
endif()

if(DUSTAGG_BUILD_TESTS)
  if(_dustagg_look)
    find_package(GTest QUIET)
  endif()
  _dustagg_pick(googletest "libgtest-dev" GTest_FOUND)
  if(_dustagg_use_bundled)
    set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    add_subdirectory(${DUSTAGG_THIRD_PARTY}/googletest ${CMAKE_BINARY_DIR}/third_party/googletest EXCLUDE_FROM_ALL SYSTEM)
  endif()
endif()

# Optional: what a collision run does not need.
set(DUSTAGG_OPTIONAL_LIBS "")
set(_dustagg_absent "")
find_package(ZLIB QUIET)  # VTK snapshots, --encoding zlib (Debian zlib1g-dev)
if(ZLIB_FOUND)
  list(APPEND DUSTAGG_OPTIONAL_LIBS ZLIB::ZLIB)
  set(DUSTAGG_HAVE_ZLIB 1)
else()
  list(APPEND _dustagg_absent "zlib (zlib1g-dev): export --encoding zlib")
  set(DUSTAGG_HAVE_ZLIB 0)
endif()
find_package(MPI QUIET COMPONENTS CXX)
if(MPI_CXX_FOUND)
  list(APPEND DUSTAGG_OPTIONAL_LIBS MPI::MPI_CXX)
  set(DUSTAGG_HAVE_MPI 1)
else()
  list(APPEND _dustagg_absent "MPI (libopenmpi-dev): study run --mpi")
  set(DUSTAGG_HAVE_MPI 0)
endif()
find_package(SQLite3 QUIET)
if(SQLite3_FOUND)
  list(APPEND DUSTAGG_OPTIONAL_LIBS SQLite::SQLite3)
  set(DUSTAGG_HAVE_SQLITE 1)
else()
  list(APPEND _dustagg_absent "SQLite (libsqlite3-dev): results.sqlite of study collect (its .csv and .json are written)")
  set(DUSTAGG_HAVE_SQLITE 0)
endif()

set(DUSTAGG_CORE_LIBS OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json fmt::fmt PkgConfig::TOMLPP PkgConfig::XXHASH
    ${DUSTAGG_OPTIONAL_LIBS})
configure_file(${PROJECT_SOURCE_DIR}/cmake/build_features.hpp.in
               ${CMAKE_BINARY_DIR}/generated/dustagg/build_features.hpp @ONLY)

string(REPLACE ";" ", " _s "${_dustagg_system}")
string(REPLACE ";" ", " _b "${_dustagg_bundled}")
if(NOT _s)
  set(_s "none")
endif()
message(STATUS "dustagg: libraries from the system: ${_s}")
if(_dustagg_bundled)
  message(STATUS "dustagg: libraries from third_party/ (DUSTAGG_BUNDLED_DEPS=${DUSTAGG_BUNDLED_DEPS}): ${_b}")
endif()
foreach(_a ${_dustagg_absent})
  message(STATUS "dustagg: not built, library absent: ${_a}")
endforeach()
