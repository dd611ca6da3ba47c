# Seawing identification manoeuvre (docs/identification.md): a steady descent, then the VBD
# pumps to positive buoyancy and the battery pack moves aft, so the glider pitches up through
# the bottom of a sawtooth and climbs: lift and angle of attack change sign. Steady glides of
# -34.4 deg at 0.47 m/s (alpha 1.46 deg) and +36.3 deg at 0.49 m/s (alpha -1.26 deg).
# A scenario file for `glidetrack simulate` (docs/scenarios.md).
description: "Seawing identification glide: descend, reverse buoyancy and mass at 60 s, climb"
vehicle: ../vehicles/seawing.yaml
duration: 300.0                    # [s]
integration: {method: rk4, step: 0.05}   # [s]
control_period: 0.1                # [s]
initial_state:
  steady_glide: {m0: 0.3, rp1: 0.02}     # [kg], [m]
inputs:                            # t [s], m0 [kg], rp1 [m], gamma [rad]
  - {t: 0.0, m0: 0.3, rp1: 0.02, gamma: 0.0}
  - {t: 60.0, m0: -0.3, rp1: -0.02, gamma: 0.0}
