cmake_minimum_required(VERSION 3.22)
project(tailsweep VERSION 0.1.0 LANGUAGES C CXX)

# Build type and flags are the including project's business when tailsweep
# is a subproject; on its own it defaults to Release at -O3, portable to any
# x86-64 (or, with TAILSWEEP_NATIVE, tuned to the building machine's CPU:
# docs/solvers.md, "Native builds").
option(TAILSWEEP_NATIVE "Release builds for the building machine's CPU only (-march=native)" OFF)
if(PROJECT_IS_TOP_LEVEL)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  # -fno-math-errno: the math functions need not set errno (nothing reads
  # it), so sqrt is one instruction; every result stays bit-identical.
  set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -fno-math-errno")
  if(TAILSWEEP_NATIVE)
    string(APPEND CMAKE_CXX_FLAGS_RELEASE " -march=native")
  endif()
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

option(TAILSWEEP_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(TAILSWEEP_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(TAILSWEEP_WERROR "Treat warnings as errors" OFF)
include(GNUInstallDirs)
set(TAILSWEEP_SANITIZE "" CACHE STRING "Sanitizers of every target: address,undefined or thread (CI)")
option(TAILSWEEP_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C HL)
# HDF5 as one interface target of its libraries and headers: exported with
# the package, so that consumers need not run FindHDF5 (which wants the C
# language enabled for the C bindings).
add_library(tailsweep_hdf5 INTERFACE)
add_library(tailsweep::hdf5 ALIAS tailsweep_hdf5)
target_include_directories(tailsweep_hdf5 SYSTEM INTERFACE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(tailsweep_hdf5 INTERFACE ${HDF5_C_LIBRARIES} ${HDF5_HL_LIBRARIES})
target_compile_definitions(tailsweep_hdf5 INTERFACE ${HDF5_DEFINITIONS})
set_target_properties(tailsweep_hdf5 PROPERTIES EXPORT_NAME hdf5)
install(TARGETS tailsweep_hdf5 EXPORT tailsweepTargets)
find_package(ZLIB REQUIRED)
find_package(NLopt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# One run over several processes (mpirun, srun): on where MPI is found;
# without it the build is complete, one process per run.
find_package(MPI COMPONENTS C QUIET)
option(TAILSWEEP_WITH_MPI "Run sweeps over MPI ranks (needs an MPI, e.g. libopenmpi-dev)" ${MPI_C_FOUND})
if(TAILSWEEP_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
endif()
if(TAILSWEEP_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(TAILSWEEP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Version and git SHA for provenance.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE TAILSWEEP_GIT_SHA OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE _git_rc)
if(NOT _git_rc EQUAL 0 OR TAILSWEEP_GIT_SHA STREQUAL "")
  set(TAILSWEEP_GIT_SHA "unknown")
endif()

# Common settings of the project's own targets (warnings): never exported.
add_library(tailsweep_settings INTERFACE)
target_compile_features(tailsweep_settings INTERFACE cxx_std_20)
target_compile_options(tailsweep_settings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${TAILSWEEP_WERROR}>:-Werror>
                       # GCC 12 reports -Wrestrict on std::string concatenation
                       # that cannot overlap (GCC bug 105651).
                       $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
if(TAILSWEEP_FUZZ)
  # Coverage for libFuzzer in every target; the fuzz targets add its runtime.
  target_compile_options(tailsweep_settings INTERFACE -fsanitize=fuzzer-no-link)
endif()
if(TAILSWEEP_SANITIZE)
  # Any finding fails the test that meets it.
  target_compile_options(tailsweep_settings INTERFACE -fsanitize=${TAILSWEEP_SANITIZE} -fno-sanitize-recover=all
                         -fno-omit-frame-pointer -g)
  target_link_options(tailsweep_settings INTERFACE -fsanitize=${TAILSWEEP_SANITIZE})
endif()

# tailsweep_layer(NAME SOURCES... DEPS ...): one library per layer.
function(tailsweep_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPS" ${ARGN})
  add_library(tailsweep_${name} ${L_SOURCES})
  add_library(tailsweep::${name} ALIAS tailsweep_${name})
  target_include_directories(tailsweep_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(tailsweep_${name} PUBLIC ${L_DEPS} PRIVATE $<BUILD_INTERFACE:tailsweep_settings>)
  target_compile_features(tailsweep_${name} PUBLIC cxx_std_20)
  set_target_properties(tailsweep_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  install(TARGETS tailsweep_${name} EXPORT tailsweepTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

add_subdirectory(model)
add_subdirectory(engine)
foreach(_layer outputs jobs tools)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${_layer}/CMakeLists.txt)
    add_subdirectory(${_layer})
  endif()
endforeach()

if(TAILSWEEP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TAILSWEEP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(TAILSWEEP_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(CMakePackageConfigHelpers)
set(TAILSWEEP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tailsweep)
install(EXPORT tailsweepTargets NAMESPACE tailsweep:: DESTINATION ${TAILSWEEP_CMAKE_DIR})
configure_package_config_file(cmake/tailsweepConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tailsweepConfig.cmake INSTALL_DESTINATION ${TAILSWEEP_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tailsweepConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tailsweepConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/tailsweepConfigVersion.cmake DESTINATION ${TAILSWEEP_CMAKE_DIR})
