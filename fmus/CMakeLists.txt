# The generic FMI 2.0 layer and the rule that turns a component into <Name>.fmu.
# ziptool (Debian package ziptool, scripts/install-deps) stores each FMU's library uncompressed.
find_program(MOWERSIM_ZIPTOOL ziptool REQUIRED)
add_library(mowersim_fmi_description STATIC adapter/model_description.cpp)
target_link_libraries(mowersim_fmi_description PUBLIC mowersim_core)

add_library(mowersim_fmi_runtime STATIC adapter/instance.cpp adapter/cvode_stepper.cpp)
# SUNDIALS linked statically by file: Debian's imported static targets pull in the shared
# libsundials_sunmatrixdense through their interface, which an FMU must not need.
set(sundials_static "")
foreach(lib cvode sunlinsoldense sunmatrixdense nvecserial generic)
  find_library(SUNDIALS_${lib}_STATIC NAMES libsundials_${lib}.a REQUIRED)
  list(APPEND sundials_static ${SUNDIALS_${lib}_STATIC})
endforeach()
target_link_libraries(mowersim_fmi_runtime PUBLIC mowersim_core ${sundials_static})

# What every FMU shares, compiled once: the exported fmi2* functions and the describe tool's
# main (neither depends on an FMU's definitions; the binding is what differs).
add_library(mowersim_fmi_export OBJECT adapter/fmi2_export.cpp)
target_link_libraries(mowersim_fmi_export PRIVATE mowersim_fmi_runtime)
add_library(mowersim_fmi_describe_main OBJECT adapter/describe_main.cpp)
target_link_libraries(mowersim_fmi_describe_main PRIVATE mowersim_fmi_description)

set(MOWERSIM_FMU_NAMES "" CACHE INTERNAL "")
set(MOWERSIM_DESCRIBED_FMUS "" CACHE INTERNAL "")

