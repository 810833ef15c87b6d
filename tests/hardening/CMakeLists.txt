# Hostile input and faults (docs/hardening.md): FMU archives that try to escape, libraries of
# the wrong platform.
add_executable(hardening_tests archive_test.cpp platform_test.cpp)
target_link_libraries(hardening_tests PRIVATE mowersim_import PkgConfig::LIBZIP GTest::gtest
  GTest::gmock GTest::gtest_main)
target_compile_definitions(hardening_tests PRIVATE MOWERSIM_FMU_DIR="${MOWERSIM_FMU_DIR}")
foreach(n ${MOWERSIM_FMU_NAMES})
  add_dependencies(hardening_tests ${n}_fmu)
endforeach()
gtest_discover_tests(hardening_tests DISCOVERY_TIMEOUT 60)
