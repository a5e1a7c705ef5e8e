#!/bin/bash
# --plot's gnuplot script (OMNISIM_PLOT_SCRIPT keeps a copy), not its pixels: simulate draws the inputs it applied
# (an axle-torque panel of the tau_ columns), the path panel sets its own tick step (1-2-5, about four ticks, so
# equal axes cannot crowd the labels into "-0.50.40.3"), and the fit plot has a residual panel (logged -
# predicted) under each signal's panel. Both figures are drawn (PNG).
set -u
omnisim="$1"
source "$(dirname "$0")/expect.sh"
T102="tau_fl=0.05,tau_fr=0.25,tau_rl=-0.05,tau_rr=0.2"
OMNISIM_PLOT_SCRIPT="$tmp/sim.gp" expect 0 "" -- "$omnisim" simulate --model zeidis2019 --input "$T102" --t-end 2 --dt 0.01 -o "$tmp/z.csv" --plot "$tmp/z.png"
[ "$(head -c 4 "$tmp/z.png" | od -An -tx1 | tr -d ' ')" = "89504e47" ] || { echo "FAIL: simulate --plot drew no PNG"; fail=1; }
# The torque panel plots exactly the tau_ columns of the CSV (gnuplot's 1-based column numbers).
want=$(head -1 "$tmp/z.csv" | tr , '\n' | grep -n '^tau_' | cut -d: -f1 | sed 's/^/1:/' | tr '\n' ' ')
got=$(sed -n "/^set title 'axle torques'/,/^plot/p" "$tmp/sim.gp" | grep '^plot' | grep -o 'using 1:[0-9]*' | sed 's/using //' | tr '\n' ' ')
[ -n "$want" ] && [ "$want" = "$got" ] || { echo "FAIL: torque panel plots '$got', the CSV's tau_ columns are '$want'"; fail=1; }
# The path panel's tick step: the script's own nice() evaluated by gnuplot for ranges from 1e-3 to 1e3 m gives a
# 1-2-5 step with 2 to 5 steps across the range (at most 6 labels).
grep -q '^set xtics nice(STATS_max_x - STATS_min_x)$' "$tmp/sim.gp" && grep -q '^set ytics nice(STATS_max_y - STATS_min_y)$' "$tmp/sim.gp" ||
  { echo "FAIL: the path panel does not set its tick step"; fail=1; }
nice=$(grep '^nice(r) = ' "$tmp/sim.gp")
for r in 0.0021 0.35 0.6 1 7.3 19.9 40 1234; do
  step=$(gnuplot -e "$nice; print sprintf('%.10g', nice($r))" 2>&1)
  python3 -c 'import math, sys
r, s = float(sys.argv[1]), float(sys.argv[2])
m = s / 10 ** math.floor(math.log10(s) + 1e-9)
assert round(m, 9) in (1, 2, 5) and 2 <= r / s <= 5, (r, s)' "$r" "$step" || { echo "FAIL: tick step $step for a range of $r"; fail=1; }
done
# fit --plot: kiwi3's 9 signals in rows of 4: 3 rows of signals, each with a row of residuals under it.
"$omnisim" simulate --model kiwi3 --input tau_w1=0.05,tau_w2=-0.02,tau_w3=0.03 --param m0=3,J0=0.04 --t-end 3 --dt 0.01 -o "$tmp/k.csv" 2> /dev/null || fail=1
OMNISIM_PLOT_SCRIPT="$tmp/fit.gp" expect 0 "" -- "$omnisim" fit --model kiwi3 --log "$tmp/k.csv" --free m0,J0 --plot "$tmp/fit.png"
[ "$(head -c 4 "$tmp/fit.png" | od -An -tx1 | tr -d ' ')" = "89504e47" ] || { echo "FAIL: fit --plot drew no PNG"; fail=1; }
grep -q "^set multiplot layout 6,4 " "$tmp/fit.gp" || { echo "FAIL: fit plot layout"; grep multiplot "$tmp/fit.gp"; fail=1; }
python3 -c 'import re, sys
lines = open(sys.argv[1]).read().splitlines()
panels = []  # (title, plot line) in the order drawn; "next" for an empty panel
for k, l in enumerate(lines):
    if l == "set multiplot next": panels.append(("next", ""))
    elif l.startswith("set title "): panels.append((l[10:], next(x for x in lines[k:] if x.startswith("plot "))))
signals = ["angle_w1", "angle_w2", "angle_w3", "x", "y", "phi", "v1", "v2", "omega"]
assert len(panels) == 24, len(panels)
for g, s in enumerate(signals):
    row, col = divmod(g, 4)
    top, under = panels[8 * row + col], panels[8 * row + 4 + col]
    assert top[0] == "%sfit k.csv: %s%s" % ("\x27", s, "\x27"), top
    assert under[0] == "%sresidual %s (logged - predicted)%s" % ("\x27", s, "\x27"), under
    a, b = 2 + 2 * g, 3 + 2 * g
    assert "using 1:%d " % a in top[1] and "using 1:%d " % b in top[1], top
    assert "using 1:($%d - $%d)" % (a, b) in under[1], under
assert [p[0] for p in panels[17:20]] == ["next"] * 3 and [p[0] for p in panels[21:24]] == ["next"] * 3' "$tmp/fit.gp" ||
  { echo "FAIL: the residual panels are not under their signals"; fail=1; }
[ $fail = 0 ] && echo "plot panels: all passed"
exit $fail
