add_executable(plate_tests
  shell_test.cpp
  plate_fe_test.cpp
  mesh_test.cpp
  craig_bampton_test.cpp
  resource_test.cpp
)
target_link_libraries(plate_tests PRIVATE mowersim_plate GTest::gtest GTest::gtest_main)
gtest_discover_tests(plate_tests DISCOVERY_TIMEOUT 60)

# The reduce tool: bad input gives a one-line error and a non-zero exit.
add_test(NAME plate_reduce_cli_refuses_bad_number COMMAND mowersim_reduce --out x --nx abc)
set_tests_properties(plate_reduce_cli_refuses_bad_number PROPERTIES WILL_FAIL TRUE)
add_test(NAME plate_reduce_cli_names_the_bad_option
  COMMAND sh -c "$<TARGET_FILE:mowersim_reduce> --out x --nx abc 2>&1; test $? -eq 2")
set_tests_properties(plate_reduce_cli_names_the_bad_option PROPERTIES
  PASS_REGULAR_EXPRESSION "^mowersim_reduce: error: option --nx expects an integer, got 'abc'\n$")
