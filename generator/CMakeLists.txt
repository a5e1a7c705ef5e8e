# The generator library (one folder per pipeline stage) and the omnigen program.
add_library(omnigen_core STATIC
  spec/spec.cpp
  symbolic/symbols.cpp
  symbolic/vehicle.cpp
  symbolic/polynomial.cpp
  symbolic/linalg.cpp
  symbolic/ordered_text.cpp
  symbolic/derivative.cpp
  symbolic/numeric_value.cpp
  formalism/quasi_velocity.cpp
  formalism/plane.cpp
  formalism/chaplygin.cpp
  analysis/controllability.cpp
  analysis/numeric_rank.cpp
  analysis/certificate_formulas.cpp
  analysis/certificate.cpp
  emit/expr_dag.cpp
  emit/cse.cpp
  emit/coefficients.cpp
  emit/cpp_printer.cpp
  emit/model_builder.cpp
  emit/parameter_jacobian.cpp
  emit/plane_model.cpp
  emit/drive_torques.cpp
  emit/contact_routines.cpp
  emit/chaplygin_model.cpp
  emit/header.cpp
  generate.cpp
  cache/model_cache.cpp
)
target_include_directories(omnigen_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
# The model table's C definition, one source (runtime/omnigen/model_table.h), as a string for the header printer.
set(OMNIGEN_MODEL_TABLE_H ${PROJECT_SOURCE_DIR}/runtime/omnigen/model_table.h)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${OMNIGEN_MODEL_TABLE_H})
file(READ ${OMNIGEN_MODEL_TABLE_H} OMNIGEN_MODEL_TABLE_TEXT)
configure_file(emit/model_table_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/emit/model_table_text.cpp @ONLY)
target_sources(omnigen_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/emit/model_table_text.cpp)
# omnigen_runtime: the model table and AnyModel the model cache hands out, the unit table (omnigen/units.hpp);
# omnigen_common: process spawning and safe text; dl: the cache loads compiled models.
# A program with OMNIGEN_FULLY_STATIC set (the omnigen program, below) links their archives instead of these shared
# libraries; their headers are in the system's include directory either way.
target_link_libraries(omnigen_core PUBLIC "$<$<NOT:$<BOOL:$<TARGET_PROPERTY:OMNIGEN_FULLY_STATIC>>>:PkgConfig::GINAC;yaml-cpp>"
                      Eigen3::Eigen omnigen_common nlohmann_json::nlohmann_json omnigen_runtime ${CMAKE_DL_LIBS})
target_compile_definitions(omnigen_core PUBLIC OMNIGEN_VERSION="${OMNIGEN_VERSION}")

# heap_pages.cpp puts glibc's heap on huge pages; small_heap.cpp replaces operator new and delete for small blocks
# (both the program only: the library leaves the allocator to whoever links it).
add_executable(omnigen cli/main.cpp cli/show.cpp cli/latex.cpp cli/ring.cpp cli/heap_pages.cpp cli/small_heap.cpp)

# Rewrites generated/ from specs/ (the freshness test says when this is needed).
add_custom_target(regenerate
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/regenerate $<TARGET_FILE:omnigen>
  DEPENDS omnigen WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} VERBATIM)
target_link_libraries(omnigen PRIVATE omnigen_core CLI11::CLI11)
# Start-up: linked to the shared GiNaC, CLN, yaml-cpp and libstdc++ the program spends ~12 ms of CPU before main
# (dynamic loading and relocation); with those linked statically ~6 ms, most of it the kernel's exec and page faults;
# linked fully statically (libc too: no dynamic loader, no relocations) ~4.5 ms, and derive of zeidis2019 13.6 ->
# 12.0 ms (docs/check-performance.md). Debian ships every archive (libginac-dev, libcln-dev, libgmp-dev,
# libyaml-cpp-dev, libc6-dev).
# Off under the sanitizers (their runtimes replace operator new and want the shared libstdc++).
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(omnigen_static_default OFF)
else()
  set(omnigen_static_default ON)
endif()
option(OMNIGEN_STATIC_PROGRAM "link the omnigen program statically (GiNaC, CLN, GMP, yaml-cpp, libstdc++, libc)" ${omnigen_static_default})
if(OMNIGEN_STATIC_PROGRAM)
  find_library(OMNIGEN_GINAC_A NAMES libginac.a)
  find_library(OMNIGEN_CLN_A NAMES libcln.a)
  find_library(OMNIGEN_GMP_A NAMES libgmp.a)
  find_library(OMNIGEN_YAML_A NAMES libyaml-cpp.a)
  find_library(OMNIGEN_LIBC_A NAMES libc.a)
  if(OMNIGEN_GINAC_A AND OMNIGEN_CLN_A AND OMNIGEN_GMP_A AND OMNIGEN_YAML_A AND OMNIGEN_LIBC_A)
    set_target_properties(omnigen PROPERTIES OMNIGEN_FULLY_STATIC ON)
    target_link_libraries(omnigen PRIVATE ${OMNIGEN_GINAC_A} ${OMNIGEN_CLN_A} ${OMNIGEN_GMP_A} ${OMNIGEN_YAML_A})
    target_link_options(omnigen PRIVATE -static)
  else()
    message(STATUS "omnigen: static GiNaC/CLN/GMP/yaml-cpp/libc archives not found; linking the program dynamically")
  endif()
endif()

# ---- sphere (issue 7) ----
target_sources(omnigen_core PRIVATE spec/fields.cpp spec/sphere_spec.cpp)
target_sources(omnigen_core PRIVATE symbolic/sphere_vehicle.cpp formalism/sphere.cpp)
target_sources(omnigen_core PRIVATE emit/sphere_model.cpp)
target_sources(omnigen_core PRIVATE analysis/sphere_certificate.cpp)

# ---- fit: actuators/friction and the inertial-parameter regressor ----
target_sources(omnigen_core PRIVATE symbolic/drive.cpp symbolic/body_friction.cpp formalism/regressor.cpp)
