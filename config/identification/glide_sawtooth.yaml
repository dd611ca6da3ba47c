# Identification manoeuvre (docs/identification.md): a descending steady glide, then buoyancy
# and movable mass are reversed, so the glider pitches up through the bottom of a sawtooth and
# climbs. The 23 s buoyancy ramp (1.72 g/s) sweeps the speed and angle of attack.
# A scenario file for `glidetrack simulate` (docs/scenarios.md).
description: "Identification glide: descend, reverse buoyancy and mass at 10 s, climb"
vehicle: ../vehicles/miniglider.yaml
duration: 60.0                     # [s]
integration: {method: rk4, step: 0.01}   # [s]
control_period: 0.1                # [s]: one log row per 0.1 s
initial_state:
  steady_glide: {m0: 0.02, rp1: 0.02}    # [kg], [m]
inputs:                            # t [s], m0 [kg], rp1 [m], delta [rad]
  - {t: 0.0, m0: 0.02, rp1: 0.02, delta: 0.0}
  - {t: 10.0, m0: -0.02, rp1: -0.02, delta: 0.0}
