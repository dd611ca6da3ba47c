# Seawing (Sea-Wing), the glider of the Shenyang Institute of Automation, as OpenMAUVe describes it
# (repository grande-dev/OpenMAUVe, OpenMAUVe/Vehicles/gliderSeawing.mo), after Zhang, Yu, Zhang
# and Zhang (2013). It has no tail and turns by rolling its movable mass, a battery pack 1.4 cm
# below its axis, about body x; its straight glide and its spiral with the mass rolled 45 deg are
# the published equilibria (docs/vehicles.md). The actuators' time constants are the source's
# (used there when its actuator dynamics are enabled). Each entry is {value, unit}.
name: "Seawing"
source: "OpenMAUVe (github.com/grande-dev/OpenMAUVe) OpenMAUVe/Vehicles/gliderSeawing.mo; S. Zhang, J. Yu, A. Zhang, F. Zhang, Spiraling motion of underwater gliders: modeling, analysis, and experimental results, Ocean Engineering 60 (2013) 1-13"
mass_model: rigid_body
length: {value: 1.99, unit: m}
environment:
  g: {value: 9.80665, unit: m/s^2}            # Modelica.Constants.g_n
  rho: {value: 1025, unit: kg/m^3}
body:
  hull_mass: {value: 54.28, unit: kg}
  hull_com: {value: [-0.0814, 0, 0.0032], unit: m}
  hull_inertia: {value: [0.6, 15.27, 15.32], unit: kg m^2}
  volume: {value: 0.063687805, unit: m^3}     # 63.69 l: the hull and the movable mass weigh as much as the water
  centre_of_buoyancy: {value: [0, 0, 0], unit: m}
added_mass:
  X_udot: {value: 1.48, unit: kg}
  Y_vdot: {value: 49.58, unit: kg}
  Z_wdot: {value: 65.92, unit: kg}
  K_pdot: {value: 0.53, unit: kg m^2}
  M_qdot: {value: 7.88, unit: kg m^2}
  N_rdot: {value: 10.18, unit: kg m^2}
  Y_rdot: {value: 2.57, unit: kg m}           # = N_vdot
  Z_qdot: {value: 3.61, unit: kg m}           # = M_wdot
hydrodynamics:
  form: dimensional                           # loads K V^2 (Leonard & Graver)
  K_D0: {value: 7.19, unit: kg/m}
  K_D: {value: 386.29, unit: kg/(m rad^2)}
  K_L0: {value: -0.36, unit: kg/m}
  K_alpha: {value: 440.99, unit: kg/(m rad)}
  K_beta: {value: -115.65, unit: kg/(m rad)}
  K_MR: {value: -58.27, unit: kg/rad}
  K_p: {value: -19.83, unit: kg s/rad}
  K_M0: {value: 0.28, unit: kg}
  K_M: {value: -65.84, unit: kg/rad}
  K_q: {value: -205.64, unit: kg s/rad}
  K_MY: {value: 34.1, unit: kg/rad}
  K_r: {value: -389.3, unit: kg s/rad}
actuators:
  buoyancy:                                   # the VBD: net buoyancy in +-0.5 kg
    min: {value: -0.5, unit: kg}
    max: {value: 0.5, unit: kg}
    time_constant: {value: 2.5, unit: s}
  shifting_mass:                              # the battery pack, shifted along body x
    mass: {value: 11, unit: kg}
    rest: {value: [0.4016, 0, 0.014], unit: m}
    inertia: {value: [0.02, 10.16, 0.17], unit: kg m^2}
    min: {value: -0.05, unit: m}
    max: {value: 0.05, unit: m}
    time_constant: {value: 2, unit: s}
  rolling_mass:                               # ... and rolled about body x
    min: {value: -1.5707963267948966, unit: rad}
    max: {value: 1.5707963267948966, unit: rad}
    time_constant: {value: 2, unit: s}
