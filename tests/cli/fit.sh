#!/bin/bash
# omnisim fit: a fit of a log simulated by omnisim itself (kiwi3 with m0 and J0 changed), the JSON keys of
# docs/conventions.md section 7, every bad-log error (exit status 2, file:line:column), the same log in a ';'-separated
# layout with three header rows, and a non-converged fit (exit 1).
set -u
omnisim="$1"; root="$2"
source "$(dirname "$0")/expect.sh"
# 3 s from rest under constant torques, m0 = 3, J0 = 0.04 (defaults 2.4, 0.03).
"$omnisim" simulate --model kiwi3 --input tau_w1=0.05,tau_w2=-0.02,tau_w3=0.03 --param m0=3,J0=0.04 --t-end 3 --dt 0.01 -o "$tmp/sim.csv" || fail=1
cp "$tmp/sim.csv" "$tmp/log.csv"  # simulate writes the torques it applied (tau_w1..3)
expect 0 '"estimates":{"m0":' -- "$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --free m0,J0 --json
for key in '"std_errors":{' '"base_parameters":\[{"formula":' '"unidentifiable":\[' '"residual_rms":{"angle_w1"' '"converged":true' '"message":'; do
  grep -q -- "$key" "$tmp/out" || { echo "FAIL: fit JSON lacks $key"; cat "$tmp/out"; fail=1; }
