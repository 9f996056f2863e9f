# ctest: installs this build into a scratch prefix, then configures, builds and runs
# tests/consumer against it: find_package(bijam CONFIG REQUIRED) and bijam::bijam
# must work for another project, C++ only, without Catch2 or bijam's source tree, and
# docs/cpp-api.md's example (run_one) must run the packing the installed `bijam run` runs.
# Arguments: -DBUILD_DIR= (bijam's build) -DSOURCE_DIR= (bijam's source) -DWORK= (scratch)
# -DCONSUMER_CXX_FLAGS= (bijam's own CMAKE_CXX_FLAGS: a sanitized library needs a sanitized
# consumer)
include(${CMAKE_CURRENT_LIST_DIR}/../cmake_step.cmake)

file(REMOVE_RECURSE ${WORK})
step("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/prefix)
foreach(f bin/bijam lib/cmake/bijam/bijamConfig.cmake include/bijam/packing/composition.hpp
          include/bijam/packing/version.hpp include/bijam/backends/run_packing.hpp
          share/doc/bijam/LICENSE)
  if(NOT EXISTS ${WORK}/prefix/${f})
    message(FATAL_ERROR "cmake --install did not install ${f}")
  endif()
endforeach()
# The consumer is copied out, so nothing of bijam's tree is on its include path.
file(COPY ${SOURCE_DIR}/tests/consumer/CMakeLists.txt ${SOURCE_DIR}/tests/consumer/main.cpp
     ${SOURCE_DIR}/tests/consumer/run_one.cpp DESTINATION ${WORK}/src)
step("configuring the consumer" ${CMAKE_COMMAND} -S ${WORK}/src -B ${WORK}/build -G Ninja
     -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${WORK}/prefix
     "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_CXX_FLAGS}")
step("building the consumer" ${CMAKE_COMMAND} --build ${WORK}/build)
step("running the consumer" ${WORK}/build/consumer)
if(NOT step_output MATCHES "N_L = 50, N_S = 50")
  message(FATAL_ERROR "the consumer printed '${step_output}', not N_L = 50, N_S = 50")
endif()
step("the installed bijam" ${WORK}/prefix/bin/bijam --version)

# run_one.cpp's packing, from C++ and from the command line.
step("running run_one" ${WORK}/build/run_one)
set(cpp_output "${step_output}")
if(NOT cpp_output MATCHES "transitions: ([0-9]+)\nphi_J1 = ([0-9.eE+-]+)\n")
  message(FATAL_ERROR "run_one printed '${cpp_output}', not its transitions and phi_J1")
endif()
set(cpp_count ${CMAKE_MATCH_1})
set(cpp_phi ${CMAKE_MATCH_2})
# 0.871 here; outside [0.80, 0.92], the range of 2D bidisperse jamming, the run is broken.
if(NOT (cpp_phi GREATER 0.80 AND cpp_phi LESS 0.92))
  message(FATAL_ERROR "run_one's phi_J1 = ${cpp_phi} lies outside [0.80, 0.92]")
endif()
step("bijam run with run_one's settings" ${WORK}/prefix/bin/bijam run --backend fire --delta 0.1
     --xs 0.05 -N 200 --seed 1 --json --quiet)
if(NOT step_output MATCHES "\"transitions\":([0-9]+),\"phi_J1\":([0-9.eE+-]+)")
  message(FATAL_ERROR "bijam run printed '${step_output}', without transitions and phi_J1")
endif()
# EQUAL compares the two as doubles: the same number whatever digits each printed.
if(NOT cpp_count EQUAL CMAKE_MATCH_1 OR NOT cpp_phi EQUAL CMAKE_MATCH_2)
  message(FATAL_ERROR "run_one found ${cpp_count} transitions, phi_J1 = ${cpp_phi}; bijam run "
                      "${CMAKE_MATCH_1}, phi_J1 = ${CMAKE_MATCH_2}")
endif()
file(REMOVE_RECURSE ${WORK})
