# Timing programs: wall time and peak memory, reported in docs/. Not tests, and not part of
# `all` (the test command does not build them: CI time, docs/decisions.md); build them with
# `cmake --build build --target benches` (or one by its name).
add_executable(beam_bench EXCLUDE_FROM_ALL beam_bench.cpp)
target_link_libraries(beam_bench PRIVATE mowersim_beam)
target_include_directories(beam_bench PRIVATE ${SPECTRA_INCLUDE_DIR})

# The built FMUs through the importer (docs/benchmarks.md).
add_executable(fmu_bench EXCLUDE_FROM_ALL fmu_bench.cpp)
target_link_libraries(fmu_bench PRIVATE mowersim_import mowersim_beam Eigen3::Eigen)
target_include_directories(fmu_bench PRIVATE ${SPECTRA_INCLUDE_DIR})
target_compile_definitions(fmu_bench PRIVATE MOWERSIM_FMU_DIR="${MOWERSIM_FMU_DIR}")
add_dependencies(fmu_bench TimoshenkoBeam_fmu CraigBamptonPlate_fmu)

# The analytic FRF on a system (docs/frf.md).
add_executable(frf_bench EXCLUDE_FROM_ALL frf_bench.cpp)
target_link_libraries(frf_bench PRIVATE mowersim_frf mowersim_diagnosis mowersim_system)
foreach(n ${MOWERSIM_FMU_NAMES})
  add_dependencies(frf_bench ${n}_fmu)
endforeach()

# Modal identification from FRFs (docs/modal_id.md).
add_executable(modal_id_bench EXCLUDE_FROM_ALL modal_id_bench.cpp)
target_link_libraries(modal_id_bench PRIVATE mowersim_analysis)

# Opening a report page in headless Chromium (docs/report.md), with the browser test's harness.
find_package(PNG REQUIRED)
add_executable(report_open_bench EXCLUDE_FROM_ALL report_open_bench.cpp ${PROJECT_SOURCE_DIR}/tests/report/chromium.cpp)
target_link_libraries(report_open_bench PRIVATE nlohmann_json::nlohmann_json PNG::PNG)
target_include_directories(report_open_bench PRIVATE ${PROJECT_SOURCE_DIR})

add_custom_target(benches DEPENDS beam_bench fmu_bench frf_bench modal_id_bench report_open_bench
  coupling_bench plate_bench)
