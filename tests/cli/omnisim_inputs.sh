#!/bin/bash
# omnisim beyond the compiled-in quasi models: models by spec path (first run compiles, second loads the cache, a
# corrupt entry is rebuilt), the other formalisms, body velocities in --init, input CSVs (and their errors), pose
# CSV trajectories, --track and --plot. Every bad input exits 2 and writes nothing.
set -u
omnisim="$1"; root="$2"
source "$(dirname "$0")/expect.sh"
export OMNIGEN_CACHE_DIR="$tmp/cache"
close() {  # close A B TOL: |A - B| <= TOL
  awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'
}
col() {  # col FILE NAME: the last row's value of column NAME
  awk -F, -v n="$2" '/^#/ { next } !k { for (i = 1; i <= NF; ++i) if ($i == n) k = i; next } { last = $k } END { print last }' "$1"
}

# --- models by spec path --------------------------------------------------------------------------------------
expect 0 "compiling the model of" -- "$omnisim" simulate --model "$root/specs/kiwi3.yaml" --input tau_w1=0.1 --t-end 1 --dt 0.5 -o "$tmp/a.csv"
expect 0 "" -- "$omnisim" simulate --model "$root/specs/kiwi3.yaml" --input tau_w1=0.1 --t-end 1 --dt 0.5 -o "$tmp/b.csv"
grep -q "compiling" "$tmp/err" && { echo "FAIL: second run recompiled"; fail=1; }
"$omnisim" simulate --model kiwi3 --input tau_w1=0.1 --t-end 1 --dt 0.5 -o "$tmp/c.csv"
# The compiled-in model adds the contact columns (docs/contact.md), which the plugin table does not carry yet.
# Compare without those columns (N_, Fx_, Fy_, util_<wheel>), wherever they sit.
drop_contact() {
  awk -F, -v OFS=, '/^#/ { print; next }
    !n { for (i = 1; i <= NF; ++i) keep[i] = $i !~ /^(N|Fx|Fy|util)_/; n = NF }
    { s = ""; for (i = 1; i <= NF; ++i) if (keep[i]) s = s (s == "" ? "" : ",") $i; print s }' "$1"
}
# The same header text, compiled by the cache (-O2) and by this build: equal to a few ulp (1e-13 relative), not
# to the byte (the two compilations may round a product differently).
paste -d'\n' <(drop_contact "$tmp/a.csv") <(drop_contact "$tmp/c.csv") | awk -F, '
  NR % 2 { n = split($0, a, ","); next }
  { if (NF != n) { bad = 1; exit }
    for (i = 1; i <= NF; ++i) {
      if (NR == 2) { if ($i != a[i]) bad = 1; continue }
      d = $i - a[i]; s = ($i < 0 ? -$i : $i); if (s < 1) s = 1
      if ((d < 0 ? -d : d) > 1e-13 * s) bad = 1 } }
  END { exit bad }' || { echo "FAIL: spec-path model differs from the compiled-in one"; fail=1; }
