# System structure: SSP 1.0 .ssd/.ssv reader with mowersim's mechanics annotation, validated
# against the FMUs' model descriptions (docs/ssd.md).
add_library(mowersim_system STATIC ssd_reader.cpp)
target_include_directories(mowersim_system PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mowersim_system PUBLIC mowersim_import Eigen3::Eigen pugixml::pugixml)
