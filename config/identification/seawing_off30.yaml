# Start vehicle of Seawing's synthetic identification study (docs/identification.md): Seawing
# (config/vehicles/seawing.yaml) with each of the 15 parameters chosen for identification moved
# by 30 %, down (x 0.7) or up (x 1.3) in turn through the file:
#   down: K_D0, K_L0, K_beta, K_p, K_M, K_MY, Z_wdot
#   up:   K_D, K_alpha, K_MR, K_M0, K_q, K_r, X_udot, M_qdot
# The identification names the coefficients of Eq. (4), which the reader makes of the
# dimensional K's as C = 2 K / (rho S) with S = 1 m^2 (K_q1..3 of K_p, K_q, K_r), so each
# coefficient is off by the same factor as its K. Every other value is Seawing's.
# A vehicle file (io/vehicle_file.h): {value, unit} per entry.
name: "Seawing start point: the 15 identified parameters off by 30 %"
source: "config/vehicles/seawing.yaml, perturbed for the synthetic study"
mass_model: rigid_body
length: {value: 1.99, unit: m}
environment:
  g: {value: 9.80665, unit: m/s^2}
  rho: {value: 1025, unit: kg/m^3}
body:
  hull_mass: {value: 54.28, unit: kg}
  hull_com: {value: [-0.0814, 0, 0.0032], unit: m}
  hull_inertia: {value: [0.6, 15.27, 15.32], unit: kg m^2}
  volume: {value: 0.063687805, unit: m^3}
  centre_of_buoyancy: {value: [0, 0, 0], unit: m}
added_mass:
  X_udot: {value: 1.924, unit: kg}            # 1.48 x 1.3
  Y_vdot: {value: 49.58, unit: kg}
  Z_wdot: {value: 46.144, unit: kg}           # 65.92 x 0.7
  K_pdot: {value: 0.53, unit: kg m^2}
  M_qdot: {value: 10.244, unit: kg m^2}       # 7.88 x 1.3
  N_rdot: {value: 10.18, unit: kg m^2}
  Y_rdot: {value: 2.57, unit: kg m}           # = N_vdot
  Z_qdot: {value: 3.61, unit: kg m}           # = M_wdot
hydrodynamics:
  form: dimensional                           # loads K V^2 (Leonard & Graver)
  K_D0: {value: 5.033, unit: kg/m}            # 7.19 x 0.7      -> C_D0
  K_D: {value: 502.177, unit: kg/(m rad^2)}   # 386.29 x 1.3    -> C_D_alpha
  K_L0: {value: -0.252, unit: kg/m}           # -0.36 x 0.7     -> C_L0
  K_alpha: {value: 573.287, unit: kg/(m rad)} # 440.99 x 1.3    -> C_L_alpha
  K_beta: {value: -80.955, unit: kg/(m rad)}  # -115.65 x 0.7   -> C_Fs_beta
  K_MR: {value: -75.751, unit: kg/rad}        # -58.27 x 1.3    -> C_MR_beta
  K_p: {value: -13.881, unit: kg s/rad}       # -19.83 x 0.7    -> K_q1
  K_M0: {value: 0.364, unit: kg}              # 0.28 x 1.3      -> C_M0
  K_M: {value: -46.088, unit: kg/rad}         # -65.84 x 0.7    -> C_MP_alpha
  K_q: {value: -267.332, unit: kg s/rad}      # -205.64 x 1.3   -> K_q2
  K_MY: {value: 23.87, unit: kg/rad}          # 34.1 x 0.7      -> C_MY_beta
  K_r: {value: -506.09, unit: kg s/rad}       # -389.3 x 1.3    -> K_q3
actuators:
  buoyancy:
    min: {value: -0.5, unit: kg}
    max: {value: 0.5, unit: kg}
    time_constant: {value: 2.5, unit: s}
  shifting_mass:
    mass: {value: 11, unit: kg}
    rest: {value: [0.4016, 0, 0.014], unit: m}
    inertia: {value: [0.02, 10.16, 0.17], unit: kg m^2}
    min: {value: -0.05, unit: m}
    max: {value: 0.05, unit: m}
    time_constant: {value: 2, unit: s}
  rolling_mass:
    min: {value: -1.5707963267948966, unit: rad}
    max: {value: 1.5707963267948966, unit: rad}
    time_constant: {value: 2, unit: s}
