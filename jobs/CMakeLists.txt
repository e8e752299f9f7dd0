string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
set(TAILSWEEP_BUILD_TYPE_FLAGS "${CMAKE_CXX_FLAGS_${_bt}}")
configure_file(src/build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.hpp @ONLY)
tailsweep_layer(jobs
  SOURCES src/build.cpp src/suggest.cpp src/spec.cpp src/json_checks.cpp src/design_spec.cpp src/designs.cpp src/sampling.cpp
          src/transition_spec.cpp src/job_list.cpp src/tally.cpp src/run_info.cpp src/progress.cpp src/journal.cpp
          src/output_lock.cpp src/sensitivity_spec.cpp src/sensitivities.cpp src/sobol_indices.cpp src/sobol_outputs.cpp src/job_identity.cpp src/reuse.cpp src/shards.cpp src/compute.cpp src/mpi.cpp src/runner.cpp
  DEPS tailsweep::engine tailsweep::outputs TBB::tbb ZLIB::ZLIB)
target_include_directories(tailsweep_jobs PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
if(TAILSWEEP_WITH_MPI)
  target_link_libraries(tailsweep_jobs PRIVATE MPI::MPI_C)
  # The C API only: no deprecated C++ bindings from mpi.h.
  target_compile_definitions(tailsweep_jobs PRIVATE TAILSWEEP_WITH_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
endif()
