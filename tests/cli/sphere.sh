#!/bin/bash
# CLI contract for the vehicle on a sphere: omnigen derive/check on a sphere spec, omnisim eval/simulate of the
# compiled-in sphere_fig8b. Expected numbers are closed forms at omega = (0.7, -0.4, 1.1):
# E = (I omega, omega)/2 = 0.04026 (I-hat = I for 2h = R), rate_w1 = -(omega, rho_1)/(s_1 h) = -2 (omega, n_1) = -0.2.
# usage: sphere.sh OMNIGEN OMNISIM SOURCE_DIR
omnigen="$1"; omnisim="$2"; src="$3"
. "$(dirname "$0")/expect.sh"
spec="$src/specs/sphere_fig8b.yaml"
expect 0 "sphere_fig8b.hpp" -- "$omnigen" derive "$spec" -o "$tmp/gen"
expect 2 "quasi-velocity formalism only" -- "$omnigen" derive "$spec" -o "$tmp/gen" --formalism chaplygin
expect 0 '"commute": false' -- "$omnigen" check "$spec" --json
expect 0 "F1 = (I-hat omega, J-hat omega): not an integral" -- "$omnigen" check "$spec"
sed 's/side: inside/side: outside/' "$spec" > "$tmp/bad.yaml"
expect 2 "bad.yaml:.*wheels\[0\].position.*R + h" -- "$omnigen" check "$tmp/bad.yaml"
state=omega1=0.7,omega2=-0.4,omega3=1.1,gamma1=0.3,gamma2=0.4,gamma3=0.8660254037844386
expect 0 '"energy":0.04026' -- "$omnisim" eval --model sphere_fig8b --state "$state" --json
expect 0 '"rate_w1":-0\.\(19999999999999\|2000000000000\)' -- "$omnisim" eval --model sphere_fig8b --state "$state" --json
expect 0 "" -- "$omnisim" simulate --model sphere_fig8b --init "$state" --t-end 1 --dt 0.5 -o "$tmp/run.csv"
head -1 "$tmp/run.csv" | grep -q "^t,omega1,omega2,omega3,gamma1,gamma2,gamma3,rate_w1,rate_w2,rate_w3,lambda_w1" ||
  { echo "FAIL: simulate header"; fail=1; }
[ "$(wc -l < "$tmp/run.csv")" = 4 ] || { echo "FAIL: simulate rows"; fail=1; }
# Orientation and contact points (issue 18): q0..q3 (integrated alongside) and cx, cy, cz, lon, lat per wheel,
# unit vectors on every row; lon = atan2(cy, cx), lat = asin(cz).
head -1 "$tmp/run.csv" | grep -Eq ",q0,q1,q2,q3,cx_w1,cy_w1,cz_w1,lon_w1,lat_w1,cx_w2,.*,lon_w3,lat_w3(,|$)" ||
  { echo "FAIL: simulate header lacks the orientation and contact columns: $(head -1 "$tmp/run.csv")"; fail=1; }
unit_check='
  NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  { q = sqrt($col["q0"]^2 + $col["q1"]^2 + $col["q2"]^2 + $col["q3"]^2); if (q - 1 > 1e-9 || 1 - q > 1e-9) bad = bad " q@" NR
    for (w = 1; w <= 3; w++) { x = $col["cx_w" w]; y = $col["cy_w" w]; z = $col["cz_w" w]
      n = sqrt(x^2 + y^2 + z^2); if (n - 1 > 1e-9 || 1 - n > 1e-9) bad = bad " c" w "@" NR
      d = $col["lon_w" w] - atan2(y, x); if (d > 1e-12 || d < -1e-12) bad = bad " lon" w "@" NR } }
  END { if (bad != "") { print "FAIL: not unit / inconsistent:" bad; exit 1 } }'
awk -F, "$unit_check" "$tmp/run.csv" || fail=1
# A spec with actuators and friction on its wheels (tests/data/sphere_drive.yaml), by path: PWM, voltage and
# current inputs; the contact paths in the plot.
export OMNIGEN_CACHE_DIR="$tmp/cache"
drive="$src/tests/data/sphere_drive.yaml"
expect 0 "" -- "$omnisim" simulate --model "$drive" --init "$state" --input pwm_w1=0.3,voltage_w2=-1.5,current_w3=0.8 \
  --t-end 2 --dt 0.1 -o "$tmp/drive.csv" --plot "$tmp/drive.png"
