# Robustness to model error: the simulation study of Sec. 4 with a plant whose
# hydrodynamics differ from the controllers' Table 1 model (docs/reproduction.md).
# The paper gives neither the initial state nor the run length; this study starts at the
# origin, level, with v_b = (0.05, 0, 0) m/s, w = 0 and every actuator at zero, and runs
# 600 s (docs/reproduction.md).
kind: simulation
name: "Robustness to hydrodynamic model error"
description: "Set-up of paper_simulation.yaml; plant C_D0 x1.2, C_L_alpha x0.8, C_Fs_delta x0.8, C_MY_beta x0.8, K_q2 x1.2."
vehicle: ../vehicles/miniglider.yaml
plant:
  scale: {C_D0: 1.2, C_L_alpha: 0.8, C_Fs_delta: 0.8, C_MY_beta: 0.8, K_q2: 1.2}
controller_presets: ../controllers/simulation.yaml
controllers: [proposed, baseline, pid, recommended]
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
