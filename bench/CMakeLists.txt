foreach(_bench trim transition)
  add_executable(tailsweep_bench_${_bench} ${_bench}_bench.cpp)
  target_link_libraries(tailsweep_bench_${_bench} PRIVATE tailsweep::engine benchmark::benchmark_main tailsweep_settings)
endforeach()
