# Timing programs: wall time and peak memory, reported in docs/. Not tests.
add_executable(beam_bench beam_bench.cpp)
target_link_libraries(beam_bench PRIVATE mowersim_beam)
target_include_directories(beam_bench PRIVATE ${SPECTRA_INCLUDE_DIR})
