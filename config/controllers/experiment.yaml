# Controller presets of the tank experiments (paper Sec. 5.3), run at 10 Hz.
# Units as in simulation.yaml. The yaw channels are those of simulation.yaml.
controllers:
  proposed:
    type: backstepping
    law: full
    yaw: turn_rate
    c: 0.3490658503988659            # pi/9
    gains: {k_z: 0.08, k_psi: 1, k_xi: 4, k1: 0.9, k2: 0.1, k3: 4}
    turn_rate: {k_psi: 0.12, heading_distance: 0.25, tail_budget: 0.6, v_min: 0.002, lookahead: 1.5, tail_filter: 2.0}
    regularisation: {eps0: 0.05, l: 0.15}
  baseline:
    type: backstepping
    law: full
    yaw: turn_rate
    c: 0.0
    gains: {k_z: 0.08, k_psi: 1, k_xi: 4, k1: 0.9, k2: 0.1, k3: 4}
    turn_rate: {k_psi: 0.12, heading_distance: 0.25, tail_budget: 0.6, v_min: 0.002, lookahead: 1.5, tail_filter: 2.0}
    regularisation: {eps0: 0.05, l: 0.15}
  # The same designs with the earlier sideslip yaw channel (command-filtered backstepping
  # through v2), kept for comparison: its tail reacts to estimate noise (docs/control.md).
  proposed_sideslip:
    type: backstepping
    law: full
    yaw: sideslip
    c: 0.3490658503988659
    gains: {k_z: 0.08, k_psi: 1, k_xi: 4, k1: 0.9, k2: 0.1, k3: 4}
    sideslip: {k_psi: 0.15, k_r: 0.5, k_v: 0.5, tau_r: 1.0, tau_v: 1.0, v_min: 0.01}
    regularisation: {eps0: 0.05, l: 0.15}
  baseline_sideslip:
    type: backstepping
    law: full
    yaw: sideslip
    c: 0.0
    gains: {k_z: 0.08, k_psi: 1, k_xi: 4, k1: 0.9, k2: 0.1, k3: 4}
    sideslip: {k_psi: 0.15, k_r: 0.5, k_v: 0.5, tau_r: 1.0, tau_v: 1.0, v_min: 0.01}
    regularisation: {eps0: 0.05, l: 0.15}
  # The turn-rate channel aiming at P_d itself (no lookahead), for the error budget's ablation.
  proposed_pursuit:
    type: backstepping
    law: full
    yaw: turn_rate
    c: 0.3490658503988659
    gains: {k_z: 0.08, k_psi: 1, k_xi: 4, k1: 0.9, k2: 0.1, k3: 4}
    turn_rate: {k_psi: 0.12, heading_distance: 0.25, tail_budget: 0.6, v_min: 0.002, lookahead: 0.0, tail_filter: 2.0}
    regularisation: {eps0: 0.05, l: 0.15}
  baseline_pursuit:
    type: backstepping
    law: full
    yaw: turn_rate
    c: 0.0
    gains: {k_z: 0.08, k_psi: 1, k_xi: 4, k1: 0.9, k2: 0.1, k3: 4}
    turn_rate: {k_psi: 0.12, heading_distance: 0.25, tail_budget: 0.6, v_min: 0.002, lookahead: 0.0, tail_filter: 2.0}
    regularisation: {eps0: 0.05, l: 0.15}
  proposed_faithful:
    type: backstepping
    law: simplified
    yaw: faithful
    c: 0.3490658503988659
    gains: {k_z: 0.08, k_psi: 1, k_xi: 4, k1: 0.9, k2: 0.1, k3: 4}
    regularisation: {eps0: 0.05, l: 0.15}
  pid:
    type: pid
    yaw: {kp: 1, ki: 0.001, kd: 1}
    pitch: {kp: 0.08, ki: 0.05, kd: 0.0375}
    depth: {kp: 0.08, ki: 0, kd: 0.1}
    regularisation: {eps0: 0.05, l: 0.15}
  # The design recommended for a real glider (docs/control.md, "The recommended design"): the
  # proposed law with glide-path scheduling on the along-track error, a sink-rate governor that
  # may move the depth reference by up to depth_allowance where the wanted glide cannot be flown,
  # integral action across the track and a current observer. Gains tuned with
  # `glidetrack tune recommended` on the benchmark's train split; depth_allowance is the depth
  # error a tank run may trade for planar progress.
  recommended:
    type: backstepping
    law: full
    yaw: turn_rate
    c: 0.3490658503988659            # pi/9, as the proposed law
    gains: {k_z: 0.08, k_psi: 1, k_xi: 4, k1: 0.9, k2: 0.1, k3: 4}
    turn_rate: {k_psi: 0.09351, heading_distance: 0.1126, tail_budget: 0.7462, v_min: 0.002, lookahead: 1.050, tail_filter: 2.0}
    glide_path: {k_t: 4.167, k_i: 0.001443, max_ratio: 0.7863, fold_margin: 0.5032, depth_allowance: 0.1, depth_return: 30, min_depth: 0.15}
    integral: {depth: 0, depth_max: 2, cross_track: 0.001706, cross_max: 1, v_min: 0.005}
    current_observer: {time_constant: 30}
    regularisation: {eps0: 0.05, l: 0.15}
  # The recommended design with one outer loop removed each, for the ablation of
  # docs/control.md ("Ablation").
  recommended_without_glide_path:  # no glide-path scheduling
    type: backstepping
    law: full
    yaw: turn_rate
    c: 0.3490658503988659            # pi/9, as the proposed law
    gains: {k_z: 0.08, k_psi: 1, k_xi: 4, k1: 0.9, k2: 0.1, k3: 4}
    turn_rate: {k_psi: 0.09351, heading_distance: 0.1126, tail_budget: 0.7462, v_min: 0.002, lookahead: 1.050, tail_filter: 2.0}
    glide_path: {k_t: 0, k_i: 0, max_ratio: 0.7863, fold_margin: 0.5032, depth_allowance: 0.1, depth_return: 30, min_depth: 0.15}
    integral: {depth: 0, depth_max: 2, cross_track: 0.001706, cross_max: 1, v_min: 0.005}
    current_observer: {time_constant: 30}
    regularisation: {eps0: 0.05, l: 0.15}
  recommended_without_along_integral:  # glide-path scheduling without its integrator
    type: backstepping
    law: full
    yaw: turn_rate
    c: 0.3490658503988659            # pi/9, as the proposed law
    gains: {k_z: 0.08, k_psi: 1, k_xi: 4, k1: 0.9, k2: 0.1, k3: 4}
    turn_rate: {k_psi: 0.09351, heading_distance: 0.1126, tail_budget: 0.7462, v_min: 0.002, lookahead: 1.050, tail_filter: 2.0}
    glide_path: {k_t: 4.167, k_i: 0, max_ratio: 0.7863, fold_margin: 0.5032, depth_allowance: 0.1, depth_return: 30, min_depth: 0.15}
    integral: {depth: 0, depth_max: 2, cross_track: 0.001706, cross_max: 1, v_min: 0.005}
    current_observer: {time_constant: 30}
    regularisation: {eps0: 0.05, l: 0.15}
  recommended_without_cross_track:  # no cross-track integrator
    type: backstepping
    law: full
    yaw: turn_rate
    c: 0.3490658503988659            # pi/9, as the proposed law
    gains: {k_z: 0.08, k_psi: 1, k_xi: 4, k1: 0.9, k2: 0.1, k3: 4}
    turn_rate: {k_psi: 0.09351, heading_distance: 0.1126, tail_budget: 0.7462, v_min: 0.002, lookahead: 1.050, tail_filter: 2.0}
    glide_path: {k_t: 4.167, k_i: 0.001443, max_ratio: 0.7863, fold_margin: 0.5032, depth_allowance: 0.1, depth_return: 30, min_depth: 0.15}
    integral: {depth: 0, depth_max: 2, cross_track: 0, cross_max: 1, v_min: 0.005}
    current_observer: {time_constant: 30}
    regularisation: {eps0: 0.05, l: 0.15}
  recommended_without_governor:  # no sink-rate governor
    type: backstepping
    law: full
    yaw: turn_rate
    c: 0.3490658503988659            # pi/9, as the proposed law
    gains: {k_z: 0.08, k_psi: 1, k_xi: 4, k1: 0.9, k2: 0.1, k3: 4}
    turn_rate: {k_psi: 0.09351, heading_distance: 0.1126, tail_budget: 0.7462, v_min: 0.002, lookahead: 1.050, tail_filter: 2.0}
    glide_path: {k_t: 4.167, k_i: 0.001443, max_ratio: 0.7863, fold_margin: 0.5032, depth_allowance: 0, depth_return: 30, min_depth: 0.15}
    integral: {depth: 0, depth_max: 2, cross_track: 0.001706, cross_max: 1, v_min: 0.005}
    current_observer: {time_constant: 30}
    regularisation: {eps0: 0.05, l: 0.15}
  recommended_without_current_observer:  # no current observer
    type: backstepping
    law: full
    yaw: turn_rate
    c: 0.3490658503988659            # pi/9, as the proposed law
    gains: {k_z: 0.08, k_psi: 1, k_xi: 4, k1: 0.9, k2: 0.1, k3: 4}
    turn_rate: {k_psi: 0.09351, heading_distance: 0.1126, tail_budget: 0.7462, v_min: 0.002, lookahead: 1.050, tail_filter: 2.0}
    glide_path: {k_t: 4.167, k_i: 0.001443, max_ratio: 0.7863, fold_margin: 0.5032, depth_allowance: 0.1, depth_return: 30, min_depth: 0.15}
    integral: {depth: 0, depth_max: 2, cross_track: 0.001706, cross_max: 1, v_min: 0.005}
    current_observer: {time_constant: 0}
    regularisation: {eps0: 0.05, l: 0.15}