done
# m0 back to 1e-4 relative from a noise-free log.
grep -o '"m0":[0-9.e+-]*' "$tmp/out" | head -1 | awk -F: '{ if ($2 < 2.9997 || $2 > 3.0003) { print "FAIL: m0 = " $2; exit 1 } }' || fail=1
# Bad logs.
cut -d, -f1-13 "$tmp/log.csv" | sed '1s/$/,tau_w2,tau_w3/; 2,$s/$/,0,0/' > "$tmp/nocol.csv"
expect 2 "missing column 'tau_w1'" -- "$omnisim" fit --model kiwi3 --log "$tmp/nocol.csv" --free m0
sed '5s/^\([^,]*\),[^,]*,/\1,nan,/' "$tmp/log.csv" > "$tmp/nan.csv"
expect 2 "nan.csv:5:.*expected a finite number" -- "$omnisim" fit --model kiwi3 --log "$tmp/nan.csv" --free m0
sed '7s/^\([^,]*\),[^,]*,/\1,inf,/' "$tmp/log.csv" > "$tmp/inf.csv"
expect 2 "inf.csv:7:.*expected a finite number" -- "$omnisim" fit --model kiwi3 --log "$tmp/inf.csv" --free m0
awk -F, -v OFS=, 'NR == 10 { $1 = "0.05" } { print }' "$tmp/log.csv" > "$tmp/back.csv"
expect 2 "back.csv:10:1: error: column 't': time 0.05 is before" -- "$omnisim" fit --model kiwi3 --log "$tmp/back.csv" --free m0
awk -F, -v OFS=, 'NR == 10 { $1 = "0.07" } { print }' "$tmp/log.csv" > "$tmp/dup.csv"
expect 2 "dup.csv:10:1: error: column 't': duplicate time 0.07" -- "$omnisim" fit --model kiwi3 --log "$tmp/dup.csv" --free m0
head -20 "$tmp/log.csv" > "$tmp/short.csv"
expect 2 "too few samples: 19 rows" -- "$omnisim" fit --model kiwi3 --log "$tmp/short.csv" --free m0
printf 'columns:\n  phi: {column: phi, unit: mm}\n' > "$tmp/badunit.yaml"
expect 2 "badunit.yaml:2:.*unit 'mm' is a length; 'phi' is an angle" -- "$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --map "$tmp/badunit.yaml" --free m0
printf 'columns:\n  heading: {column: phi}\n' > "$tmp/badname.yaml"
expect 2 "badname.yaml:2:3: error: field 'columns.heading': model kiwi3 has no signal 'heading'" -- "$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --map "$tmp/badname.yaml" --free m0
expect 2 "unknown parameter 'mass'" -- "$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --free mass
expect 2 "is geometry" -- "$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --free L
expect 2 "cannot open" -- "$omnisim" fit --model kiwi3 --log "$tmp/none.csv" --free m0
# A mapping that renames and converts: t in ms, phi in degrees.
awk -F, -v OFS=, 'NR == 1 { $1 = "time_ms"; $4 = "heading_deg"; print; next } { $1 = $1 * 1000; $4 = $4 * 180 / 3.141592653589793; print }' "$tmp/log.csv" > "$tmp/renamed.csv"
printf 'time: {column: time_ms, unit: ms}\ncolumns:\n  phi: {column: heading_deg, unit: deg}\n' > "$tmp/map.yaml"
expect 0 '"converged":true' -- "$omnisim" fit --model kiwi3 --log "$tmp/renamed.csv" --map "$tmp/map.yaml" --free m0,J0 --json
# --plot: a PNG of logged vs predicted, written atomically (no temporary left beside it); a bad extension or folder
# is refused before any work.
expect 0 '"converged":true' -- "$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --free m0,J0 --json --plot "$tmp/fit.png"
[ "$(head -c 4 "$tmp/fit.png" | od -An -tx1 | tr -d ' ')" = "89504e47" ] || { echo "FAIL: --plot wrote no PNG"; fail=1; }
ls "$tmp" | grep -q 'fit.png.tmp' && { echo "FAIL: --plot left a temporary"; fail=1; }
expect 2 "--plot expects a file name ending in .png or .svg" -- "$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --free m0 --plot "$tmp/fit.pdf"
expect 2 "--plot: the folder .* does not exist" -- "$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --free m0 --plot "$tmp/no/such/fit.png"
# --robust: the report counts the outliers; --huber needs a positive number.
expect 0 '"outliers":{"huber":3.0,"residuals":' -- "$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --free m0,J0 --json --robust
expect 2 "--huber expects a positive threshold in noise sigmas, got '-1'" -- "$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --free m0 --huber -1
# --progress: a line per iteration on stderr; stdout stays one JSON document.
"$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --free m0,J0 --json --progress > "$tmp/p.out" 2> "$tmp/p.err" || fail=1
grep -q '^fit: iteration 0: cost ' "$tmp/p.err" || { echo "FAIL: --progress printed no iteration line on stderr"; cat "$tmp/p.err"; fail=1; }
[ "$(wc -l < "$tmp/p.out")" = 1 ] && head -c 1 "$tmp/p.out" | grep -q '{' || { echo "FAIL: --progress polluted stdout"; cat "$tmp/p.out"; fail=1; }
expect 2 "--progress and --quiet exclude each other" -- "$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --free m0 --progress --quiet
# Another logger's layout (the Festo Robotino's): ';' with a trailing ';', description and unit rows above the names.
{ echo "omnisim log;"; echo "s;m;m;rad;"; sed 's/,/;/g; s/$/;/' "$tmp/log.csv"; } > "$tmp/semi.csv"
printf 'delimiter: ";"\nheader_rows: 3\nnames_row: 3\n' > "$tmp/semi.yaml"
expect 0 '"converged":true' -- "$omnisim" fit --model kiwi3 --log "$tmp/semi.csv" --map "$tmp/semi.yaml" --free m0,J0 --json
grep -o '"m0":[0-9.e+-]*' "$tmp/out" | head -1 | awk -F: '{ if ($2 < 2.9997 || $2 > 3.0003) { print "FAIL: ;-separated log: m0 = " $2; exit 1 } }' || fail=1
printf 'header_rows: 3\n' > "$tmp/nodelim.yaml"
expect 2 "semi.csv:3:2: error: the names row is one column holding ';': expected comma-separated names" -- "$omnisim" fit --model kiwi3 --log "$tmp/semi.csv" --map "$tmp/nodelim.yaml" --free m0
printf 'header_rows: 0\n' > "$tmp/badrows.yaml"
expect 2 "badrows.yaml:1:14: error: field 'header_rows': expected a whole number from 1 to 1000" -- "$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --map "$tmp/badrows.yaml" --free m0
# A gap longer than the mapping allows: 0.5 s added to every time from line 13 on; named at the row after it.
awk -F, -v OFS=, 'NR >= 13 { $1 = $1 + 0.5 } { print }' "$tmp/log.csv" > "$tmp/gap.csv"
printf 'max_gap: {value: 50, unit: ms}\n' > "$tmp/gap.yaml"
expect 2 "gap.csv:13:1: error: column 't': time step of 0.51 s since line 12 (t = 0.1 s, now 0.61 s); expected a gap of at most 50 ms (max_gap, .*gap.yaml:1:1)" -- "$omnisim" fit --model kiwi3 --log "$tmp/gap.csv" --map "$tmp/gap.yaml" --free m0
# An unsigned column given the sign of another (sign_from) holds a negative value (tau_w2 = -0.02; its field
# found from the header).
field=$(head -1 "$tmp/log.csv" | tr , '\n' | grep -n '^tau_w2$' | cut -d: -f1)
col=$(sed -n 2p "$tmp/log.csv" | awk -F, -v f="$field" '{ n = 1; for (k = 1; k < f; ++k) n += length($k) + 1; print n }')
printf 'columns:\n  tau_w2: {column: tau_w2, sign_from: tau_w1}\n' > "$tmp/sign.yaml"
expect 2 "log.csv:2:$col: error: column 'tau_w2': expected a magnitude >= 0 (the mapping gives 'tau_w2' the sign of column 'tau_w1'), got -0.02" -- "$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --map "$tmp/sign.yaml" --free m0
# --free none: nothing fitted; the true parameters predict the log open loop from its first sample (R^2 ~ 1:
# the same model and integrator, the start velocities from the smoothed log), the defaults (m0 2.4, J0 0.03
# against 3, 0.04) clearly less. --validate is repeatable; each log is one entry of "validation".
expect 0 '"validation":\[{"file":' -- "$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --free none --set m0=3,J0=0.04 --validate "$tmp/log.csv" --validate "$tmp/log.csv" --json
python3 -c 'import json, sys
d = json.load(open(sys.argv[1]))
assert d["estimates"] == {} and len(d["validation"]) == 2, d
for v in d["validation"]:
    for n, s in v["signals"].items():
        assert s["r2"] > 0.9999 and s["nrmse_fit"] > 99, (n, s)
    assert "segment_restart" in v and v["dropped_rows"] == 0 and v["missing_samples"] == {}
