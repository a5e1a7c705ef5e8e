#!/bin/bash
# Exact decimals make huge integers (the unit axle -0.8682431421244592 squared has a 32-digit numerator): the
# header must print them as doubles, compile warning-free, and give the same model as the same vehicle written
# with small numbers (axles given as the radial vectors r_i, which the spec reader normalises itself).
set -u
omnigen="$1"; root="$2"; cxx="${CXX:-c++}"
source "$(dirname "$0")/../cli/expect.sh"
sed -e 's/^name: omni3_offset_com/name: radial/' "$root/tests/data/omni3_offset_com.yaml" > "$tmp/radial.yaml"
sed -e 's/^name: omni3_offset_com/name: decimal/' \
    -e 's/axle: \[-0.14, -0.08\]/axle: [-0.8682431421244592, -0.4961389383568338]/' \
    -e 's/axle: \[0.13, -0.075\]/axle: [0.8661855860486004, -0.49972245348957717]/' "$root/tests/data/omni3_offset_com.yaml" > "$tmp/decimal.yaml"
grep -q 0.8682431421244592 "$tmp/decimal.yaml" || { echo "FAIL: the decimal spec was not made"; exit 1; }
for s in radial decimal; do "$omnigen" derive "$tmp/$s.yaml" -o "$tmp" > /dev/null || { echo "FAIL: derive $s"; exit 1; }; done
grep -E 'T\([0-9]{17,}\)' "$tmp/decimal.hpp" | head -2 | grep . && { echo "FAIL: integer literals beyond 2^53 in the header"; fail=1; }
cat > "$tmp/compare.cpp" <<'CPP'
#include <cmath>
#include <cstdio>
#include "radial.hpp"
#include "decimal.hpp"
int main() {
  namespace a = omnigen::models::radial;
  namespace b = omnigen::models::decimal;
  double ca[a::nc + 1], cb[b::nc + 1], fa[6], fb[6];
  a::prepare(a::default_params.data(), ca);
  b::prepare(b::default_params.data(), cb);
  const double x[6] = {0.1, -0.2, 0.7, 0.4, -0.25, 2.0}, u[3] = {0.05, -0.02, 0.03};
  a::rhs(x, u, ca, fa);
  b::rhs(x, u, cb, fb);
  double worst = 0;
  for (int i = 0; i < 6; ++i) worst = std::fmax(worst, std::fabs(fa[i] - fb[i]) / (1 + std::fabs(fa[i])));
  std::printf("%.3g\n", worst);
  return worst < 1e-12 ? 0 : 1;  // the decimals are the radial unit vectors to 1e-16
}
CPP
if ! "$cxx" -std=c++17 -O1 -Wall -Wextra -Wpedantic -Werror -I"$tmp" "$tmp/compare.cpp" -o "$tmp/compare" 2> "$tmp/cc.log"; then
  echo "FAIL: the headers do not compile warning-free"; head -5 "$tmp/cc.log"; fail=1
elif ! "$tmp/compare" > "$tmp/diff.txt"; then
  echo "FAIL: decimal and radial axles give different models: $(cat "$tmp/diff.txt")"; fail=1
fi
[ "$fail" = 0 ] && echo "big integers: all passed (largest relative difference $(cat "$tmp/diff.txt"))"
exit $fail
