# A project that uses an installed tailsweep through find_package, in C++
# only (tests/tools/install_consumer_test.sh builds and runs it).
cmake_minimum_required(VERSION 3.22)
project(tailsweep_consumer LANGUAGES CXX)
find_package(tailsweep 0.1 REQUIRED)
add_executable(trim_one_point trim_one_point.cpp)
target_link_libraries(trim_one_point PRIVATE tailsweep::engine)
