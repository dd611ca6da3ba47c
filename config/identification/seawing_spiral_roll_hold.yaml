# Seawing identification manoeuvre (docs/identification.md): a steady descent, then the battery
# pack is rolled 45 deg to port and held, so the glider settles into a descending spiral to
# starboard (the published spiral of docs/vehicles.md).
# A scenario file for `glidetrack simulate` (docs/scenarios.md).
description: "Seawing identification spiral: movable mass rolled to 0.785 rad at 20 s and held"
vehicle: ../vehicles/seawing.yaml
duration: 300.0                    # [s]
integration: {method: rk4, step: 0.05}   # [s]
control_period: 0.1                # [s]
initial_state:
  steady_glide: {m0: 0.3, rp1: 0.02}     # [kg], [m]
inputs:                            # t [s], m0 [kg], rp1 [m], gamma [rad]
  - {t: 0.0, m0: 0.3, rp1: 0.02, gamma: 0.0}
  - {t: 20.0, m0: 0.3, rp1: 0.02, gamma: 0.7853981633974483}
