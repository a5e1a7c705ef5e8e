# The Robotino dc_motor_model_identification logs (data/real/robotino_tpu/datasets/
# dc_motor_model_identification): equal set speeds on the three motors, steps of +-25..175 rad/s. Their position
# columns are all zero, so the motion signal is the logged motor speed (rad/s at the motor, quantum 2.83 rad/s;
# / 16 at the wheel). Currents: unsigned, signed by the set speed as in robotino_map.yaml (0 while the set speed
# is 0: the coast-down phases carry no torque sign).
description: Festo Robotino v2, dc_motor_model_identification runs (motor speeds, currents)
delimiter: ";"
header_rows: 3
names_row: 3
units_row: 2                    # the logger's unit row: every `unit` below must match it
max_gap: {value: 0.1, unit: s}
time: {column: t, unit: ms}
columns:
  rate_w1: {column: m1vel, unit: rad/s, scale: 0.0625}
  rate_w2: {column: m2vel, unit: rad/s, scale: 0.0625}
  rate_w3: {column: m3vel, unit: rad/s, scale: 0.0625}
  current_w1: {column: m1cur, unit: A, sign_from: {column: m1setvel, dead_band: 0.01}}
  current_w2: {column: m2cur, unit: A, sign_from: {column: m2setvel, dead_band: 0.01}}
  current_w3: {column: m3cur, unit: A, sign_from: {column: m3setvel, dead_band: 0.01}}
