# libFuzzer targets (clang, -DOMNIGEN_FUZZ=ON; scripts/test-hardening builds and runs them). The rest of the build
# is compiled with -fsanitize=fuzzer-no-link there, so the reader code they call is coverage-instrumented.
add_executable(fuzz_spec fuzz_spec.cpp)
target_link_libraries(fuzz_spec PRIVATE omnigen_core)
add_executable(fuzz_csv fuzz_csv.cpp)
target_link_libraries(fuzz_csv PRIVATE omnigen_runtime)
foreach(t fuzz_spec fuzz_csv)
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
