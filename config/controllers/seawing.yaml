# Controller presets of Seawing (config/vehicles/seawing.yaml), run at 10 Hz: the designs of
# config/controllers/experiment.yaml at an ocean glider's scale. Seawing has no tail; each
# design turns by rolling its movable mass (yaw: turn_rate, docs/control.md), and the PID's yaw
# loop drives the roll, its sign flipped between dive and climb. Units as in simulation.yaml;
# distances (regularisation, heading_distance, lookahead) are about 20 times the Miniglider's,
# and the pitch and depth poles are slower, below the 2-2.5 s lags of its actuators. xi_length
# spreads Eq. (8)'s switch over 5 m of along-track error instead of the paper's 1 m: with 1 m the
# xi law falls into a pitch and buoyancy limit cycle near the reference (docs/benchmark.md).
controllers:
  proposed:
    type: backstepping
    law: full
    yaw: turn_rate
    c: 0.3490658503988659            # pi/9
    gains: {k_z: 0.02, k_psi: 1, k_xi: 0.25, k1: 0.3, k2: 0.1, k3: 1}
    turn_rate: {k_psi: 0.02, heading_distance: 10, tail_budget: 0.6, v_min: 0.02, lookahead: 30, tail_filter: 5}
    regularisation: {eps0: 1, l: 3, xi_length: 5}
  baseline:
    type: backstepping
    law: full
    yaw: turn_rate
    c: 0.0
    gains: {k_z: 0.02, k_psi: 1, k_xi: 0.25, k1: 0.3, k2: 0.1, k3: 1}
    turn_rate: {k_psi: 0.02, heading_distance: 10, tail_budget: 0.6, v_min: 0.02, lookahead: 30, tail_filter: 5}
    regularisation: {eps0: 1, l: 3, xi_length: 5}
  pid:
    type: pid
    yaw: {kp: 1, ki: 0.001, kd: 5}       # e_psi [rad] -> gamma [rad]
    pitch: {kp: 0.05, ki: 0.005, kd: 0.1}  # e_theta [rad] -> rp1 [m]
    depth: {kp: 0.05, ki: 0, kd: 1}     # e_z [m] -> m0 [kg]
    regularisation: {eps0: 1, l: 3}
  # The recommended design (docs/control.md, "The recommended design") at Seawing's scale.
  recommended:
    type: backstepping
    law: full
    yaw: turn_rate
    c: 0.3490658503988659            # pi/9, as the proposed law
    gains: {k_z: 0.02, k_psi: 1, k_xi: 0.25, k1: 0.3, k2: 0.1, k3: 1}
    turn_rate: {k_psi: 0.07439, heading_distance: 13.21, tail_budget: 0.6551, v_min: 0.02, lookahead: 23.89, tail_filter: 5}
    glide_path: {k_t: 0.3092, k_i: 6.043e-05, max_ratio: 0.3849, fold_margin: 1.251, depth_allowance: 2, depth_return: 60, min_depth: 3}
    integral: {depth: 0, depth_max: 40, cross_track: 0.002451, cross_max: 20, v_min: 0.05}
    current_observer: {time_constant: 60}
    regularisation: {eps0: 1, l: 3, xi_length: 5}
