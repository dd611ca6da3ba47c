# Guidance laws for the Miniglider (config/vehicles/miniglider.yaml), which turns with its tail:
# distances in units of L = 1 m (docs/guidance.md, "Mission files"; every key: docs/parameters.md,
# "Guidance laws"). Look-ahead distances of one L, an ALOS adaptation gain of 0.02 / L, a pitch
# loop at 0.3 rad/s, a heading gain of at most V / (0.65 L), and corners flown on arcs of 0.5 L by
# the project's law (the choice of gains: docs/guidance.md, "The path-following benchmark").
# path_parameter and tracking fly the recommended preset of the controllers file.
kind: guidance
controllers: ../controllers/simulation.yaml
guidance:
  alos:
    law: alos
    los: {delta_h: 1, delta_v: 1, gamma_h: 0.02, gamma_v: 0.02}          # [m], [m], [1/(m s)], [1/(m s)]
    filter: {frequency: 0.2, damping: 1}                                      # [rad/s], [1]
    autopilot: {pitch_frequency: 0.3, k_psi: 0.075, heading_distance: 0.65, turn_filter: 5}  # [rad/s], [1/s], [m], [s]
  ilos:
    law: ilos
    los: {delta_h: 1, delta_v: 1, kappa: 0.02}                                # [m], [m], [1]
    filter: {frequency: 0.2, damping: 1}
    autopilot: {pitch_frequency: 0.3, k_psi: 0.075, heading_distance: 0.65, turn_filter: 5}
  backstepping:
    law: backstepping
    course: {delta_h: 1, delta_v: 1, k_course: 0.05, turn_radius: 0.5}        # [m], [m], [1/s], [m]
    autopilot: {pitch_frequency: 0.3, k_psi: 0.075, heading_distance: 0.65, turn_filter: 5}
  path_parameter:
    law: path_parameter
    preset: recommended
    speed: {distance: 0.5}                                                    # [m]
  tracking:
    law: tracking
    preset: recommended
