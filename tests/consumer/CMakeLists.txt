# Another project using an installed bijam, built by the test suite
# (tests/consumer/check.cmake) to prove the installed package works.
cmake_minimum_required(VERSION 3.20)
project(bijam_consumer LANGUAGES C CXX)
find_package(bijam CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE bijam::bijam)
