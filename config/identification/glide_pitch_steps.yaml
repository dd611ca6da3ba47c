# Identification manoeuvre (docs/identification.md): a slow, steep-incidence descent, then the
# movable mass steps forward (lower angle of attack, faster glide), then more buoyancy and the
# mass half-way back. Three steady glides and two pitch transients in one descent.
# A scenario file for `glidetrack simulate` (docs/scenarios.md).
description: "Identification glide: movable-mass and buoyancy steps during a descent"
vehicle: ../vehicles/miniglider.yaml
duration: 60.0                     # [s]
integration: {method: rk4, step: 0.01}   # [s]
control_period: 0.1                # [s]
initial_state:
  steady_glide: {m0: 0.015, rp1: 0.012}  # [kg], [m]
inputs:                            # t [s], m0 [kg], rp1 [m], delta [rad]
  - {t: 0.0, m0: 0.015, rp1: 0.012, delta: 0.0}
  - {t: 10.0, m0: 0.015, rp1: 0.035, delta: 0.0}
  - {t: 35.0, m0: 0.022, rp1: 0.02, delta: 0.0}
