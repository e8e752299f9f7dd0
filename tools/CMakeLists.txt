# The paper-envelope spec is embedded so that `tailsweep run` works without one.
file(READ ${PROJECT_SOURCE_DIR}/examples/paper-envelope.json TAILSWEEP_DEFAULT_SPEC)
configure_file(cli/default_spec.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/default_spec.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/paper-envelope.json)

# The analysis commands (figures, report, export) run the Python tools with
# Debian's interpreter, which has h5py, xarray, pandas and matplotlib.
find_program(TAILSWEEP_TOOLS_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

add_executable(tailsweep cli/main.cpp cli/model_curves.cpp cli/python_tool.cpp)
target_include_directories(tailsweep PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(tailsweep PRIVATE TAILSWEEP_PYTHON="${TAILSWEEP_TOOLS_PYTHON}"
                                             TAILSWEEP_SOURCE_TOOLS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tailsweep PRIVATE tailsweep::jobs CLI11::CLI11 tailsweep_settings)
install(TARGETS tailsweep RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES tailsweep_io.py tailsweep_figures.py tailsweep_report.py tailsweep_export.py compare_envelopes.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/tailsweep/tools)
install(DIRECTORY tsfigures DESTINATION ${CMAKE_INSTALL_DATADIR}/tailsweep/tools FILES_MATCHING PATTERN "*.py")
