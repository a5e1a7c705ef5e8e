#!/bin/bash
# omnisim simulate writes the wheel angles (angle_<wheel>, integrated alongside the model) and the inputs it applied
# (tau_<wheel>), so its CSV goes straight back into omnisim fit: simulated with changed parameters, fitted from the
# spec's values, the parameters come back. Also: the angle columns are the integral of the rate columns (Simpson's
# rule on the CSV itself, an independent quadrature) for every method and formalism; the input columns are the
# inputs held as asked.
set -u
omnisim="$1"
source "$(dirname "$0")/expect.sh"

# 1. kiwi3 under constant torques with m0 = 3, J0 = 0.04 (spec values 2.4, 0.03), fitted from the CSV as written.
expect 0 "" -- "$omnisim" simulate --model kiwi3 --input tau_w1=0.05,tau_w2=-0.02,tau_w3=0.03 --param m0=3,J0=0.04 --t-end 3 --dt 0.01 -o "$tmp/k.csv"
head -1 "$tmp/k.csv" | grep -q ',angle_w1,angle_w2,angle_w3,tau_w1,tau_w2,tau_w3$' || { echo "FAIL: kiwi3 CSV header"; head -1 "$tmp/k.csv"; fail=1; }
expect 0 '"converged":true' -- "$omnisim" fit --model kiwi3 --log "$tmp/k.csv" --free m0,J0 --json
# Noise-free: the log is DOPRI5 at rtol 1e-10, the fit's model RK4 on the 10 ms samples; measured 4e-10 relative
# for m0 and 3e-14 for J0. 1e-7 leaves that discretisation a factor 250 and is 1e6 below the 25 % offset of the start.
python3 -c 'import json, sys
d = json.load(open(sys.argv[1]))
e = d["estimates"]
assert abs(e["m0"] / 3 - 1) < 1e-7 and abs(e["J0"] / 0.04 - 1) < 1e-7, e
assert "angle_w1" in d["residual_rms"], d["residual_rms"]' "$tmp/out" || { echo "FAIL: kiwi3 fit of its own simulation"; cat "$tmp/out"; fail=1; }

# 2. borisov2015_mecanum under torques that ramp between samples (--input-csv, --hold linear), m = 4, I_O = 0.009
# (spec: 3.581, 0.00783). The fit interpolates logged inputs linearly, which is this hold exactly.
printf 't,tau_w1,tau_w2,tau_w3,tau_w4\n0,0.05,-0.02,0.03,0.01\n1,-0.03,0.04,0.02,-0.05\n2,0.02,0.03,-0.04,0.03\n3,0,-0.02,0.05,0.02\n' > "$tmp/in.csv"
expect 0 "" -- "$omnisim" simulate --model borisov2015_mecanum --input-csv "$tmp/in.csv" --hold linear --param m=4,I_O=0.009 --t-end 3 --dt 0.01 -o "$tmp/b.csv"
expect 0 '"converged":true' -- "$omnisim" fit --model borisov2015_mecanum --log "$tmp/b.csv" --free m,I_O --json
# Measured 5e-9 relative for m; 1e-7 as above.
python3 -c 'import json, sys
e = json.load(open(sys.argv[1]))["estimates"]
assert abs(e["m"] / 4 - 1) < 1e-7 and abs(e["I_O"] / 0.009 - 1) < 1e-7, e' "$tmp/out" || { echo "FAIL: mecanum fit of its own simulation"; cat "$tmp/out"; fail=1; }
# The input columns: at t = 0.5 s halfway along the first ramp (0.05 -> -0.03 is 0.01), and the columns of the file.
python3 -c 'import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
r = next(r for r in rows if abs(float(r["t"]) - 0.5) < 1e-12)
want = {"tau_w1": 0.01, "tau_w2": 0.01, "tau_w3": 0.025, "tau_w4": -0.02}
assert all(abs(float(r[k]) - v) < 1e-15 for k, v in want.items()), r' "$tmp/b.csv" || { echo "FAIL: input columns"; fail=1; }

# 3. angle_<w> = integral of rate_<w> from 0: composite Simpson over the CSV's 1 ms rows (error h^4 max|d4 rate| / 180
# per second), for each method and for formalisms whose rates are states (chaplygin, pseudoinverse) and not (quasi).
# The angles reach 40 rad in the 1 s; measured |angle - Simpson| 2e-10 (dopri5), 5e-10 (rk4: fixed 1 ms steps), 2e-8
# (ros2, order 2 at its default rtol 1e-8). Bounds: 1e-10 relative (4e-9 rad), 1e-8 relative for ros2.
T102="tau_fl=0.05,tau_fr=0.25,tau_rl=-0.05,tau_rr=0.2"
for run in "dopri5 quasi" "rk4 quasi" "ros2 quasi" "dopri5 chaplygin" "ros2 pseudoinverse"; do
  set -- $run
  expect 0 "" -- "$omnisim" simulate --model zeidis2019 --formalism $2 --method $1 --init v1=0.2,omega=0.5 --input "$T102" --t-end 1 --dt 0.001 -o "$tmp/a.csv"
  tol=1e-10; [ "$1" = ros2 ] && tol=1e-8
  python3 -c 'import csv, sys
rows = list(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#")))  # the reactions note
tol = float(sys.argv[2])
wheels = [k[5:] for k in rows[0] if k.startswith("rate_")]
assert wheels == ["fl", "fr", "rl", "rr"], wheels
h = float(rows[1]["t"]) - float(rows[0]["t"])
n = len(rows) - 1
assert n % 2 == 0
for w in wheels:
    r = [float(x["rate_" + w]) for x in rows]
    simpson = h / 3 * (r[0] + r[n] + 4 * sum(r[1:n:2]) + 2 * sum(r[2:n-1:2]))
    a = float(rows[-1]["angle_" + w])
    assert float(rows[0]["angle_" + w]) == 0, w
    assert abs(a - simpson) < tol * max(1, abs(a)), (w, a, simpson)' "$tmp/a.csv" $tol || { echo "FAIL: $1 $2: angle_ is not the integral of rate_"; fail=1; }
done

# 4. A sphere model writes its wheel angles and inputs too.
state=omega1=0.7,omega2=-0.4,omega3=1.1,gamma1=0.3,gamma2=0.4,gamma3=0.8660254037844386
expect 0 "" -- "$omnisim" simulate --model sphere_fig8b --init "$state" --t-end 1 --dt 0.5 -o "$tmp/s.csv"
head -1 "$tmp/s.csv" | grep -q ',angle_w1,angle_w2,angle_w3,tau_w1,tau_w2,tau_w3' || { echo "FAIL: sphere CSV header"; head -1 "$tmp/s.csv"; fail=1; }
[ $fail = 0 ] && echo "simulate -> fit: all passed"
exit $fail
