add_executable(plate_tests
  shell_test.cpp
  plate_fe_test.cpp
)
target_link_libraries(plate_tests PRIVATE mowersim_plate GTest::gtest GTest::gtest_main)
gtest_discover_tests(plate_tests DISCOVERY_TIMEOUT 60)
