# Beam component tests: one executable, every claim checked against an independent reference.
add_executable(beam_tests
  section_test.cpp
  element_test.cpp
  builder_test.cpp
  modal_test.cpp
  mass_form_test.cpp
  beam_model_test.cpp
  timoshenko_exact.cpp
)
target_link_libraries(beam_tests PRIVATE mowersim_beam GTest::gmock GTest::gtest_main)
gtest_discover_tests(beam_tests)
