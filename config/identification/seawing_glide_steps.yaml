# Seawing identification manoeuvre (docs/identification.md): a shallow, slow descent at a high
# angle of attack, then the battery pack shifts forward (steeper, faster, lower alpha), then
# more buoyancy with the pack half-way back. Three steady glides, of -20.9, -45.5 and -34.3 deg
# at 0.29, 0.44 and 0.51 m/s and alpha 2.80, 0.98 and 1.46 deg (`glidetrack glide --vehicle
# seawing --m0 M0 --rp1 RP1`), and two pitch transients, in one descent.
# A scenario file for `glidetrack simulate` (docs/scenarios.md).
description: "Seawing identification glide: mass-shift and buoyancy steps during a descent"
vehicle: ../vehicles/seawing.yaml
duration: 300.0                    # [s]
integration: {method: rk4, step: 0.05}   # [s]
control_period: 0.1                # [s]: one log row per 0.1 s
initial_state:
  steady_glide: {m0: 0.2, rp1: 0.01}     # [kg], [m]
inputs:                            # t [s], m0 [kg], rp1 [m], gamma [rad]
  - {t: 0.0, m0: 0.2, rp1: 0.01, gamma: 0.0}
  - {t: 60.0, m0: 0.2, rp1: 0.03, gamma: 0.0}
  - {t: 170.0, m0: 0.35, rp1: 0.02, gamma: 0.0}
