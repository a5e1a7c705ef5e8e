# Small pieces both programs use: starting a program without a shell (process), text from outside on its way to a
# terminal or a generated file (safe_text; docs/security.md), and outputs written whole or not at all
# (omnigen/atomic_file.hpp).
add_library(omnigen_common STATIC process.cpp safe_text.cpp atomic_file.cpp)
target_include_directories(omnigen_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
set_target_properties(omnigen_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
