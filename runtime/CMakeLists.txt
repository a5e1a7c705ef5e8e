# Header-first runtime on Eigen.
add_library(omnigen_runtime INTERFACE)
target_include_directories(omnigen_runtime INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(omnigen_runtime INTERFACE Eigen3::Eigen)
