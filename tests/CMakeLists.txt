add_subdirectory(core)
add_subdirectory(fmus)
add_subdirectory(beam)
add_subdirectory(plate)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/system/CMakeLists.txt)  # while issue 5 lands
  add_subdirectory(system)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/coupling/CMakeLists.txt)  # while issue 5 lands
  add_subdirectory(coupling)
endif()
