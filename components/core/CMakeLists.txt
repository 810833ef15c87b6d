add_library(mowersim_core STATIC variables.cpp linear_structure.cpp)
target_link_libraries(mowersim_core PUBLIC Eigen3::Eigen)
mowersim_numeric_kernel(linear_structure.cpp)