awk -F, "$unit_check" "$tmp/drive.csv" || fail=1
[ "$(head -c 8 "$tmp/drive.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || { echo "FAIL: no PNG from --plot"; fail=1; }
expect 2 "unknown name 'tau_w1'" -- "$omnisim" simulate --model "$drive" --input tau_w1=0.1 --t-end 1 --dt 0.5
sed 's/friction: {viscous: c2}/friction: {viscus: c2}/' "$drive" > "$tmp/badkey.yaml"
expect 2 "badkey.yaml:33:[0-9]*: error: field 'wheels\[1\].friction.viscus': unknown key 'viscus'; did you mean 'viscous'?" -- \
  "$omnigen" derive "$tmp/badkey.yaml" -o "$tmp/gen"
# plan on a sphere (turn about a tilted body axis from a tilted vertical): the planned PWM, voltage and current,
# fed back to simulate (linear hold between the 5 ms samples), reproduce the planned omega and orientation.
turn="psi0=3,e1=0.3,e2=-0.2,e3=1,gamma1=0.1,gamma2=0.2,gamma3=1"
expect 0 "" -- "$omnisim" plan --model "$drive" --trajectory turn --set "$turn" --t-end 1 --dt 0.005 -o "$tmp/plan.csv" --plot "$tmp/plan.png"
head -1 "$tmp/plan.csv" | grep -q "^t,omega1,omega2,omega3,gamma1,gamma2,gamma3,omega1dot,omega2dot,omega3dot,pwm_w1,voltage_w2,current_w3,lambda_w1,lambda_w2,lambda_w3,q0,q1,q2,q3,cx_w1" ||
  { echo "FAIL: sphere plan header: $(head -1 "$tmp/plan.csv")"; fail=1; }
awk -F, "$unit_check" "$tmp/plan.csv" || fail=1
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i }
         { print $1 "," $col["pwm_w1"] "," $col["voltage_w2"] "," $col["current_w3"] }' "$tmp/plan.csv" > "$tmp/inputs.csv"
g0=$(awk -F, 'NR == 2 { print "gamma1=" $5 ",gamma2=" $6 ",gamma3=" $7 }' "$tmp/plan.csv")
expect 0 "" -- "$omnisim" simulate --model "$drive" --init "$g0" --input-csv "$tmp/inputs.csv" --hold linear --t-end 1 --dt 0.005 -o "$tmp/replay.csv"
# Linear hold of inputs sampled every 5 ms: errors of order dt^2 |u''| / 8 integrated over 1 s (peak omega 4.7 rad/s).
paste -d, "$tmp/plan.csv" "$tmp/replay.csv" | awk -F, -v tol=1e-3 '
  NR == 1 { n = NF; for (i = 1; i <= NF; i++) if (!($i in a)) a[$i] = i; else b[$i] = i; next }
  { for (k = 1; k <= 3; k++) { d = $a["omega" k] - $b["omega" k]; if (d < 0) d = -d; if (d > worst) worst = d }
    for (k = 0; k <= 3; k++) { d = $a["q" k] - $b["q" k]; if (d < 0) d = -d; if (d > wq) wq = d } }
  END { printf "sphere plan replayed: max |omega| error %.3g rad/s, max |q| error %.3g\n", worst, wq
        if (!(worst < tol && wq < tol)) { print "FAIL: the planned inputs do not reproduce the turn"; exit 1 } }' || fail=1
