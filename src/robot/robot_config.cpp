// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/robot/robot_config.h"

#include <cmath>
#include <limits>

#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/references/reference_reader.h"

namespace glidetrack {

ServoMap read_servo_map(const ConfigNode& node) {
  node.allow_keys({"centre_deg", "deg_per_rad", "min_deg", "max_deg"});
  ServoMap s;
  s.centre_deg = node.get_double("centre_deg");
  s.deg_per_rad = node.get_double("deg_per_rad");
  if (s.deg_per_rad == 0.0) node.at("deg_per_rad").fail("expected a non-zero scale, got 0");
  s.min_deg = node.get_double("min_deg");
  s.max_deg = node.get_double("max_deg");
  if (!(s.min_deg < s.max_deg)) node.at("max_deg").fail("expected max_deg > min_deg");
  node.finish();
  return s;
}

std::vector<FaultSpec> read_fault_schedule(const ConfigNode& node) {
  if (!node.is_sequence()) node.fail("expected a sequence of faults, got " + node.describe());
  std::vector<FaultSpec> out;
  double previous = 0.0;
  for (const ConfigNode& f : node.elements()) {
    f.allow_keys({"at", "kind", "duration", "delay"});
    FaultSpec s;
    s.at = f.get_non_negative("at");
    if (s.at < previous) f.at("at").fail("expected fault times in increasing order");
    previous = s.at;
    const std::string kind =
        f.get_choice("kind", {"dropout", "nan", "garbage", "stall", "delay", "disconnect", "clear"});
    parse_fault_kind(kind, s.kind);
    s.duration = s.kind == FaultKind::kClear ? f.get_double_or("duration", 0.0)
                                             : f.get_double("duration", 0.0, kMaxFaultDuration);
    if (s.kind == FaultKind::kDelay) s.value = f.get_double("delay", 0.0, 60.0);
    f.finish();
    out.push_back(s);
  }
  return out;
}

namespace {

ActuatorWiring read_wiring(const ConfigNode& root, const VehicleParams& vehicle) {
  ActuatorWiring w;
  w.map = vehicle.actuator_map;
  w.limits = root.has("actuator_limits") ? read_actuator_limits(root.at("actuator_limits")) : ActuatorLimits::paper();
  w.servo = read_servo_map(root.at("servo"));
  return w;
}

void require_launch_in_limits(const ConfigNode& node, const InitialCondition& ic, const ActuatorLimits& lim) {
  auto check = [&](double v, const ChannelLimits& c, const char* name) {
    if (!(v >= c.min && v <= c.max))
      node.fail(std::string("expected the initial ") + name + " within the actuator limits [" + std::to_string(c.min) +
                ", " + std::to_string(c.max) + "], got " + std::to_string(v));
  };
  check(ic.achieved.m0, lim.m0, "m0");
  check(ic.achieved.rp1, lim.rp1, "rp1");
  check(ic.achieved.delta, lim.delta, "delta");
}

}  // namespace

RunRobotConfig read_run_robot_config(const ConfigNode& root) {
  root.allow_keys({"description", "vehicle", "tank", "estimator", "controller", "reference", "actuator_limits", "servo",
                   "launch", "robot", "loop", "log", "failsafe", "metric_c"});
  RunRobotConfig c;
  c.file = root.file();
  root.get_string_or("description", "");
  c.vehicle_file = root.get_file("vehicle");
  c.vehicle = load_vehicle_file(c.vehicle_file);
  const GliderModel model(c.vehicle);
  c.tank = load_tank(root.get_file("tank"));
  c.estimator = load_estimator_params(root.get_file("estimator"));
  c.wiring = read_wiring(root, c.vehicle);

  const ConfigNode ctrl = root.at("controller");
  ctrl.allow_keys({"presets", "name"});
  const std::string presets = ctrl.get_file("presets");
  const std::string name = ctrl.get_string("name");
  ctrl.finish();
  c.controller = read_controller_presets(ConfigNode::load_file(presets), {name}, c.wiring.limits).front();

  c.reference = read_reference(root.at("reference"));
  c.reference_name = c.reference->name();
  c.launch = read_initial_state(root.at("launch"), model);
  require_launch_in_limits(root.at("launch"), c.launch, c.wiring.limits);

  const ConfigNode robot = root.at("robot");
  robot.allow_keys({"host", "port", "protocol", "pct_decimals", "servo_decimals", "clock", "connect_timeout",
                    "io_timeout", "send_timeout", "max_owed", "reconnect"});
  c.link.host = robot.get_string("host");
  if (c.link.host.empty()) robot.at("host").fail("expected a host name or an IP address, got an empty string");
  c.link.port = static_cast<int>(robot.get_int("port", 1, 65535));
  robot.get_choice("protocol", {"text"});
  c.protocol.pct_decimals = static_cast<int>(robot.get_int_or("pct_decimals", 2, 0, 6));
  c.protocol.servo_decimals = static_cast<int>(robot.get_int_or("servo_decimals", 0, 0, 6));
  c.runtime.clock = robot.get_choice("clock", {"local", "server"}) == "server" ? ClockSource::kServer : ClockSource::kLocal;
  c.link.connect_timeout = robot.get_positive("connect_timeout");
  c.link.io_timeout = robot.get_positive("io_timeout");
  c.link.send_timeout = robot.get_positive("send_timeout");
  c.link.max_owed = static_cast<int>(robot.get_int_or("max_owed", 64, 1, 1000000));
  const ConfigNode rc = robot.at("reconnect");
  rc.allow_keys({"attempts", "interval"});
  c.runtime.reconnect_attempts = static_cast<int>(rc.get_int("attempts", 0, 1000000));
  c.runtime.reconnect_interval = rc.get_non_negative("interval");

  const ConfigNode loop = root.at("loop");
  loop.allow_keys({"rate", "duration"});
  c.runtime.rate = loop.get_positive("rate");
  if (!(c.runtime.rate >= kMinControlRate && c.runtime.rate <= kMaxControlRate))
    loop.at("rate").fail("expected a rate in [0.001, 1000] Hz, got " + loop.at("rate").describe());
  c.runtime.duration = loop.get_positive("duration");
  if (c.link.io_timeout >= 1.0 / c.runtime.rate)
    robot.at("io_timeout").fail("expected a read window shorter than the control period " +
                                std::to_string(1.0 / c.runtime.rate) + " s");
  // Optional: the rows reach the kernel every cycle; fsync_every also syncs them to storage.
  if (root.has("log")) {
    const ConfigNode log = root.at("log");
    log.allow_keys({"fsync_every"});
    c.runtime.fsync_every = log.get_int_or("fsync_every", 0, 0, kMaxSyncEvery);
    log.finish();
  }

  const ConfigNode fs = root.at("failsafe");
  fs.allow_keys({"sensor_timeout", "tank_margin", "hold"});
  c.failsafe.sensor_timeout = fs.get_positive("sensor_timeout");
  c.failsafe.tank_margin = fs.get_non_negative("tank_margin");
  c.failsafe.hold = fs.get_non_negative("hold");
  c.failsafe.tank = c.tank.geometry;
  c.runtime.metric_errors.c = root.get_double_or("metric_c", 3.14159265358979323846 / 9.0);
  root.finish();
  return c;
}

RunRobotConfig load_run_robot_config(const std::string& path) { return read_run_robot_config(ConfigNode::load_file(path)); }

SimRobotConfig read_sim_robot_config(const ConfigNode& root) {
  root.allow_keys({"description", "vehicle", "tank", "sensors", "sensor_noise", "seed", "actuator_limits", "servo",
                   "initial_state", "server", "faults"});
  SimRobotConfig c;
  c.file = root.file();
  root.get_string_or("description", "");
  c.vehicle_file = root.get_file("vehicle");
  c.vehicle = load_vehicle_file(c.vehicle_file);
  const GliderModel model(c.vehicle);
  c.tank = load_tank(root.get_file("tank"));
  c.sensors = load_sensor_config(root.get_file("sensors"));
  c.sensor_noise = root.get_bool("sensor_noise");
  if (!c.sensor_noise) c.sensors = c.sensors.noise_free();
  const long seed = root.get_int("seed", 0, std::numeric_limits<long>::max());
  c.sensor_seed = static_cast<std::uint64_t>(seed);
  c.wiring = read_wiring(root, c.vehicle);
  c.initial = read_initial_state(root.at("initial_state"), model);
  require_launch_in_limits(root.at("initial_state"), c.initial, c.wiring.limits);

  const ConfigNode s = root.at("server");
  s.allow_keys({"clock", "speed", "step", "reply_digits", "log_period", "max_clients", "sampling"});
  c.server.stepped = s.get_choice("clock", {"stepped", "free"}) == "stepped";
  if (s.has("sampling"))
    c.server.sampling = s.get_choice("sampling", {"on_read", "every_step"}) == "every_step" ? SensorSampling::kEveryStep
                                                                                            : SensorSampling::kOnRead;
  c.server.speed = s.get_double("speed", kMinServerSpeed, kMaxServerSpeed);
  c.server.dt = s.get_double("step", kMinServerStep, kMaxServerStep);
  c.server.reply_digits = static_cast<int>(s.get_int("reply_digits", 1, 17));
  c.server.log_period = s.get_positive("log_period");
  const double ratio = c.server.log_period / c.server.dt;
  if (!(ratio >= 0.5 && ratio <= 1e6) || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio)
    s.at("log_period").fail("expected a whole multiple of step (at most 1000000 steps), got " +
                            s.at("log_period").describe());
  c.server.max_clients = static_cast<int>(s.get_int_or("max_clients", 4, 1, 1000));
  c.server.seed = c.sensor_seed;
  if (root.has("faults")) c.server.faults = read_fault_schedule(root.at("faults"));
  root.finish();
  return c;
}

SimRobotConfig load_sim_robot_config(const std::string& path) { return read_sim_robot_config(ConfigNode::load_file(path)); }

}  // namespace glidetrack