# mowersim_add_fmu(<Name> BINDING <file> LIBS <libs> [RESOURCES_DIR <dir> RESOURCES_DEPENDS <t>])
# Builds <Name>_describe (writes modelDescription.xml and the GUID source), the shared object
# <Name>.so exporting only fmi2* symbols, and packs build/fmus/<Name>.fmu.
function(mowersim_add_fmu NAME)
  cmake_parse_arguments(ARG "NO_DESCRIPTION_CHECK" "BINDING;RESOURCES_DIR" "LIBS;RESOURCES_DEPENDS;DEFINITIONS" ${ARGN})
  set(stage ${MOWERSIM_FMU_DIR}/${NAME})
  set(guid_cpp ${CMAKE_CURRENT_BINARY_DIR}/${NAME}_guid.cpp)

  # The binding, compiled once (position-independent) for the describe tool and the FMU.
  add_library(${NAME}_binding OBJECT ${ARG_BINDING})
  target_link_libraries(${NAME}_binding PRIVATE mowersim_fmi_description ${ARG_LIBS})
  target_compile_definitions(${NAME}_binding PRIVATE ${ARG_DEFINITIONS})
  add_executable(${NAME}_describe $<TARGET_OBJECTS:mowersim_fmi_describe_main> $<TARGET_OBJECTS:${NAME}_binding>)
  target_link_libraries(${NAME}_describe PRIVATE mowersim_fmi_description ${ARG_LIBS})
  set_target_properties(${NAME}_describe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
  add_custom_command(
    OUTPUT ${stage}/modelDescription.xml ${guid_cpp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}
    COMMAND ${NAME}_describe ${stage}/modelDescription.xml ${guid_cpp} ${ARG_RESOURCES_DIR}
    DEPENDS ${NAME}_describe ${ARG_RESOURCES_DEPENDS}
    COMMENT "Describing FMU ${NAME}")

  add_library(${NAME} SHARED $<TARGET_OBJECTS:mowersim_fmi_export> $<TARGET_OBJECTS:${NAME}_binding> ${guid_cpp})
  target_link_libraries(${NAME} PRIVATE mowersim_fmi_runtime ${ARG_LIBS})
  target_compile_definitions(${NAME} PRIVATE ${ARG_DEFINITIONS})
  set_target_properties(${NAME} PROPERTIES PREFIX "" OUTPUT_NAME ${NAME}
    LIBRARY_OUTPUT_DIRECTORY ${stage}/binaries/linux64
    LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fmi2.map
    BUILD_RPATH "$ORIGIN")
  target_link_options(${NAME} PRIVATE
    -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/fmi2.map -Wl,--exclude-libs,ALL)
  if(NOT MOWERSIM_SANITIZE)
    target_link_options(${NAME} PRIVATE -Wl,--no-undefined)
  endif()

  set(contents modelDescription.xml binaries)
  set(copy_resources "")
  if(ARG_RESOURCES_DIR)
    list(APPEND contents resources)
    set(copy_resources COMMAND ${CMAKE_COMMAND} -E copy_directory ${ARG_RESOURCES_DIR} ${stage}/resources)
  endif()
  add_custom_command(
    OUTPUT ${MOWERSIM_FMU_DIR}/${NAME}.fmu
    ${copy_resources}
    COMMAND ${CMAKE_COMMAND} -E rm -f ${MOWERSIM_FMU_DIR}/${NAME}.fmu.tmp
    COMMAND ${CMAKE_COMMAND} -E chdir ${stage} ${CMAKE_COMMAND} -E tar cf ../${NAME}.fmu.tmp --format=zip ${contents}
    COMMAND ${CMAKE_COMMAND} -DZIPTOOL=${MOWERSIM_ZIPTOOL} -DARCHIVE=${MOWERSIM_FMU_DIR}/${NAME}.fmu.tmp
      -DENTRY=binaries/linux64/${NAME}.so -P ${CMAKE_CURRENT_SOURCE_DIR}/store_binary.cmake
    COMMAND ${CMAKE_COMMAND} -E rename ${MOWERSIM_FMU_DIR}/${NAME}.fmu.tmp ${MOWERSIM_FMU_DIR}/${NAME}.fmu
    DEPENDS ${NAME} ${stage}/modelDescription.xml ${ARG_RESOURCES_DEPENDS}
      ${CMAKE_CURRENT_SOURCE_DIR}/store_binary.cmake
    COMMENT "Packing ${NAME}.fmu")
  add_custom_target(${NAME}_fmu ALL DEPENDS ${MOWERSIM_FMU_DIR}/${NAME}.fmu)

  # One source of truth: the committed modelDescriptions/<Name>.xml must equal the generated one.
  if(NOT ARG_NO_DESCRIPTION_CHECK)
    add_test(NAME ModelDescription.${NAME}MatchesVariableTable
      COMMAND ${CMAKE_COMMAND} -E compare_files
        ${PROJECT_SOURCE_DIR}/modelDescriptions/${NAME}.xml ${stage}/modelDescription.xml)
    set(MOWERSIM_DESCRIBED_FMUS ${MOWERSIM_DESCRIBED_FMUS} ${NAME} CACHE INTERNAL "")
  endif()
  set(MOWERSIM_FMU_NAMES ${MOWERSIM_FMU_NAMES} ${NAME} CACHE INTERNAL "")
endfunction()

mowersim_add_fmu(Tire BINDING bindings/tire.cpp LIBS mowersim_tire)
mowersim_add_fmu(RigidBody BINDING bindings/rigid_body.cpp LIBS mowersim_rigid_body)
mowersim_add_fmu(Shaker BINDING bindings/shaker.cpp LIBS mowersim_shaker)
mowersim_add_fmu(TimoshenkoBeam BINDING bindings/timoshenko_beam.cpp LIBS mowersim_beam)
mowersim_add_fmu(CraigBamptonPlate BINDING bindings/craig_bampton_plate.cpp LIBS mowersim_cb_plate
  RESOURCES_DIR ${MOWERSIM_PLATE_RESOURCE} RESOURCES_DEPENDS cb_plate_resource
    ${MOWERSIM_PLATE_RESOURCE}/metadata.json)

# Plate FMUs with other resources (MOWERSIM_PLATE_VARIANTS, components/plate/CMakeLists.txt).
foreach(variant ${MOWERSIM_PLATE_VARIANTS})
  string(REPLACE "|" ";" parts "${variant}")
  list(GET parts 0 name)
  set(dir ${CMAKE_BINARY_DIR}/resources/${name})
  mowersim_add_fmu(${name} BINDING bindings/craig_bampton_plate.cpp LIBS mowersim_cb_plate
    DEFINITIONS MOWERSIM_PLATE_IDENTIFIER="${name}"
    RESOURCES_DIR ${dir} RESOURCES_DEPENDS ${name}_resource ${dir}/metadata.json
    NO_DESCRIPTION_CHECK)
endforeach()
# The 48-element beam with the lumped mass and its sparse Jacobian pattern (docs/beam.md).
mowersim_add_fmu(TimoshenkoBeamLumped BINDING bindings/timoshenko_beam.cpp LIBS mowersim_beam
  DEFINITIONS MOWERSIM_BEAM_SPARSE=1 MOWERSIM_BEAM_IDENTIFIER="TimoshenkoBeamLumped")

# Beam FMUs with other element counts: -DMOWERSIM_EXTRA_BEAM_ELEMENTS="6;24" builds
# build/fmus/TimoshenkoBeam6.fmu and TimoshenkoBeam24.fmu (docs/fmus.md).
set(MOWERSIM_EXTRA_BEAM_ELEMENTS "" CACHE STRING "Element counts of extra TimoshenkoBeam FMUs")
foreach(n ${MOWERSIM_EXTRA_BEAM_ELEMENTS})
  mowersim_add_fmu(TimoshenkoBeam${n} BINDING bindings/timoshenko_beam.cpp LIBS mowersim_beam
    DEFINITIONS MOWERSIM_BEAM_ELEMENTS=${n} MOWERSIM_BEAM_IDENTIFIER="TimoshenkoBeam${n}"
    NO_DESCRIPTION_CHECK)
endforeach()
# The same with the lumped mass and its sparse pattern, as the MTR 122 uses it:
# -DMOWERSIM_EXTRA_LUMPED_BEAM_ELEMENTS="96;192;480" builds TimoshenkoBeamLumped96.fmu and so on
# (the vehicle's convergence variants, vehicles/mtr122/mtr122_eN.ssd, and bench/modes_bench.sh).
foreach(n ${MOWERSIM_EXTRA_LUMPED_BEAM_ELEMENTS})
  mowersim_add_fmu(TimoshenkoBeamLumped${n} BINDING bindings/timoshenko_beam.cpp LIBS mowersim_beam
    DEFINITIONS MOWERSIM_BEAM_ELEMENTS=${n} MOWERSIM_BEAM_SPARSE=1
                MOWERSIM_BEAM_IDENTIFIER="TimoshenkoBeamLumped${n}"
    NO_DESCRIPTION_CHECK)
endforeach()

# cmake --build build --target update_model_descriptions: copy the generated descriptions
# into modelDescriptions/ (after a deliberate change of a variable table).
set(copies "")
foreach(n ${MOWERSIM_DESCRIBED_FMUS})
  list(APPEND copies COMMAND ${CMAKE_COMMAND} -E copy ${MOWERSIM_FMU_DIR}/${n}/modelDescription.xml
       ${PROJECT_SOURCE_DIR}/modelDescriptions/${n}.xml)
endforeach()
add_custom_target(update_model_descriptions ${copies} VERBATIM)
foreach(n ${MOWERSIM_DESCRIBED_FMUS})
  add_dependencies(update_model_descriptions ${n}_fmu)
endforeach()
