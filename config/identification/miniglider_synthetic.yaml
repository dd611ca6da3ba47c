# Synthetic identification study of the Miniglider (docs/identification.md):
#   glidetrack identify config/identification/miniglider_synthetic.yaml --out out/identify
# Four open-loop manoeuvres are simulated with the Table 1 vehicle and logged with sensor
# noise (position 0.05 m, attitude 1 deg, body rates 0.01 rad/s). The swarm starts from a
# vehicle with every chosen parameter 30 % off, fits three logs (two glides, one spiral) and
# is checked on the fourth, held out. Which 15 parameters, and why: docs/identification.md.
vehicle: miniglider_off30.yaml            # start particle: "measured values + fitted coefficients"
truth_vehicle: ../vehicles/miniglider.yaml  # synthetic study only: truth columns in the report

parameters:                               # search ranges, SI units (vehicle-file units)
  m1:         {min: 6.0,   max: 27.0}     # [kg] surge mass incl. added mass
  m3:         {min: 3.3,   max: 15.0}     # [kg] heave mass incl. added mass
  J2:         {min: 0.03,  max: 0.137}    # [kg m^2] pitch inertia
  C_D0:       {min: 0.8,   max: 3.6}      # [1]
  C_D_alpha:  {min: 16.0,  max: 71.0}     # [rad^-2]
  C_D_delta:  {min: 1.9,   max: 8.4}      # [rad^-2]
  C_L0:       {min: 0.23,  max: 1.06}     # [1]
  C_L_alpha:  {min: 9.9,   max: 44.0}     # [rad^-1]
  C_Fs_delta: {min: -6.4,  max: -1.4}     # [rad^-1]
  C_M0:       {min: 0.13,  max: 0.58}     # [m]
  C_MP_alpha: {min: 0.11,  max: 0.5}      # [m/rad]
  C_MY_delta: {min: -0.38, max: -0.084}   # [m/rad]
  K_q1:       {min: -21.5, max: -4.8}     # [m s/rad]
  K_q2:       {min: -27.0, max: -6.0}     # [m s/rad]
  K_q3:       {min: -21.8, max: -4.8}     # [m s/rad]

logs:
  - name: glide_sawtooth
    synthetic: {scenario: glide_sawtooth.yaml, seed: 1}
  - name: glide_pitch_steps
    synthetic: {scenario: glide_pitch_steps.yaml, seed: 2}
  - name: spiral_tail_hold
    synthetic: {scenario: spiral_tail_hold.yaml, seed: 3}
  - name: spiral_tail_steps
    holdout: true
    synthetic: {scenario: spiral_tail_steps.yaml, seed: 4}

cost:
  weights:                                # 1 / sigma^2 of the sensor noise
    position: 400.0                       # [1/m^2]        (0.05 m)
    orientation: 3282.8063500117437       # [1/rad^2]      (1 deg)
    angular_velocity: 10000.0             # [1/(rad/s)^2]  (0.01 rad/s)

replay:
  max_step: 0.1                           # [s] RK4 step (one per log sample)
  input_hold: midpoint
  initial_state: steady_glide             # every manoeuvre starts from a steady straight glide
  initial_window: 5.0                     # [s] line fit for the initial position and yaw
  estimate_initial_pose: true

pso:
  particles: 100
  max_iterations: 100
  stagnation_iterations: 30
  stagnation_tolerance: 1.0e-6
  seed: 1
  threads: 0                              # all cores; the result does not depend on it
  inertia: 0.72984                        # Clerc-Kennedy constriction, Poli et al. (2007)
  cognitive: 1.49618
  social: 1.49618

refinement:                               # Levenberg-Marquardt polish of the swarm's best point
  max_iterations: 20
  relative_tolerance: 1.0e-9

identifiability:
  well_determined_rel_se: 0.02
  sensitivity_change: 0.1
