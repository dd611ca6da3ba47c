# Synthetic identification study of Seawing (docs/identification.md, "Seawing"):
#   glidetrack identify config/identification/seawing_synthetic.yaml --out out/identify_seawing
# Four open-loop manoeuvres are simulated with Seawing (config/vehicles/seawing.yaml) and logged
# without noise: two glides and a spiral are fitted, a second spiral is held out. The swarm starts
# from a vehicle with every chosen parameter 30 % off. On noise-free logs the fit recovers every
# parameter the logs determine; the identifiability verdicts are taken at the sensor noise the
# cost weights stand for (residual_variance: 1 below), so they say which parameters these
# manoeuvres would determine on a real glider's logs.
vehicle: seawing_off30.yaml                # start particle
truth_vehicle: ../vehicles/seawing.yaml     # synthetic study only: truth columns in the report

parameters:                                # search ranges: 0.4 to 1.8 times Seawing's values
  C_D0:       {min: 0.0056,   max: 0.025}    # [1]      C = 2 K / (rho S), S = 1 m^2: K_D0
  C_D_alpha:  {min: 0.3,      max: 1.4}      # [rad^-2] K_D
  C_L0:       {min: -0.0013,  max: -0.00028} # [1]      K_L0
  C_L_alpha:  {min: 0.34,     max: 1.5}      # [rad^-1] K_alpha
  C_Fs_beta:  {min: -0.41,    max: -0.09}    # [rad^-1] K_beta
  C_MR_beta:  {min: -0.2,     max: -0.045}   # [m/rad]  K_MR
  C_M0:       {min: 0.00022,  max: 0.00098}  # [m]      K_M0
  C_MP_alpha: {min: -0.23,    max: -0.051}   # [m/rad]  K_M
  C_MY_beta:  {min: 0.027,    max: 0.12}     # [m/rad]  K_MY
  K_q1:       {min: -0.07,    max: -0.015}   # [m s/rad] K_p
  K_q2:       {min: -0.72,    max: -0.16}    # [m s/rad] K_q
  K_q3:       {min: -1.4,     max: -0.3}     # [m s/rad] K_r
  X_udot:     {min: 0.59,     max: 2.7}      # [kg] surge added mass
  Z_wdot:     {min: 26.0,     max: 119.0}    # [kg] heave added mass
  M_qdot:     {min: 3.2,      max: 14.0}     # [kg m^2] pitch added inertia

logs:                                      # noise-free: every sigma 0 (no seed needed)
  - name: seawing_glide_steps
    synthetic: {scenario: seawing_glide_steps.yaml,
                noise: {position: 0.0, orientation: 0.0, angular_rate: 0.0}}
  - name: seawing_sawtooth
    synthetic: {scenario: seawing_sawtooth.yaml,
                noise: {position: 0.0, orientation: 0.0, angular_rate: 0.0}}
  - name: seawing_spiral_roll_hold
    synthetic: {scenario: seawing_spiral_roll_hold.yaml,
                noise: {position: 0.0, orientation: 0.0, angular_rate: 0.0}}
  - name: seawing_roll_steps
    holdout: true
    synthetic: {scenario: seawing_roll_steps.yaml,
                noise: {position: 0.0, orientation: 0.0, angular_rate: 0.0}}

cost:
  weights:                                 # 1 / sigma^2 of the sensor noise of the Miniglider study
    position: 400.0                        # [1/m^2]        (0.05 m)
    orientation: 3282.8063500117437        # [1/rad^2]      (1 deg)
    angular_velocity: 10000.0              # [1/(rad/s)^2]  (0.01 rad/s)

replay:
  max_step: 0.05                           # [s] RK4 step, as the scenarios integrate
  input_hold: midpoint
  initial_state: steady_glide              # every manoeuvre starts from a steady straight glide
  initial_window: 5.0                      # [s] line fit for the initial position and yaw
  estimate_initial_pose: true

pso:
  particles: 40
  max_iterations: 40
  stagnation_iterations: 15
  stagnation_tolerance: 1.0e-6
  seed: 1
  threads: 0                               # all cores; the result does not depend on it
  inertia: 0.72984                         # Clerc-Kennedy constriction, Poli et al. (2007)
  cognitive: 1.49618
  social: 1.49618

refinement:                                # Levenberg-Marquardt polish of the swarm's best point
  max_iterations: 30
  relative_tolerance: 1.0e-12

identifiability:
  well_determined_rel_se: 0.02
  sensitivity_change: 0.1
  residual_variance: 1.0                   # s^2 at the weights' sensor noise, not the logs' (none)
