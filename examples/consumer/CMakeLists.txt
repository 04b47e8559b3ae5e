# A program using granwave's C++ API. Against an installed granwave:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=PREFIX
# or from a parent project that add_subdirectory()s the granwave source tree first
# (tests/install/embed/CMakeLists.txt), where granwave::granwave already exists.
cmake_minimum_required(VERSION 3.20)
project(granwave_consumer LANGUAGES CXX)

if(NOT TARGET granwave::granwave)
  find_package(granwave 0.1 REQUIRED)
endif()

add_executable(pulse_in_a_bar main.cpp)
target_link_libraries(pulse_in_a_bar PRIVATE granwave::granwave)
