include(Catch)

# One executable per test file, so a file being worked on never stops the
# others from building; Catch's main is compiled once.
add_library(bijam_catch_main OBJECT main.cpp)
target_link_libraries(bijam_catch_main PUBLIC Catch2::Catch2)

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${test_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} $<TARGET_OBJECTS:bijam_catch_main>)
  target_link_libraries(${name} PRIVATE bijam_app bijam_sweeps bijam_compare bijam_diagram
                                        bijam_scaling Catch2::Catch2)
  target_compile_definitions(${name} PRIVATE BIJAM_EXECUTABLE="$<TARGET_FILE:bijam>"
                                             BIJAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(name MATCHES "_cli$")
    add_dependencies(${name} bijam)
  endif()
  # Tests tagged [validation] are long physics runs: they carry the ctest label
  # "validation" and are left out of the default run (ctest -LE validation).
  # A test of threads inside a run wants the CPUs to itself: beside another test its threads
  # wait on each other's time slices, and a second of work takes minutes.
  set(serial_property "")
  if(name MATCHES "threads")
    set(serial_property PROPERTIES RUN_SERIAL TRUE)
  endif()
  catch_discover_tests(${name} TEST_SPEC "~[validation]" TEST_PREFIX "${name}: "
                       ${serial_property})
  file(READ ${src} text)
  string(FIND "${text}" "[validation]" has_validation)
  if(has_validation GREATER -1)
    catch_discover_tests(${name} TEST_SPEC "[validation]" TEST_PREFIX "${name}: "
                         PROPERTIES LABELS validation)
  endif()
endforeach()

# Another project builds against the installed package (find_package(bijam)).
# A consumer of a sanitized build links the sanitizer runtime too, so it gets the same flags.
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 "-DCONSUMER_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer_work -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check.cmake)

# The Python package's tests (python/tests), run by Debian's interpreter with the built bijam;
# exit 77 = skipped, with the reason (a missing python3-* package).
function(bijam_python_test name script)
  add_test(NAME ${name} COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/python/tests/${script})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "BIJAM_EXECUTABLE=$<TARGET_FILE:bijam>"
                                          SKIP_RETURN_CODE 77)
endfunction()
bijam_python_test(python_reader test_reader.py)   # the reader of run and sweep files
bijam_python_test(python_ase_xyz test_ase_xyz.py) # extended XYZ as ASE reads it (python3-ase)
# Installed with Debian's pip and setuptools into a temporary folder and used from there
# (fails, naming the apt packages, without python3-pip, python3-setuptools, python3-wheel).
bijam_python_test(python_install test_install.py)
bijam_python_test(python_studies test_studies.py) # converge, scaling and equivalence loaders
bijam_python_test(python_api test_api.py)         # the public API's exports and docstrings
# The README's Python snippet, its n_L and n_S lines unbroken (needs python3-matplotlib).
bijam_python_test(python_readme_snippet test_readme_snippet.py)

# The default build against one for another instruction set (builds bijam again).
add_test(NAME reproducible_across_instruction_sets
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DDEFAULT_BIJAM=$<TARGET_FILE:bijam>
                 "-DTHIS_ARCH=${BIJAM_ARCH}" -DTHIS_FP_CONTRACT=${BIJAM_FP_CONTRACT}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/reproducible -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/reproducible_build/check.cmake)
set_tests_properties(reproducible_across_instruction_sets PROPERTIES LABELS validation)
