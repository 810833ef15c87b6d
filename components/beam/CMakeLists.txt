# 3D Timoshenko beam: section, element and mesh builder (physics only, no FMI).
add_library(mowersim_beam STATIC
  section.cpp
  element.cpp
  builder.cpp
  beam_model.cpp
)
target_link_libraries(mowersim_beam PUBLIC Eigen3::Eigen mowersim_core)
# Repository root, so that "components/beam/section.hpp" resolves for every consumer.
target_include_directories(mowersim_beam PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_compile_features(mowersim_beam PUBLIC cxx_std_20)

# Benchmark bench/beam_bench.cpp: plain std::chrono timing like bench/plate_bench.cpp, no
# benchmark library; Spectra is header-only (/usr/include/Spectra). Not built from here; to be
# wired from bench/ by the top level, for example:
#
#   add_executable(beam_bench ${PROJECT_SOURCE_DIR}/bench/beam_bench.cpp)
#   target_link_libraries(beam_bench PRIVATE mowersim_beam)
