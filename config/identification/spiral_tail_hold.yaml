# Identification manoeuvre (docs/identification.md): a steady descent, then the tail is
# deflected to 1 rad and held, so the glider settles into a descending spiral.
# A scenario file for `glidetrack simulate` (docs/scenarios.md).
description: "Identification spiral: tail to 1 rad at 5 s and held"
vehicle: ../vehicles/miniglider.yaml
duration: 60.0                     # [s]
integration: {method: rk4, step: 0.01}   # [s]
control_period: 0.1                # [s]
initial_state:
  steady_glide: {m0: 0.02, rp1: 0.02}    # [kg], [m]
inputs:                            # t [s], m0 [kg], rp1 [m], delta [rad]
  - {t: 0.0, m0: 0.02, rp1: 0.02, delta: 0.0}
  - {t: 5.0, m0: 0.02, rp1: 0.02, delta: 1.0}
