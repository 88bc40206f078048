# A project outside gaitkit that uses the installed library: find_package(gaitkit) and one
# program that reads a subject, fits a markers.csv and prints the stride length. Built and run
# by the ctest `install_consumer` (tests/consumer/run_consumer_test.sh) against a
# `cmake --install` into a temporary prefix.
cmake_minimum_required(VERSION 3.22)
project(gaitkit_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(gaitkit 0.1 REQUIRED)

add_executable(stride_length stride_length.cc)
target_link_libraries(stride_length PRIVATE gaitkit::pipeline)
