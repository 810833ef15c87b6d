add_subdirectory(core)
add_subdirectory(fmus)
add_subdirectory(beam)
add_subdirectory(plate)
