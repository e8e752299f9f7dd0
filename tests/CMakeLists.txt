include(GoogleTest)
find_program(TAILSWEEP_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

# tailsweep_test(path/to/name_test.cpp [LIBS ...]): one test executable per
# source file, linked to every layer, its cases registered with CTest under
# the label `unit` and the executable added to the target tailsweep_unit_tests
# (scripts/sanitizers.sh builds that target and runs `ctest -L unit` under
# ASan+UBSan, so no unit test can be left out of it).
function(tailsweep_test path)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  get_filename_component(name ${path} NAME_WE)
  get_filename_component(dir ${path} DIRECTORY)
  set(target ${dir}_${name})
  add_executable(${target} ${PROJECT_SOURCE_DIR}/tests/${path})
  target_link_libraries(${target} PRIVATE GTest::gtest_main tailsweep_settings ${T_LIBS})
  target_compile_definitions(${target} PRIVATE
    TAILSWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TAILSWEEP_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  gtest_discover_tests(${target} TEST_PREFIX "${dir}." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
  set_property(GLOBAL APPEND PROPERTY TAILSWEEP_UNIT_TESTS ${target})
endfunction()

foreach(_dir model engine outputs jobs tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()

# Every unit-test executable (and the C++ programs of tests labelled `unit`).
get_property(_unit_tests GLOBAL PROPERTY TAILSWEEP_UNIT_TESTS)
add_custom_target(tailsweep_unit_tests)
add_dependencies(tailsweep_unit_tests ${_unit_tests})
