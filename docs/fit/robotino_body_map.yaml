# Column mapping for the Robotino gray_surface runs with the body-friction spec docs/fit/robotino_body.yaml: the same
# columns as docs/fit/robotino_map.yaml (whose comments say why), plus the fit docs/fit.md recommends for that spec
# (Coulomb friction F of the body free, the axle friction at its no-load values). The command line overrides it.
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
fit: {free: [F]}
