# Identification manoeuvre (docs/identification.md): a faster descent with the tail stepped
# the other way, first to -0.6 rad and then to -1.4 rad: two spirals of different radius.
# A scenario file for `glidetrack simulate` (docs/scenarios.md).
description: "Identification spiral: tail to -0.6 rad at 5 s, -1.4 rad at 30 s"
vehicle: ../vehicles/miniglider.yaml
duration: 60.0                     # [s]
integration: {method: rk4, step: 0.01}   # [s]
control_period: 0.1                # [s]
initial_state:
  steady_glide: {m0: 0.018, rp1: 0.03}   # [kg], [m]
inputs:                            # t [s], m0 [kg], rp1 [m], delta [rad]
  - {t: 0.0, m0: 0.018, rp1: 0.03, delta: 0.0}
  - {t: 5.0, m0: 0.018, rp1: 0.03, delta: -0.6}
  - {t: 30.0, m0: 0.018, rp1: 0.03, delta: -1.4}
