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
mowersim_numeric_kernel(shell.cpp mesh.cpp assembly.cpp modes.cpp craig_bampton.cpp)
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

# Variants for the MTR 122 vehicle (vehicles/mtr122, docs/vehicle.md): "NAME|mowersim_reduce
# arguments separated by commas"; each resource is made in build/resources/NAME and packed into build/fmus/NAME.fmu
# (fmus/CMakeLists.txt). 3 mm plate lying on the rails' top face (mid-surface 1.5 mm above
# it), with the default 30 fixed-interface modes and with 60 (the vehicle's plate-mode
# convergence).
# The 60-mode plate serves only the vehicle's plate-mode convergence test (Release component
# tests): the sanitizer stage does not build it (its reduction costs minutes under ASan).
set(MOWERSIM_PLATE_VARIANTS "CraigBamptonPlate3mm|--thickness,0.003,--z,0.3515")
if(MOWERSIM_COMPONENT_TESTS)
  list(APPEND MOWERSIM_PLATE_VARIANTS "CraigBamptonPlate3mm60|--thickness,0.003,--z,0.3515,--modes,60")
endif()
set(MOWERSIM_PLATE_VARIANTS "${MOWERSIM_PLATE_VARIANTS}" CACHE INTERNAL "")
foreach(variant ${MOWERSIM_PLATE_VARIANTS})
  string(REPLACE "|" ";" parts "${variant}")
  list(GET parts 0 name)
  list(GET parts 1 arguments)
  string(REPLACE "," ";" arguments "${arguments}")
  set(dir ${CMAKE_BINARY_DIR}/resources/${name})
  add_custom_command(
    OUTPUT ${dir}/metadata.json ${dir}/M.mtx ${dir}/K.mtx
    COMMAND mowersim_reduce --out ${dir} ${arguments}
    DEPENDS mowersim_reduce
    COMMENT "Reducing the MTR 122 central plate (${name})")
  add_custom_target(${name}_resource DEPENDS ${dir}/metadata.json)
endforeach()

# Timing of the reduction (plain std::chrono; results in docs/plate.md).
add_executable(plate_bench EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/../../bench/plate_bench.cpp)
target_link_libraries(plate_bench PRIVATE mowersim_plate)
