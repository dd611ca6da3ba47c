# Seawing's ALOS with and without its vertical adaptation (docs/guidance.md, "The path-following
# benchmark"): alos as in seawing.yaml, and alos_fixed_alpha with gamma_v = 0, whose angle-of-attack
# estimates stay at the model's steady values. The ablation behind ALOS's infeasible runs in
# strong currents: a banked turn of the rolled glider sinks it below the path, alpha_hat winds up
# and pitches the glider flat until it stalls. Benchmark: config/benchmarks/paths_seawing_alos_alpha.yaml.
kind: guidance
guidance:
  alos:
    law: alos
    los: {delta_h: 20, delta_v: 20, gamma_h: 0.001, gamma_v: 0.001}          # [m], [m], [1/(m s)], [1/(m s)]
    filter: {frequency: 0.2, damping: 1}                                      # [rad/s], [1]
    autopilot: {pitch_frequency: 0.3, k_psi: 0.075, heading_distance: 13, turn_filter: 5}  # [rad/s], [1/s], [m], [s]
  alos_fixed_alpha:
    law: alos
    los: {delta_h: 20, delta_v: 20, gamma_h: 0.001, gamma_v: 0}
    filter: {frequency: 0.2, damping: 1}
    autopilot: {pitch_frequency: 0.3, k_psi: 0.075, heading_distance: 13, turn_filter: 5}
  backstepping:
    law: backstepping
    course: {delta_h: 20, delta_v: 20, k_course: 0.05, turn_radius: 100}      # [m], [m], [1/s], [m]
    autopilot: {pitch_frequency: 0.3, k_psi: 0.075, heading_distance: 13, turn_filter: 5}
