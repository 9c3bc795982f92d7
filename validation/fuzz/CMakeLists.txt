# libFuzzer harnesses of the readers (clang only), one per reader: validation/fuzz/run.sh configures them.
set(_readers agg checkpoint material study)
foreach(_k RANGE 3)
  list(GET _readers ${_k} _name)
  add_executable(fuzz_${_name} fuzz_readers.cpp)
  target_compile_definitions(fuzz_${_name} PRIVATE DUSTAGG_FUZZ_READER=${_k})
  target_link_libraries(fuzz_${_name} PRIVATE dustagg_core)
  target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
endforeach()
