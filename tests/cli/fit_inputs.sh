#!/bin/bash
# omnisim fit: predicted inputs (inverse dynamics along the smoothed logged motion) and --save-predictions. Logs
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
  paste -d, "$tmp/$1_sim.csv" <(cut -d, -f2- "$tmp/$1_in.csv") > "$tmp/$1.csv"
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
exit $fail
