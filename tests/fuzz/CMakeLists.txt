# libFuzzer targets (clang, TAILSWEEP_FUZZ=ON): the spec and vehicle parsers
# on arbitrary bytes. scripts/fuzz.sh runs them on tests/fuzz/corpus.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TAILSWEEP_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++)")
endif()
add_executable(tailsweep_fuzz_parsers parsers_fuzz.cpp)
target_link_libraries(tailsweep_fuzz_parsers PRIVATE tailsweep::jobs tailsweep_settings)
target_compile_options(tailsweep_fuzz_parsers PRIVATE -fsanitize=fuzzer)
target_link_options(tailsweep_fuzz_parsers PRIVATE -fsanitize=fuzzer)
