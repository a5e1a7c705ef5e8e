cmake_minimum_required(VERSION 3.20)
project(omnigen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac cln)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)  # the JSON the programs print (docs/security.md)
find_package(CLI11 2.1 REQUIRED)         # the programs' command lines (header-only; docs/cli.md)

add_compile_options(-Wall -Wextra -Wpedantic)

# The generator version goes into every generated header: bump it when output changes.
set(OMNIGEN_VERSION ${PROJECT_VERSION})

add_subdirectory(common)
add_subdirectory(generator)
add_subdirectory(runtime)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# cmake --install: programs, runtime headers, the CMake package (cmake/).
include(cmake/install.cmake)