assert d["fit"][0]["signals"]["phi"]["rms"] < 1e-3, d["fit"]' "$tmp/out" || { echo "FAIL: --free none with the true parameters"; cat "$tmp/out"; fail=1; }
expect 0 '"validation":\[{"file":' -- "$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --free none --validate "$tmp/log.csv" --json
python3 -c 'import json, sys
d = json.load(open(sys.argv[1]))
assert min(s["r2"] for s in d["validation"][0]["signals"].values()) < 0.99, d["validation"]' "$tmp/out" || { echo "FAIL: --free none with wrong parameters predicts too well"; cat "$tmp/out"; fail=1; }
expect 0 'open loop from the first sample' -- "$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --free none --validate "$tmp/log.csv"
# non_increasing_times: drop: the duplicated time of line 10 is dropped and counted.
printf 'non_increasing_times: drop\n' > "$tmp/drop.yaml"
expect 0 '"dropped_rows":1' -- "$omnisim" fit --model kiwi3 --log "$tmp/dup.csv" --map "$tmp/drop.yaml" --free m0,J0 --json
printf 'non_increasing_times: skip\n' > "$tmp/baddrop.yaml"
expect 2 "baddrop.yaml:1:23: error: field 'non_increasing_times': expected 'error'" -- "$omnisim" fit --model kiwi3 --log "$tmp/dup.csv" --map "$tmp/baddrop.yaml" --free m0
# Not converged: Ceres' own message, exit status 1.
expect 1 "did not converge: Maximum number of iterations reached" -- "$omnisim" fit --model kiwi3 --log "$tmp/log.csv" --set m0=20 --free m0,J0 --max-iterations 1
exit $fail
