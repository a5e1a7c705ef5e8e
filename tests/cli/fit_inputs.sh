#!/bin/bash
# omnisim fit: predicted inputs (inverse dynamics along the smoothed logged motion), --save-predictions and the
# mapping's fit: block. Logs
# simulated by omnisim itself (kiwi3 under smooth torques that vary in time): with the true parameters the torques
# the motion needs are the logged ones, up to the smoothing of the logged rates (cubic fits over +-50 ms of a
# motion whose inputs vary on a 0.5 s scale: well under 1 % of the torque amplitude).
set -u
omnisim="$1"
source "$(dirname "$0")/expect.sh"
make_log() {  # $1 name, $2 phase: torques of 0.03-0.05 N m amplitude, sampled as the simulation's output
  awk -v ph="$2" 'BEGIN { print "t,tau_w1,tau_w2,tau_w3"; for (i = 0; i <= 300; i++) { t = i * 0.01;
    printf "%.2f,%.8f,%.8f,%.8f\n", t, 0.05 * sin(2 * t + ph), -0.03 + 0.02 * cos(3 * t), 0.03 * sin(1.3 * t + 1 + ph) } }' > "$tmp/$1_in.csv"
  "$omnisim" simulate --model kiwi3 --input-csv "$tmp/$1_in.csv" --t-end 3 --dt 0.01 -o "$tmp/$1_sim.csv" > /dev/null 2>&1 || fail=1
  # simulate writes the inputs it applied; without its angle_ columns the fit compares the wheel rates, whose
  # predicted inputs need one derivative of the smoothed log, not two
  awk -F, -v OFS=, '!n { for (i = 1; i <= NF; ++i) keep[i] = $i !~ /^angle_/; n = NF }
    { s = ""; for (i = 1; i <= NF; ++i) if (keep[i]) s = s (s == "" ? "" : ",") $i; print s }' "$tmp/$1_sim.csv" > "$tmp/$1.csv"
}
make_log a 0
make_log b 0.7
mkdir -p "$tmp/pred"
expect 0 '"inputs":{"tau_w1":{"rms":' -- "$omnisim" fit --model kiwi3 --log "$tmp/a.csv" --free none --validate "$tmp/b.csv" --json --save-predictions "$tmp/pred"
grep -q '"validation_inputs_pooled":{"rms":' "$tmp/out" || { echo "FAIL: no pooled input figure"; cat "$tmp/out"; fail=1; }
# Every input's RMS below 1 % of the largest amplitude (5e-4 of 0.05 N m) and R^2 above 0.999, fitted and held out.
grep -o '"tau_w[123]":{"rms":[^}]*}' "$tmp/out" | sed 's/.*"rms":\([^,]*\),"r2":\(.*\)}/\1 \2/' > "$tmp/figures"
[ "$(wc -l < "$tmp/figures")" = 6 ] || { echo "FAIL: expected 6 input figures"; cat "$tmp/out"; fail=1; }
awk '{ if (!($1 < 5e-4 && $2 > 0.999)) { print "FAIL: predicted input rms " $1 ", r2 " $2; bad = 1 } } END { exit bad }' "$tmp/figures" || fail=1
# --save-predictions: one CSV per log named after its stem, the columns of the issue, one row per log row.
for stem in a b; do
  [ -f "$tmp/pred/$stem.csv" ] || { echo "FAIL: no $tmp/pred/$stem.csv"; fail=1; continue; }
  head -1 "$tmp/pred/$stem.csv" | grep -q '^t,.*rate_w1,rate_w1_pred,.*tau_w1,tau_w1_pred,tau_w2,tau_w2_pred,tau_w3,tau_w3_pred$' ||
    { echo "FAIL: $stem.csv header: $(head -1 "$tmp/pred/$stem.csv")"; fail=1; }
  [ "$(wc -l < "$tmp/pred/$stem.csv")" = 302 ] || { echo "FAIL: $stem.csv has $(wc -l < "$tmp/pred/$stem.csv") lines"; fail=1; }
