#!/bin/bash
# simulate --ros-names: odometry columns as nav_msgs/Odometry has them. The twist is the body velocity of the
# standard columns (v1, v2, omega: equal), and, independently, R(yaw)^T times the world velocity of the pose
# differentiated here by central differences: measured 4.9e-6 at h = 1 ms and 4x
# that at 2 ms, so what is left is the differences' own h^2 error (bound 2e-5, ratio 3.5..4.5). The pose
# columns are the pose, the quaternion (0, 0, qz, qw) has unit norm and turns by the yaw. On a sphere: exit 2.
set -u
omnisim="$1"
source "$(dirname "$0")/expect.sh"
T102="tau_fl=0.05,tau_fr=0.25,tau_rl=-0.05,tau_rr=0.2"
for f in quasi chaplygin; do
  expect 0 "" -- "$omnisim" simulate --model zeidis2019 --formalism $f --init v1=0.2,v2=-0.1,omega=0.5,phi=3 --input "$T102" --t-end 1 --dt 0.001 --ros-names -o "$tmp/$f.csv"
  head -1 "$tmp/$f.csv" | grep -q ',tau_rr,pose_x,pose_y,pose_yaw,pose_qz,pose_qw,twist_vx,twist_vy,twist_wz$' || { echo "FAIL: $f: header"; head -1 "$tmp/$f.csv"; fail=1; }
  python3 -c 'import csv, math, sys
rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(sys.argv[1]))]
for r in rows:
    assert (r["pose_x"], r["pose_y"], r["pose_yaw"]) == (r["x"], r["y"], r["phi"]), r
    assert (r["twist_vx"], r["twist_vy"], r["twist_wz"]) == (r["v1"], r["v2"], r["omega"]), r
    assert abs(r["pose_qz"] ** 2 + r["pose_qw"] ** 2 - 1) < 1e-15, r
    assert abs(math.remainder(2 * math.atan2(r["pose_qz"], r["pose_qw"]) - r["pose_yaw"], 2 * math.pi)) < 1e-12, r
def fd_error(k):  # central differences over 2k rows (h = k ms)
    worst = 0
    for a, r, b in zip(rows, rows[k:], rows[2 * k:]):
        h = b["t"] - a["t"]
        xd, yd, wd = (b["pose_x"] - a["pose_x"]) / h, (b["pose_y"] - a["pose_y"]) / h, (b["pose_yaw"] - a["pose_yaw"]) / h
        c, s = math.cos(r["pose_yaw"]), math.sin(r["pose_yaw"])
        worst = max(worst, abs(c * xd + s * yd - r["twist_vx"]), abs(-s * xd + c * yd - r["twist_vy"]), abs(wd - r["twist_wz"]))
    return worst
e1, e2 = fd_error(1), fd_error(2)
assert e1 < 2e-5 and 3.5 < e2 / e1 < 4.5, (e1, e2)
print("ok: %s: body-frame twist = R(yaw)^T d(pose)/dt to %.1e (h = 1 ms; %.2fx at 2 ms: the differences error)" % (sys.argv[2], e1, e2 / e1))' "$tmp/$f.csv" $f || { echo "FAIL: $f: odometry columns"; fail=1; }
done
# A log with only the odometry columns and the torques (as a robot's /odom with its commands would give) is fitted
# through a mapping of the ROS names to ours: m0 = 3, J0 = 0.04 back to 1e-6 (noise-free; the pose alone: the
# fit differentiates it; measured 1.3e-9).
"$omnisim" simulate --model kiwi3 --input tau_w1=0.05,tau_w2=-0.02,tau_w3=0.03 --param m0=3,J0=0.04 --t-end 3 --dt 0.01 --ros-names -o "$tmp/k.csv" 2> /dev/null || fail=1
python3 -c 'import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
keep = ["t", "pose_x", "pose_y", "pose_yaw", "twist_vx", "twist_vy", "twist_wz", "tau_w1", "tau_w2", "tau_w3"]
with open(sys.argv[2], "w") as f:
    f.write(",".join(keep) + "\n")
    for r in rows: f.write(",".join(r[k] for k in keep) + "\n")' "$tmp/k.csv" "$tmp/odom.csv" || fail=1
printf 'columns:\n  x: pose_x\n  y: pose_y\n  phi: pose_yaw\n  v1: twist_vx\n  v2: twist_vy\n  omega: twist_wz\n' > "$tmp/ros.yaml"
expect 0 '"converged":true' -- "$omnisim" fit --model kiwi3 --log "$tmp/odom.csv" --map "$tmp/ros.yaml" --free m0,J0 --json
python3 -c 'import json, sys
e = json.load(open(sys.argv[1]))["estimates"]
assert abs(e["m0"] / 3 - 1) < 1e-6 and abs(e["J0"] / 0.04 - 1) < 1e-6, e' "$tmp/out" || { echo "FAIL: fit of the odometry columns"; cat "$tmp/out"; fail=1; }
state=omega1=0.7,omega2=-0.4,omega3=1.1,gamma1=0.3,gamma2=0.4,gamma3=0.8660254037844386
expect 2 "--ros-names: odometry columns (pose x, y, yaw; twist in the body frame) are for a vehicle on the plane; sphere_fig8b rolls on a sphere" -- \
  "$omnisim" simulate --model sphere_fig8b --init "$state" --t-end 1 --dt 0.5 --ros-names -o "$tmp/s.csv"
[ -e "$tmp/s.csv" ] && { echo "FAIL: a refused --ros-names wrote a CSV"; fail=1; }
[ $fail = 0 ] && echo "simulate --ros-names: all passed"
exit $fail
