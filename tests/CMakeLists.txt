# One doctest executable; each test source is registered with CTest on its own (doctest's -sf filter),
# so ctest reports per area and a failure names the file.
find_package(doctest REQUIRED)

set(OMNIGEN_TEST_SOURCES
  generator/test_spec_errors.cpp
  generator/test_quasi_velocity_borisov.cpp
  generator/test_zeidis_constraints.cpp
)
add_executable(omnigen_tests main.cpp ${OMNIGEN_TEST_SOURCES})
target_link_libraries(omnigen_tests PRIVATE omnigen_core omnigen_runtime doctest::doctest)
target_include_directories(omnigen_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(omnigen_tests PRIVATE
  OMNIGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  OMNIGEN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  OMNIGEN_BINARY="$<TARGET_FILE:omnigen>")
add_dependencies(omnigen_tests omnigen)

foreach(src ${OMNIGEN_TEST_SOURCES})
  get_filename_component(stem ${src} NAME_WE)
  add_test(NAME ${stem} COMMAND omnigen_tests -sf=*${stem}.cpp)
endforeach()

add_test(NAME cli_exit_codes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/exit_codes.sh $<TARGET_FILE:omnigen> ${PROJECT_SOURCE_DIR})
