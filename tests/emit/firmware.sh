#!/bin/bash
# Firmware build of generated headers: each header compiled alone as C++17 with -fno-exceptions -fno-rtti, T =
# float, by g++ and by clang++, -Wall -Wextra -Wpedantic -Werror, at -O2 (some warnings need the optimiser).
# The object must need nothing from the C++ runtime: its undefined symbols may only be libm/libc functions
# (no operator new, no __cxa_*, no std::), so it links on a bare-metal target.
# usage: firmware.sh SOURCE_DIR HEADER...
set -uo pipefail
src="$1"; shift
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
flags=(-std=c++17 -fno-exceptions -fno-rtti -O2 -Wall -Wextra -Wpedantic -Werror -DOMNIGEN_FIRMWARE)
# What a float model may call: <cmath> in float and double (std::sin on float is sinf; constants may be double).
allowed='^(sinf|cosf|tanf|sqrtf|atan2f|expf|logf|powf|sincosf|sin|cos|tan|sqrt|atan2|exp|log|pow|sincos|memcpy|memset|memmove)$'
passed=0; failed=0
for cxx in g++ clang++; do
  extra=(); [ "$cxx" = clang++ ] && extra=(-Wreserved-identifier)  # a double underscore or _Upper name is reserved
  command -v "$cxx" > /dev/null || { echo "FAIL: $cxx not found (scripts/setup installs it)"; failed=$((failed + 1)); continue; }
  for hdr in "$@"; do
    model=$(basename "$hdr" .hpp)
    sed "s/@MODEL@/$model/g" "$src/tests/emit/header_standalone.cpp.in" > "$tmp/$model.cpp"
    obj="$tmp/$model.$cxx.o"
    if ! "$cxx" "${flags[@]}" "${extra[@]}" -I "$(dirname "$hdr")" -c "$tmp/$model.cpp" -o "$obj" 2> "$tmp/err"; then
      echo "FAIL: $cxx $model: does not compile as firmware:"; head -30 "$tmp/err"; failed=$((failed + 1)); continue
    fi
    bad=$(nm -u "$obj" | awk '{ print $NF }' | grep -Ev "$allowed" || true)
    if [ -n "$bad" ]; then
      echo "FAIL: $cxx $model: needs symbols a firmware link may not have:"; echo "$bad" | head -20; failed=$((failed + 1)); continue
    fi
    echo "ok: $cxx $model ($(nm -u "$obj" | awk '{ print $NF }' | tr '\n' ' '))"
    passed=$((passed + 1))
  done
done
echo "firmware: $passed passed, $failed failed"
[ $failed = 0 ]
