# Column mapping for the Festo Robotino v2 logs (data/real/robotino_tpu, SOURCE.md): ';'-separated
# with a trailing ';', three header rows (description / unit / short name), time in ms, ~31 ms sampling.
# Encoder ticks: ~314 per motor radian (the logged ticks against the integral of the logged motor speed,
# 313-316 over the gray_surface runs), gear 16: 1 / (314 * 16) = 1.99045e-4 rad of wheel per tick.
# Currents are unsigned magnitudes (quantum 1/39 A): they take the sign of the motor's set speed, the direction
# the speed controller drives the motor in (see docs/fit.md, "Robotino", for why not the measured speed). Set
# speeds within 0.01 rad/s of 0 count as 0 (no sign): a wheel meant to stand still is logged with rounding
# residue such as -6.1e-6 rad/s (exp168), whose sign would turn its holding current into a drive torque; the
# smallest real set speed in these runs is 3.5 rad/s.
# The overhead camera's pose (xpos, ypos, ang) disagrees with the encoders (wheel slip): docs/fit/robotino_camera_map.yaml.
description: Festo Robotino v2, data/real/robotino_tpu (gray_surface runs)
delimiter: ";"
header_rows: 3
names_row: 3
units_row: 2                    # the logger's unit row: every `unit` below must match it
max_gap: {value: 0.1, unit: s}
time: {column: t, unit: ms}
columns:
  angle_w1: {column: m1pos, scale: 1.99045e-4}
  angle_w2: {column: m2pos, scale: 1.99045e-4}
  angle_w3: {column: m3pos, scale: 1.99045e-4}
  current_w1: {column: m1cur, unit: A, sign_from: {column: m1setvel, dead_band: 0.01}}
  current_w2: {column: m2cur, unit: A, sign_from: {column: m2setvel, dead_band: 0.01}}
  current_w3: {column: m3cur, unit: A, sign_from: {column: m3setvel, dead_band: 0.01}}
