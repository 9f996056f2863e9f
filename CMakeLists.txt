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
# The pair loop gains about 15 % from the build machine's instruction set (one
# rounding instruction for the minimum image, fused multiply-adds). Set
# -DBIJAM_ARCH= (empty) for a binary that must run on other, older CPUs, e.g. one
# built on a cluster's login node for compute nodes of another generation.
set(BIJAM_ARCH "native" CACHE STRING "value of -march= (empty: the compiler's default)")
if(BIJAM_ARCH)
  add_compile_options(-march=${BIJAM_ARCH})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Catch2 2 REQUIRED)

# One library per folder; each folder's sources are globbed so that adding a
# file (a contact law, a minimiser) touches nothing else.
function(bijam_library name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(sources)
    add_library(bijam_${name} STATIC ${sources})
    target_include_directories(bijam_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(bijam_${name} PUBLIC ${ARGN})
  else()
    add_library(bijam_${name} INTERFACE)
    target_include_directories(bijam_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(bijam_${name} INTERFACE ${ARGN})
  endif()
endfunction()

configure_file(packing/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/packing/version.hpp)

# The link lines are the include graph (tests/test_layering.cpp checks every
# #include against them): a folder includes only what it links, directly or
# through the folders it links.
bijam_library(packing Eigen3::Eigen fmt::fmt)
target_include_directories(bijam_packing PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
bijam_library(backbone bijam_packing)
bijam_library(io bijam_backbone)
# hdf5.h is included by io's own sources only (hdf5_file.hpp keeps it out).
target_link_libraries(bijam_io PRIVATE hdf5::hdf5)
target_compile_definitions(bijam_io PRIVATE H5_USE_110_API)
bijam_library(fire bijam_backbone NLopt::nlopt)
bijam_library(dem bijam_backbone)
bijam_library(sweeps bijam_io bijam_fire bijam_dem tomlplusplus::tomlplusplus
              nlohmann_json::nlohmann_json)
bijam_library(compare bijam_sweeps bijam_io GSL::gsl)

file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(bijam ${app_sources})
target_link_libraries(bijam PRIVATE bijam_sweeps bijam_compare CLI11::CLI11 nlohmann_json::nlohmann_json)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
