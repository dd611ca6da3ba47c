# Seawing's square of examples/mission_compare.cpp (docs/guidance.md, "One mission, five laws"):
# three legs of 1000 m round a square, yo-yoing between 5 and 100 m at 30 deg, in a steady
# current of 0.1 m/s east, across the first and third legs.
description: "Seawing: three legs of 1000 m round a square, yo-yo 5-100 m at 30 deg, 0.1 m/s current east"
vehicle: ../vehicles/seawing.yaml
guidance: ../guidance/seawing.yaml
integration: {method: rk4, step: 0.05}       # [s]
control_period: 0.1                          # [s]
start: {x: 0, y: 0, z: 5, psi: 0, speed: 0.2}   # [m], [m], [m], [rad], [m/s]: half the mission speed
current: {velocity: [0, 0.1, 0]}             # [m/s], NED
mission:
  speed: 0.4                                 # [m/s]
  waypoints: [[0, 0], [1000, 0], [1000, 1000], [0, 1000]]   # [x, y] [m], x north, y east
  depth: {yoyo: {min: 5, max: 100, glide_angle: 0.5235987755982988}}   # [m], [m], [rad] (30 deg)
  switching: {rule: radius, radius: 100}     # [m]
  time_limit: 20000                          # [s]
  progress_window: 2000                      # [s]
