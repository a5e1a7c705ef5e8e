#!/bin/bash
# omnisim fit --model path/to/spec.yaml: a robot written here (not bundled) is derived, compiled, cached and fitted
# like a compiled-in one. The spec is the kiwi3 layout under another name, so the compiled-in kiwi3 is the
# reference: on the same log both fits give the same numbers (every number of the JSON report to 1e-12 relative;
# the JSON prints 17 significant digits) and recover the parameters the log was simulated with.
set -u
omnisim="$1"
source "$(dirname "$0")/expect.sh"
export OMNIGEN_CACHE_DIR="$tmp/cache"
cat > "$tmp/my_robot.yaml" <<'SPEC'
# A three-wheeled robot of our own: omniwheels at 120deg on a ring of radius L.
name: my_robot
parameters:
  m0: {value: 2.4, unit: kg, description: platform mass}
  J0: {value: 0.03, unit: kg m^2, description: platform yaw inertia about its centre of mass}
  mw: {value: 0.2, unit: kg, description: wheel mass}
  Ja: {value: 9.0e-5, unit: kg m^2, description: wheel axial inertia}
  Jd: {value: 5.0e-5, unit: kg m^2, description: wheel diametral inertia}
  r: {value: 0.03, unit: m, description: wheel radius}
  L: {value: 0.15, unit: m, description: distance of the wheel centres from O}
platform: {mass: m0, inertia: J0}
wheels:
  - {name: w1, position: [L, 0], drive_angle: 90deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: w2, position: [-L/2, L*sqrt(3)/2], drive_angle: 210deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: w3, position: [-L/2, -L*sqrt(3)/2], drive_angle: 330deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
SPEC
# 3 s from rest under constant torques with m0 = 3, J0 = 0.04 (spec values 2.4, 0.03).
"$omnisim" simulate --model kiwi3 --input tau_w1=0.05,tau_w2=-0.02,tau_w3=0.03 --param m0=3,J0=0.04 --t-end 3 --dt 0.01 -o "$tmp/sim.csv" || fail=1
cp "$tmp/sim.csv" "$tmp/log.csv"  # simulate writes the torques it applied (tau_w1..3)

expect 0 '"converged":true' -- "$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --free m0,J0 --json
cp "$tmp/out" "$tmp/bundled.json"
expect 0 "compiling the model of" -- "$omnisim" fit --model "$tmp/my_robot.yaml" --log "$tmp/log.csv" --free m0,J0 --json
cp "$tmp/out" "$tmp/path.json"
grep -q '"model":"my_robot"' "$tmp/path.json" || { echo "FAIL: the spec-path fit is not of my_robot"; cat "$tmp/path.json"; fail=1; }
# The same numbers, in the same order.
numbers() { sed 's/"[^"]*"//g' "$1" | grep -oE '[-+]?[0-9][0-9.]*(e[-+]?[0-9]+)?'; }
paste <(numbers "$tmp/bundled.json") <(numbers "$tmp/path.json") > "$tmp/pairs"
[ "$(wc -l < "$tmp/pairs")" -ge 10 ] || { echo "FAIL: too few numbers in the reports"; cat "$tmp/bundled.json"; fail=1; }
# 1e-12 relative, plus 1e-15 absolute: the residual figures of this noise-free fit sit at the rounding floor
# (1e-14..1e-9), where two compilations of one header (the cache's c++ -O2, this build's flags, e.g. the sanitizers'
# -O1) round differently (measured: 2e-19 apart).
awk '{ a = $1; b = $2; d = a - b; if (d < 0) d = -d; m = (a < 0 ? -a : a);
       if (NF != 2 || d > 1e-12 * m + 1e-15) { print "FAIL: compiled-in " a " vs spec path " b; bad = 1 } } END { exit bad }' "$tmp/pairs" || fail=1
# The parameters the log was made with, to 1e-4 relative (noise-free log).
grep -o '"m0":[0-9.e+-]*' "$tmp/path.json" | head -1 | awk -F: '{ if ($2 < 2.9997 || $2 > 3.0003) { print "FAIL: m0 = " $2; exit 1 } }' || fail=1
grep -o '"J0":[0-9.e+-]*' "$tmp/path.json" | head -1 | awk -F: '{ if ($2 < 0.039996 || $2 > 0.040004) { print "FAIL: J0 = " $2; exit 1 } }' || fail=1
# The second run loads the cache; a spec error is the spec's file:line:column; a model without regressor is refused.
expect 0 '"converged":true' -- "$omnisim" fit --model "$tmp/my_robot.yaml" --log "$tmp/log.csv" --free m0,J0 --json
grep -q "compiling" "$tmp/err" && { echo "FAIL: the second run recompiled"; fail=1; }
sed 's/mass: m0, inertia: J0/mass: m0, inertia: J9/' "$tmp/my_robot.yaml" > "$tmp/broken.yaml"
expect 2 "broken.yaml:11:.*undefined parameter 'J9'" -- "$omnisim" fit --model "$tmp/broken.yaml" --log "$tmp/log.csv" --free m0
expect 2 "has no inertial-parameter regressor" -- "$omnisim" fit --model sphere_fig8b --log "$tmp/log.csv" --free m0
exit $fail
