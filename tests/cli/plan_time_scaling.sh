#!/bin/bash
# omnisim plan --max-utilisation (docs/contact.md): Borisov's Example 2 time-scaled to U = 0.8 prints the plan's
# CSV with the new duration on stderr, stays in the cones at its samples and ends at the same pose; a limit the
# original already meets leaves the plan unchanged; the Chaplygin model gives the same duration; a bad U (not a
# positive number) or a model without contact routines or without mu exits 2, writing nothing.
set -u
omnisim="$1"
source "$(dirname "$0")/expect.sh"
plan=("$omnisim" plan --model borisov2015_mecanum --trajectory sine --set R=0.1,l0=1 --t-end 1 --dt 0.005)
expect 0 "" -- "${plan[@]}" -o "$tmp/orig.csv"
expect 0 '^time scaling: utilisation <= 0.8: duration 1 s -> 1\.6[0-9]* s (x1\.6[0-9]*); slowest ds/dt = 0\.[0-9]* at t = [0-9.]*$' -- \
  "${plan[@]}" --max-utilisation 0.8 -o "$tmp/scaled.csv"
grep -q '^contact: largest utilisation 0\.8 at wheel w[1-4], t = [0-9.]*; no slip; no lift-off' "$tmp/err" ||
  { echo "FAIL: scaled plan's contact summary"; cat "$tmp/err"; fail=1; }
[ "$(head -1 "$tmp/orig.csv")" = "$(head -1 "$tmp/scaled.csv")" ] || { echo "FAIL: the scaled plan has other columns"; fail=1; }
# Every util_ column (31-34) at or below 0.8 (+1e-5: the cones hold at the grid, the samples lie between), the
# last row's pose (columns 2-4) the original's, and the last time the duration of the summary (4 digits).
awk -F, 'NR > 1 { for (i = 31; i <= 34; ++i) if ($i > 0.8 * (1 + 1e-5)) { print "FAIL: util " $i " at t = " $1; bad = 1 } }
         END { exit bad }' "$tmp/scaled.csv" || fail=1
[ "$(tail -1 "$tmp/orig.csv" | cut -d, -f2-4)" = "$(tail -1 "$tmp/scaled.csv" | cut -d, -f2-4)" ] ||
  { echo "FAIL: end pose differs"; tail -1 "$tmp/orig.csv" | cut -d, -f2-4; tail -1 "$tmp/scaled.csv" | cut -d, -f2-4; fail=1; }
want=$(tail -1 "$tmp/scaled.csv" | awk -F, '{ printf "%.4g", $1 }')
grep -q -- "-> $want s" "$tmp/err" || { echo "FAIL: the last row's time $want is not the reported duration"; cat "$tmp/err"; fail=1; }
# Already within the limit (the original peaks at 4.153): the very same plan.
expect 0 "duration 1 s unchanged" -- "${plan[@]}" --max-utilisation 5 -o "$tmp/same.csv"
cmp -s "$tmp/orig.csv" "$tmp/same.csv" || { echo "FAIL: --max-utilisation 5 changed the plan"; fail=1; }
for bad in 0 -0.5 abc "" 0.8x inf; do
  expect 2 "--max-utilisation" -- "${plan[@]}" --max-utilisation "$bad" -o "$tmp/bad.csv"
  [ -e "$tmp/bad.csv" ] && { echo "FAIL: output written for --max-utilisation '$bad'"; fail=1; rm -f "$tmp/bad.csv"; }
done
expect 2 "expected a positive limit" -- "${plan[@]}" --max-utilisation 0
expect 2 "expected a finite number, got 'abc'" -- "${plan[@]}" --max-utilisation abc
expect 2 "option --max-utilisation expects a value" -- "${plan[@]}" --max-utilisation
# The Chaplygin model: the same forces along the same motion, the same duration (4 digits).
expect 0 "duration 1 s -> $want s" -- "${plan[@]}" --formalism chaplygin --max-utilisation 0.8 -o "$tmp/ch.csv"
expect 2 "has no contact routines" -- "$omnisim" plan --model borisov2015_mecanum --formalism pseudoinverse --trajectory sine \
  --t-end 1 --dt 0.005 --max-utilisation 0.8
expect 2 "no wheel of omni4_x has a friction coefficient mu" -- "$omnisim" plan --model omni4_x --trajectory sine \
  --t-end 1 --dt 0.005 --max-utilisation 0.8
[ "$fail" = 0 ] && echo "plan --max-utilisation cli: all passed"
exit $fail
