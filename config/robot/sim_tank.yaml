# The simulated robot server for the tank experiments (docs/robot.md): the Miniglider in the
# 4.6 x 3.1 x 1.2 m tank of Sec. 5.1 with its AprilTags, the sensor models of
# config/sensors/default.yaml, and a stepped clock that the runtime advances one control
# period at a time. Serve it with
#   glidetrack sim-robot config/robot/sim_tank.yaml --port 5005 --out out/sim
description: "Miniglider in the paper's tank, noisy sensors, stepped clock"
vehicle: ../vehicles/miniglider.yaml
tank: ../tanks/paper_tank.yaml
sensors: ../sensors/default.yaml
sensor_noise: true            # false: every noise, bias and dropout of the sensor file set to zero
seed: 1                       # sensor noise and garbage lines
servo:                        # tail servo calibration (Sec. 5.1): deg = centre + deg_per_rad * delta
  centre_deg: 0.0
  deg_per_rad: 57.29577951308232
  min_deg: -115.0
  max_deg: 115.0
initial_state:                # at the start of Eq. (21), heading along it
  position: [-1.0, -1.0, 0.15]          # [m], tank frame (NED, z = depth)
  euler: [0.0, 0.0, 0.6947382761967033] # [rad]; psi = atan2(0.01, 0.012)
  v_body: [0.05, 0.0, 0.0]              # [m/s]
  w_body: [0.0, 0.0, 0.0]               # [rad/s]
  inputs: {m0: 0.0, rp1: 0.0, delta: 0.0}
server:
  clock: stepped              # stepped | free
  speed: 1.0                  # free-running only: server seconds per wall second
  step: 0.01                  # plant integration step [s] (RK4)
  reply_digits: 9             # significant digits of the numbers in replies
  sampling: on_read           # on_read: the sensors sample once per read time; every_step: after
                              # every plant step, as the experiment study's (docs/robot.md)
  log_period: 0.1             # plant.csv row interval [s]
  max_clients: 4
