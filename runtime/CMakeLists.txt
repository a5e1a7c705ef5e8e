# Header-first runtime on Eigen (runtime/omnigen/), and the omnisim program (runtime/cli/).
add_library(omnigen_runtime INTERFACE)
target_include_directories(omnigen_runtime INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(omnigen_runtime INTERFACE Eigen3::Eigen)

add_executable(omnisim cli/omnisim.cpp cli/bundled_models.cpp)
target_include_directories(omnisim PRIVATE ${PROJECT_SOURCE_DIR}/generated)
target_link_libraries(omnisim PRIVATE omnigen_runtime)
target_compile_definitions(omnisim PRIVATE OMNIGEN_VERSION="${OMNIGEN_VERSION}")
