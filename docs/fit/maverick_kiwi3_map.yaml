# Column mapping for the MaverickST logs (sensor_data/exp*.txt, rotation_tests, motor_tests): wheel speeds w1..w3
# [rad/s], PWM u1..u3 [%], IMU yaw alpha [rad].
description: MaverickST kiwi robot, data/real/maverickst_kiwi3
time: {column: t, unit: s}
columns:
  rate_w1: {column: w1, unit: rad/s}
  rate_w2: {column: w2, unit: rad/s}
  rate_w3: {column: w3, unit: rad/s}
  pwm_w1: {column: u1, unit: "%"}
  pwm_w2: {column: u2, unit: "%"}
  pwm_w3: {column: u3, unit: "%"}
  # The IMU yaw turns clockwise-positive in the wheel/command convention (z up, drive directions counter-clockwise):
  # exp1 at t > 10 s commands wb_sp = -1.2 rad/s, all three PWM are about -20 %, and alpha rises by ~2 rad/s.
  phi: {column: alpha, unit: rad, scale: -1}
# exp5-exp8 have 1-4 rows whose time does not increase, and from the first of them on the IMU columns read
# exactly 0 (no reading, not a heading of 0): those rows are dropped, those yaw samples marked missing.
non_increasing_times: drop
missing: [{columns: [ax, ay, alpha], when: 0}]
# The fit docs/fit.md recommends for these runs (the command line overrides each key): robust, J0, kt, Ra, cf free.
fit: {free: [J0, kt, Ra, cf], robust: true}
