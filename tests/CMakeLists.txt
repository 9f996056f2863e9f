include(Catch)

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bijam_tests ${test_sources})
target_link_libraries(bijam_tests PRIVATE bijam_sweeps bijam_compare Catch2::Catch2)
target_compile_definitions(bijam_tests PRIVATE BIJAM_EXECUTABLE="$<TARGET_FILE:bijam>")
add_dependencies(bijam_tests bijam)

# Tests tagged [validation] are long physics runs: they carry the ctest label
# "validation" and are left out of the default run (ctest -LE validation).
catch_discover_tests(bijam_tests TEST_SPEC "~[validation]" TEST_PREFIX "unit: ")
catch_discover_tests(bijam_tests TEST_SPEC "[validation]" TEST_PREFIX "validation: "
                     PROPERTIES LABELS validation)
