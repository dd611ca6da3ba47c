# Start vehicle of the synthetic identification study (docs/identification.md): Table 1 of
# the paper (config/vehicles/miniglider.yaml) with each of the 15 parameters chosen for
# identification moved by 30 %, up (x 1.3) or down (x 0.7) in turn:
#   up:   m1, J2, C_D_alpha, C_L0, C_Fs_delta, C_MP_alpha, K_q1, K_q3
#   down: m3, C_D0, C_D_delta, C_L_alpha, C_M0, C_MY_delta, K_q2
# Every other value is Table 1. A vehicle file (io/vehicle_file.h): {value, unit} per entry.
name: "Miniglider start point: the 15 identified parameters of Table 1 off by 30 %"
mass_model: lumped                            # the paper's Eq. (2): M, J lumped with the added mass (Table 1)
mass:
  m1: {value: 19.5143, unit: kg}                  # diagonal of M incl. added mass
  m2: {value: 6.077, unit: kg}
  m3: {value: 5.8037, unit: kg}
  m_bar: {value: 0.287, unit: kg}                 # movable point mass
  m_w: {value: 0.819, unit: kg}                   # offset point mass (r_w = [0, 0, r_w3])
  r_w3: {value: 0.011, unit: m}                   # body-z position of m_w
inertia:
  J1: {value: 0.801, unit: kg m^2}                # diagonal of J
  J2: {value: 0.0988, unit: kg m^2}
  J3: {value: 1.6, unit: kg m^2}
environment:
  g: {value: 9.82, unit: m/s^2}                   # gravitational acceleration
  rho: {value: 992.2, unit: kg/m^3}               # water density
hydrodynamics:
  S: {value: 0.013, unit: m^2}                    # reference area of Eq. (4)
  C_D0: {value: 1.3895, unit: 1}                  # drag at zero incidence
  C_D_alpha: {value: 51.35, unit: rad^-2}         # drag growth with alpha^2
  C_D_delta: {value: 3.2858, unit: rad^-2}  # drag growth with delta^2
  C_Fs_beta: {value: -4.65, unit: rad^-1}         # side force per sideslip
  C_Fs_delta: {value: -4.5877, unit: rad^-1}      # side force per tail angle
  C_L0: {value: 0.7644, unit: 1}                  # lift at zero incidence
  C_L_alpha: {value: 17.262, unit: rad^-1}        # lift slope
  C_MR_beta: {value: 0.631, unit: m/rad}          # roll moment per sideslip
  C_M0: {value: 0.2247, unit: m}     # pitch moment at zero incidence
  C_MP_alpha: {value: 0.3627, unit: m/rad}        # pitch moment per alpha
  C_MY_beta: {value: 14, unit: m/rad}             # yaw moment per sideslip
  C_MY_delta: {value: -0.147, unit: m/rad}        # yaw moment per tail angle
  K_q1: {value: -15.561, unit: m s/rad}  # roll damping
  K_q2: {value: -10.472, unit: m s/rad}           # pitch damping
  K_q3: {value: -15.73, unit: m s/rad}            # yaw damping
actuator_map:
  m0_c: {value: 0.446, unit: 1}                   # pump position giving m0 = 0 (Sec. 5.1)
  m0_s: {value: -0.051, unit: kg}                 # m0 = (mu - m0_c) * m0_s
  rp1_c: {value: 0.445, unit: 1}                  # slider position giving rp1 = 0
  rp1_s: {value: -0.1, unit: m}                   # rp1 = (mu - rp1_c) * rp1_s
actuators:                                    # Sec. 4.1: range and rate of each input
  buoyancy:                                   # net buoyancy m0 of the syringe pump
    min: {value: -0.0279, unit: kg}
    max: {value: 0.0225, unit: kg}
    rate: {value: 0.00172, unit: kg/s}
  shifting_mass:                              # the movable mass m_bar's position rp1 on body x
    min: {value: -0.0555, unit: m}
    max: {value: 0.0445, unit: m}
    rate: {value: 0.0125, unit: m/s}
  tail:                                       # the tail angle delta
    min: {value: -1.92, unit: rad}
    max: {value: 1.92, unit: rad}
    rate: {value: 1.05, unit: rad/s}
