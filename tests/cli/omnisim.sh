#!/bin/bash
# omnisim's contract: compiled-in models (one per bundled spec), eval JSON keys, simulate CSV header and values
# (zeidis2019 under Zeidis' torques (102) against the first-principles reference at t = 1 s), and exit status 2
# with a clear message for bad input, writing nothing.
set -u
omnisim="$1"; root="$2"
source "$(dirname "$0")/expect.sh"
"$omnisim" list > "$tmp/list"
for spec in "$root"/specs/*.yaml; do
  grep -q "^$(basename "$spec" .yaml) " "$tmp/list" || { echo "FAIL: $(basename "$spec") is not compiled into omnisim"; fail=1; }
done
T102="tau_fl=0.05,tau_fr=0.25,tau_rl=-0.05,tau_rr=0.2"
expect 0 '"xdot":{"x":' -- "$omnisim" eval --model zeidis2019 --state v1=0.5 --input "$T102" --json
for key in '"wheel_rates":{"rate_fl"' '"reactions":{"lambda_fl"' '"energy":'; do
  grep -q -- "$key" "$tmp/out" || { echo "FAIL: eval JSON lacks $key"; fail=1; }
done
# Contact (docs/contact.md): JSON keys, the summary line on stderr, and the pseudo-inverse model's note.
expect 0 '"normal_loads":{"N_w1"' -- "$omnisim" eval --model borisov2015_mecanum --state v1=0.5,omega=1 --input tau_w1=0.05 --json
for key in '"contact_forces":{"w1":\[' '"utilisation":{"util_w1"'; do
  grep -q -- "$key" "$tmp/out" || { echo "FAIL: eval JSON lacks $key"; fail=1; }
done
expect 0 '"normal_loads":null' -- "$omnisim" eval --model zeidis2019 --formalism pseudoinverse --state v1=0.5 --json
grep -q "has no constraint forces" "$tmp/err" || { echo "FAIL: pseudoinverse eval does not say it has no constraint forces"; fail=1; }
expect 2 "unknown model 'nosuch'" -- "$omnisim" eval --model nosuch --state x=0
expect 2 "unknown name 'speed'" -- "$omnisim" eval --model kiwi3 --state speed=1
expect 2 "expected one of: x, y, phi, v1, v2, omega" -- "$omnisim" eval --model kiwi3 --state speed=1
expect 2 "expected a finite number" -- "$omnisim" eval --model kiwi3 --state v1=fast
expect 2 "unknown option '--bogus'" -- "$omnisim" eval --model kiwi3 --bogus 1
expect 2 "unknown command" -- "$omnisim" frobnicate
# The command line (CLI11, docs/cli.md): every command's help has its options; refused: an option given twice, a
# stray word, a value missing, fit's --robust with --huber, fit's --segment and --max-iterations not numbers.
for c in eval simulate plan fit slip; do
  expect 0 "usage: omnisim $c --model M" -- "$omnisim" $c --help
  grep -q -- "--model M  *a compiled-in model" "$tmp/out" || { echo "FAIL: omnisim $c --help does not describe --model"; fail=1; }
done
expect 2 "omnisim simulate: error: option --dt is given more than once" -- "$omnisim" simulate --model kiwi3 --t-end 1 --dt 0.5 --dt 0.25 -o "$tmp/twice.csv"
[ -e "$tmp/twice.csv" ] && { echo "FAIL: output written for a refused command line"; fail=1; }
expect 2 "omnisim eval: error: unexpected argument 'v1=1'" -- "$omnisim" eval --model kiwi3 v1=1
expect 2 "omnisim eval: error: option --state expects a value" -- "$omnisim" eval --model kiwi3 --state
expect 0 "dx/dt = 0.5" -- "$omnisim" eval --model=kiwi3 --state=v1=0.5
expect 2 "omnisim fit: error: --robust excludes --huber" -- "$omnisim" fit --model kiwi3 --log x.csv --robust --huber 2
expect 2 "omnisim fit: error: --segment expects a positive length in seconds, got 'long'" -- "$omnisim" fit --model kiwi3 --log x.csv --segment long
expect 2 "omnisim fit: error: --max-iterations expects a whole number from 1 to 1000000, got '2.5'" -- "$omnisim" fit --model kiwi3 --log x.csv --max-iterations 2.5
expect 2 "0 < --dt <= --t-end" -- "$omnisim" simulate --model kiwi3 --t-end 1 --dt -1 -o "$tmp/bad.csv"
[ -e "$tmp/bad.csv" ] && { echo "FAIL: output written for bad input"; fail=1; }
expect 0 "" -- "$omnisim" simulate --model zeidis2019 --input "$T102" --t-end 1 --dt 0.25 --rtol 1e-12 -o "$tmp/z.csv"
head -1 "$tmp/z.csv" | grep -q '^t,x,y,phi,v1,v2,omega,rate_fl,rate_fr,rate_rl,rate_rr,lambda_fl,lambda_fr,lambda_rl,lambda_rr,N_fl,Fx_fl,Fy_fl,N_fr,Fx_fr,Fy_fr,N_rl,Fx_rl,Fy_rl,N_rr,Fx_rr,Fy_rr,angle_fl,angle_fr,angle_rl,angle_rr,tau_fl,tau_fr,tau_rl,tau_rr$' ||
  { echo "FAIL: CSV header"; head -1 "$tmp/z.csv"; fail=1; }
# zz_fig4_exact_102.json, snapshots_tight_tolerance at t = 1: x_c, y_c, psi.
tail -1 "$tmp/z.csv" | awk -F, '{ dx = $2 - 0.22617725672576994; dy = $3 - 0.361243098586712; dp = $4 - 7.248244314155018;
  if (dx < 0) dx = -dx; if (dy < 0) dy = -dy; if (dp < 0) dp = -dp;
  if (dx > 1e-8 || dy > 1e-8 || dp > 1e-7) { print "FAIL: t = 1 s state " $2 ", " $3 ", " $4; exit 1 } }' || fail=1
expect 0 "" -- "$omnisim" simulate --model zeidis2019 --input "$T102" --t-end 1 --dt 0.25 --method ros2 --rtol 1e-10 -o "$tmp/r.csv"
# The implicit method agrees with the reference at t = 1 s to 1e-6 (order 2 at rtol 1e-10).
tail -1 "$tmp/r.csv" | awk -F, '{ dx = $2 - 0.22617725672576994; dy = $3 - 0.361243098586712;
  if (dx < 0) dx = -dx; if (dy < 0) dy = -dy; if (dx > 1e-6 || dy > 1e-6) { print "FAIL: ros2 t = 1 s state " $2 ", " $3; exit 1 } }' || fail=1
[ "$(wc -l < "$tmp/z.csv")" = 6 ] || { echo "FAIL: expected 5 rows at t = 0, 0.25, ..., 1"; fail=1; }
expect 0 "" -- "$omnisim" plan --model borisov2015_mecanum --trajectory sine --set R=0.1,l0=1 --t-end 1 --dt 0.5 -o "$tmp/p.csv"
head -1 "$tmp/p.csv" | grep -q '^t,x,y,phi,xdot,ydot,phidot,xddot,yddot,phiddot,tau_w1,tau_w2,tau_w3,tau_w4,lambda_w1,lambda_w2,lambda_w3,lambda_w4,N_w1,Fx_w1,Fy_w1,N_w2,Fx_w2,Fy_w2,N_w3,Fx_w3,Fy_w3,N_w4,Fx_w4,Fy_w4,util_w1,util_w2,util_w3,util_w4$' ||
  { echo "FAIL: plan CSV header"; head -1 "$tmp/p.csv"; fail=1; }
grep -q '^contact: largest utilisation [0-9.e+-]* at wheel w[1-4], t = [0-9.e+-]*; \(no slip\|first slip: wheel w[1-4] at t = [0-9.e+-]*\); no lift-off (loads of 4 wheels: rigid platform on equal vertical wheel stiffnesses)$' "$tmp/err" ||
  { echo "FAIL: plan contact summary"; cat "$tmp/err"; fail=1; }
# The summary's largest utilisation is the largest util_ column of the CSV (4 significant digits).
want=$(awk -F, 'NR > 1 { for (i = 31; i <= 34; ++i) if ($i > m) m = $i } END { printf "%.4g", m }' "$tmp/p.csv")
grep -q "largest utilisation $want at" "$tmp/err" || { echo "FAIL: summary does not give the CSV's largest utilisation $want"; cat "$tmp/err"; fail=1; }
# bkm_example2_eq47.csv, t = 0.5: M1 = -5.727804460564102e-02 in the reference axle convention (ours: -M1).
sed -n 3p "$tmp/p.csv" | awk -F, '{ d = $11 - 5.727804460564102e-02; if (d < 0) d = -d; if (d > 1e-9) { print "FAIL: tau_w1 at 0.5 s = " $11; exit 1 } }' || fail=1
expect 2 "expects line-rotate, sine or a CSV file of poses" -- "$omnisim" plan --model kiwi3 --trajectory circle --t-end 1 --dt 0.1
expect 2 "unknown name 'psi'" -- "$omnisim" plan --model kiwi3 --trajectory line-rotate --set psi=1 --t-end 1 --dt 0.1
[ "$fail" = 0 ] && echo "omnisim cli: all passed"
exit $fail
