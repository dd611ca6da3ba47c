# The simulation study of Sec. 4 (Table 2, Figs. 4 and 5).
# The paper gives neither the initial state nor the run length; this study starts at the
# origin, level, with v_b = (0.05, 0, 0) m/s, w = 0 and every actuator at zero, and runs
# 600 s (docs/reproduction.md).
kind: simulation
name: "Simulation study (Sec. 4)"
description: "Linear glide and sawtooth references, 600 s, control and RK4 at 100 Hz, Sec. 4.1 limits and gains."
vehicle: ../vehicles/miniglider.yaml
controller_presets: ../controllers/simulation.yaml
controllers: [proposed, baseline, pid, recommended, proposed_sideslip, baseline_sideslip, proposed_faithful, baseline_faithful]
duration: 600.0                 # [s]
integration: {method: rk4, step: 0.01}
control_period: 0.01            # [s]
initial_state:
  position: [0.0, 0.0, 0.0]     # [m]
  euler: [0.0, 0.0, 0.0]        # [rad]
  v_body: [0.05, 0.0, 0.0]      # [m/s]
  w_body: [0.0, 0.0, 0.0]       # [rad/s]
  inputs: {m0: 0.0, rp1: 0.0, delta: 0.0}   # actuators at zero
metrics:
  xi_c: 0.3490658503988659      # pi/9, for every controller (Table 2)
trajectories:
  linear: {type: linear_glide}
  sawtooth: {type: sawtooth}
# Table 2 of the paper, for comparison.
paper:
  linear:
    proposed: {e_z: 0.0510, e_rho: 2.0920, e_theta: 0.2500, xi: 0.2130}
    baseline: {e_z: 0.0450, e_rho: 3.4910, e_theta: 0.2130, xi: 0.3010}
    pid: {e_z: 0.0630, e_rho: 3.1110, e_theta: 0.2210, xi: 0.2720}
  sawtooth:
    proposed: {e_z: 0.5280, e_rho: 0.9690, e_theta: 0.0920, xi: 0.0260}
    baseline: {e_z: 0.4350, e_rho: 1.3870, e_theta: 0.0190, xi: 0.1230}
    pid: {e_z: 0.3690, e_rho: 1.3640, e_theta: 0.0180, xi: 0.1210}
