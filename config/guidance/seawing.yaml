# Guidance laws for Seawing (config/vehicles/seawing.yaml), which turns by rolling its movable
# mass, distances in units of L = 20 m (docs/guidance.md, "Mission files"; every key:
# docs/parameters.md, "Guidance laws"). ALOS with MSS's defaults for a 1.6 m AUV (look-ahead
# 20 m, adaptation gain 0.001), a pitch loop at 0.3 rad/s, a heading gain of at most V / (0.65 L),
# and corners flown on arcs of 5 L, about Seawing's turning radius, by the project's law (the
# choice of gains: docs/guidance.md, "The path-following benchmark"). path_parameter and
# tracking fly the recommended preset.
kind: guidance
controllers: ../controllers/seawing.yaml
guidance:
  alos:
    law: alos
    los: {delta_h: 20, delta_v: 20, gamma_h: 0.001, gamma_v: 0.001}          # [m], [m], [1/(m s)], [1/(m s)]
    filter: {frequency: 0.2, damping: 1}                                      # [rad/s], [1]
    autopilot: {pitch_frequency: 0.3, k_psi: 0.075, heading_distance: 13, turn_filter: 5}  # [rad/s], [1/s], [m], [s]
  ilos:
    law: ilos
    los: {delta_h: 20, delta_v: 20, kappa: 0.02}                              # [m], [m], [1]
    filter: {frequency: 0.2, damping: 1}
    autopilot: {pitch_frequency: 0.3, k_psi: 0.075, heading_distance: 13, turn_filter: 5}
  backstepping:
    law: backstepping
    course: {delta_h: 20, delta_v: 20, k_course: 0.05, turn_radius: 100}      # [m], [m], [1/s], [m]
    autopilot: {pitch_frequency: 0.3, k_psi: 0.075, heading_distance: 13, turn_filter: 5}
  path_parameter:
    law: path_parameter
    preset: recommended
    speed: {distance: 10}                                                     # [m]
  tracking:
    law: tracking
    preset: recommended
