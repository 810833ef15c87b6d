# Plate component: MITC4 shell FE model and Craig-Bampton reduction (docs/plate.md).

# Resource reader/writer: Matrix Market + JSON, validation. Eigen and nlohmann_json only, so
# that the FMU can link it (Debian's SuiteSparse static libraries are not PIC).
add_library(mowersim_plate_resource STATIC
  matrix_market.cpp
  resource.cpp
)
target_link_libraries(mowersim_plate_resource PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)

# The reduced plate as an FMU component (links only the resource reader).
add_library(mowersim_cb_plate STATIC cb_plate_model.cpp)
target_link_libraries(mowersim_cb_plate PUBLIC mowersim_plate_resource mowersim_core)

# The default resource of the CraigBamptonPlate FMU: the MTR 122 plate, made at build time.
set(MOWERSIM_PLATE_RESOURCE ${CMAKE_BINARY_DIR}/resources/CraigBamptonPlate CACHE INTERNAL "")

# FE model and reduction: build-time tool and tests only (CHOLMOD, Spectra).
find_library(CHOLMOD_LIB cholmod REQUIRED)
find_path(SPECTRA_INCLUDE_DIR Spectra/SymGEigsShiftSolver.h REQUIRED)
add_library(mowersim_plate STATIC
  shell.cpp
  mesh.cpp
  assembly.cpp
  modes.cpp
  craig_bampton.cpp
  plate_model.cpp
)
target_include_directories(mowersim_plate PUBLIC /usr/include/suitesparse ${SPECTRA_INCLUDE_DIR})
target_link_libraries(mowersim_plate PUBLIC mowersim_plate_resource Eigen3::Eigen
  nlohmann_json::nlohmann_json ${CHOLMOD_LIB})

add_executable(mowersim_reduce reduce_main.cpp)
target_link_libraries(mowersim_reduce PRIVATE mowersim_plate)
add_custom_command(
  OUTPUT ${MOWERSIM_PLATE_RESOURCE}/metadata.json ${MOWERSIM_PLATE_RESOURCE}/M.mtx ${MOWERSIM_PLATE_RESOURCE}/K.mtx
  COMMAND mowersim_reduce --out ${MOWERSIM_PLATE_RESOURCE}
  DEPENDS mowersim_reduce
  COMMENT "Reducing the MTR 122 central plate (Craig-Bampton)")
add_custom_target(cb_plate_resource DEPENDS ${MOWERSIM_PLATE_RESOURCE}/metadata.json)

# Timing of the reduction (plain std::chrono; results in docs/plate.md).
add_executable(plate_bench ${CMAKE_CURRENT_SOURCE_DIR}/../../bench/plate_bench.cpp)
target_link_libraries(plate_bench PRIVATE mowersim_plate)
