# The tracking benchmark of Seawing (docs/benchmark.md): the Miniglider's reference families at
# an ocean glider's scale, and its dive cycles of 50-200 m, each flown from an offset start by a
# plant that differs from the controllers' model, in still water or a steady current of up to
# half the glider's speed. Every controller flies every case of a split on the true state at
# 10 Hz. Run with
#   glidetrack benchmark config/benchmarks/seawing.yaml --split test --out out/benchmark_seawing
kind: benchmark
name: "Seawing tracking benchmark"
description: "Dives of 50-200 m, straight glides, yo-yos, helices and waypoint legs at 0.24-0.48 m/s, offset starts, plants perturbed from the source's values, currents up to 0.2 m/s; 10 Hz control on the true state."
vehicle: ../vehicles/seawing.yaml
controller_presets: ../controllers/seawing.yaml
controllers: [proposed, baseline, pid, recommended]
baselines: [baseline, pid]
simulation:
  duration: 1500.0              # [s]
  integration: {method: rk4, step: 0.05}   # [s]
  control_period: 0.1           # [s], 10 Hz
initial_v_body: [0.3, 0.0, 0.0]   # [m/s]; level, actuators at zero
metrics:
  xi_c: 0.3490658503988659      # pi/9, for every controller
splits:
  train: {seed: 3003, cases: 100}
  test: {seed: 4004, cases: 200}
references:                     # the Miniglider's shapes scaled up (docs/benchmark.md)
  length_scale: 20              # distances and depths: helix radii 60-240 m, top depth 20 m
  speed_scale: 8                # speeds: 0.24-0.48 m/s along a straight glide
  descent: [25, 45]             # [deg] glide angles Seawing holds within its buoyancy and mass range
  climb: [25, 45]
  dive_depth: [50, 200]         # [m] per leg of a dive
families:
  dive: {weight: 2}
  straight: {weight: 1}
  yoyo: {weight: 1}
  helix: {weight: 1}
  waypoints: {weight: 1}
start:
  offset: 20.0                  # [m]
  depth_offset: 6.0             # [m]
  heading_error: 1.0            # [rad]
perturbation:                   # factors uniform in [1 - r, 1 + r], per case
  hydrodynamics: 0.2            # every coefficient of Eq. (4)
  masses: 0.05                  # the added masses
  inertias: 0.05                # the hull's inertia
  m_w: 0
  r_w3: 0.1                     # the hull's centre-of-mass height
current:
  probability: 0.5
  speed: 0.2                    # [m/s]: up to half of Seawing's speed
feasibility:
  step: 1.0                     # [s]
  max_flagged_share: 0.1
report:
  worst_cases: 2
