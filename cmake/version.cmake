# Writes the version header with the current `git describe` at every build (not only at configure
# time: outputs must name the revision that made them). Rewrites the file only when it changes,
# so an unchanged revision recompiles nothing.
#   cmake -DSRC=<source dir> -DOUT=<header> -DVERSION=<project version> -P version.cmake
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${SRC}
                OUTPUT_VARIABLE DUSTAGG_GIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT DUSTAGG_GIT)
  set(DUSTAGG_GIT "unknown")
endif()
set(PROJECT_VERSION ${VERSION})
configure_file(${SRC}/cmake/version.hpp.in ${OUT}.tmp @ONLY)
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUT}.tmp)
