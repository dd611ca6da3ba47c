# A physically absurd but well-typed start: 1000 m/s forward, about 10^4 times the
# Miniglider's glide speed. Quadratic drag then has a time constant m1 / (rho S C_D0 V)
# of about 0.6 ms, far below the 10 ms RK4 step, so the explicit integration diverges and
# the state overflows to infinity within a few steps. Used to check that such a run stops
# with exit code 1, a message naming the time and the variable, and a complete log.
vehicle: ../../../config/vehicles/miniglider.yaml
duration: 10.0
integration: {method: rk4, step: 0.01}
control_period: 0.01
initial_state:
  position: [0.0, 0.0, 0.0]
  euler: [0.0, 0.0, 0.0]
  v_body: [1000.0, 0.0, 0.0]
  w_body: [0.0, 0.0, 0.0]
  inputs: {m0: 0.02, rp1: 0.02, delta: 0.0}
inputs:
  - {t: 0.0, m0: 0.02, rp1: 0.02, delta: 0.0}
