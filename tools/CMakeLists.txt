# The paper-envelope spec is embedded so that `tailsweep run` works without one.
file(READ ${PROJECT_SOURCE_DIR}/examples/paper-envelope.json TAILSWEEP_DEFAULT_SPEC)
configure_file(cli/default_spec.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/default_spec.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/paper-envelope.json)

add_executable(tailsweep cli/main.cpp)
target_include_directories(tailsweep PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(tailsweep PRIVATE tailsweep::jobs CLI11::CLI11 tailsweep_settings)
install(TARGETS tailsweep RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
