# Header-first runtime on Eigen (runtime/omnigen/), and the omnisim program (runtime/cli/).
add_library(omnigen_runtime INTERFACE)
target_include_directories(omnigen_runtime INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(omnigen_runtime INTERFACE Eigen3::Eigen)
# The runtime headers and the generated headers are C++17 (tests/runtime/consumer_std.sh builds a consumer as C++17
# and as C++20); a consumer gets at least C++17 from the target.
target_compile_features(omnigen_runtime INTERFACE cxx_std_17)

# omnisim compiles in every bundled spec: the committed quasi-velocity headers (generated/), and the Chaplygin and
# pseudo-inverse headers derived here at build time.
set(OMNISIM_SPECS borisov2015_mecanum hex6 kiwi3 omni4_x zeidis2019)
set(OMNISIM_MODEL_DIR ${CMAKE_CURRENT_BINARY_DIR}/models)
set(OMNISIM_MODEL_HEADERS)
foreach(spec ${OMNISIM_SPECS})
  foreach(formalism chaplygin pseudoinverse)
    set(header ${OMNISIM_MODEL_DIR}/${spec}_${formalism}.hpp)
    add_custom_command(OUTPUT ${header}
      COMMAND omnigen derive ${PROJECT_SOURCE_DIR}/specs/${spec}.yaml -o ${OMNISIM_MODEL_DIR}
              --formalism ${formalism} --name ${spec}_${formalism} > /dev/null 2>&1
      DEPENDS omnigen ${PROJECT_SOURCE_DIR}/specs/${spec}.yaml VERBATIM)
    list(APPEND OMNISIM_MODEL_HEADERS ${header})
  endforeach()
endforeach()

# Spec paths (--model path/to/spec.yaml) go through the model cache of the generator library (omnigen_core).
add_executable(omnisim cli/omnisim.cpp cli/bundled_models.cpp cli/models.cpp cli/plot.cpp cli/sphere_plan.cpp ${OMNISIM_MODEL_HEADERS})
target_include_directories(omnisim PRIVATE ${PROJECT_SOURCE_DIR}/generated ${OMNISIM_MODEL_DIR})
target_link_libraries(omnisim PRIVATE omnigen_runtime omnigen_core omnigen_common nlohmann_json::nlohmann_json CLI11::CLI11)

# ---- fit: identification as a compiled library (runtime/fit/), and omnisim fit ----
# omnigen_fit (exported as omnigen::fit): its public headers are runtime/omnigen/fit*.hpp and name neither Ceres
# nor yaml-cpp (tests/fit/public_headers.sh checks it), so both are private dependencies: only the library's
# sources (runtime/fit/*.cpp) are compiled with them.
find_package(Ceres REQUIRED)
add_library(omnigen_fit STATIC fit/equation_error.cpp fit/hints.cpp fit/inputs.cpp fit/kinematics.cpp fit/log_mapping.cpp
  fit/log_reader.cpp fit/output_error.cpp fit/report.cpp fit/segment_cost.cpp fit/signals.cpp fit/traces.cpp)
target_link_libraries(omnigen_fit PUBLIC omnigen_runtime PRIVATE Ceres::ceres yaml-cpp nlohmann_json::nlohmann_json)
target_sources(omnisim PRIVATE cli/fit.cpp cli/slip.cpp)
target_link_libraries(omnisim PRIVATE omnigen_fit)
# The real robots of docs/fit.md are fitted by spec path (omnisim fit --model docs/fit/robotino.yaml).
