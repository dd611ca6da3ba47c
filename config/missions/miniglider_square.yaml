# The Miniglider's square of examples/mission_compare.cpp (docs/guidance.md, "One mission, five
# laws"): three legs of 50 m round a square, yo-yoing between 0.2 and 2 m at 40 deg, in a steady
# current of 0.01 m/s east, across the first and third legs.
description: "Miniglider: three legs of 50 m round a square, yo-yo 0.2-2 m at 40 deg, 0.01 m/s current east"
vehicle: ../vehicles/miniglider.yaml
guidance: ../guidance/miniglider.yaml
integration: {method: rk4, step: 0.05}       # [s]
control_period: 0.1                          # [s]
start: {x: 0, y: 0, z: 0.2, psi: 0, speed: 0.025}   # [m], [m], [m], [rad], [m/s]: half the mission speed
current: {velocity: [0, 0.01, 0]}            # [m/s], NED
mission:
  speed: 0.05                                # [m/s]
  waypoints: [[0, 0], [50, 0], [50, 50], [0, 50]]   # [x, y] [m], x north, y east
  depth: {yoyo: {min: 0.2, max: 2, glide_angle: 0.6981317007977318}}   # [m], [m], [rad] (40 deg)
  switching: {rule: radius, radius: 0.5}     # [m]
  time_limit: 6000                           # [s]
  progress_window: 600                       # [s]
