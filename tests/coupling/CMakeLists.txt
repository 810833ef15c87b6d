add_executable(coupling_tests
  mock_models.cpp
  assembly_test.cpp
  mock_algorithms_test.cpp
  rigid_body_on_tires_test.cpp
  flexible_case_test.cpp
  plate_case_test.cpp
  statics_test.cpp
  modal_test.cpp
  jacobian_groups_test.cpp
  jacobian_reuse_test.cpp
  macro_step_test.cpp
)
target_link_libraries(coupling_tests PRIVATE mowersim_coupling mowersim_cb_plate mowersim_system GTest::gtest GTest::gtest_main)
target_compile_definitions(coupling_tests PRIVATE MOWERSIM_FMU_DIR="${MOWERSIM_FMU_DIR}"
  MOWERSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(n ${MOWERSIM_FMU_NAMES})
  add_dependencies(coupling_tests ${n}_fmu)
endforeach()
gtest_discover_tests(coupling_tests DISCOVERY_TIMEOUT 60)
