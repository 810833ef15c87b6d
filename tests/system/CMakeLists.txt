add_executable(system_tests ssd_reader_test.cpp)
target_link_libraries(system_tests PRIVATE mowersim_system GTest::gtest_main GTest::gmock)
target_compile_definitions(system_tests PRIVATE MOWERSIM_FMU_DIR="${MOWERSIM_FMU_DIR}"
  MOWERSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The tests validate the example systems against the built FMUs.
foreach(n ${MOWERSIM_FMU_NAMES})
  add_dependencies(system_tests ${n}_fmu)
endforeach()
gtest_discover_tests(system_tests DISCOVERY_TIMEOUT 60)
