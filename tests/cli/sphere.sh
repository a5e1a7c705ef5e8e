#!/bin/bash
# CLI contract for the vehicle on a sphere: omnigen derive/check on a sphere spec, omnisim eval/simulate of the
# compiled-in sphere_fig8b. Expected numbers are closed forms at omega = (0.7, -0.4, 1.1):
# E = (I omega, omega)/2 = 0.04026 (I-hat = I for 2h = R), rate_w1 = -(omega, rho_1)/(s_1 h) = -2 (omega, n_1) = -0.2.
# usage: sphere.sh OMNIGEN OMNISIM SOURCE_DIR
omnigen="$1"; omnisim="$2"; src="$3"
. "$(dirname "$0")/expect.sh"
spec="$src/specs/sphere_fig8b.yaml"
expect 0 "sphere_fig8b.hpp" -- "$omnigen" derive "$spec" -o "$tmp/gen"
expect 2 "quasi-velocity formalism only" -- "$omnigen" derive "$spec" -o "$tmp/gen" --formalism chaplygin
expect 0 '"commute": false' -- "$omnigen" check "$spec" --json
expect 0 "F1 = (I-hat omega, J-hat omega): not an integral" -- "$omnigen" check "$spec"
sed 's/side: inside/side: outside/' "$spec" > "$tmp/bad.yaml"
expect 2 "bad.yaml:.*wheels\[0\].position.*R + h" -- "$omnigen" check "$tmp/bad.yaml"
state=omega1=0.7,omega2=-0.4,omega3=1.1,gamma1=0.3,gamma2=0.4,gamma3=0.8660254037844386
expect 0 '"energy":0.04026' -- "$omnisim" eval --model sphere_fig8b --state "$state" --json
expect 0 '"rate_w1":-0\.\(19999999999999\|2000000000000\)' -- "$omnisim" eval --model sphere_fig8b --state "$state" --json
expect 0 "" -- "$omnisim" simulate --model sphere_fig8b --init "$state" --t-end 1 --dt 0.5 -o "$tmp/run.csv"
head -1 "$tmp/run.csv" | grep -q "^t,omega1,omega2,omega3,gamma1,gamma2,gamma3,rate_w1,rate_w2,rate_w3,lambda_w1" ||
  { echo "FAIL: simulate header"; fail=1; }
[ "$(wc -l < "$tmp/run.csv")" = 4 ] || { echo "FAIL: simulate rows"; fail=1; }
[ $fail = 0 ] && echo "sphere CLI: all passed"
exit $fail
