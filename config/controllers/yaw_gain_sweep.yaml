# Gain sweep of the sideslip yaw channel (docs/control.md): the proposed design (c = pi/9)
# with the Sec. 4.1 gains, and five sets of yaw-channel gains. Run with
#   glidetrack study config/studies/yaw_gain_sweep.yaml --out out/yaw_gain_sweep --no-plots
controllers:
  yaw_slow:
    type: backstepping
    law: full
    yaw: sideslip
    c: 0.3490658503988659
    gains: {k_z: 1, k_psi: 1, k_xi: 1, k1: 10, k2: 1, k3: 2}
    sideslip: {k_psi: 0.1, k_r: 0.3, k_v: 1.0, tau_r: 1.0, tau_v: 1.0, v_min: 0.01}
    regularisation: {eps0: 0.05, l: 0.15}
  yaw_recommended:
    type: backstepping
    law: full
    yaw: sideslip
    c: 0.3490658503988659
    gains: {k_z: 1, k_psi: 1, k_xi: 1, k1: 10, k2: 1, k3: 2}
    sideslip: {k_psi: 0.15, k_r: 0.5, k_v: 0.5, tau_r: 1.0, tau_v: 1.0, v_min: 0.01}
    regularisation: {eps0: 0.05, l: 0.15}
  yaw_stiff_sway:
    type: backstepping
    law: full
    yaw: sideslip
    c: 0.3490658503988659
    gains: {k_z: 1, k_psi: 1, k_xi: 1, k1: 10, k2: 1, k3: 2}
    sideslip: {k_psi: 0.15, k_r: 0.5, k_v: 1.0, tau_r: 1.0, tau_v: 1.0, v_min: 0.01}
    regularisation: {eps0: 0.05, l: 0.15}
  yaw_fast:
    type: backstepping
    law: full
    yaw: sideslip
    c: 0.3490658503988659
    gains: {k_z: 1, k_psi: 1, k_xi: 1, k1: 10, k2: 1, k3: 2}
    sideslip: {k_psi: 0.2, k_r: 0.6, k_v: 1.2, tau_r: 1.0, tau_v: 1.0, v_min: 0.01}
    regularisation: {eps0: 0.05, l: 0.15}
  yaw_fastest:
    type: backstepping
    law: full
    yaw: sideslip
    c: 0.3490658503988659
    gains: {k_z: 1, k_psi: 1, k_xi: 1, k1: 10, k2: 1, k3: 2}
    sideslip: {k_psi: 0.3, k_r: 1.0, k_v: 2.0, tau_r: 1.0, tau_v: 1.0, v_min: 0.01}
    regularisation: {eps0: 0.05, l: 0.15}
