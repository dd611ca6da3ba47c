# Seawing's path-following benchmark flown by ALOS with and without its vertical adaptation
# (config/guidance/seawing_ablations.yaml; docs/guidance.md, "The path-following benchmark").
# Run with
#   glidetrack path-benchmark config/benchmarks/paths_seawing_alos_alpha.yaml --split test --out out/paths_seawing_alos_alpha
kind: path_benchmark
name: "Seawing path-following benchmark, ALOS without its vertical adaptation"
description: "2-4 legs of 0.6-1.6 km turning 30-150 deg, yo-yo 5 m down through 50-150 m at 25-40 deg and 0.3-0.45 m/s, currents up to 0.5 U, plants perturbed; 2 Hz control on the true state."
vehicle: ../vehicles/seawing.yaml
guidance: ../guidance/seawing_ablations.yaml
laws: [alos, alos_fixed_alpha, backstepping]
baseline: alos
simulation:
  integration: {method: rk4, step: 0.05}   # [s]
  control_period: 0.5                      # [s], 2 Hz: an ocean glider's turns take minutes
initial_speed: 0.2              # [m/s] along body x; level, actuators at zero
splits:
  train: {seed: 7007, cases: 30}
  test: {seed: 8008, cases: 40}
missions:
  length: 20.0                  # L [m]: the unit of the distances below
  legs: [2, 4]
  leg_length: [30, 80]          # [L]
  turn: [30, 150]               # [deg] at each waypoint, to either side
  speed: [0.3, 0.45]            # [m/s] through the water
  glide_angle: [25, 40]         # [deg], descending and climbing
  depth_min: 5.0                # [m] top of the band
  band: [50, 150]               # [m] band height
  switch_radius: 5.0            # [L]: 100 m, about Seawing's turning radius
  progress_window: 2000         # [s]
  time_factor: 3
  offset: 1.0                   # [L]
  heading_error: 1.0            # [rad]
current:
  share: 0.5
  sheared_probability: 0.5
perturbation:
  hydrodynamics: 0.2
  masses: 0.05
  inertias: 0.05
  m_w: 0
  r_w3: 0.1
