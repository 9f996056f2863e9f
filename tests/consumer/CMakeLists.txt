# Another project using an installed bijam, built by the test suite
# (tests/consumer/check.cmake) to prove the installed package works. C++ only, as a C++
# user's project is: bijam's package must not need the project to enable C itself.
cmake_minimum_required(VERSION 3.20)
project(bijam_consumer LANGUAGES CXX)
find_package(bijam CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE bijam::bijam)
# docs/cpp-api.md's example: one FIRE packing run from C++.
add_executable(run_one run_one.cpp)
target_link_libraries(run_one PRIVATE bijam::bijam)
