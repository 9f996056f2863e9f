# ctest (label validation, it builds bijam once or twice more): the default, portable
# build, a build for another instruction set (-march=x86-64-v3: AVX2, FMA) and one
# without the default build's AVX2 copy of the pair loop (SSE2 only) give
# bit-identical phi_J1 and phi_J2 (and n_L1, n_S1, P1, the force-evaluation count)
# for a few seeds. The default build contracts no multiply-adds (-ffp-contract=off),
# so the instruction set may change how fast the arithmetic runs, not what it gives.
# A test folder configured otherwise (-DBIJAM_ARCH=native, or with contraction)
# builds the default configuration too, so the check is always of the default build.
# Arguments: -DSOURCE_DIR= -DDEFAULT_BIJAM= (this build's bijam) -DTHIS_ARCH=
# -DTHIS_FP_CONTRACT= (this build's BIJAM_ARCH, BIJAM_FP_CONTRACT) -DWORK= (scratch)
include(${CMAKE_CURRENT_LIST_DIR}/../cmake_step.cmake)

function(build_bijam what dir)
  step("configuring the ${what} build" ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${dir} -G Ninja
       -DCMAKE_BUILD_TYPE=Release -DBIJAM_BUILD_TESTS=OFF ${ARGN})
  step("building the ${what} build" ${CMAKE_COMMAND} --build ${dir} --target bijam)
endfunction()

if("${THIS_ARCH}" STREQUAL "" AND NOT THIS_FP_CONTRACT)
  set(default_bijam ${DEFAULT_BIJAM})
else()
  message(STATUS "this build is -march=${THIS_ARCH}, contraction ${THIS_FP_CONTRACT}: "
                 "building the default one")
  build_bijam("default" ${WORK}/default "-DBIJAM_ARCH=" -DBIJAM_FP_CONTRACT=OFF)
  set(default_bijam ${WORK}/default/bijam)
endif()
build_bijam("x86-64-v3" ${WORK}/x86-64-v3 -DBIJAM_ARCH=x86-64-v3 -DBIJAM_FP_CONTRACT=OFF)
# The default build runs its pair loop's AVX2 copy on a CPU that has AVX2: this one
# never runs the SSE2 copy, so a build without the AVX2 copy stands in for a CPU
# without it.
build_bijam("SSE2-only" ${WORK}/sse2 "-DBIJAM_ARCH=" -DBIJAM_FP_CONTRACT=OFF -DBIJAM_AVX2_CLONES=OFF)

# Three one-transition packings and two deep in the two-transition region.
foreach(case "0.5;0.2;64;1" "0.5;0.2;64;2" "0.5;0.2;64;3" "0.1;0.05;200;1" "0.1;0.05;200;2")
  list(GET case 0 delta)
  list(GET case 1 xs)
  list(GET case 2 n)
  list(GET case 3 seed)
  set(args run --delta ${delta} --xs ${xs} -N ${n} --seed ${seed} --quiet --json)
  step("the default build, ${args}" ${default_bijam} ${args})
  set(a "${step_output}")
  foreach(other x86-64-v3 sse2)
    step("the ${other} build, ${args}" ${WORK}/${other}/bijam ${args})
    set(b "${step_output}")
    foreach(key phi_J1 phi_J2 n_L1 n_S1 P1 force_evaluations)
      string(JSON va ERROR_VARIABLE ea GET "${a}" ${key})
      string(JSON vb ERROR_VARIABLE eb GET "${b}" ${key})
      if(NOT "${va}" STREQUAL "${vb}")
        message(FATAL_ERROR "delta ${delta}, X_S ${xs}, seed ${seed}: ${key} = ${va} (default) but ${vb} (${other})")
      endif()
    endforeach()
  endforeach()
  string(JSON phi1 GET "${a}" phi_J1)
  string(JSON phi2 ERROR_VARIABLE none GET "${a}" phi_J2)
  message(STATUS "delta ${delta}, X_S ${xs}, N ${n}, seed ${seed}: identical (phi_J1 = ${phi1}, phi_J2 = ${phi2})")
endforeach()
