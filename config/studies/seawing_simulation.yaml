# The simulation study of Sec. 4 at an ocean glider's scale: Seawing (config/vehicles/seawing.yaml),
# which has no tail and turns by rolling its movable mass, flies a 200 m dive, a yo-yo between
# 20 and 90 m and a descending turn of 120 m radius with the controllers of
# config/controllers/seawing.yaml at 10 Hz. It starts at the origin, level, at 0.3 m/s, every
# actuator at zero, above the references' start (10 m; 20 m for the yo-yo) (docs/vehicles.md,
# "Controllers for each vehicle").
kind: simulation
name: "Seawing simulation study"
description: "Seawing: 200 m dive, 20-90 m yo-yo and 120 m descending turn at 0.3-0.4 m/s, 1000 s, control at 10 Hz, RK4 at 20 Hz."
vehicle: ../vehicles/seawing.yaml
controller_presets: ../controllers/seawing.yaml
controllers: [proposed, baseline, pid, recommended]
duration: 1000.0                # [s]
integration: {method: rk4, step: 0.05}
control_period: 0.1             # [s]
initial_state:
  position: [0.0, 0.0, 0.0]     # [m]
  euler: [0.0, 0.0, 0.0]        # [rad]
  v_body: [0.3, 0.0, 0.0]       # [m/s]
  w_body: [0.0, 0.0, 0.0]       # [rad/s]
  inputs: {m0: 0.0, rp1: 0.0, gamma: 0.0}   # actuators at zero
metrics:
  xi_c: 0.3490658503988659      # pi/9, for every controller
trajectories:
  dive:                         # a straight glide at 35 deg and 0.35 m/s down to 210 m
    type: linear
    p0: [20.0, 10.0, 10.0]      # [m]
    velocity: [0.2, 0.2, 0.2]   # [m/s]
    theta: -0.55                # [rad]
  yoyo:                         # 20 m to 90 m and back in 1000 s at 0.3 m/s
    type: sinusoidal
    x: {rate: 0.3}
    z: {offset: 55.0, cos: -35.0, omega: 0.006283185307179587}
    theta: {sin: -0.6, omega: 0.006283185307179587}
  helix:                        # a turn to starboard of 120 m radius at 0.3 m/s, sinking 0.2 m/s
    type: sinusoidal
    x: {sin: 120.0, omega: 0.0025}
    y: {offset: 120.0, cos: -120.0, omega: 0.0025}
    z: {offset: 10.0, rate: 0.2}
    theta: {offset: -0.55}
