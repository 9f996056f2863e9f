# ctest (label validation, it builds bijam a second time): the default, portable
# build and a build for another instruction set (-march=x86-64-v3: AVX2, FMA) give
# bit-identical phi_J1 and phi_J2 for a few seeds. The default build contracts no
# multiply-adds (-ffp-contract=off), so the instruction set may change how fast the
# arithmetic runs, not what it gives.
# Arguments: -DSOURCE_DIR= -DDEFAULT_BIJAM= (the default build's bijam) -DWORK= (scratch)
include(${CMAKE_CURRENT_LIST_DIR}/../cmake_step.cmake)

step("configuring the x86-64-v3 build" ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK} -G Ninja
     -DCMAKE_BUILD_TYPE=Release -DBIJAM_ARCH=x86-64-v3 -DBIJAM_FP_CONTRACT=OFF
     -DBIJAM_BUILD_TESTS=OFF)
step("building the x86-64-v3 build" ${CMAKE_COMMAND} --build ${WORK} --target bijam)
foreach(seed 1 2 3)
  set(args run --delta 0.5 --xs 0.2 -N 64 --seed ${seed} --quiet --json)
  step("the default build, seed ${seed}" ${DEFAULT_BIJAM} ${args})
  set(a "${step_output}")
  step("the x86-64-v3 build, seed ${seed}" ${WORK}/bijam ${args})
  set(b "${step_output}")
  foreach(key phi_J1 phi_J2 n_L1 n_S1 P1 force_evaluations)
    string(JSON va ERROR_VARIABLE ea GET "${a}" ${key})
    string(JSON vb ERROR_VARIABLE eb GET "${b}" ${key})
    if(NOT "${va}" STREQUAL "${vb}")
      message(FATAL_ERROR "seed ${seed}: ${key} = ${va} (default) but ${vb} (x86-64-v3)")
    endif()
  endforeach()
  message(STATUS "seed ${seed}: identical")
endforeach()
