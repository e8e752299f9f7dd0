# Tests of the output layer. tailsweep_test(PATH LIBS ...) (PATH relative to tests/)
# and TAILSWEEP_PYTHON (/usr/bin/python3, Debian's, which has h5py) come
# from tests/CMakeLists.txt.
tailsweep_test(outputs/h5_test.cpp LIBS tailsweep::outputs)
tailsweep_test(outputs/sweep_file_test.cpp LIBS tailsweep::outputs)
tailsweep_test(outputs/transition_file_test.cpp LIBS tailsweep::outputs)

# A small synthetic sweep file, read back by the Python reader test and drawn
# by the figures tool (both must also work on files from a real run).
add_executable(write_synthetic_file write_synthetic_file.cpp)
# GTest for test_support.hpp (TempFile); the program has its own main().
target_link_libraries(write_synthetic_file PRIVATE tailsweep::outputs tailsweep_settings GTest::gtest)
set(_synthetic_file ${CMAKE_CURRENT_BINARY_DIR}/synthetic.h5)
add_test(NAME outputs.write_synthetic_file COMMAND write_synthetic_file ${_synthetic_file})
# A C++ test of the writer: labelled `unit` with the GoogleTest cases.
set_tests_properties(outputs.write_synthetic_file PROPERTIES FIXTURES_SETUP outputs_synthetic_file LABELS unit)
set_property(GLOBAL APPEND PROPERTY TAILSWEEP_UNIT_TESTS write_synthetic_file)
if(TAILSWEEP_PYTHON)
  add_test(NAME outputs.python_reads_file
           COMMAND ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/../tools/test_envelope_file.py
                   $<TARGET_FILE:tailsweep> ${_synthetic_file})
  # Run directly, without the binary: the model figures are skipped, the rest drawn.
  add_test(NAME outputs.figures_draw_file
           COMMAND ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/../../tools/tailsweep_figures.py
                   ${_synthetic_file} -o ${CMAKE_CURRENT_BINARY_DIR}/synthetic-figures --only fig07-envelope,fig17-forward-J1)
  set_tests_properties(outputs.python_reads_file outputs.figures_draw_file
                       PROPERTIES FIXTURES_REQUIRED outputs_synthetic_file)
endif()
