# One doctest executable; each test source is registered with CTest on its own (doctest's -sf filter),
# so ctest reports per area and a failure names the file.
find_package(doctest REQUIRED)
# The hardening job builds and runs a subset of the suite under the sanitizers (the end of this file).
option(OMNIGEN_SANITIZER_SUBSET "leave out the tests that only check numbers or compile code (sanitized builds)" OFF)

set(OMNIGEN_TEST_SOURCES
  generator/test_spec_errors.cpp
  generator/test_spec_units.cpp
  generator/test_quasi_velocity_borisov.cpp
  generator/test_zeidis_constraints.cpp
  formalism/test_chaplygin_zeidis.cpp
  analysis/test_certificate.cpp
  analysis/test_certificate_numeric.cpp
  emit/test_degenerate_layouts.cpp
  emit/test_coefficients.cpp
  symbolic/test_ordered_text.cpp
  symbolic/test_derivative.cpp
  runtime/test_csv.cpp
)
add_executable(omnigen_tests main.cpp ${OMNIGEN_TEST_SOURCES})
target_link_libraries(omnigen_tests PRIVATE omnigen_core omnigen_runtime doctest::doctest)
target_include_directories(omnigen_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(omnigen_tests PRIVATE
  OMNIGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  OMNIGEN_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/reference"
  OMNIGEN_BINARY="$<TARGET_FILE:omnigen>")
add_dependencies(omnigen_tests omnigen)

foreach(src ${OMNIGEN_TEST_SOURCES})
  get_filename_component(stem ${src} NAME_WE)
  add_test(NAME ${stem} COMMAND omnigen_tests -sf=*${stem}.cpp)
endforeach()

add_test(NAME cli_exit_codes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/exit_codes.sh $<TARGET_FILE:omnigen> ${PROJECT_SOURCE_DIR})

# The omnigen program's operator new and delete, linked into a test executable of their own as into the program.
find_package(Threads REQUIRED)
add_executable(omnigen_small_heap_tests main.cpp cli/test_small_heap.cpp ${PROJECT_SOURCE_DIR}/generator/cli/small_heap.cpp)
target_link_libraries(omnigen_small_heap_tests PRIVATE doctest::doctest Threads::Threads)
target_include_directories(omnigen_small_heap_tests PRIVATE ${PROJECT_SOURCE_DIR}/generator)
add_test(NAME test_small_heap COMMAND omnigen_small_heap_tests)

# ---------------------------------------------------------------------------------------------------------------
# Generated models used by the tests: the committed generated/ headers, plus random layouts and a folded variant
# derived at build time.
find_package(Ceres REQUIRED)
set(TEST_MODEL_DIR ${CMAKE_CURRENT_BINARY_DIR}/models)
set(TEST_MODEL_HEADERS)
foreach(n 3 4 5 6 7 8)
  set(spec ${CMAKE_CURRENT_SOURCE_DIR}/data/random${n}.yaml)
  add_custom_command(OUTPUT ${TEST_MODEL_DIR}/random${n}.hpp
    COMMAND omnigen derive ${spec} -o ${TEST_MODEL_DIR}
    DEPENDS omnigen ${spec} VERBATIM)
  list(APPEND TEST_MODEL_HEADERS ${TEST_MODEL_DIR}/random${n}.hpp)
endforeach()
foreach(n 3 4 5 6 7 8)
  set(spec ${CMAKE_CURRENT_SOURCE_DIR}/data/random${n}.yaml)
  add_custom_command(OUTPUT ${TEST_MODEL_DIR}/random${n}_chaplygin.hpp
    COMMAND omnigen derive ${spec} -o ${TEST_MODEL_DIR} --formalism chaplygin --name random${n}_chaplygin
    DEPENDS omnigen ${spec} VERBATIM)
  list(APPEND TEST_MODEL_HEADERS ${TEST_MODEL_DIR}/random${n}_chaplygin.hpp)
endforeach()
set(ZSPEC ${PROJECT_SOURCE_DIR}/specs/zeidis2019.yaml)
add_custom_command(OUTPUT ${TEST_MODEL_DIR}/zeidis2019_chaplygin.hpp
  COMMAND omnigen derive ${ZSPEC} -o ${TEST_MODEL_DIR} --formalism chaplygin --independent fl,fr,rl --name zeidis2019_chaplygin
  DEPENDS omnigen ${ZSPEC} VERBATIM)
add_custom_command(OUTPUT ${TEST_MODEL_DIR}/zeidis2019_pinv.hpp
  COMMAND omnigen derive ${ZSPEC} -o ${TEST_MODEL_DIR} --formalism pseudoinverse --name zeidis2019_pinv
  DEPENDS omnigen ${ZSPEC} VERBATIM)
add_custom_command(OUTPUT ${TEST_MODEL_DIR}/zeidis2019_pinv_nh.hpp
  COMMAND omnigen derive ${ZSPEC} -o ${TEST_MODEL_DIR} --formalism pseudoinverse_nh --name zeidis2019_pinv_nh
  DEPENDS omnigen ${ZSPEC} VERBATIM)
list(APPEND TEST_MODEL_HEADERS ${TEST_MODEL_DIR}/zeidis2019_chaplygin.hpp ${TEST_MODEL_DIR}/zeidis2019_pinv.hpp ${TEST_MODEL_DIR}/zeidis2019_pinv_nh.hpp)
# A pseudo-inverse header whose jac_p is accumulated in reverse (28 parameters; docs/check-performance.md).
add_custom_command(OUTPUT ${TEST_MODEL_DIR}/random3_pinv_nh.hpp
  COMMAND omnigen derive ${CMAKE_CURRENT_SOURCE_DIR}/data/random3.yaml -o ${TEST_MODEL_DIR} --formalism pseudoinverse_nh --name random3_pinv_nh
  DEPENDS omnigen ${CMAKE_CURRENT_SOURCE_DIR}/data/random3.yaml VERBATIM)
list(APPEND TEST_MODEL_HEADERS ${TEST_MODEL_DIR}/random3_pinv_nh.hpp)
add_custom_command(OUTPUT ${TEST_MODEL_DIR}/zeidis2019_folded.hpp
  COMMAND omnigen derive ${PROJECT_SOURCE_DIR}/specs/zeidis2019.yaml -o ${TEST_MODEL_DIR} --fold all --name zeidis2019_folded
  DEPENDS omnigen ${PROJECT_SOURCE_DIR}/specs/zeidis2019.yaml VERBATIM)
list(APPEND TEST_MODEL_HEADERS ${TEST_MODEL_DIR}/zeidis2019_folded.hpp)
# Contact-force test vehicles (tests/emit/test_contact.cpp): heights, gravity and mu given.
foreach(name contact3 contact4 contact4_friction)
  set(spec ${CMAKE_CURRENT_SOURCE_DIR}/data/${name}.yaml)
  add_custom_command(OUTPUT ${TEST_MODEL_DIR}/${name}.hpp
    COMMAND omnigen derive ${spec} -o ${TEST_MODEL_DIR}
    DEPENDS omnigen ${spec} VERBATIM)
  list(APPEND TEST_MODEL_HEADERS ${TEST_MODEL_DIR}/${name}.hpp)
endforeach()
# Their Chaplygin headers: the same contact forces and loads along the same motion (tests/formalism/test_formalisms_agree.cpp).
foreach(name contact3 contact4)
  set(spec ${CMAKE_CURRENT_SOURCE_DIR}/data/${name}.yaml)
  add_custom_command(OUTPUT ${TEST_MODEL_DIR}/${name}_chaplygin.hpp
    COMMAND omnigen derive ${spec} -o ${TEST_MODEL_DIR} --formalism chaplygin --name ${name}_chaplygin
    DEPENDS omnigen ${spec} VERBATIM)
  list(APPEND TEST_MODEL_HEADERS ${TEST_MODEL_DIR}/${name}_chaplygin.hpp)
endforeach()
add_custom_target(test_models DEPENDS ${TEST_MODEL_HEADERS})

add_executable(omnigen_model_tests main.cpp emit/test_generated_models.cpp formalism/test_formalisms_agree.cpp
  analysis/test_free_motion.cpp runtime/test_integrators.cpp runtime/test_rosenbrock.cpp runtime/test_plan.cpp
  runtime/test_spline_track.cpp runtime/test_time_scaling.cpp runtime/test_simulate_stream.cpp)
add_dependencies(omnigen_model_tests test_models)
target_include_directories(omnigen_model_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/generated ${TEST_MODEL_DIR})
target_link_libraries(omnigen_model_tests PRIVATE omnigen_core omnigen_runtime Ceres::ceres doctest::doctest)
# GCC 12 at -O1 reports -Wmaybe-uninitialized inside Eigen's VectorXd copy constructor (a known false positive).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(omnigen_model_tests PRIVATE -Wno-maybe-uninitialized)
endif()
target_compile_definitions(omnigen_model_tests PRIVATE OMNIGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  OMNIGEN_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/reference")
add_test(NAME test_generated_models COMMAND omnigen_model_tests -sfe=*test_integrators.cpp,*test_rosenbrock.cpp,*test_plan.cpp,*test_spline_track.cpp,*test_sphere_model.cpp,*test_sphere_drive.cpp,*test_sphere_body_friction.cpp,*test_sphere_motion.cpp,*test_time_scaling.cpp,*test_simulate_stream.cpp)
# Contact forces and normal loads against Newton-Euler and the first-principles multipliers (docs/contact.md).
add_executable(omnigen_contact_tests main.cpp emit/test_contact.cpp)
add_dependencies(omnigen_contact_tests test_models)
target_include_directories(omnigen_contact_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/generated ${TEST_MODEL_DIR})
target_link_libraries(omnigen_contact_tests PRIVATE omnigen_core omnigen_runtime doctest::doctest)
target_compile_definitions(omnigen_contact_tests PRIVATE OMNIGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(omnigen_contact_tests PRIVATE -Wno-maybe-uninitialized)
endif()
add_test(NAME test_contact COMMAND omnigen_contact_tests -sfe=*test_sphere_contact.cpp)
# On a sphere: against the Newton-Euler model's contact multipliers and the linear momentum balance.
target_sources(omnigen_contact_tests PRIVATE emit/test_sphere_contact.cpp)
add_dependencies(omnigen_contact_tests sphere_test_models)
add_test(NAME test_sphere_contact COMMAND omnigen_contact_tests -sf=*test_sphere_contact.cpp)
add_test(NAME test_integrators COMMAND omnigen_model_tests -sf=*test_integrators.cpp,*test_rosenbrock.cpp)
add_test(NAME test_plan COMMAND omnigen_model_tests -sf=*test_plan.cpp,*test_spline_track.cpp)
# plan --max-utilisation: time scaling under the friction cones (docs/contact.md).
add_test(NAME test_time_scaling COMMAND omnigen_model_tests -sf=*test_time_scaling.cpp)
# The chunked input stream of omnisim simulate --input-csv, as a library call (runtime/omnigen/simulate_stream.hpp).
add_test(NAME test_simulate_stream COMMAND omnigen_model_tests -sf=*test_simulate_stream.cpp)

# A header compiled on its own as C++17, warning-free, for double, float and ceres::Jet: an object library
# standalone_<MODEL> built before CONSUMER, after the target MODELS that generates the header.
function(omnigen_standalone_header MODEL MODELS CONSUMER)
  if(OMNIGEN_SANITIZER_SUBSET)  # a compile check: the unsanitized build has it
    return()
  endif()
  configure_file(emit/header_standalone.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/standalone/${MODEL}.cpp @ONLY)
  add_library(standalone_${MODEL} OBJECT ${CMAKE_CURRENT_BINARY_DIR}/standalone/${MODEL}.cpp)
  add_dependencies(standalone_${MODEL} ${MODELS})
  set_target_properties(standalone_${MODEL} PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
  target_compile_options(standalone_${MODEL} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_include_directories(standalone_${MODEL} PRIVATE ${PROJECT_SOURCE_DIR}/generated ${TEST_MODEL_DIR})
  target_link_libraries(standalone_${MODEL} PRIVATE Ceres::ceres)
  add_dependencies(${CONSUMER} standalone_${MODEL})
endfunction()
# Every committed header.
file(GLOB GENERATED_HEADERS ${PROJECT_SOURCE_DIR}/generated/*.hpp)
foreach(hdr ${GENERATED_HEADERS} ${TEST_MODEL_DIR}/zeidis2019_folded.hpp)
  get_filename_component(model ${hdr} NAME_WE)
  omnigen_standalone_header(${model} test_models omnigen_model_tests)
endforeach()

add_test(NAME generated_fresh COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-generated $<TARGET_FILE:omnigen>)
add_test(NAME generated_deterministic COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-deterministic $<TARGET_FILE:omnigen> ${PROJECT_SOURCE_DIR}/specs/zeidis2019.yaml)

# The model test instantiates every routine of eleven models for several Jet sizes; -O1 keeps its build short
# (numbers are compared with tolerances that do not depend on optimisation).
target_compile_options(omnigen_model_tests PRIVATE -O1)

add_test(NAME cli_omnisim COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/omnisim.sh $<TARGET_FILE:omnisim> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_plan_time_scaling COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/plan_time_scaling.sh $<TARGET_FILE:omnisim>)
add_test(NAME cli_omnisim_inputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/omnisim_inputs.sh $<TARGET_FILE:omnisim> ${PROJECT_SOURCE_DIR})

# ---- paper reproductions ----
# Zeidis Figs. 5-7 and Borisov Sec. 3 free motions on the generated headers (tests/papers/). Their own executable:
# the test_generated_models entry above runs every file of omnigen_model_tests not excluded by name.
set(PAPER_MODEL_HEADERS ${TEST_MODEL_DIR}/omni3_offset_com.hpp)
add_custom_command(OUTPUT ${TEST_MODEL_DIR}/omni3_offset_com.hpp
  COMMAND omnigen derive ${CMAKE_CURRENT_SOURCE_DIR}/data/omni3_offset_com.yaml -o ${TEST_MODEL_DIR}
  DEPENDS omnigen ${CMAKE_CURRENT_SOURCE_DIR}/data/omni3_offset_com.yaml VERBATIM)
add_custom_target(paper_test_models DEPENDS ${PAPER_MODEL_HEADERS})
add_executable(omnigen_paper_tests main.cpp papers/test_zeidis_figures.cpp papers/test_borisov_free_motion.cpp)
add_dependencies(omnigen_paper_tests test_models paper_test_models)
target_include_directories(omnigen_paper_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/generated ${TEST_MODEL_DIR})
target_link_libraries(omnigen_paper_tests PRIVATE omnigen_core omnigen_runtime doctest::doctest)
target_compile_definitions(omnigen_paper_tests PRIVATE OMNIGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  OMNIGEN_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/reference")
add_test(NAME test_zeidis_figures COMMAND omnigen_paper_tests -sf=*test_zeidis_figures.cpp)
add_test(NAME test_borisov_free_motion COMMAND omnigen_paper_tests -sf=*test_borisov_free_motion.cpp)

# ---- embedding and hardening (issue 8) ----
# Firmware: every committed header (and a fully folded one) compiled alone with -fno-exceptions -fno-rtti, T = float,
# by g++ and clang++, -Werror; the objects need nothing from the C++ runtime.
add_test(NAME header_firmware COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/emit/firmware.sh ${PROJECT_SOURCE_DIR}
  ${GENERATED_HEADERS} ${TEST_MODEL_DIR}/zeidis2019_folded.hpp)
add_test(NAME version COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/version.sh $<TARGET_FILE:omnigen> $<TARGET_FILE:omnisim> ${PROJECT_SOURCE_DIR})
add_test(NAME emit_big_integers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/emit/big_integers.sh $<TARGET_FILE:omnigen> ${PROJECT_SOURCE_DIR})
if(OMNIGEN_FUZZ)
  add_subdirectory(fuzz)
endif()
add_test(NAME output_safety COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/output_safety.sh $<TARGET_FILE:omnigen> $<TARGET_FILE:omnisim> ${PROJECT_SOURCE_DIR})
# The bad-log catalogue at the CSV reader level; the big-log (peak memory) case in a process of its own.
target_sources(omnigen_tests PRIVATE runtime/test_csv_catalogue.cpp)
add_test(NAME test_csv_catalogue COMMAND omnigen_tests -sf=*test_csv_catalogue.cpp "-tce=*big log*")
add_test(NAME csv_streaming COMMAND omnigen_tests "-tc=*big log*")
# Inputs that once broke a reader (tests/data/fuzz/): each ends in the reader's error, quickly.
target_sources(omnigen_tests PRIVATE generator/test_fuzz_regressions.cpp)
add_test(NAME test_fuzz_regressions COMMAND omnigen_tests -sf=*test_fuzz_regressions.cpp)
set_tests_properties(test_fuzz_regressions PROPERTIES TIMEOUT 60)

# ---- sphere (issue 7) ----
target_sources(omnigen_tests PRIVATE generator/test_sphere_spec.cpp)
add_test(NAME test_sphere_spec COMMAND omnigen_tests -sf=*test_sphere_spec.cpp)
add_test(NAME generated_deterministic_sphere COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-deterministic $<TARGET_FILE:omnigen> ${PROJECT_SOURCE_DIR}/specs/sphere_fig8b.yaml)
# Symbolic geometry and random layouts with every number a parameter (issue 18), plane and sphere, 10 processes each.
set(D ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME generated_deterministic_symbolic COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/emit/deterministic.sh $<TARGET_FILE:omnigen>
  ${D}/sphere_symbolic.yaml ${D}/sphere_random3.yaml ${D}/sphere_random4.yaml ${D}/sphere_drive.yaml ${D}/sphere_body_friction3.yaml
  ${D}/random3.yaml ${D}/random4.yaml ${D}/random5.yaml ${D}/random6.yaml ${D}/random7.yaml ${D}/random8.yaml
  "${D}/random4.yaml:--formalism chaplygin" "${D}/random6.yaml:--formalism chaplygin"
  "${D}/random4.yaml:--formalism pseudoinverse" "${D}/random5.yaml:--formalism pseudoinverse_nh")
target_sources(omnigen_tests PRIVATE formalism/test_sphere_derivation.cpp)
add_test(NAME test_sphere_derivation COMMAND omnigen_tests -sf=*test_sphere_derivation.cpp)
target_sources(omnigen_model_tests PRIVATE emit/test_sphere_model.cpp)
add_test(NAME test_sphere_model COMMAND omnigen_model_tests -sf=*test_sphere_model.cpp)
target_sources(omnigen_tests PRIVATE analysis/test_sphere_certificate.cpp)
add_test(NAME test_sphere_certificate COMMAND omnigen_tests -sf=*test_sphere_certificate.cpp)
add_test(NAME cli_sphere COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/sphere.sh $<TARGET_FILE:omnigen> $<TARGET_FILE:omnisim> ${PROJECT_SOURCE_DIR})
add_custom_command(OUTPUT ${TEST_MODEL_DIR}/sphere_quat.hpp
  COMMAND omnigen derive ${CMAKE_CURRENT_SOURCE_DIR}/data/sphere_quat.yaml -o ${TEST_MODEL_DIR}
  DEPENDS omnigen ${CMAKE_CURRENT_SOURCE_DIR}/data/sphere_quat.yaml VERBATIM)
foreach(name sphere_random3 sphere_random4 sphere_symbolic sphere_drive sphere_friction sphere_contact
    sphere_body_friction3 sphere_body_friction4)
  add_custom_command(OUTPUT ${TEST_MODEL_DIR}/${name}.hpp
    COMMAND omnigen derive ${CMAKE_CURRENT_SOURCE_DIR}/data/${name}.yaml -o ${TEST_MODEL_DIR}
    DEPENDS omnigen ${CMAKE_CURRENT_SOURCE_DIR}/data/${name}.yaml VERBATIM)
endforeach()
add_custom_target(sphere_test_models DEPENDS ${TEST_MODEL_DIR}/sphere_quat.hpp ${TEST_MODEL_DIR}/sphere_random3.hpp
  ${TEST_MODEL_DIR}/sphere_random4.hpp ${TEST_MODEL_DIR}/sphere_symbolic.hpp
  ${TEST_MODEL_DIR}/sphere_drive.hpp ${TEST_MODEL_DIR}/sphere_friction.hpp ${TEST_MODEL_DIR}/sphere_contact.hpp
  ${TEST_MODEL_DIR}/sphere_body_friction3.hpp ${TEST_MODEL_DIR}/sphere_body_friction4.hpp)
add_dependencies(omnigen_model_tests sphere_test_models)
# Friction and actuators on sphere wheels (issue 18).
target_sources(omnigen_model_tests PRIVATE emit/test_sphere_drive.cpp)
add_test(NAME test_sphere_drive COMMAND omnigen_model_tests -sf=*test_sphere_drive.cpp)
# Body friction on a sphere (platform.friction, issue 16).
target_sources(omnigen_model_tests PRIVATE emit/test_sphere_body_friction.cpp)
# -O1: its two headers (every number a parameter) make jac_p large; -O2 took > 15 min and 6 GB to compile.
set_source_files_properties(emit/test_sphere_body_friction.cpp PROPERTIES COMPILE_OPTIONS -O1)
add_test(NAME test_sphere_body_friction COMMAND omnigen_model_tests -sf=*test_sphere_body_friction.cpp)
# Orientation and contact points on the sphere (issue 18).
target_sources(omnigen_model_tests PRIVATE runtime/test_sphere_motion.cpp)
add_test(NAME test_sphere_motion COMMAND omnigen_model_tests -sf=*test_sphere_motion.cpp)

# ---- the model table (issue 14): every header's table against its namespace ----
add_executable(omnigen_table_tests main.cpp emit/test_model_table.cpp)
add_dependencies(omnigen_table_tests test_models sphere_test_models)
target_include_directories(omnigen_table_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/generated ${TEST_MODEL_DIR})
target_link_libraries(omnigen_table_tests PRIVATE omnigen_runtime doctest::doctest)
target_compile_definitions(omnigen_table_tests PRIVATE OMNIGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  OMNIGEN_TEST_MODEL_DIR="${TEST_MODEL_DIR}" OMNIGEN_VERSION="${OMNIGEN_VERSION}")
target_compile_options(omnigen_table_tests PRIVATE -O1)
add_test(NAME test_model_table COMMAND omnigen_table_tests)


# ---- fit: friction/actuator specs, regressor, identification ----
set(FIT_MODEL_HEADERS)
foreach(name kiwi3_friction kiwi3_pwm)
  add_custom_command(OUTPUT ${TEST_MODEL_DIR}/${name}.hpp
    COMMAND omnigen derive ${CMAKE_CURRENT_SOURCE_DIR}/data/${name}.yaml -o ${TEST_MODEL_DIR}
    DEPENDS omnigen ${CMAKE_CURRENT_SOURCE_DIR}/data/${name}.yaml VERBATIM)
  list(APPEND FIT_MODEL_HEADERS ${TEST_MODEL_DIR}/${name}.hpp)
endforeach()
# The Robotino spec of docs/fit (current-driven motors), for the log-mapping tests.
add_custom_command(OUTPUT ${TEST_MODEL_DIR}/robotino.hpp
  COMMAND omnigen derive ${PROJECT_SOURCE_DIR}/docs/fit/robotino.yaml -o ${TEST_MODEL_DIR}
  DEPENDS omnigen ${PROJECT_SOURCE_DIR}/docs/fit/robotino.yaml VERBATIM)
list(APPEND FIT_MODEL_HEADERS ${TEST_MODEL_DIR}/robotino.hpp)
add_custom_target(fit_test_models DEPENDS ${FIT_MODEL_HEADERS})
target_sources(omnigen_tests PRIVATE generator/test_spec_drive.cpp formalism/test_regressor_zeidis.cpp)
add_test(NAME test_spec_drive COMMAND omnigen_tests -sf=*test_spec_drive.cpp)
add_test(NAME test_regressor_zeidis COMMAND omnigen_tests -sf=*test_regressor_zeidis.cpp)
add_executable(omnigen_fit_tests main.cpp fit/test_regressor_models.cpp fit/test_fit_synthetic.cpp fit/test_fit_log_io.cpp
  fit/test_fit_open_loop.cpp fit/test_fit_report.cpp)
add_dependencies(omnigen_fit_tests fit_test_models)
target_include_directories(omnigen_fit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/generated ${TEST_MODEL_DIR})
target_link_libraries(omnigen_fit_tests PRIVATE omnigen_fit doctest::doctest nlohmann_json::nlohmann_json)
target_compile_definitions(omnigen_fit_tests PRIVATE OMNIGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  OMNIGEN_REAL_DATA_DIR="${PROJECT_SOURCE_DIR}/data/real")
add_test(NAME test_regressor_models COMMAND omnigen_fit_tests -sf=*test_regressor_models.cpp)
# The friction case (two output-error fits) is the longest test under the sanitizers: a process of its own, so
# ctest -j 2 runs it beside the rest.
add_test(NAME test_fit_synthetic COMMAND omnigen_fit_tests -sf=*test_fit_synthetic.cpp "-tce=a friction log*")
add_test(NAME test_fit_synthetic_friction COMMAND omnigen_fit_tests -sf=*test_fit_synthetic.cpp "-tc=a friction log*")
add_test(NAME test_fit_log_io COMMAND omnigen_fit_tests -sf=*test_fit_log_io.cpp)
add_test(NAME test_fit_open_loop COMMAND omnigen_fit_tests -sf=*test_fit_open_loop.cpp)
add_test(NAME test_fit_report COMMAND omnigen_fit_tests -sf=*test_fit_report.cpp)
add_test(NAME cli_fit COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/fit.sh $<TARGET_FILE:omnisim> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_fit_spec_path COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/fit_spec_path.sh $<TARGET_FILE:omnisim>)
# The fit library's public headers compile without Ceres and yaml-cpp (they are its private dependencies).
add_test(NAME fit_public_headers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fit/public_headers.sh ${CMAKE_CXX_COMPILER}
  ${PROJECT_SOURCE_DIR}/runtime "$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>")
# Identification benchmark (tests/bench/run_fit), built on demand.
add_executable(bench_fit EXCLUDE_FROM_ALL bench/bench_fit.cpp)
target_include_directories(bench_fit PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/generated)
target_link_libraries(bench_fit PRIVATE omnigen_fit)
target_compile_options(bench_fit PRIVATE -O3)

# ctest -j starts tests in descending COST (until it has timings of its own, which a fresh checkout never has):
# the long ones first, so the short ones fill the other core instead of the longest starting last. The figures
# are seconds measured under scripts/test-hardening's sanitizers on 2 loaded cores.
set_tests_properties(test_fit_synthetic_friction PROPERTIES COST 370)
set_tests_properties(test_zeidis_figures PROPERTIES COST 250)
set_tests_properties(test_fit_synthetic PROPERTIES COST 125)
set_tests_properties(test_borisov_free_motion PROPERTIES COST 90)
set_tests_properties(cli_omnisim PROPERTIES COST 35)
set_tests_properties(test_integrators PROPERTIES COST 33)
set_tests_properties(cli_omnisim_inputs PROPERTIES COST 31)
set_tests_properties(cli_fit PROPERTIES COST 25)

# ---- specs and logs are data, never code (issue 19, docs/security.md) ----
target_link_libraries(omnigen_tests PRIVATE omnigen_common)
target_sources(omnigen_tests PRIVATE common/test_process.cpp common/test_safe_text.cpp emit/test_spec_text_property.cpp)
target_compile_definitions(omnigen_tests PRIVATE OMNIGEN_TEST_CXX="${CMAKE_CXX_COMPILER}")
add_test(NAME test_process COMMAND omnigen_tests -sf=*test_process.cpp)
add_test(NAME test_safe_text COMMAND omnigen_tests -sf=*test_safe_text.cpp)
# Outputs written whole or not at all (common/omnigen/atomic_file.hpp).
target_sources(omnigen_tests PRIVATE common/test_atomic_file.cpp)
add_test(NAME test_atomic_file COMMAND omnigen_tests -sf=*test_atomic_file.cpp)
# Derives and compiles (-fsyntax-only) every accepted spec of the fuzz corpus: about 20 headers.
add_test(NAME test_spec_text_property COMMAND omnigen_tests -sf=*test_spec_text_property.cpp)
set_tests_properties(test_spec_text_property PROPERTIES TIMEOUT 600 COST 40)
add_test(NAME cli_security COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/security.sh $<TARGET_FILE:omnigen> $<TARGET_FILE:omnisim> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_security PROPERTIES COST 30)
# omnigen show --latex: complete documents for a plane and a sphere spec (issue 18).
add_test(NAME cli_show_latex COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/latex.sh $<TARGET_FILE:omnigen> ${PROJECT_SOURCE_DIR})
# ---- the details a user meets (issue 20) ----
# simulate's CSV (wheel angles, inputs) fed straight back to fit.
add_test(NAME cli_simulate_fit COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/simulate_fit.sh $<TARGET_FILE:omnisim>)
# A fit that does not converge (or converges on a wrong unit) says what to look at.
add_test(NAME cli_fit_hints COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/fit_hints.sh $<TARGET_FILE:omnisim>)
# plan --duration / --speed of the built-in paths.
add_test(NAME cli_plan_duration COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/plan_duration.sh $<TARGET_FILE:omnisim>)
# The runtime is C++17: a consumer of its headers and a generated header as C++17 and C++20 (-Werror), and the
# installed omnigen::runtime requiring cxx_std_17. Installs into a temporary prefix (needs the whole build).
add_test(NAME runtime_consumer_std COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runtime/consumer_std.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(runtime_consumer_std PROPERTIES COST 60)
# simulate --ros-names: odometry columns.
add_test(NAME cli_simulate_ros COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/simulate_ros.sh $<TARGET_FILE:omnisim>)
# --plot's gnuplot scripts: the input panel, the path panel's ticks, the fit plot's residual panels.
add_test(NAME cli_plot_panels COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/plot_panels.sh $<TARGET_FILE:omnisim>)

# ---- body friction (issue 16): platform.friction in every plane formalism, the spec's errors ----
set(BODY_FRICTION_HEADERS)
foreach(variant "body_friction3:quasi" "body_friction3_chaplygin:chaplygin" "body_friction3_pinv:pseudoinverse" "body_friction_kiwi:quasi")
  string(REPLACE ":" ";" parts ${variant})
  list(GET parts 0 name)
  list(GET parts 1 formalism)
  string(REGEX REPLACE "_(chaplygin|pinv)$" "" spec_name ${name})
  add_custom_command(OUTPUT ${TEST_MODEL_DIR}/${name}.hpp
    COMMAND omnigen derive ${CMAKE_CURRENT_SOURCE_DIR}/data/${spec_name}.yaml -o ${TEST_MODEL_DIR} --formalism ${formalism} --name ${name}
    DEPENDS omnigen ${CMAKE_CURRENT_SOURCE_DIR}/data/${spec_name}.yaml VERBATIM)
  list(APPEND BODY_FRICTION_HEADERS ${TEST_MODEL_DIR}/${name}.hpp)
endforeach()
add_custom_target(body_friction_test_models DEPENDS ${BODY_FRICTION_HEADERS})
add_executable(omnigen_body_friction_tests main.cpp emit/test_body_friction.cpp)
add_dependencies(omnigen_body_friction_tests body_friction_test_models)
target_include_directories(omnigen_body_friction_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${TEST_MODEL_DIR})
target_link_libraries(omnigen_body_friction_tests PRIVATE doctest::doctest Eigen3::Eigen)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(omnigen_body_friction_tests PRIVATE -Wno-maybe-uninitialized)
endif()
add_test(NAME test_body_friction COMMAND omnigen_body_friction_tests)
target_sources(omnigen_tests PRIVATE generator/test_body_friction_spec.cpp)
add_test(NAME test_body_friction_spec COMMAND omnigen_tests -sf=*test_body_friction_spec.cpp)
# Warning-free as C++17 on its own, like the committed headers (the quasi header; the Chaplygin one instantiated for
# Jets takes over 10 min to compile on a loaded machine: its routines are checked by the test above).
omnigen_standalone_header(body_friction3 body_friction_test_models omnigen_body_friction_tests)
# Predicted inputs and --save-predictions (issue 16).
add_test(NAME cli_fit_inputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/fit_inputs.sh $<TARGET_FILE:omnisim>)
# The body-friction headers are byte-identical over 10 processes (every formalism that takes them).
add_test(NAME generated_deterministic_body_friction COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/emit/deterministic.sh $<TARGET_FILE:omnigen>
  ${CMAKE_CURRENT_SOURCE_DIR}/data/body_friction3.yaml ${CMAKE_CURRENT_SOURCE_DIR}/data/body_friction_kiwi.yaml
  "${CMAKE_CURRENT_SOURCE_DIR}/data/body_friction3.yaml:--formalism chaplygin" "${CMAKE_CURRENT_SOURCE_DIR}/data/body_friction3.yaml:--formalism pseudoinverse"
  "${CMAKE_CURRENT_SOURCE_DIR}/data/body_friction3.yaml:--formalism pseudoinverse_nh" ${PROJECT_SOURCE_DIR}/docs/fit/robotino_body.yaml)

# ---- the sanitizers' subset (scripts/test-hardening, docs/hardening.md) ----
# .ci/run has 45 min on 2 cores, too few for the whole suite a second time under ASan + UBSan (a cold sanitized
# build took 2240 CPU s, 880 of them for omnigen_model_tests; the suite 805 s). The sanitized build leaves out what
# only checks numbers, determinism or that code compiles, and reads no outside input of its own: the model and
# paper binaries, the standalone-header and firmware compiles, the consumer compiles, the determinism runs, the
# long fits. Everything that reads a spec, a log, a mapping or a command line stays. The left-out tests are
# DISABLED, so ctest lists each as "Not Run (Disabled)" rather than hiding it; the unsanitized suite runs them all.
if(OMNIGEN_SANITIZER_SUBSET)
  set_target_properties(omnigen_model_tests omnigen_paper_tests PROPERTIES EXCLUDE_FROM_ALL ON)
  set_tests_properties(
    test_generated_models test_integrators test_plan test_time_scaling test_sphere_model test_sphere_drive test_sphere_body_friction
    test_sphere_motion test_simulate_stream test_zeidis_figures test_borisov_free_motion
    generated_deterministic generated_deterministic_sphere generated_deterministic_symbolic
    generated_deterministic_body_friction header_firmware runtime_consumer_std fit_public_headers
    test_fit_synthetic_friction test_fit_open_loop cli_fit_hints
    PROPERTIES DISABLED ON)
endif()
