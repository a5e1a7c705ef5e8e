# The Robotino logs (see robotino_map.yaml) with the overhead camera's pose as the motion signal instead of the
# encoders. Pixel sizes from config/camera_params.json (1.8405 mm in x, 1.8372 mm in y). The image's y axis points
# down, so y = -1.8372 mm x ypos gives a right-handed frame; the heading is then ang + 90 deg: with these signs
# R(phi)^T (dx, dy) of consecutive samples equals the logger's own robot-local deltas (columns dx, dy; median
# difference 0.006 mm), and the direction of travel in the robot frame is within 10 deg of the commanded one in
# all 180 gray_surface runs (median 3.5 deg).
description: Festo Robotino v2, data/real/robotino_tpu (gray_surface runs), camera pose
delimiter: ";"
header_rows: 3
names_row: 3
units_row: 2                    # the logger's unit row: every `unit` below must match it
max_gap: {value: 0.1, unit: s}
time: {column: t, unit: ms}
columns:
  x: {column: xpos, scale: 1.8404619693756104e-3}    # pixels (the units row says pix) to m
  y: {column: ypos, scale: -1.8371639251708984e-3}   # pixels to m; the image y axis points down
  phi: {column: ang, unit: deg, offset: 1.5707963267948966}
  current_w1: {column: m1cur, unit: A, sign_from: {column: m1setvel, dead_band: 0.01}}
  current_w2: {column: m2cur, unit: A, sign_from: {column: m2setvel, dead_band: 0.01}}
  current_w3: {column: m3cur, unit: A, sign_from: {column: m3setvel, dead_band: 0.01}}
