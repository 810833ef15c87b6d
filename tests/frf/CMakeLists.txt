# FRF foundations (docs/frf.md): the shaker's signal, UFF dataset 58, the analytic FRF.
add_executable(frf_tests shaker_signal_test.cpp uff58_test.cpp analytic_frf_test.cpp h1_test.cpp)
target_link_libraries(frf_tests PRIVATE mowersim_shaker mowersim_frf GTest::gtest GTest::gmock
  GTest::gtest_main)
gtest_discover_tests(frf_tests DISCOVERY_TIMEOUT 60)
