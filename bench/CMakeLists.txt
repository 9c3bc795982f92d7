# Microbenchmarks of the contact kernel and its pieces (Google Benchmark; Debian libbenchmark-dev).
# Benchmarks live apart from the tests (STYLE 12): build/bin/bench_contact, run on request.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found (apt-get install libbenchmark-dev): bench_contact not built")
  return()
endif()
add_executable(bench_contact bench_contact.cpp)
target_link_libraries(bench_contact PRIVATE dustagg_core benchmark::benchmark)
