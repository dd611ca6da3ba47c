# A SLOCUM-like glider as OpenMAUVe describes it (repository grande-dev/OpenMAUVe,
# OpenMAUVe/Vehicles/gliderSLOCUMLike.mo, after Graver 2005; its published equilibrium is the unit
# test OpenMAUVe/UnitTesting/TestVehicles/Groundtruth/SLOCUMLikeGroundtruthResults.mo).
# The source adds rotational damping K_Ome_2_1 = K_Ome_2_2 = 50 about the pitch axis; its
# verification test (TestSLOCUMLikeVehicle.mo) sets both to 0, and with the signs of its
# HydrodynamicsQuasiStatic.mo they would feed the pitch rate back positively, so they are left
# out. No steering actuator (the source's rolling range is 0) and no lateral damping: it glides in
# its vertical plane, and its longitudinal equilibria are the test (docs/vehicles.md).
name: "SLOCUM-like"
source: "OpenMAUVe (github.com/grande-dev/OpenMAUVe) OpenMAUVe/Vehicles/gliderSLOCUMLike.mo; J. G. Graver, Underwater gliders: dynamics, control and design, PhD thesis, Princeton University, 2005"
mass_model: rigid_body
length: {value: 1.5, unit: m}
environment:
  g: {value: 9.80665, unit: m/s^2}            # Modelica.Constants.g_n
  rho: {value: 1000, unit: kg/m^3}
body:
  hull_mass: {value: 40, unit: kg}
  hull_com: {value: [0, 0, 0], unit: m}
  hull_inertia: {value: [4, 12, 11], unit: kg m^2}
  volume: {value: 0.05, unit: m^3}            # 50 l: the hull and the movable mass weigh 1 kg less
  centre_of_buoyancy: {value: [0, 0, 0], unit: m}
added_mass:
  X_udot: {value: 5, unit: kg}
  Y_vdot: {value: 60, unit: kg}
  Z_wdot: {value: 70, unit: kg}
  K_pdot: {value: 0, unit: kg m^2}
  M_qdot: {value: 0, unit: kg m^2}
  N_rdot: {value: 0, unit: kg m^2}
  Y_rdot: {value: 0, unit: kg m}
  Z_qdot: {value: 0, unit: kg m}
hydrodynamics:
  form: dimensional                           # loads K V^2 (Leonard & Graver)
  K_D0: {value: 2.15, unit: kg/m}
  K_D: {value: 25, unit: kg/(m rad^2)}
  K_L0: {value: 0, unit: kg/m}
  K_alpha: {value: 132.5, unit: kg/(m rad)}
  K_beta: {value: 90, unit: kg/(m rad)}
  K_MR: {value: 0, unit: kg/rad}
  K_p: {value: 0, unit: kg s/rad}
  K_M0: {value: 0, unit: kg}
  K_M: {value: -100, unit: kg/rad}
  K_q: {value: 0, unit: kg s/rad}
  K_MY: {value: 0, unit: kg/rad}
  K_r: {value: 0, unit: kg s/rad}
actuators:
  buoyancy:                                   # m0 = ballast mass - 1 kg, ballast 0.5 to 1.5 kg, instantaneous;
    min: {value: -0.5, unit: kg}              # the source's VBD range (+-10 kg) is a placeholder wider than
    max: {value: 0.5, unit: kg}               # the hull: at -10 kg ROGUE's total mass would be 0.2 kg
  shifting_mass:
    mass: {value: 9, unit: kg}
    rest: {value: [0, 0, 0.05], unit: m}
    inertia: {value: [0, 0, 0], unit: kg m^2}
    min: {value: -0.0198, unit: m}
    max: {value: 0.0198, unit: m}
