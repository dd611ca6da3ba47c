# Controller presets of the simulation study (paper Sec. 4.1).
# Units: gains k_z, k_psi, k_xi [1/s^2]; k1, k2, k3 [1/s]; c [rad]; eps0, l [m].
# PID gains map e_z [m] -> m0 [kg], e_theta [rad] -> rp1 [m], e_psi [rad] -> delta [rad].
controllers:
  # The proposed design (c = pi/9) with the turn-rate yaw channel: the heading loop asks for a
  # yaw rate the tail can hold and the tail angle comes from the model's steady lateral
  # response (docs/control.md). Eq. (10) gains as in Sec. 4.1.
  proposed:
    type: backstepping
    law: full
    yaw: turn_rate
    c: 0.3490658503988659            # pi/9
    gains: {k_z: 1, k_psi: 1, k_xi: 1, k1: 10, k2: 1, k3: 2}
    turn_rate: {k_psi: 0.12, heading_distance: 0.25, tail_budget: 0.6, v_min: 0.002, lookahead: 1.5, tail_filter: 2.0}
    regularisation: {eps0: 0.05, l: 0.15}
  # The baseline backstepping design: the same with c = 0.
  baseline:
    type: backstepping
    law: full
    yaw: turn_rate
    c: 0.0
    gains: {k_z: 1, k_psi: 1, k_xi: 1, k1: 10, k2: 1, k3: 2}
    turn_rate: {k_psi: 0.12, heading_distance: 0.25, tail_budget: 0.6, v_min: 0.002, lookahead: 1.5, tail_filter: 2.0}
    regularisation: {eps0: 0.05, l: 0.15}
  # The same designs with the earlier sideslip yaw channel (command-filtered backstepping
  # through v2), kept for comparison: its tail reacts to estimate noise (docs/control.md).
  proposed_sideslip:
    type: backstepping
    law: full
    yaw: sideslip
    c: 0.3490658503988659
    gains: {k_z: 1, k_psi: 1, k_xi: 1, k1: 10, k2: 1, k3: 2}
    sideslip: {k_psi: 0.15, k_r: 0.5, k_v: 0.5, tau_r: 1.0, tau_v: 1.0, v_min: 0.01}
    regularisation: {eps0: 0.05, l: 0.15}
  baseline_sideslip:
    type: backstepping
    law: full
    yaw: sideslip
    c: 0.0
    gains: {k_z: 1, k_psi: 1, k_xi: 1, k1: 10, k2: 1, k3: 2}
    sideslip: {k_psi: 0.15, k_r: 0.5, k_v: 0.5, tau_r: 1.0, tau_v: 1.0, v_min: 0.01}
    regularisation: {eps0: 0.05, l: 0.15}
  # The paper's own laws, kept for comparison: Eq. (19) with u3 = Gamma_2 / f23.
  proposed_faithful:
    type: backstepping
    law: simplified
    yaw: faithful
    c: 0.3490658503988659
    gains: {k_z: 1, k_psi: 1, k_xi: 1, k1: 10, k2: 1, k3: 2}
    regularisation: {eps0: 0.05, l: 0.15}
  baseline_faithful:
    type: backstepping
    law: simplified
    yaw: faithful
    c: 0.0
    gains: {k_z: 1, k_psi: 1, k_xi: 1, k1: 10, k2: 1, k3: 2}
    regularisation: {eps0: 0.05, l: 0.15}
  # Eq. (11) solved in full (quadratic in u3), with the faithful yaw row.
  proposed_full_faithful:
    type: backstepping
    law: full
    yaw: faithful
    c: 0.3490658503988659
    gains: {k_z: 1, k_psi: 1, k_xi: 1, k1: 10, k2: 1, k3: 2}
    regularisation: {eps0: 0.05, l: 0.15}
  pid:
    type: pid
    yaw: {kp: 1, ki: 0.001, kd: 1}
    pitch: {kp: 1, ki: 0, kd: 2}
    depth: {kp: 1, ki: 0, kd: 10}
    regularisation: {eps0: 0.05, l: 0.15}
  # The design recommended for a real glider (docs/control.md, "The recommended design"): the
  # proposed law with glide-path scheduling on the along-track error, a sink-rate governor,
  # integral action across the track and a current observer. The outer loops are those of
  # experiment.yaml's `recommended`, tuned on the benchmark's train split, but for the depth
  # allowance, 0.3 m for the open-water references of Sec. 4 (0.1 m in the tank); the inner
  # gains are Sec. 4.1's.
  recommended:
    type: backstepping
    law: full
    yaw: turn_rate
    c: 0.3490658503988659            # pi/9, as the proposed law
    gains: {k_z: 1, k_psi: 1, k_xi: 1, k1: 10, k2: 1, k3: 2}
    turn_rate: {k_psi: 0.09351, heading_distance: 0.1126, tail_budget: 0.7462, v_min: 0.002, lookahead: 1.050, tail_filter: 2.0}
    glide_path: {k_t: 4.167, k_i: 0.001443, max_ratio: 0.7863, fold_margin: 0.5032, depth_allowance: 0.3, depth_return: 30, min_depth: 0}
    integral: {depth: 0, depth_max: 2, cross_track: 0.001706, cross_max: 1, v_min: 0.005}
    current_observer: {time_constant: 30}
    regularisation: {eps0: 0.05, l: 0.15}
  # The recommended design without its sink-rate governor, for the ablation of docs/control.md.
  recommended_without_governor:
    type: backstepping
    law: full
    yaw: turn_rate
    c: 0.3490658503988659            # pi/9, as the proposed law
    gains: {k_z: 1, k_psi: 1, k_xi: 1, k1: 10, k2: 1, k3: 2}
    turn_rate: {k_psi: 0.09351, heading_distance: 0.1126, tail_budget: 0.7462, v_min: 0.002, lookahead: 1.050, tail_filter: 2.0}
    glide_path: {k_t: 4.167, k_i: 0.001443, max_ratio: 0.7863, fold_margin: 0.5032, depth_allowance: 0, depth_return: 30, min_depth: 0}
    integral: {depth: 0, depth_max: 2, cross_track: 0.001706, cross_max: 1, v_min: 0.005}
    current_observer: {time_constant: 30}
    regularisation: {eps0: 0.05, l: 0.15}
