# A small identification run for the tests (tests/identification/test_identification_cli.cpp):
# the study of config/identification/miniglider_synthetic.yaml cut to one fitted glide, one
# held-out spiral, four parameters and a 12-particle, 5-iteration swarm.
vehicle: ../../../config/identification/miniglider_off30.yaml
parameters:
  C_D0:      {min: 0.8,   max: 3.6}
  C_L_alpha: {min: 9.9,   max: 44.0}
  K_q2:      {min: -27.0, max: -6.0}
  m1:        {min: 6.0,   max: 27.0}
logs:
  - name: glide
    synthetic: {scenario: ../../../config/identification/glide_pitch_steps.yaml, seed: 7}
  - name: spiral
    holdout: true
    synthetic: {scenario: ../../../config/identification/spiral_tail_hold.yaml, seed: 8}
replay:
  initial_state: steady_glide
pso:
  particles: 12
  max_iterations: 5
  seed: 3
refinement:
  max_iterations: 3
