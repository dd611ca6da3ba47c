# The experiments of Sec. 5 in simulation (Table 3, Figs. 8, 9 and 11): Eq. (21) and
# Eq. (22) for 420 s, 10 seeded trials per controller, controllers at 10 Hz on the
# estimates of the model EKF (the paper's Kalman filter and velocity observer are the
# alternative estimator file), with the Sec. 5.3 gains.
# The plant differs from the controllers' model (Table 1) as set under `plant`, and a
# slowly varying water current acts on it (docs/reproduction.md).
kind: experiment
name: "Experiment study (Sec. 5)"
description: "Eq. (21) and Eq. (22), 420 s, 10 trials, 10 Hz output feedback, plant perturbed from Table 1, Gauss-Markov current."
vehicle: ../vehicles/miniglider.yaml
plant:
  scale: {C_D0: 1.1, C_L_alpha: 0.9, C_M0: 1.1, m_w: 0.95}   # factors on the Table 1 values
controller_presets: ../controllers/experiment.yaml
controllers: [proposed, baseline, pid, recommended]
duration: 420.0                 # [s]
integration: {method: rk4, step: 0.01}
control_period: 0.1             # [s], 10 Hz (Sec. 5.3)
initial_v_body: [0.05, 0.0, 0.0]   # [m/s]; the run starts at P_d(0), level, heading along the reference
tank: ../tanks/paper_tank.yaml
sensors: ../sensors/default.yaml
estimator: ../sensors/estimator_ekf.yaml   # recommended; ../sensors/estimator.yaml is the paper's pipeline
current: {type: gauss_markov, mean: [0.0, 0.0, 0.0], sigma: [0.003, 0.003, 0.0], tau: 60.0}   # [m/s], [s]
trials: 10
seed: 2021
metrics:
  xi_c: 0.3490658503988659      # pi/9 for every controller
trajectories:
  eq21: {type: eq21}
  eq22: {type: eq22}
# Table 3 of the paper.
paper:
  eq21:
    proposed: {e_z: 0.070, e_rho: 0.643, e_theta: 0.0412, xi: 0.0349}
    baseline: {e_z: 0.070, e_rho: 0.768, e_theta: 0.03787, xi: 0.1119}
    pid: {e_z: 0.039, e_rho: 0.873, e_theta: 0.2631, xi: 0.3359}
  eq22:
    proposed: {e_z: 0.071, e_rho: 0.884, e_theta: 0.0496, xi: 0.0295}
    baseline: {e_z: 0.068, e_rho: 1.115, e_theta: 0.0332, xi: 0.1237}
    pid: {e_z: 0.050, e_rho: 1.297, e_theta: 0.1181, xi: 0.1933}
