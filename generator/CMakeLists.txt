# The generator library (one folder per pipeline stage) and the omnigen program.
add_library(omnigen_core STATIC
  spec/error.cpp
  spec/spec.cpp
  symbolic/symbols.cpp
  symbolic/vehicle.cpp
  symbolic/polynomial.cpp
  symbolic/linalg.cpp
  formalism/quasi_velocity.cpp
  formalism/plane.cpp
  formalism/chaplygin.cpp
  analysis/controllability.cpp
  analysis/certificate.cpp
  emit/expr_dag.cpp
  emit/cse.cpp
  emit/cpp_printer.cpp
  emit/model_builder.cpp
  emit/plane_model.cpp
  emit/contact_routines.cpp
  emit/chaplygin_model.cpp
  emit/header.cpp
)
target_include_directories(omnigen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(omnigen_core PUBLIC PkgConfig::GINAC yaml-cpp fmt::fmt Eigen3::Eigen omnigen_common nlohmann_json::nlohmann_json)
target_compile_definitions(omnigen_core PUBLIC OMNIGEN_VERSION="${OMNIGEN_VERSION}")

add_executable(omnigen cli/main.cpp cli/show.cpp cli/ring.cpp)

# Rewrites generated/ from specs/ (the freshness test says when this is needed).
add_custom_target(regenerate
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/regenerate $<TARGET_FILE:omnigen>
  DEPENDS omnigen WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} VERBATIM)
target_link_libraries(omnigen PRIVATE omnigen_core)
target_include_directories(omnigen PRIVATE ${PROJECT_SOURCE_DIR}/runtime)

# ---- sphere (issue 7) ----
target_sources(omnigen_core PRIVATE spec/fields.cpp spec/sphere_spec.cpp)
target_sources(omnigen_core PRIVATE symbolic/sphere_vehicle.cpp formalism/sphere.cpp)
target_sources(omnigen_core PRIVATE emit/sphere_model.cpp)
target_sources(omnigen_core PRIVATE analysis/sphere_certificate.cpp)

# ---- fit: actuators/friction and the inertial-parameter regressor ----
target_sources(omnigen_core PRIVATE symbolic/drive.cpp formalism/regressor.cpp)
