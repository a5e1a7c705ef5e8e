# A project with a robot of its own, as a user builds it: find the installed package and link the generator
# (omnigen::core: generate, the model cache) and identification (omnigen::fit); the model is derived at run time.
cmake_minimum_required(VERSION 3.20)
project(omnigen_fit_robot_example LANGUAGES CXX)

find_package(omnigen CONFIG REQUIRED)

add_executable(fit_robot fit_robot.cpp)
target_compile_features(fit_robot PRIVATE cxx_std_17)
target_compile_options(fit_robot PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(fit_robot PRIVATE omnigen::core omnigen::fit)
