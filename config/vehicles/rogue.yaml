# ROGUE, the laboratory glider of Graver (2005), as OpenMAUVe describes it (repository
# grande-dev/OpenMAUVe, OpenMAUVe/Vehicles/gliderROGUE.mo; its published equilibria are the
# unit tests OpenMAUVe/UnitTesting/TestVehicles/Groundtruth/ROGUEGroundtruthResults.mo).
# A rigid hull with a movable mass 4 cm below the centre; no steering actuator (the source's
# rolling range is 0) and no lateral damping at all: it glides in its vertical plane, and its
# longitudinal equilibria are the test (docs/vehicles.md). Each entry is {value, unit}.
name: "ROGUE"
source: "OpenMAUVe (github.com/grande-dev/OpenMAUVe) OpenMAUVe/Vehicles/gliderROGUE.mo; J. G. Graver, Underwater gliders: dynamics, control and design, PhD thesis, Princeton University, 2005"
mass_model: rigid_body
length: {value: 0.31, unit: m}                # L_vehicle of the source
environment:
  g: {value: 9.80665, unit: m/s^2}            # Modelica.Constants.g_n
  rho: {value: 1000, unit: kg/m^3}
body:
  hull_mass: {value: 8.22, unit: kg}
  hull_com: {value: [0, 0, 0], unit: m}
  hull_inertia: {value: [0.1, 0.1, 0.1], unit: kg m^2}
  volume: {value: 0.01122, unit: m^3}         # 11.22 l: the hull and the movable mass weigh 1 kg less
  centre_of_buoyancy: {value: [0, 0, 0], unit: m}
added_mass:
  X_udot: {value: 2, unit: kg}
  Y_vdot: {value: 0, unit: kg}
  Z_wdot: {value: 14, unit: kg}
  K_pdot: {value: 0, unit: kg m^2}
  M_qdot: {value: 0, unit: kg m^2}
  N_rdot: {value: 0, unit: kg m^2}
  Y_rdot: {value: 0, unit: kg m}
  Z_qdot: {value: 0, unit: kg m}
hydrodynamics:
  form: dimensional                           # loads K V^2 (Leonard & Graver)
  K_D0: {value: 18, unit: kg/m}
  K_D: {value: 109, unit: kg/(m rad^2)}
  K_L0: {value: 0, unit: kg/m}
  K_alpha: {value: 306, unit: kg/(m rad)}
  K_beta: {value: 0, unit: kg/(m rad)}
  K_MR: {value: 0, unit: kg/rad}
  K_p: {value: 0, unit: kg s/rad}
  K_M0: {value: 0, unit: kg}
  K_M: {value: -36.5, unit: kg/rad}
  K_q: {value: 0, unit: kg s/rad}
  K_MY: {value: 0, unit: kg/rad}
  K_r: {value: 0, unit: kg s/rad}
actuators:
  buoyancy:                                   # m0 = ballast mass - 1 kg, ballast 0.5 to 1.5 kg, instantaneous;
    min: {value: -0.5, unit: kg}              # the source's VBD range (+-10 kg) is a placeholder wider than
    max: {value: 0.5, unit: kg}               # the hull: at -10 kg ROGUE's total mass would be 0.2 kg
  shifting_mass:
    mass: {value: 2, unit: kg}
    rest: {value: [0, 0, 0.04], unit: m}
    inertia: {value: [0, 0, 0], unit: kg m^2}
    min: {value: -0.1, unit: m}
    max: {value: 0.1, unit: m}
