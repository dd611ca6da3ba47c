# Guidance laws for Seawing (config/vehicles/seawing.yaml), which turns by rolling its movable
# mass: the gains of examples/mission_compare.cpp, distances in units of L = 20 m (docs/guidance.md,
# "Mission files"; every key: docs/parameters.md, "Guidance laws"). Look-ahead distances of one L,
# an ALOS adaptation gain of 0.02 / L, a pitch loop at 0.3 rad/s, and a heading gain of at most
# V / (0.65 L). path_parameter and tracking fly the recommended preset of the controllers file.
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
    course: {delta_h: 20, delta_v: 20, k_course: 0.05}                        # [m], [m], [1/s]
    autopilot: {pitch_frequency: 0.3, k_psi: 0.075, heading_distance: 13, turn_filter: 5}
  path_parameter:
    law: path_parameter
    preset: recommended
    speed: {distance: 10}                                                     # [m]
  tracking:
    law: tracking
    preset: recommended
