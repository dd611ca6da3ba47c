# The tracking benchmark (docs/benchmark.md): references the controllers were not designed on,
# each flown from an offset start by a plant that differs from the controllers' model, in
# still water or a steady current. Every controller flies every case of a split on the true
# state at 10 Hz, as on the robot. Run with
#   glidetrack benchmark config/benchmarks/tracking.yaml --split test --out out/benchmark_test
kind: benchmark
name: "Tracking benchmark"
description: "Seven reference families in any heading and sense of turn, offset starts, plants perturbed from Table 1, steady currents; 10 Hz control on the true state."
vehicle: ../vehicles/miniglider.yaml
controller_presets: ../controllers/experiment.yaml   # the gains the paper flew at 10 Hz (Sec. 5.3)
controllers: [proposed, baseline, pid, recommended]
baselines: [baseline, pid]      # every other controller is also compared with the better of these
simulation:
  duration: 600.0               # [s], for families that set none (the runs of Sec. 4)
  integration: {method: rk4, step: 0.01}   # [s]
  control_period: 0.1           # [s], 10 Hz (Sec. 5.3)
initial_v_body: [0.05, 0.0, 0.0]   # [m/s]; level, actuators at zero
metrics:
  xi_c: 0.3490658503988659      # pi/9, for every controller
splits:                         # different seeds, so the splits share no case
  train: {seed: 1001, cases: 250}
  test: {seed: 2002, cases: 500}
families:                       # weight: relative share of the cases; duration [s]
  straight: {weight: 1}
  yoyo: {weight: 1}
  sawtooth: {weight: 0.5}        # the paper's Fig. 5 shape: level at every turn, mostly infeasible
  helix: {weight: 1}
  waypoints: {weight: 1}
  figure_eight: {weight: 0.25, duration: 420.0}  # tank scale, 420 s as one experiment; too flat to
  ellipse: {weight: 0.25, duration: 420.0}       # glide steadily, so infeasible
start:                          # drawn uniformly per case
  offset: 1.0                   # [m] horizontal distance from P_d(0), in [0, offset]
  depth_offset: 0.3             # [m] in [-depth_offset, depth_offset]
  heading_error: 1.0            # [rad] in [-heading_error, heading_error]
perturbation:                   # each parameter's factor uniform in [1 - r, 1 + r], per case
  hydrodynamics: 0.2            # every coefficient of Eq. (4): C_D0 ... K_q3
  masses: 0.05                  # m1, m2, m3, m_bar
  inertias: 0.05                # J1, J2, J3
  m_w: 0.1
  r_w3: 0.1
current:                        # steady and horizontal, in a random direction
  probability: 0.5              # share of the cases with a current
  speed: 0.01                   # [m/s], uniform in [0, speed]
feasibility:                    # the steady-glide check of docs/references.md
  step: 0.5                     # [s] between checked samples
  max_flagged_share: 0.1        # feasible: at most this share of the run is flagged
report:
  worst_cases: 2                # per controller, the feasible cases whose paths are drawn
