#!/bin/bash
# The public headers of omnigen::fit (runtime/omnigen/fit*.hpp) include neither Ceres nor yaml-cpp: a consumer
# compiles them with only the runtime's and Eigen's include folders (the installed package gives no others), and
# the tree of headers the compiler opens (-H) names no ceres/ or yaml-cpp/ file. A control translation unit
# that does include Ceres shows the check sees it.
# usage: public_headers.sh CXX RUNTIME_DIR EIGEN_INCLUDE_DIRS (;-separated)
set -u
cxx="$1"; runtime="$2"; IFS=';' read -r -a eigen <<< "$3"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
flags=(-std=c++17 -fsyntax-only -H -Wall -Wextra -Wpedantic -Werror -I "$runtime")
for d in "${eigen[@]}"; do flags+=(-isystem "$d"); done
fail=0
headers=$(cd "$runtime" && ls omnigen/fit*.hpp)
[ -n "$headers" ] || { echo "FAIL: no fit header in $runtime/omnigen"; exit 1; }
# One translation unit with every header (one compile: Eigen's headers are the slow part).
for h in $headers; do printf '#include "%s"\n' "$h"; done > "$tmp/use.cpp"
echo 'int main() { return 0; }' >> "$tmp/use.cpp"
if ! "$cxx" "${flags[@]}" "$tmp/use.cpp" 2> "$tmp/tree"; then
  echo "FAIL: the fit headers do not compile with only the runtime and Eigen include folders:"; grep -v '^\.' "$tmp/tree"; fail=1
elif grep -E '/(ceres|yaml-cpp)/' "$tmp/tree"; then
  echo "FAIL: a fit header reaches the headers above"; fail=1
else
  echo "ok: "$headers" need neither Ceres nor yaml-cpp"
fi
# Control: the same check on a file that includes Ceres finds it.
printf '#include <ceres/ceres.h>\nint main() { return 0; }\n' > "$tmp/control.cpp"
"$cxx" "${flags[@]}" "$tmp/control.cpp" 2> "$tmp/tree" || true
if grep -qE '/ceres/' "$tmp/tree"; then echo "ok: the check sees Ceres where it is included"; else echo "FAIL: the control file's Ceres was not seen"; fail=1; fi
exit $fail
