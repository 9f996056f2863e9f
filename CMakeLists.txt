cmake_minimum_required(VERSION 3.20)
project(bijam VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic)
# sqrt never sees a negative argument here; without errno it inlines to one instruction.
add_compile_options(-fno-math-errno)
# Nothing here reads the floating-point exception flags, so operations may be
# evaluated where their result is then discarded: that is what lets the pair loop's
# "touching ? ... : 0" selects become SIMD without AVX-512's masks (SSE2, AVX2). It
# changes no value (no reassociation, no contraction, same rounding).
add_compile_options(-fno-trapping-math)
# The default build is portable and bit-reproducible: the compiler's default
# instruction set (x86-64) and no fused multiply-adds, so the same seed gives the
# same numbers on any x86-64 machine. -DBIJAM_ARCH=native uses this machine's
# instruction set (SIMD gathers, FMA) and lets the compiler contract a * b + c:
# faster (see docs/architecture.md, "Builds"), but the last bits of a result then depend on the CPU.
set(BIJAM_ARCH "" CACHE STRING "value of -march= (empty: the compiler's default; native: this machine's)")
if(BIJAM_ARCH STREQUAL "native")
  set(bijam_contract_default ON)
else()
  set(bijam_contract_default OFF)
endif()
option(BIJAM_FP_CONTRACT "let the compiler fuse multiply-adds (results depend on the CPU)"
       ${bijam_contract_default})
set(bijam_arch_flags "")
if(BIJAM_ARCH)
  list(APPEND bijam_arch_flags -march=${BIJAM_ARCH})
endif()
# GCC contracts by default in C++ (-ffp-contract=fast); only "off" needs a flag.
if(NOT BIJAM_FP_CONTRACT)
  list(APPEND bijam_arch_flags -ffp-contract=off)
endif()
add_compile_options(${bijam_arch_flags})
# The default build also carries an AVX2 copy of the pair loop's first pass, picked at
# run time where the CPU has it (GCC target_clones): the loop is bound by its square
# roots and division, which AVX2 does four at a time instead of two. Without
# contraction every lane rounds as the scalar code does, so the numbers stay the
# same to the bit (tests/reproducible_build checks an AVX2 build against this one).
option(BIJAM_AVX2_CLONES "default build: an AVX2 copy of the pair loop, chosen at run time" ON)
if(BIJAM_AVX2_CLONES AND NOT BIJAM_ARCH AND NOT BIJAM_FP_CONTRACT
   AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_compile_definitions(BIJAM_AVX2_CLONES=1)
  set(BIJAM_DISPATCH_TEXT "; pair loop also as an AVX2 clone, chosen at run time")
endif()
# What every output file records of how this binary was built.
string(TOUPPER "${CMAKE_BUILD_TYPE}" bijam_build_type)
list(JOIN bijam_arch_flags " " bijam_arch_flags_text)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${bijam_build_type}} -Wall -Wextra -Wpedantic -fno-math-errno -fno-trapping-math ${bijam_arch_flags_text}" BIJAM_BUILD_FLAGS)
set(BIJAM_COMPILER "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
if(BIJAM_ARCH)
  set(BIJAM_ARCH_TEXT "${BIJAM_ARCH}")
else()
  set(BIJAM_ARCH_TEXT "compiler default${BIJAM_DISPATCH_TEXT}")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Threads inside one run (packing/loop_threads.cpp, the only file with an OpenMP pragma): GCC's
# own libgomp, no package beyond the compiler.
find_package(OpenMP REQUIRED COMPONENTS CXX)
option(BIJAM_BUILD_TESTS "build the test suite (needs Catch2)" ON)
if(BIJAM_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
endif()

# One library per folder; each folder's sources are globbed so that adding a
# file (a contact law, a minimiser) touches nothing else.
function(bijam_library name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(sources)
    add_library(bijam_${name} STATIC ${sources})
    target_include_directories(bijam_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
    target_link_libraries(bijam_${name} PUBLIC ${ARGN})
    target_compile_features(bijam_${name} PUBLIC cxx_std_20)
  else()
    add_library(bijam_${name} INTERFACE)
    target_include_directories(bijam_${name} INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
    target_link_libraries(bijam_${name} INTERFACE ${ARGN})
    target_compile_features(bijam_${name} INTERFACE cxx_std_20)
  endif()
  # cmake/install.cmake installs every library named here, with its headers.
  set_property(GLOBAL APPEND PROPERTY BIJAM_LIBRARIES bijam_${name})
endfunction()

configure_file(packing/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/packing/version.hpp)

# The link lines are the include graph (tests/test_layering.cpp checks every
# #include against them): a folder includes only what it links, directly or
# through the folders it links.
bijam_library(packing Eigen3::Eigen fmt::fmt)
target_link_libraries(bijam_packing PRIVATE OpenMP::OpenMP_CXX)
target_include_directories(bijam_packing PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
# The source commit every output records (packing/provenance.hpp), refreshed at every build.
add_custom_target(bijam_git_commit
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/packing/git_commit.hpp
                          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_commit.cmake
                  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/packing/git_commit.hpp)
add_dependencies(bijam_packing bijam_git_commit)
bijam_library(backbone bijam_packing)
bijam_library(io bijam_backbone)
# hdf5.h is included by io's own sources only (hdf5_file.hpp keeps it out).
target_link_libraries(bijam_io PRIVATE hdf5::hdf5)
target_compile_definitions(bijam_io PRIVATE H5_USE_110_API)
bijam_library(protocol bijam_backbone)
bijam_library(fire bijam_protocol bijam_backbone NLopt::nlopt)
bijam_library(dem bijam_protocol bijam_backbone)
# The backend registry, RunSpec and execute(): one run, by backend name. Each
# backend's options are CLI11 options, kept out of its headers.
bijam_library(backends bijam_fire bijam_dem)
target_link_libraries(bijam_backends PRIVATE CLI11::CLI11)
bijam_library(sweeps bijam_io bijam_backends tomlplusplus::tomlplusplus
              nlohmann_json::nlohmann_json)
# Plain statistics and fits (no bijam type but the error); what every report shares (the
# folder rule, the gnuplot runner, the figure style, .dat files) and single-run pictures; the
# diagram's analysis and report; the finite-size scaling study; and compare/, the design card's
# comparison of the two backends (crosscheck, equivalence, strain-rate convergence).
bijam_library(stats bijam_packing GSL::gsl)
bijam_library(figures bijam_io)
bijam_library(diagram bijam_stats bijam_figures bijam_sweeps)
bijam_library(scaling bijam_stats bijam_figures bijam_io)
bijam_library(compare bijam_stats bijam_figures bijam_dem)

# The command line: every command and the dispatcher (app/*.cpp but main.cpp) in one library,
# bijam_app, so that a test can run the dispatcher in-process with a command of its own; the
# executable is main.cpp on it. The executable's link line below is app/'s place in the graph
# (tests/test_layering.cpp reads it); the library links what it lists, read back from it.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
list(REMOVE_ITEM app_sources ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp)
add_executable(bijam app/main.cpp)
target_link_libraries(bijam PRIVATE bijam_sweeps bijam_compare bijam_diagram bijam_scaling CLI11::CLI11
                                    nlohmann_json::nlohmann_json)
get_target_property(bijam_app_links bijam LINK_LIBRARIES)
add_library(bijam_app STATIC ${app_sources})
target_link_libraries(bijam_app PUBLIC ${bijam_app_links})
target_link_libraries(bijam PRIVATE bijam_app)

include(cmake/install.cmake)

if(BIJAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
