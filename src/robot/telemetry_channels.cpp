// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/robot/telemetry_channels.h"

#include <cmath>
#include <cstdint>

#include "glidetrack/io/json.h"
#include "glidetrack/robot/failsafe.h"

namespace glidetrack {

namespace {

struct ChannelSpec {
  const char* topic;        // after the prefix where prefixed
  bool prefixed;
  const char* schema_name;
  const char* description;
  std::vector<const char*> required;
  std::vector<const char*> optional;
  TelemetryChannel::Kind kind = TelemetryChannel::Kind::kFields;
};

const std::vector<ChannelSpec>& specs() {
  using K = TelemetryChannel::Kind;
  static const std::vector<ChannelSpec> s = {
      {"/pose", true, "foxglove.PoseInFrame", "position (NED) and attitude",
       {"x", "y", "z", "phi", "theta", "psi"}, {}, K::kPose},
      {"/state", true, "glidetrack.State", "the 12 states [m, rad, m/s, rad/s]",
       {"t", "x", "y", "z", "phi", "theta", "psi", "v1", "v2", "v3", "w1", "w2", "w3"},
       {"sigma_x", "sigma_y", "sigma_z", "sigma_psi", "dead_reckoning"}},
      {"/reference", false, "glidetrack.Reference", "the reference [m, rad] and the tracking errors",
       {"t", "x_d", "y_d", "z_d", "theta_d"}, {"e_rho", "e_z", "e_theta", "xi", "e_psi", "euler_limit"}},
      {"/command", false, "glidetrack.Command", "the command [kg, m, rad] and the controller's own output",
       {"t", "m0_cmd", "rp1_cmd"}, {"delta_cmd", "gamma_cmd", "ctrl_m0", "ctrl_rp1", "ctrl_delta", "ctrl_gamma", "sent"}},
      {"/actuators", true, "glidetrack.Actuators", "the achieved inputs [kg, m, rad], the robot's units and the limits",
       {"t", "m0", "rp1"},
       {"delta", "gamma", "mass_pct", "pump_pct", "servo_deg", "mass_pct_cmd", "pump_pct_cmd", "servo_deg_cmd"}},
      {"/measurements", false, "glidetrack.Measurements", "the sensor replies [m, rad, rad/s] and their status",
       {"t", "meas_depth", "meas_phi", "meas_theta", "meas_psi"},
       {"meas_w1", "meas_w2", "meas_w3", "meas_tags", "meas_tag_x", "meas_tag_y", "meas_tag_z", "meas_tag_psi",
        "st_depth", "st_attitude", "st_rates", "st_tags", "st_inputs"}},
      {"/failsafe", false, "glidetrack.Failsafe", "the failsafe: 0 none, else the latched reason",
       {"t", "failsafe"}, {}, K::kFailsafe},
      {"/link", false, "glidetrack.Link", "the robot link: connected (1/0) and replies owed", {"t", "connected"},
       {"owed"}},
      {"/timing", false, "glidetrack.Timing", "the cycle's timing [s]", {"t", "late", "compute"},
       {"t_wall", "overrun", "skipped"}},
      {"/faults", true, "glidetrack.Faults", "the simulated robot's injected faults and clients", {"t", "faults"},
       {"clients"}},
  };
  return s;
}

std::string time_schema() {
  return R"({"type":"object","properties":{"sec":{"type":"integer","minimum":0},"nsec":{"type":"integer","minimum":0,"maximum":999999999}},"required":["sec","nsec"]})";
}

std::string pose_schema() {
  const std::string v3 =
      R"({"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"}},"required":["x","y","z"]})";
  const std::string q =
      R"({"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"},"w":{"type":"number"}},"required":["x","y","z","w"]})";
  return R"({"title":"foxglove.PoseInFrame","type":"object","properties":{"timestamp":)" + time_schema() +
         R"(,"frame_id":{"type":"string"},"pose":{"type":"object","properties":{"position":)" + v3 +
         R"(,"orientation":)" + q + R"(},"required":["position","orientation"]}},"required":["timestamp","frame_id","pose"]})";
}

std::string log_schema() {
  return R"({"title":"foxglove.Log","type":"object","properties":{"timestamp":)" + time_schema() +
         R"(,"level":{"type":"integer","minimum":0,"maximum":5},"message":{"type":"string"},"name":{"type":"string"},"file":{"type":"string"},"line":{"type":"integer","minimum":0}},"required":["timestamp","level","message","name","file","line"]})";
}

// Fields are numbers, or null where the log holds NaN (a reply that was not valid).
std::string fields_schema(const std::string& title, const std::string& description,
                          const std::vector<std::string>& fields, bool failsafe, bool limits) {
  std::string s = R"({"title":)" + json_string(title) + R"(,"description":)" + json_string(description) +
                  R"(,"type":"object","properties":{)";
  std::string required;
  for (const std::string& f : fields) {
    s += json_string(f) + R"(:{"type":["number","null"]},)";
    required += json_string(f) + ",";
  }
  if (failsafe) {
    s += R"("reason":{"type":"string"},)";
    required += R"("reason",)";
  }
  if (limits) s += R"("limits":{"type":"object"},)";
  s.back() = '}';
  required.pop_back();
  return s + R"(,"required":[)" + required + "]}";
}

void append_stamp(std::string& out, std::uint64_t ns) {
  out += R"({"sec":)";
  out += std::to_string(ns / 1000000000u);
  out += R"(,"nsec":)";
  out += std::to_string(ns % 1000000000u);
  out += '}';
}

std::string limits_json(const ActuatorLimits& l) {
  std::string s = "{";
  auto add = [&](const char* name, const ChannelLimits& c) {
    if (!c.used) return;
    s += json_string(name) + R"(:{"min":)" + json_number(c.min) + R"(,"max":)" + json_number(c.max) +
         R"(,"rate":)" + json_number(c.rate) + "},";
  };
  add("m0", l.m0);
  add("rp1", l.rp1);
  add("delta", l.delta);
  add("gamma", l.gamma);
  if (s.size() > 1) s.pop_back();
  return s + "}";
}

}  // namespace

TelemetryChannels::TelemetryChannels(const std::vector<std::string>& columns, const std::string& prefix,
                                     const ActuatorLimits& limits)
    : names_(columns), limits_json_(limits_json(limits)) {
  for (const ChannelSpec& spec : specs()) {
    TelemetryChannel c;
    bool complete = true;
    for (const char* f : spec.required) {
      const long i = column(f);
      if (i < 0) {
        complete = false;
        break;
      }
      c.columns.push_back(static_cast<std::size_t>(i));
      c.fields.emplace_back(f);
    }
    if (!complete) continue;
    for (const char* f : spec.optional) {
      const long i = column(f);
      if (i < 0) continue;
      c.columns.push_back(static_cast<std::size_t>(i));
      c.fields.emplace_back(f);
    }
    c.topic = (spec.prefixed ? prefix : std::string()) + spec.topic;
    c.schema_name = spec.schema_name;
    c.kind = spec.kind;
    const bool actuators = std::string(spec.topic) == "/actuators";
    c.schema = spec.kind == TelemetryChannel::Kind::kPose
                   ? pose_schema()
                   : fields_schema(spec.schema_name, spec.description, c.fields,
                                   spec.kind == TelemetryChannel::Kind::kFailsafe, actuators);
    channels_.push_back(std::move(c));
  }
  TelemetryChannel events;
  events.topic = prefix + "/events";
  events.schema_name = "foxglove.Log";
  events.schema = log_schema();
  events_ = channels_.size();
  channels_.push_back(std::move(events));
}

long TelemetryChannels::column(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<long>(i);
  return -1;
}

void TelemetryChannels::encode(std::size_t i, const double* row, std::uint64_t stamp_ns, std::string& out) const {
  const TelemetryChannel& c = channels_[i];
  out.clear();
  if (c.kind == TelemetryChannel::Kind::kPose) {
    const double x = row[c.columns[0]], y = row[c.columns[1]], z = row[c.columns[2]];
    const double hr = 0.5 * row[c.columns[3]], hp = 0.5 * row[c.columns[4]], hy = 0.5 * row[c.columns[5]];
    // ZYX Euler angles to the quaternion of the body-to-NED rotation.
    const double cr = std::cos(hr), sr = std::sin(hr), cp = std::cos(hp), sp = std::sin(hp), cy = std::cos(hy),
                 sy = std::sin(hy);
    const double qw = cr * cp * cy + sr * sp * sy, qx = sr * cp * cy - cr * sp * sy,
                 qy = cr * sp * cy + sr * cp * sy, qz = cr * cp * sy - sr * sp * cy;
    out += R"({"timestamp":)";
    append_stamp(out, stamp_ns);
    out += R"(,"frame_id":"ned","pose":{"position":{"x":)" + json_number(x) + R"(,"y":)" + json_number(y) +
           R"(,"z":)" + json_number(z) + R"(},"orientation":{"x":)" + json_number(qx) + R"(,"y":)" +
           json_number(qy) + R"(,"z":)" + json_number(qz) + R"(,"w":)" + json_number(qw) + "}}}";
    return;
  }
  out += '{';
  for (std::size_t k = 0; k < c.columns.size(); ++k) {
    if (k > 0) out += ',';
    out += '"';
    out += c.fields[k];
    out += "\":";
    out += json_number(row[c.columns[k]]);
  }
  if (c.kind == TelemetryChannel::Kind::kFailsafe) {
    const double code = row[c.columns[1]];
    const bool known = code >= 0.0 && code <= 8.0 && code == std::floor(code);
    out += R"(,"reason":)";
    out += json_string(known ? failsafe_reason_name(static_cast<FailsafeReason>(static_cast<int>(code))) : "unknown");
  }
  if (c.topic.size() >= 10 && c.topic.compare(c.topic.size() - 10, 10, "/actuators") == 0) {
    out += R"(,"limits":)";
    out += limits_json_;
  }
  out += '}';
}

void TelemetryChannels::encode_event(const std::string& text, std::uint64_t stamp_ns, std::string& out) const {
  out.clear();
  out += R"({"timestamp":)";
  append_stamp(out, stamp_ns);
  const bool failsafe = text.rfind("failsafe", 0) == 0;
  out += R"(,"level":)";
  out += failsafe ? "4" : "2";  // foxglove.LogLevel: 2 INFO, 4 ERROR
  out += R"(,"message":)" + json_string(text) + R"(,"name":"glidetrack","file":"","line":0})";
}

}  // namespace glidetrack
