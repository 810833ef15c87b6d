add_library(mowersim_tire STATIC tire.cpp)
target_link_libraries(mowersim_tire PUBLIC mowersim_core)
