#!/bin/bash
# A fit that does not converge says what to look at: the start of each log against the model's prediction at the
# reference parameters. The logs are simulate's own CSV (the spec's parameters, from rest, so the prediction is
# the log itself up to the unit changed here): angles and heading in degrees, positions in mm, the torques in
# mN m, one wheel's angle with the wrong sign, the time in ms. The hint names the cause, also when the fit converged to
# parameters that absorbed the unit; a clean log prints no hint.
set -u
omnisim="$1"
source "$(dirname "$0")/expect.sh"
"$omnisim" simulate --model kiwi3 --input tau_w1=0.05,tau_w2=-0.02,tau_w3=0.03 --t-end 3 --dt 0.01 -o "$tmp/sim.csv" 2> /dev/null || fail=1
# convert.py IN OUT FACTOR COLUMN...: the named columns times FACTOR (the others as they are).
cat > "$tmp/convert.py" << 'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
f = float(sys.argv[3]); cols = [rows[0].index(c) for c in sys.argv[4:]]
with open(sys.argv[2], "w") as out:
    for k, r in enumerate(rows):
        out.write(",".join(r if k == 0 else [repr(float(v) * f) if i in cols else v for i, v in enumerate(r)]) + "\n")
PY
convert() { python3 "$tmp/convert.py" "$@" || fail=1; }

# Degrees: the angles change 180/pi = 57.3 times as fast as predicted (printed with two digits: 57x).
convert "$tmp/sim.csv" "$tmp/deg.csv" 57.29577951308232 angle_w1 angle_w2 angle_w3 phi omega rate_w1 rate_w2 rate_w3
expect 1 "did not converge" -- "$omnisim" fit --model kiwi3 --log "$tmp/deg.csv" --free m0,J0 --quiet
for want in "hint: the logged wheel angles change 57x faster than predicted: degrees? (a mapping converts them: unit: deg" \
            "hint: the logged heading (phi) changes 57x faster than predicted: degrees?" \
            "hint: the logged yaw rate (omega) changes 57x faster than predicted: degrees? (a mapping converts them: unit: deg/s"; do
  grep -qF -- "$want" "$tmp/err" || { echo "FAIL: degrees: no '$want'"; cat "$tmp/err"; fail=1; }
done
grep -q "positions (x, y) 1x" "$tmp/err" || { echo "FAIL: degrees: the positions are not at 1x"; cat "$tmp/err"; fail=1; }
# Positions in millimetres: the fit converges (the wheel angles determine the masses), the hint is printed anyway.
convert "$tmp/sim.csv" "$tmp/mm.csv" 1000 x y v1 v2
expect 0 "" -- "$omnisim" fit --model kiwi3 --log "$tmp/mm.csv" --free m0,J0 --quiet
grep -qF "hint: the logged positions (x, y) change 1000x faster than predicted: millimetres? (unit: mm)" "$tmp/err" ||
  { echo "FAIL: millimetres not named"; cat "$tmp/err"; fail=1; }
# Torques logged in mN m: every motion is predicted 1000 times too large. The fit converges to a platform 1000x
# heavier (the log cannot tell), so the hint is what tells.
convert "$tmp/sim.csv" "$tmp/mnm.csv" 1000 tau_w1 tau_w2 tau_w3
expect 0 "" -- "$omnisim" fit --model kiwi3 --log "$tmp/mnm.csv" --free m0,J0 --quiet
grep -qF "hint: every signal is off by the same factor 0.001x: the inputs' unit (torques in N m: mN m is 1000x)" "$tmp/err" ||
  { echo "FAIL: the inputs' unit not named"; cat "$tmp/err"; fail=1; }
# One wheel's angle with the wrong sign.
convert "$tmp/sim.csv" "$tmp/sign.csv" -1 angle_w2 rate_w2
expect 1 "did not converge" -- "$omnisim" fit --model kiwi3 --log "$tmp/sign.csv" --free m0,J0 --quiet --max-iterations 5
grep -qF "hint: angle_w2 moves against its prediction at the start: its sign" "$tmp/err" || { echo "FAIL: the sign not named"; cat "$tmp/err"; fail=1; }
grep -q "hint: angle_w1 moves against" "$tmp/err" && { echo "FAIL: angle_w1 named for a sign it has right"; fail=1; }
# Time in milliseconds read as seconds: a 10 "s" time step (21 rows, the fewest a log may have at that step:
# every row of a 200 "s" log is simulated at 1 ms, so the log is kept short). --free none: nothing to converge.
awk -F, -v OFS=, 'NR == 1 { print; next } NR <= 22 { $1 = $1 * 1000; print }' "$tmp/sim.csv" > "$tmp/ms.csv"
expect 0 "" -- "$omnisim" fit --model kiwi3 --log "$tmp/ms.csv" --free none --quiet
grep -qF "hint: $tmp/ms.csv: the time step is 10 s: milliseconds read as seconds? (time: {column: t, unit: ms})" "$tmp/err" ||
  { echo "FAIL: milliseconds not named"; cat "$tmp/err"; fail=1; }
# Converged: no hint.
expect 0 "" -- "$omnisim" fit --model kiwi3 --log "$tmp/sim.csv" --free m0,J0 --quiet
grep -q "hint:" "$tmp/err" && { echo "FAIL: a converged fit printed hints"; cat "$tmp/err"; fail=1; }
[ $fail = 0 ] && echo "fit hints: all passed"
exit $fail