entry=$(ls -d "$tmp"/cache/*/ | head -1)
for so in "$entry"/model-*.so; do echo "garbage" > "$so"; done
expect 0 "stale or corrupt (.*); rebuilding" -- "$omnisim" eval --model "$root/specs/kiwi3.yaml" --state v1=1
# A library that loads but was built for another key (here: the quasi model under the Chaplygin entry) is rebuilt,
# and the rebuilt one loads in the same run.
"$omnisim" eval --model "$root/specs/kiwi3.yaml" --formalism chaplygin --state v1=1 > /dev/null 2>&1
quasi_so=$(ls "$entry"/model-*.so)
for e in "$tmp"/cache/*/; do [ "$e" = "$entry" ] || chap="$e"; done
for so in "$chap"/model-*.so; do cp "$quasi_so" "$so"; done
expect 0 "built for another spec, formalism or generator); rebuilding" -- "$omnisim" eval --model "$root/specs/kiwi3.yaml" --formalism chaplygin --state v1=1
grep -q "rate_w1" "$tmp/out" || { echo "FAIL: the rebuilt Chaplygin model did not run"; fail=1; }
printf 'corrupt' > "$chap/stamp"
expect 0 "its stamp does not match" -- "$omnisim" eval --model "$root/specs/kiwi3.yaml" --formalism chaplygin --state v1=1
printf 'name: broken\nparameters: {m0: 1}\nplatform: {mass: m0, inertia: J}\nwheels: []\n' > "$tmp/broken.yaml"
expect 2 "broken.yaml:3" -- "$omnisim" eval --model "$tmp/broken.yaml" --state v1=1
expect 2 "no such file" -- "$omnisim" eval --model "$tmp/none.yaml" --state v1=1

# --- formalisms, body velocities in --init ---------------------------------------------------------------------
T102="tau_fl=0.05,tau_fr=0.25,tau_rl=-0.05,tau_rr=0.2"
for f in quasi chaplygin; do
  expect 0 "" -- "$omnisim" simulate --model zeidis2019 --formalism $f --init v1=0.2,omega=0.5 --input "$T102" --t-end 1 --dt 1 -o "$tmp/$f.csv"
done
# Chaplygin's form and the quasi-velocity equations are the same mechanics: same pose at 1 s (rtol 1e-10).
for n in x y phi v1 omega; do
  close "$(col "$tmp/quasi.csv" $n)" "$(col "$tmp/chaplygin.csv" $n)" 1e-8 || { echo "FAIL: chaplygin vs quasi $n"; fail=1; }
done
expect 0 '"reactions":"none: the pseudoinverse model (Lagrange'"'"'s equations in independent wheel angles) has no constraint multipliers"' -- "$omnisim" eval --model zeidis2019 --formalism pseudoinverse --state v1=1 --json
expect 0 'reactions: none: the pseudoinverse model' -- "$omnisim" eval --model zeidis2019 --formalism pseudoinverse --state v1=1
expect 0 "" -- "$omnisim" simulate --model zeidis2019 --formalism pseudoinverse --t-end 0.1 --dt 0.1 -o "$tmp/pinv.csv"
head -1 "$tmp/pinv.csv" | grep -q '^# reactions: none: the pseudoinverse model' || { echo "FAIL: the pseudo-inverse CSV does not say it has no reactions"; fail=1; }
# Chaplygin's reactions are the quasi-velocity model's (same mechanics): eval at the same state and torques.
"$omnisim" eval --model zeidis2019 --state v1=0.3,omega=0.5 --input tau_fl=0.1,tau_rr=-0.05 > "$tmp/eq.txt"
"$omnisim" eval --model zeidis2019 --formalism chaplygin --state v1=0.3,omega=0.5 --input tau_fl=0.1,tau_rr=-0.05 > "$tmp/ec.txt"
for w in fl fr rl rr; do
  a=$(awk -v k="lambda_$w" '$1 == k { print $3 }' "$tmp/eq.txt"); b=$(awk -v k="lambda_$w" '$1 == k { print $3 }' "$tmp/ec.txt")
  [ -n "$a" ] && [ -n "$b" ] && close "$a" "$b" 1e-10 || { echo "FAIL: chaplygin vs quasi lambda_$w ('$a' vs '$b')"; fail=1; }
done
expect 2 "not both" -- "$omnisim" eval --model zeidis2019 --formalism chaplygin --state v1=1,rate_fl=2
expect 2 "--formalism expects one of" -- "$omnisim" eval --model zeidis2019 --formalism lagrange --state v1=1
# Planning in Chaplygin's form gives the quasi-velocity torques (one mechanics; the same minimum-norm choice).
"$omnisim" plan --model zeidis2019 --trajectory sine --t-end 1 --dt 0.25 -o "$tmp/pq.csv"
expect 0 "" -- "$omnisim" plan --model zeidis2019 --formalism chaplygin --trajectory sine --t-end 1 --dt 0.25 -o "$tmp/pc.csv"
for n in tau_fl tau_fr tau_rl tau_rr; do
  close "$(col "$tmp/pq.csv" $n)" "$(col "$tmp/pc.csv" $n)" 1e-9 || { echo "FAIL: chaplygin plan $n"; fail=1; }
done
for n in lambda_fl lambda_fr lambda_rl lambda_rr; do  # Chaplygin's reactions are the quasi-velocity model's
  close "$(col "$tmp/pq.csv" $n)" "$(col "$tmp/pc.csv" $n)" 1e-9 || { echo "FAIL: chaplygin plan $n"; fail=1; }
done

# --- input CSV ---------------------------------------------------------------------------------------------------
printf 't,tau_fl,tau_fr,tau_rl,tau_rr\n0,0.05,0.25,-0.05,0.2\n0.3,0.05,0.25,-0.05,0.2\n2,0.05,0.25,-0.05,0.2\n' > "$tmp/const.csv"
expect 0 "" -- "$omnisim" simulate --model zeidis2019 --input-csv "$tmp/const.csv" --t-end 1 --dt 0.25 -o "$tmp/csvin.csv"
expect 0 "" -- "$omnisim" simulate --model zeidis2019 --input "$T102" --t-end 1 --dt 0.25 -o "$tmp/const_out.csv"
close "$(col "$tmp/csvin.csv" x)" "$(col "$tmp/const_out.csv" x)" 1e-9 || { echo "FAIL: constant input CSV != --input"; fail=1; }
# A step at t = 0.5 held (zoh) equals two runs chained by hand: 0.5 s under A from rest, then 0.5 s under B.
printf 't,tau_fl\n0,0.2\n0.5,-0.1\n' > "$tmp/step.csv"
expect 0 "" -- "$omnisim" simulate --model zeidis2019 --input-csv "$tmp/step.csv" --t-end 1 --dt 0.5 -o "$tmp/step_out.csv"
"$omnisim" simulate --model zeidis2019 --input tau_fl=0.2 --t-end 0.5 --dt 0.5 -o "$tmp/h1.csv"
init=$(awk -F, 'NR == 1 { for (i = 2; i <= 7; ++i) n[i] = $i } END { s = ""; for (i = 2; i <= 7; ++i) s = s (i > 2 ? "," : "") n[i] "=" $i; print s }' "$tmp/h1.csv")
"$omnisim" simulate --model zeidis2019 --init "$init" --input tau_fl=-0.1 --t-end 0.5 --dt 0.5 -o "$tmp/h2.csv"
for n in x y phi v1; do
  close "$(col "$tmp/step_out.csv" $n)" "$(col "$tmp/h2.csv" $n)" 1e-9 || { echo "FAIL: zoh step vs chained runs: $n"; fail=1; }
done
# Every method sees the step at 0.5 s from 0.5 s on (rk4 with 0.1 s steps: its own error, about 1e-6 here).
for method in rk4 ros2; do
  expect 0 "" -- "$omnisim" simulate --model zeidis2019 --input-csv "$tmp/step.csv" --method $method --t-end 1 --dt 0.1 -o "$tmp/step_$method.csv"
  close "$(col "$tmp/step_$method.csv" v1)" "$(col "$tmp/h2.csv" v1)" 1e-5 || { echo "FAIL: $method with the zoh step: v1"; fail=1; }
done
# A sample time that is the end time up to rounding (0.3 vs 3 x 0.1) is the same instant.
printf 't,tau_fl\n0,0\n0.3,1\n' > "$tmp/end.csv"
expect 0 "" -- "$omnisim" simulate --model zeidis2019 --input-csv "$tmp/end.csv" --t-end 0.3 --dt 0.1 -o "$tmp/end_out.csv"
[ "$(tail -1 "$tmp/end_out.csv" | cut -d, -f1)" = 0.29999999999999999 ] || { echo "FAIL: the last row is not t = 0.3"; fail=1; }
expect 2 "is not a whole number of --dt" -- "$omnisim" simulate --model zeidis2019 --t-end 1 --dt 0.3
expect 2 "expected a tolerance" -- "$omnisim" simulate --model zeidis2019 --t-end 1 --dt 0.5 --rtol 0
expect 2 "rk4 takes fixed steps" -- "$omnisim" simulate --model zeidis2019 --t-end 1 --dt 0.5 --method rk4 --rtol 1e-6
expect 0 "" -- "$omnisim" simulate --model zeidis2019 --input-csv "$tmp/step.csv" --hold linear --t-end 1 --dt 0.5 -o "$tmp/lin.csv"
cmp -s "$tmp/lin.csv" "$tmp/step_out.csv" && { echo "FAIL: linear hold equals zoh"; fail=1; }
# The series is streamed in chunks of rows (65536; OMNISIM_INPUT_CHUNK_ROWS here): chunks of 2 and 3 rows give
# the same run as the whole series at once, for every method and both holds (every method restarts at each
# sample, so the join is exact: byte-identical output), including samples starting after 0 and ending
# before t_end (held values outside) and sample times off the output grid.
awk 'BEGIN { print "t,tau_fl,tau_rr"; for (k = 0; k < 23; ++k) printf "%.3f,%.3f,%.3f\n", 0.05 + 0.137 * k, 0.2 * sin(k), 0.1 * cos(2 * k) }' > "$tmp/many.csv"
for method in dopri5 rk4 ros2; do
  for hold in zoh linear; do
    expect 0 "" -- "$omnisim" simulate --model zeidis2019 --input-csv "$tmp/many.csv" --method $method --hold $hold --t-end 3.5 --dt 0.1 -o "$tmp/whole.csv"
    for rows in 2 3; do
      OMNISIM_INPUT_CHUNK_ROWS=$rows "$omnisim" simulate --model zeidis2019 --input-csv "$tmp/many.csv" --method $method --hold $hold --t-end 3.5 --dt 0.1 -o "$tmp/chunked.csv" || fail=1
      cmp -s "$tmp/chunked.csv" "$tmp/whole.csv" || { echo "FAIL: chunked ($rows rows, $method, $hold) differs from the whole run"; diff "$tmp/chunked.csv" "$tmp/whole.csv" | head -4; fail=1; }
    done
  done
done
# An error in a later chunk (line 20 of 24) still leaves no output file.
sed '20s/,[^,]*$/,oops/' "$tmp/many.csv" > "$tmp/late.csv"
OMNISIM_INPUT_CHUNK_ROWS=4 expect 2 "late.csv:20:.*expected a number, got 'oops'" -- "$omnisim" simulate --model zeidis2019 --input-csv "$tmp/late.csv" --t-end 3.5 --dt 0.1 -o "$tmp/late_out.csv"
[ -e "$tmp/late_out.csv" ] && { echo "FAIL: a late CSV error left an output file"; fail=1; }
ls "$tmp" | grep -q 'late_out.csv.' && { echo "FAIL: a late CSV error left a temporary"; fail=1; }
printf 't,tau_fl\n0,0.1\n0.5,abc\n' > "$tmp/text.csv"
expect 2 "text.csv:3:5: error: column 'tau_fl': expected a number, got 'abc'" -- "$omnisim" simulate --model zeidis2019 --input-csv "$tmp/text.csv" --t-end 1 --dt 0.5 -o "$tmp/no1.csv"
printf 't,tau_fl\n0,0.1\n0.5,0.2\n0.5,0.3\n' > "$tmp/dup.csv"
expect 2 "dup.csv:4:1: error: column 't': duplicate time 0.5" -- "$omnisim" simulate --model zeidis2019 --input-csv "$tmp/dup.csv" --t-end 1 --dt 0.5 -o "$tmp/no2.csv"
printf 't,tau_fl\n0,0.1\n0.5,0.2\n0.4,0.3\n' > "$tmp/back.csv"
expect 2 "expected strictly increasing times" -- "$omnisim" simulate --model zeidis2019 --input-csv "$tmp/back.csv" --t-end 1 --dt 0.5 -o "$tmp/no3.csv"
printf 't,tau_xx\n0,0.1\n0.5,0.2\n' > "$tmp/unk.csv"
expect 2 "unknown column 'tau_xx'" -- "$omnisim" simulate --model zeidis2019 --input-csv "$tmp/unk.csv" --t-end 1 --dt 0.5 -o "$tmp/no4.csv"
printf 'time,tau_fl\n0,0.1\n0.5,0.2\n' > "$tmp/hdr.csv"
expect 2 "missing column 't'" -- "$omnisim" simulate --model zeidis2019 --input-csv "$tmp/hdr.csv" --t-end 1 --dt 0.5 -o "$tmp/no5.csv"
printf 't,tau_fl\n0,0.1\n0.5,nan\n' > "$tmp/nan.csv"
expect 2 "expected a finite number, got 'nan'" -- "$omnisim" simulate --model zeidis2019 --input-csv "$tmp/nan.csv" --t-end 1 --dt 0.5 -o "$tmp/no6.csv"
: > "$tmp/empty.csv"
expect 2 "the file is empty" -- "$omnisim" simulate --model zeidis2019 --input-csv "$tmp/empty.csv" --t-end 1 --dt 0.5 -o "$tmp/no7.csv"
expect 2 "cannot open" -- "$omnisim" simulate --model zeidis2019 --input-csv "$tmp/missing.csv" --t-end 1 --dt 0.5 -o "$tmp/no8.csv"
expect 2 "--hold expects zoh or linear" -- "$omnisim" simulate --model zeidis2019 --input-csv "$tmp/step.csv" --hold cubic --t-end 1 --dt 0.5
for f in "$tmp"/no*.csv; do [ -e "$f" ] && { echo "FAIL: output $f written for bad input"; fail=1; }; done

# --- pose CSV trajectories, tracking, plots ----------------------------------------------------------------------
"$omnisim" plan --model borisov2015_mecanum --trajectory sine --t-end 1 --dt 0.002 -o "$tmp/sine.csv"
cut -d, -f1-4 "$tmp/sine.csv" > "$tmp/poses.csv"
expect 0 "" -- "$omnisim" plan --model borisov2015_mecanum --trajectory "$tmp/poses.csv" --t-end 1 --dt 0.1 -o "$tmp/from_poses.csv"
# Interior row t = 0.5: torques from the splined samples equal the closed form's to 1e-4 N m (peak ~0.5 N m).
a=$(awk -F, '$1 == 0.5 { print $11 }' "$tmp/sine.csv"); b=$(awk -F, '$1 == 0.5 { print $11 }' "$tmp/from_poses.csv")
close "$a" "$b" 1e-4 || { echo "FAIL: pose-CSV torque at 0.5 s: $b vs $a"; fail=1; }
# A log whose clock starts at 10 s plans the same, from its first row.
awk -F, 'NR == 1 { print; next } { printf "%.17g,%s,%s,%s\n", $1 + 10, $2, $3, $4 }' "$tmp/poses.csv" > "$tmp/late.csv"
expect 0 "" -- "$omnisim" plan --model borisov2015_mecanum --trajectory "$tmp/late.csv" --t-end 1 --dt 0.1 -o "$tmp/from_late.csv"
c=$(awk -F, '$1 == 0.5 { print $11 }' "$tmp/from_late.csv")
close "$b" "$c" 1e-9 || { echo "FAIL: a shifted clock changed the plan: $c vs $b"; fail=1; }
expect 2 "after the trajectory's last time" -- "$omnisim" plan --model borisov2015_mecanum --trajectory "$tmp/poses.csv" --t-end 2 --dt 0.1
cut -d, -f1-3 "$tmp/sine.csv" > "$tmp/nophi.csv"
expect 2 "missing column 'phi'" -- "$omnisim" plan --model borisov2015_mecanum --trajectory "$tmp/nophi.csv" --t-end 1 --dt 0.1
expect 0 "" -- "$omnisim" plan --model borisov2015_mecanum --trajectory sine --track --init x=-0.05,phi=0.461 --t-end 0.5 --dt 0.5 -o "$tmp/track.csv"
# Critically damped at 5 rad/s, from 5 cm and 0.1 rad off (Eq. 4.7 starts at x = 0, phi = atan(0.2 pi) = 0.5610):
# e(t) = e0 (1 + 5 t) exp(-5 t), 0.05 * 3.5 * exp(-2.5) = 0.0143646 m at 0.5 s (DOPRI5 at rtol 1e-10).
close "$(col "$tmp/track.csv" x_ref)" "$(awk -v x="$(col "$tmp/track.csv" x)" 'BEGIN { print x + 0.05 * 3.5 * exp(-2.5) }')" 1e-7 ||
  { echo "FAIL: tracking x error at 0.5 s"; fail=1; }
close "$(col "$tmp/track.csv" phi_ref)" "$(awk -v p="$(col "$tmp/track.csv" phi)" 'BEGIN { print p + (atan2(0.2 * 3.14159265358979, 1) - 0.461) * 3.5 * exp(-2.5) }')" 1e-6 ||
  { echo "FAIL: tracking phi error at 0.5 s"; fail=1; }
expect 0 "" -- "$omnisim" simulate --model zeidis2019 --input "$T102" --t-end 1 --dt 0.05 --plot "$tmp/fig.png"
head -c 8 "$tmp/fig.png" | grep -q PNG || { echo "FAIL: --plot wrote no PNG"; fail=1; }
expect 0 "" -- "$omnisim" plan --model borisov2015_mecanum --trajectory sine --t-end 1 --dt 0.05 -o "$tmp/p.csv" --plot "$tmp/fig.svg"
grep -q "<svg" "$tmp/fig.svg" || { echo "FAIL: --plot wrote no SVG"; fail=1; }
expect 0 "" -- "$omnisim" simulate --model zeidis2019 --t-end 1 --dt 0.5 --plot "$tmp/it's a \$(touch INJECTED).png"
[ -e "$tmp/it's a \$(touch INJECTED).png" ] || { echo "FAIL: a plot path with quotes"; fail=1; }
[ -e INJECTED ] || [ -e "$tmp/INJECTED" ] && { echo "FAIL: the plot path reached the shell"; fail=1; }
expect 2 "does not exist" -- "$omnisim" simulate --model zeidis2019 --t-end 1 --dt 0.5 -o "$tmp/noplot.csv" --plot "$tmp/nodir/f.png"
[ -e "$tmp/noplot.csv" ] && { echo "FAIL: -o written although --plot was bad"; fail=1; }
expect 2 "weights do not apply" -- "$omnisim" plan --model zeidis2019 --formalism pseudoinverse --trajectory sine --weights tau_fl=2 --t-end 1 --dt 0.5
expect 2 "ending in .png or .svg" -- "$omnisim" simulate --model zeidis2019 --t-end 1 --dt 0.5 --plot "$tmp/fig.pdf"
expect 0 "" -- "$omnisim" plan --model borisov2015_mecanum --trajectory sine --weights tau_w1=10 --t-end 1 --dt 0.5 -o "$tmp/w.csv"
"$omnisim" plan --model borisov2015_mecanum --trajectory sine --t-end 1 --dt 0.5 -o "$tmp/w1.csv"
cmp -s "$tmp/w.csv" "$tmp/w1.csv" && { echo "FAIL: --weights changed nothing"; fail=1; }
expect 2 "expected a positive weight" -- "$omnisim" plan --model borisov2015_mecanum --trajectory sine --weights tau_w1=0 --t-end 1 --dt 0.5
for c in eval simulate plan list; do expect 0 "usage: omnisim $c" -- "$omnisim" $c --help; done
[ "$fail" = 0 ] && echo "omnisim inputs: all passed"
exit $fail
