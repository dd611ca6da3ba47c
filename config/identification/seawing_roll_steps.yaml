# Seawing identification manoeuvre (docs/identification.md), held out of the fit: a faster
# descent with the battery pack rolled the other way in two steps, to starboard by 0.4 rad at
# 20 s and by 1.0 rad at 150 s: two spirals to port of different radius.
# A scenario file for `glidetrack simulate` (docs/scenarios.md).
description: "Seawing identification spiral: movable mass rolled to -0.4 rad at 20 s, -1.0 rad at 150 s"
vehicle: ../vehicles/seawing.yaml
duration: 300.0                    # [s]
integration: {method: rk4, step: 0.05}   # [s]
control_period: 0.1                # [s]
initial_state:
  steady_glide: {m0: 0.4, rp1: 0.025}    # [kg], [m]
inputs:                            # t [s], m0 [kg], rp1 [m], gamma [rad]
  - {t: 0.0, m0: 0.4, rp1: 0.025, gamma: 0.0}
  - {t: 20.0, m0: 0.4, rp1: 0.025, gamma: -0.4}
  - {t: 150.0, m0: 0.4, rp1: 0.025, gamma: -1.0}
