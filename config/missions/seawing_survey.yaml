# Seawing on a survey: three transects of 2000 m, 500 m apart, yo-yoing between 10 and 150 m at
# 30 deg, then a loiter of 150 m radius for 30 min at the last waypoint. The current runs north
# at 0.05 m/s at the surface and turns east with depth (a shear of 0.0008 1/s: 0.12 m/s east at
# 150 m), so every leg meets a current that changes along each dive.
description: "Seawing: three transects of 2000 m, yo-yo 10-150 m at 30 deg, sheared current, a 30 min loiter"
vehicle: ../vehicles/seawing.yaml
guidance: ../guidance/seawing.yaml
laws: [alos, ilos, backstepping]             # the path followers; the others: --law tracking
integration: {method: rk4, step: 0.05}       # [s]
control_period: 0.1                          # [s]
start: {x: 0, y: 0, z: 10, psi: 0, speed: 0.2}   # [m], [m], [m], [rad], [m/s]
current: {velocity: [0.05, 0, 0], shear: [0, 0.0008, 0]}   # [m/s] at the surface, [1/s] per metre of depth
mission:
  speed: 0.4                                 # [m/s]
  waypoints: [[0, 0], [2000, 0], [2000, 500], [0, 500], [0, 1000], [2000, 1000]]   # [x, y] [m]
  depth: {yoyo: {min: 10, max: 150, glide_angle: 0.5235987755982988}}   # [m], [m], [rad] (30 deg)
  switching: {rule: radius, radius: 100}     # [m]
  loiter: {radius: 150, duration: 1800}      # [m], [s]
  time_limit: 40000                          # [s]
  progress_window: 2000                      # [s]