expect 2 "a sphere model plans a turn about a body axis" -- "$omnisim" plan --model sphere_fig8b --trajectory sine --t-end 1 --dt 0.1
expect 2 "unknown name 'psi'" -- "$omnisim" plan --model sphere_fig8b --trajectory turn --set psi=1 --t-end 1 --dt 0.1
expect 2 "axis of the turn must be non-zero" -- "$omnisim" plan --model sphere_fig8b --trajectory turn --set e3=0 --t-end 1 --dt 0.1
expect 2 "closed-loop tracking is for plane models" -- "$omnisim" plan --model sphere_fig8b --trajectory turn --track --t-end 1 --dt 0.1
# Contact forces, normal loads and utilisation on a sphere (docs/contact.md): tests/data/sphere_contact.yaml is
# Fig. 8b with m = 2 kg, g = 9.81 m/s^2 and mu. At rest with the centre of mass straight below the centre (gamma =
# -e3, no torque): N_w1 = N_w2 = m g (R - h) / (2 z1) = 19.62 * 0.1 / 0.16 = 12.2625 N, N_w3 = 0, no tangential force.
contact="$src/tests/data/sphere_contact.yaml"
expect 0 '"normal_loads":{"N_w1":12.26\(25\|24999\)' -- "$omnisim" eval --model "$contact" --state gamma3=-1 --json
expect 0 '"contact_forces":{"w1":\[0.0,0.0,0.0\],"w2":\[0.0,0.0,0.0\],"w3":\[0.0,0.0,0.0\]}' -- "$omnisim" eval --model "$contact" --state gamma3=-1 --json
expect 0 '"utilisation":{"util_w1":0.0,"util_w2":0.0,"util_w3":0.0}' -- "$omnisim" eval --model "$contact" --state gamma3=-1 --json
expect 0 "^Fz_w3 = 0" -- "$omnisim" eval --model "$contact" --state gamma3=-1
# Released tilted (gamma = (0, 0.3, -1) normalised) under a torque on w1: the vehicle swings; every row's
# utilisation is |(Fx, Fy, Fz)| / (mu N) of its own row (mu = 0.6, 0.6, 0.8 from the spec).
expect 0 "contact: largest utilisation .* at wheel w[123], t = " -- "$omnisim" simulate --model "$contact" \
  --init gamma2=0.2873478855663454,gamma3=-0.9578262852211514 --input tau_w1=0.05 --t-end 1 --dt 0.05 -o "$tmp/contact.csv"
head -1 "$tmp/contact.csv" | grep -q ",lambda_w3,N_w1,Fx_w1,Fy_w1,Fz_w1,N_w2,Fx_w2,Fy_w2,Fz_w2,N_w3,Fx_w3,Fy_w3,Fz_w3,util_w1,util_w2,util_w3,q0," ||
  { echo "FAIL: sphere simulate lacks the contact columns: $(head -1 "$tmp/contact.csv")"; fail=1; }
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  { split("0.6 0.6 0.8", mu, " ")
    for (w = 1; w <= 3; w++) { N = $col["N_w" w]; if (N <= 0) continue; rows++
      f = sqrt($col["Fx_w" w]^2 + $col["Fy_w" w]^2 + $col["Fz_w" w]^2); d = $col["util_w" w] - f / (mu[w] * N)
      if (d > 1e-9 || d < -1e-9) bad = bad " w" w "@" NR } }
  END { if (bad != "" || rows < 40) { print "FAIL: utilisation columns (" rows " loaded rows):" bad; exit 1 } }' "$tmp/contact.csv" || fail=1
expect 0 "contact: largest utilisation" -- "$omnisim" plan --model "$contact" --trajectory turn --set gamma3=-1 --t-end 1 --dt 0.1 -o "$tmp/cplan.csv"
head -1 "$tmp/cplan.csv" | grep -q ",lat_w3,N_w1,Fx_w1,Fy_w1,Fz_w1,.*,util_w3$" || { echo "FAIL: sphere plan contact columns: $(head -1 "$tmp/cplan.csv")"; fail=1; }
expect 2 "time scaling is for plane models" -- "$omnisim" plan --model "$contact" --trajectory turn --t-end 1 --dt 0.1 --max-utilisation 0.8
# The bundled sphere_fig8b gives no mu: loads and forces, no utilisation.
expect 0 "contact: no wheel has mu" -- "$omnisim" simulate --model sphere_fig8b --init "$state" --t-end 1 --dt 0.5 -o "$tmp/run2.csv"
expect 0 '"utilisation":{}' -- "$omnisim" eval --model sphere_fig8b --state "$state" --json
[ $fail = 0 ] && echo "sphere CLI: all passed"
exit $fail