done
ls -a "$tmp/pred" | grep -q 'tmp' && { echo "FAIL: --save-predictions left a temporary"; fail=1; }
# --inputs-from: only the later samples are compared; bad values and a missing folder are refused before any work.
expect 0 '"inputs_from":2.0' -- "$omnisim" fit --model kiwi3 --log "$tmp/a.csv" --free none --json --inputs-from 2
expect 2 "--inputs-from expects a non-negative time in seconds, got '-1'" -- "$omnisim" fit --model kiwi3 --log "$tmp/a.csv" --free none --inputs-from -1
expect 2 "--save-predictions: '$tmp/none' is not an existing folder" -- "$omnisim" fit --model kiwi3 --log "$tmp/a.csv" --free none --save-predictions "$tmp/none"
# A mapping's fit: block is the recommended fit: used where the command line gives nothing, overridden where it does.
printf 'fit:\n  free: [m0, J0]\n  set: {m0: 2.0}\n  robust: true\n  segment: 1.5\n' > "$tmp/fit.yaml"
expect 0 '"estimates":{"m0":[0-9.e+-]*,"J0":' -- "$omnisim" fit --model kiwi3 --log "$tmp/a.csv" --map "$tmp/fit.yaml" --json
grep -q '"outliers":{"huber":3.0' "$tmp/out" || { echo "FAIL: fit.robust not applied"; cat "$tmp/out"; fail=1; }
expect 0 '"estimates":{"J0":[0-9.e+-]*},' -- "$omnisim" fit --model kiwi3 --log "$tmp/a.csv" --map "$tmp/fit.yaml" --free J0 --json
printf 'fit:\n  free: none\n' > "$tmp/none.yaml"
expect 0 '"message":"nothing fitted (--free none)"' -- "$omnisim" fit --model kiwi3 --log "$tmp/a.csv" --map "$tmp/none.yaml" --json
# --set overrides the block's set entry by entry: m0 = 2.0 from the block, then 2.4 (the truth) from --set; with
# nothing free the inputs are then predicted as logged.
printf 'fit:\n  free: none\n  set: {m0: 2.0, J0: 0.03}\n' > "$tmp/set.yaml"
expect 0 '"inputs":{"tau_w1":{"rms":' -- "$omnisim" fit --model kiwi3 --log "$tmp/a.csv" --map "$tmp/set.yaml" --set m0=2.4 --json
grep -o '"tau_w1":{"rms":[^,]*' "$tmp/out" | awk -F: '{ if (!($3 < 5e-4)) { print "FAIL: --set did not override fit.set: rms " $3; exit 1 } }' || fail=1
for bad in "free: [mass]|2:10: error: field 'fit.free': expected a parameter of kiwi3" "free: 3|2:9: error: field 'fit.free': expected a list of parameters" \
           "set: {m0: heavy}|2:13: error: field 'fit.set.m0': expected a number" "set: {mass: 1}|2:9: error: field 'fit.set': expected a parameter" \
           "robust: maybe|2:11: error: field 'fit.robust': expected true or false" "segment: -1|2:12: error: field 'fit.segment': expected a positive number" \
           "segmnt: 2|2:3: error: field 'fit.segmnt': unknown key (valid keys: free, set, robust, segment)"; do
  printf 'fit:\n  %s\n' "${bad%%|*}" > "$tmp/bad.yaml"
  expect 2 "bad.yaml:${bad#*|}" -- "$omnisim" fit --model kiwi3 --log "$tmp/a.csv" --map "$tmp/bad.yaml" --json
done
printf 'fit: [m0]\n' > "$tmp/bad.yaml"
expect 2 "bad.yaml:1:6: error: field 'fit': expected a mapping with keys free, set, robust, segment" -- "$omnisim" fit --model kiwi3 --log "$tmp/a.csv" --map "$tmp/bad.yaml"
expect 2 "fit expects --free p1,p2,... (the parameters to estimate) or --free none" -- "$omnisim" fit --model kiwi3 --log "$tmp/a.csv"
# --equation-error: the regressor's least squares only, reported as such (m0 2.4, J0 0.03 within 0.5 % of this
# noise-free log: the derivatives of the smoothed rates are what limits it).
expect 0 '"message":"equation error only' -- "$omnisim" fit --model kiwi3 --log "$tmp/a.csv" --free m0,J0 --equation-error --json
grep -o '"estimates":{"m0":[^,]*,"J0":[^}]*' "$tmp/out" | sed 's/.*"m0":\([^,]*\),"J0":\(.*\)/\1 \2/' |
  awk '{ if (!($1 > 2.388 && $1 < 2.412 && $2 > 0.02985 && $2 < 0.03015)) { print "FAIL: --equation-error estimates " $0; exit 1 } }' || fail=1
# omnisim slip: the same log read through a wheel mapping and a pose mapping. A simulated run slips by 0 (the pose
# integrated from the rates by trapezoids at 10 ms against the simulated one: within 0.2 %); its pose scaled by
# 0.7 slips by 30 %.
"$omnisim" simulate --model kiwi3 --input tau_w1=0.05,tau_w2=-0.02,tau_w3=0.03 --t-end 3 --dt 0.01 -o "$tmp/s.csv" > /dev/null 2>&1 || fail=1
cp "$tmp/s.csv" "$tmp/slog.csv"  # with the inputs applied
printf 'description: as logged\n' > "$tmp/plain.yaml"
printf 'columns:\n  x: {column: x, scale: 0.7}\n  y: {column: y, scale: 0.7}\n' > "$tmp/scaled.yaml"
expect 0 '"slip":' -- "$omnisim" slip --model kiwi3 --log "$tmp/slog.csv" --map "$tmp/plain.yaml" --pose-map "$tmp/plain.yaml" --json
grep -o '"slip":[^,]*' "$tmp/out" | awk -F: '{ if (!($2 > -0.002 && $2 < 0.002)) { print "FAIL: slip of a simulated run " $2; exit 1 } }' || fail=1
expect 0 '"slip":' -- "$omnisim" slip --model kiwi3 --log "$tmp/slog.csv" --map "$tmp/plain.yaml" --pose-map "$tmp/scaled.yaml" --json
grep -o '"slip":[^,]*' "$tmp/out" | awk -F: '{ if (!($2 > 0.298 && $2 < 0.302)) { print "FAIL: slip of a pose scaled by 0.7: " $2; exit 1 } }' || fail=1
expect 0 'wheels 0.86[0-9]* m, pose 0.60[0-9]* m in 3 s: slip [23][09]' -- "$omnisim" slip --model kiwi3 --log "$tmp/slog.csv" --map "$tmp/plain.yaml" --pose-map "$tmp/scaled.yaml"
cut -d, -f1,5- "$tmp/slog.csv" > "$tmp/nopose.csv"  # without x, y, phi
expect 2 "has no x, y and phi" -- "$omnisim" slip --model kiwi3 --log "$tmp/nopose.csv" --map "$tmp/plain.yaml" --pose-map "$tmp/plain.yaml"
expect 2 "slip expects --model, at least one --log, --map and --pose-map" -- "$omnisim" slip --model kiwi3 --log "$tmp/slog.csv" --map "$tmp/plain.yaml"
exit $fail
