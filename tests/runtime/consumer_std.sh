#!/bin/bash
# The runtime is C++17 like the generated headers, and the installed omnigen::runtime target says so
# (target_compile_features cxx_std_17): a consumer of every runtime header and a generated header builds warning-
# free (-Wall -Wextra -Wpedantic -Werror) as C++17 and as C++20, and the installed target carries the requirement.
# usage: consumer_std.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
src="$1"; build="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
eigen=$(pkg-config --cflags-only-I eigen3 | sed 's/-I/-isystem /g')
# Compiled and run: g++ in both modes, clang++ as C++17 (~15 s of CPU each). The fit headers (Ceres) only
# checked (-fsyntax-only) as C++17: the project's own build compiles them as C++20.
for run in "g++ 17" "g++ 20" "clang++ 17" "g++ 17 fit"; do
  set -- $run
  cxx=$1; std=$2; fit=${3:-}
  what="$cxx -std=c++$std${fit:+ with the fit headers}"
  out_flags=(-o "$tmp/consumer"); [ -n "$fit" ] && out_flags=(-fsyntax-only -DCONSUMER_FIT)
  if ! "$cxx" -std=c++$std -Wall -Wextra -Wpedantic -Werror $eigen -I "$src/runtime" -I "$src/generated" \
       "$src/tests/runtime/consumer_std.cpp" "${out_flags[@]}" 2> "$tmp/err"; then
    echo "FAIL: $what:"; head -20 "$tmp/err"; fail=1; continue
  fi
  [ -n "$fit" ] && { echo "ok: $what"; continue; }
  out=$("$tmp/consumer") || { echo "FAIL: $what: $out"; fail=1; continue; }
  [ "$out" = "ok: C++$std" ] && echo "ok: $what" || { echo "FAIL: $what ran as '$out'"; fail=1; }
done
# The installed package: omnigen::runtime requires C++17 of its consumers (g++ 12 and clang 14 default to gnu++17,
# so CMake adds no flag for it there; a compiler defaulting to C++14 gets -std=gnu++17 from the requirement).
cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log" || { echo "FAIL: cmake --install"; cat "$tmp/install.log"; exit 1; }
targets=$(find "$tmp/prefix" -name omnigenTargets.cmake)
grep -A12 'set_target_properties(omnigen::runtime' "$targets" | grep -q 'INTERFACE_COMPILE_FEATURES "cxx_std_17"' &&
  echo "ok: the installed omnigen::runtime requires cxx_std_17" || { echo "FAIL: omnigen::runtime declares no C++ standard:"; grep -A12 'set_target_properties(omnigen::runtime' "$targets"; fail=1; }
exit $fail
