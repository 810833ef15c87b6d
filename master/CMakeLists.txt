find_package(CLI11 REQUIRED)

add_library(mowersim_import STATIC
  import/temp_dir.cpp import/archive.cpp import/model_description.cpp import/fmu.cpp)
target_link_libraries(mowersim_import PUBLIC pugixml::pugixml PkgConfig::LIBZIP ${CMAKE_DL_LIBS})

add_library(mowersim_analysis STATIC analysis/free_decay.cpp analysis/modal_id.cpp io/atomic_file.cpp)
target_link_libraries(mowersim_analysis PUBLIC Eigen3::Eigen)
target_include_directories(mowersim_analysis PUBLIC ${PROJECT_SOURCE_DIR})

# The commands as a library (tests drive them without a process), the executable is main.cpp.
add_library(mowersim_cli STATIC cli/command_line.cpp cli/checks.cpp cli/demo.cpp cli/commands.cpp
  cli/info.cpp cli/modes_command.cpp)
target_link_libraries(mowersim_cli PUBLIC mowersim_import mowersim_analysis mowersim_system mowersim_coupling CLI11::CLI11)
add_executable(mowersim cli/main.cpp)
target_link_libraries(mowersim PRIVATE mowersim_cli mowersim_frf_cli)
# The CLI finds the FMUs next to itself (build/bin/../fmus); it needs them built.
foreach(n ${MOWERSIM_FMU_NAMES})
  add_dependencies(mowersim ${n}_fmu)
endforeach()

add_subdirectory(system)
add_subdirectory(coupling)

# FRF foundations (docs/frf.md): UFF dataset 58 files and the analytic FRF of the descriptor.
add_library(mowersim_frf STATIC io/uff58.cpp analysis/frf.cpp analysis/h1.cpp)
target_link_libraries(mowersim_frf PUBLIC mowersim_analysis mowersim_coupling)

# The `frf` command (master/cli/frf_command.hpp): registered by main.cpp through
# add_frf_command; built as a library so its tests need no main.
add_library(mowersim_frf_cli STATIC cli/frf_command.cpp)
target_link_libraries(mowersim_frf_cli PUBLIC mowersim_frf mowersim_system mowersim_cli CLI11::CLI11)
