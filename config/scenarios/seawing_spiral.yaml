# Seawing (config/vehicles/seawing.yaml) in its published straight glide, then its movable mass
# rolled 45 deg to port and held: Seawing has no tail and turns by rolling the mass, so its path
# becomes a downward helix of about 100 m radius (docs/vehicles.md, "Published equilibria").
description: "Seawing: glide for 60 s at m0 = 0.3 kg, rp1 = 20 mm, then the movable mass rolled 45 deg: a descending spiral"
vehicle: ../vehicles/seawing.yaml
duration: 900.0                    # [s]
integration:
  method: rk4
  step: 0.05                       # [s]
control_period: 0.5                # [s]
initial_state:
  steady_glide: {m0: 0.3, rp1: 0.02}    # [kg], [m]
inputs:                            # t [s], m0 [kg], rp1 [m], gamma [rad]
  - {t: 0.0, m0: 0.3, rp1: 0.02, gamma: 0.0}
  - {t: 60.0, m0: 0.3, rp1: 0.02, gamma: 0.7853981633974483}
