# The Miniglider gliding robotic fish: Table 1 of the paper, as cleaned up in
# the project reference data. The same values are compiled into miniglider_params().
# Each entry is {value, unit}; the unit must be exactly the one written here
# (SI, angles in rad). Every hydrodynamic force is 0.5*rho*V^2*S*C and every
# moment 0.5*rho*V^2*S*C with C in m or m/rad (Eq. 4).
name: "Miniglider"
mass_model: lumped                            # the paper's Eq. (2): M, J lumped with the added mass (Table 1)
mass:
  m1: {value: 15.011, unit: kg}                 # diagonal of M incl. added mass
  m2: {value: 6.077, unit: kg}
  m3: {value: 8.291, unit: kg}
  m_bar: {value: 0.287, unit: kg}               # movable point mass
  m_w: {value: 0.819, unit: kg}                 # offset point mass (r_w = [0, 0, r_w3])
  r_w3: {value: 0.011, unit: m}                 # body-z position of m_w
inertia:
  J1: {value: 0.801, unit: kg m^2}              # diagonal of J
  J2: {value: 0.076, unit: kg m^2}
  J3: {value: 1.6, unit: kg m^2}
environment:
  g: {value: 9.82, unit: m/s^2}                 # gravitational acceleration
  rho: {value: 992.2, unit: kg/m^3}             # water density
hydrodynamics:
  S: {value: 0.013, unit: m^2}                  # reference area of Eq. (4)
  C_D0: {value: 1.985, unit: "1"}               # drag at zero incidence
  C_D_alpha: {value: 39.5, unit: rad^-2}        # drag growth with alpha^2
  C_D_delta: {value: 4.694, unit: rad^-2}       # drag growth with delta^2
  C_Fs_beta: {value: -4.65, unit: rad^-1}       # side force per sideslip
  C_Fs_delta: {value: -3.529, unit: rad^-1}     # side force per tail angle
  C_L0: {value: 0.588, unit: "1"}               # lift at zero incidence
  C_L_alpha: {value: 24.66, unit: rad^-1}       # lift slope
  C_MR_beta: {value: 0.631, unit: m/rad}        # roll moment per sideslip
  C_M0: {value: 0.321, unit: m}                 # pitch moment at zero incidence
  C_MP_alpha: {value: 0.279, unit: m/rad}       # pitch moment per alpha
  C_MY_beta: {value: 14.0, unit: m/rad}         # yaw moment per sideslip
  C_MY_delta: {value: -0.21, unit: m/rad}       # yaw moment per tail angle
  K_q1: {value: -11.97, unit: m s/rad}          # roll damping
  K_q2: {value: -14.96, unit: m s/rad}          # pitch damping
  K_q3: {value: -12.1, unit: m s/rad}           # yaw damping
actuator_map:
  m0_c: {value: 0.446, unit: "1"}               # pump position giving m0 = 0 (Sec. 5.1)
  m0_s: {value: -0.051, unit: kg}               # m0 = (mu - m0_c) * m0_s
  rp1_c: {value: 0.445, unit: "1"}              # slider position giving rp1 = 0
  rp1_s: {value: -0.1, unit: m}                 # rp1 = (mu - rp1_c) * rp1_s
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
