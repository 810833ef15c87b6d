add_library(mowersim_shaker STATIC signal.cpp shaker.cpp)
target_link_libraries(mowersim_shaker PUBLIC mowersim_core)
