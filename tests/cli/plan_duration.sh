#!/bin/bash
# plan --duration / --speed: the built-in paths (Borisov Eq. 4.6, 4.7; 1 s in the paper) run slower. The path
# scaled in time reaches the same end pose, its velocities scale by 1/T and, for a model without friction (every
# term of the equations quadratic in the rates), its torques by 1/T^2; --speed V gives the duration length / V
# with the length of Eq. 4.7's path integrated here by the trapezoidal rule over its period (exponentially
# accurate for a smooth periodic integrand: another method than plan's Simpson in time); bad values exit 2 and
# write nothing.
set -u
omnisim="$1"
source "$(dirname "$0")/expect.sh"
M="--model borisov2015_mecanum"
expect 0 "" -- "$omnisim" plan $M --trajectory sine --t-end 1 --dt 0.25 -o "$tmp/t1.csv"
expect 0 "plan: sine in 4 s" -- "$omnisim" plan $M --trajectory sine --duration 4 --t-end 4 --dt 1 -o "$tmp/t4.csv"
python3 -c 'import csv, sys
a = list(csv.DictReader(open(sys.argv[1]))); b = list(csv.DictReader(open(sys.argv[2])))
assert len(a) == len(b) == 5
for ra, rb in zip(a, b):  # row k: t = k / 4 (T = 1) and t = k (T = 4), the same point of the path
    for k in ("x", "y", "phi"):
        assert abs(float(ra[k]) - float(rb[k])) < 1e-12, (k, ra[k], rb[k])
    for k in ("xdot", "ydot", "phidot"):
        assert abs(float(ra[k]) / 4 - float(rb[k])) < 1e-12, (k, ra[k], rb[k])
    for k in ("tau_w1", "tau_w2", "tau_w3", "tau_w4", "xddot", "phiddot"):
        assert abs(float(ra[k]) / 16 - float(rb[k])) <= 1e-12 * max(1, abs(float(ra[k]))), (k, ra[k], rb[k])
assert abs(float(b[-1]["x"]) - 1) < 1e-12' "$tmp/t1.csv" "$tmp/t4.csv" || { echo "FAIL: the path in 4 s is not the path in 1 s slowed down"; fail=1; }
# --speed 0.5 on Eq. 4.7 (R = 0.1, l0 = 1): x = l0 s, y = R sin(2 pi s), length = int_0^1 sqrt(l0^2 + (2 pi R cos 2 pi s)^2) ds.
expect 0 "plan: sine in .* s (.* m at a mean 0.5 m/s)" -- "$omnisim" plan $M --trajectory sine --speed 0.5 --t-end 1 --dt 0.5 -o "$tmp/v.csv"
python3 -c 'import re, sys, math
T = float(re.search(r"sine in (\S+) s", open(sys.argv[1]).read()).group(1))
n = 256
L = sum(math.hypot(1.0, 2 * math.pi * 0.1 * math.cos(2 * math.pi * k / n)) for k in range(n)) / n
assert abs(T - L / 0.5) < 1e-9 * T, (T, L / 0.5)' "$tmp/err" || { echo "FAIL: --speed duration"; cat "$tmp/err"; fail=1; }
expect 0 "plan: line-rotate in 3 s" -- "$omnisim" plan $M --trajectory line-rotate --duration 3 --track --init x=0.01 --t-end 3 --dt 0.5 -o "$tmp/track.csv"
# Bad values: exit 2, a clear message, no output.
for bad in "--duration 0" "--duration -2" "--duration abc" "--duration inf" "--duration 1e9"; do
  expect 2 "--duration: expected the path's duration in seconds, a number in (0, 1e6], got" -- "$omnisim" plan $M --trajectory sine $bad --t-end 1 --dt 0.5 -o "$tmp/no.csv"
done
for bad in "--speed 0" "--speed -1" "--speed nan" "--speed fast"; do
  expect 2 "--speed: expected the mean speed of the reference point along the path in m/s, a positive number, got" -- "$omnisim" plan $M --trajectory sine $bad --t-end 1 --dt 0.5 -o "$tmp/no.csv"
done
expect 2 "--speed 1e-09: the path would take .* s; expected at most 1e6 s" -- "$omnisim" plan $M --trajectory sine --speed 1e-09 --t-end 1 --dt 0.5 -o "$tmp/no.csv"
expect 2 "--duration and --speed exclude each other" -- "$omnisim" plan $M --trajectory sine --duration 2 --speed 1 --t-end 1 --dt 0.5 -o "$tmp/no.csv"
expect 2 "--speed: the line-rotate path does not move the reference point (l0 = 0: a turn on the spot); give --duration instead" -- \
  "$omnisim" plan $M --trajectory line-rotate --set l0=0 --speed 1 --t-end 1 --dt 0.5 -o "$tmp/no.csv"
printf 't,x,y,phi\n0,0,0,0\n1,1,0,0\n2,2,0,0\n3,3,0,0\n' > "$tmp/poses.csv"
expect 2 "--duration applies to line-rotate and sine; a CSV of poses has its own times" -- "$omnisim" plan $M --trajectory "$tmp/poses.csv" --duration 2 --t-end 1 --dt 0.5 -o "$tmp/no.csv"
[ -e "$tmp/no.csv" ] && { echo "FAIL: bad input wrote an output"; fail=1; }
[ $fail = 0 ] && echo "plan --duration/--speed: all passed"
exit $fail
