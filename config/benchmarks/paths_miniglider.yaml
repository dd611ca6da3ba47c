# The path-following benchmark of the Miniglider (docs/guidance.md, "The path-following
# benchmark"): missions of 2-4 waypoint legs yo-yoing through a depth band, in currents of up to
# half the glide's horizontal speed from every direction, half of them varying with depth, each
# flown by every guidance law on a plant perturbed from the controllers' model. Run with
#   glidetrack path-benchmark config/benchmarks/paths_miniglider.yaml --split test --out out/paths_miniglider
kind: path_benchmark
name: "Miniglider path-following benchmark"
description: "2-4 legs of 30-80 m turning 30-150 deg, yo-yo 1 m down through 2-4 m at 42-52 deg and 0.04-0.06 m/s, currents up to 0.5 U, plants perturbed; 10 Hz control on the true state."
vehicle: ../vehicles/miniglider.yaml
guidance: ../guidance/miniglider.yaml
laws: [alos, ilos, backstepping]
baseline: alos
simulation:
  integration: {method: rk4, step: 0.05}   # [s]
  control_period: 0.1                      # [s], 10 Hz
initial_speed: 0.025            # [m/s] along body x; level, actuators at zero
splits:
  train: {seed: 5005, cases: 40}
  test: {seed: 6006, cases: 60}
missions:
  length: 1.0                   # L [m]: the unit of the distances below
  legs: [2, 4]
  leg_length: [30, 80]          # [L]
  turn: [30, 150]               # [deg] at each waypoint, to either side
  speed: [0.04, 0.06]           # [m/s] through the water
  glide_angle: [42, 52]         # [deg], descending and climbing
  depth_min: 1.0                # [m] top of the band
  band: [2, 4]                  # [m] band height
  switch_radius: 0.5            # [L]
  progress_window: 600          # [s]: no progress over it ends a run as infeasible
  time_factor: 3                # time limit: this times the path length over the glide's horizontal speed
  offset: 1.0                   # [L] start off the first waypoint, up to
  heading_error: 1.0            # [rad] start heading off the first leg, up to
current:
  share: 0.5                    # speed up to this share of the glide's horizontal speed U
  sheared_probability: 0.5      # share of cases whose current varies linearly with depth
perturbation:                   # factors uniform in [1 - r, 1 + r], per case
  hydrodynamics: 0.2
  masses: 0.05
  inertias: 0.05
  m_w: 0.1
  r_w3: 0.1
