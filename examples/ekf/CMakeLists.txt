# A project that uses omnigen as a user would: find the installed package, derive a model from its own spec at
# build time, and compile an estimator against the generated header.
cmake_minimum_required(VERSION 3.20)
project(omnigen_ekf_example LANGUAGES CXX)

find_package(omnigen CONFIG REQUIRED)

# cart.hpp (namespace omnigen::models::cart), re-derived whenever cart.yaml or omnigen changes; the wheel mass
# and diametral inertia are folded into numbers (they stay exact in the derivation).
omnigen_add_model(cart_model SPEC cart.yaml FOLD mw Jd)

add_executable(ekf ekf.cpp)
target_compile_features(ekf PRIVATE cxx_std_17)
target_compile_options(ekf PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(ekf PRIVATE cart_model omnigen::runtime)
