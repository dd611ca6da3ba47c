// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/loop/log_mcap.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "glidetrack/io/json.h"
#include "glidetrack/model/attitude.h"
#include "glidetrack/model/state.h"

namespace glidetrack {

namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

// A group of columns that makes one channel: `names` in this order, then the columns that
// start with one of `prefixes`, in log order. The channel exists if every `required` column
// is there (with none required, if any of its columns is).
struct Group {
  std::string name, schema, description;
  std::vector<std::string> names;
  std::vector<std::string> prefixes;
  std::vector<std::string> required;
};

std::vector<std::string> state_names(const std::string& suffix) {
  std::vector<std::string> v;
  for (const char* s : kStateNames) v.push_back(s + suffix);
  return v;
}

// The time of a Foxglove message: a MCAP Timestamp split into whole seconds and nanoseconds.
Json time_schema(const std::string& description) {
  return {{"type", "object"},
          {"title", "time"},
          {"description", description},
          {"properties",
           {{"sec", {{"type", "integer"}, {"minimum", 0}}},
            {"nsec", {{"type", "integer"}, {"minimum", 0}, {"maximum", 999999999}}}}},
          {"required", {"sec", "nsec"}}};
}

Json number_or_null() { return {{"type", {"number", "null"}}}; }

Json object_schema(const std::string& title, const std::string& description, const std::vector<std::string>& keys) {
  Json props = Json::object();
  for (const std::string& k : keys) props[k] = number_or_null();
  return {{"title", title}, {"description", description}, {"type", "object"}, {"properties", props}, {"required", keys}};
}

// foxglove.PoseInFrame (github.com/foxglove/schemas), with its fields required and a number
// that the log holds as NaN allowed as null.
std::string pose_schema() {
  Json s = {{"title", "foxglove.PoseInFrame"},
            {"description", "A timestamped pose for an object or reference frame in 3D space"},
            {"type", "object"}};
  s["properties"]["timestamp"] = time_schema("Timestamp of pose");
  s["properties"]["frame_id"] = {{"type", "string"}, {"description", "Frame of reference for pose position and orientation"}};
  Json pose = {{"title", "foxglove.Pose"}, {"description", "Pose in 3D space"}, {"type", "object"}};
  pose["properties"]["position"] = object_schema("foxglove.Vector3", "Point denoting position in 3D space", {"x", "y", "z"});
  pose["properties"]["orientation"] =
      object_schema("foxglove.Quaternion", "Quaternion denoting orientation in 3D space", {"x", "y", "z", "w"});
  pose["required"] = {"position", "orientation"};
  s["properties"]["pose"] = pose;
  s["required"] = {"timestamp", "frame_id", "pose"};
  return json_text_compact(s);
}

void append_uint(std::string& out, std::uint64_t v) {
  char buf[24];
  out.append(buf, static_cast<std::size_t>(std::to_chars(buf, buf + sizeof buf, v).ptr - buf));
}

// {"timestamp":{"sec":S,"nsec":N}
void begin_message(std::string& out, std::uint64_t log_time) {
  out.clear();
  out += "{\"timestamp\":{\"sec\":";
  append_uint(out, log_time / 1000000000u);
  out += ",\"nsec\":";
  append_uint(out, log_time % 1000000000u);
  out += '}';
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

}  // namespace

LogMcap::LogMcap(MessageSink& writer, const std::vector<std::string>& columns, LogMcapSettings settings)
    : writer_(writer), settings_(std::move(settings)), columns_(columns), n_columns_(columns.size()) {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].empty()) throw std::invalid_argument("LogMcap: column " + std::to_string(i + 1) + " has no name");
    for (std::size_t j = 0; j < i; ++j)
      if (columns[j] == columns[i]) throw std::invalid_argument("LogMcap: column '" + columns[i] + "' is there twice");
    if (columns[i] == "t") t_column_ = i;
  }
  auto at = [&](const std::string& name) {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return i;
    return kNone;
  };
  std::vector<bool> taken(columns.size(), false);
  if (t_column_ != kNone) taken[t_column_] = true;

  const std::vector<std::string> state = state_names("");
  const std::vector<std::string> estimate = settings_.state_is_estimate ? state : state_names("_hat");
  std::vector<std::string> estimate_group = estimate;
  for (const char* s : {"sigma_x", "sigma_y", "sigma_z", "sigma_psi", "dead_reckoning", "time_since_tag"})
    estimate_group.emplace_back(s);
  std::vector<Group> groups;
  if (!settings_.state_is_estimate)
    groups.push_back({"state", "glidetrack.State",
                      "The plant's state of Eq. (1): position [m] in NED, ZYX Euler angles [rad] of the body (FRD), "
                      "body velocities [m/s] and rates [rad/s]",
                      state, {}, state});
  groups.push_back({"estimate", "glidetrack.Estimate",
                    "The estimator's state (as the state), its standard deviations sigma_* [m, rad] and its mode",
                    estimate_group, {}, estimate});
  groups.push_back({"reference", "glidetrack.Reference",
                    "The reference P_d [m, rad] and the tracking errors against it [m, rad] (docs/control.md)",
                    {"x_d", "y_d", "z_d", "theta_d", "s_ref", "e_rho", "e_z", "e_theta", "xi", "e_psi", "euler_limit"},
                    {},
                    {"x_d", "y_d", "z_d"}});
  groups.push_back({"command", "glidetrack.Command",
                    "The inputs commanded [kg, m, rad], the controller's own output (ctrl_*, null where it did not "
                    "run) and the command in the robot's units [%, deg]",
                    {"m0_cmd", "rp1_cmd", "delta_cmd", "gamma_cmd", "ctrl_m0", "ctrl_rp1", "ctrl_delta", "ctrl_gamma",
                     "mass_pct", "pump_pct", "servo_deg", "mass_pct_cmd", "pump_pct_cmd", "servo_deg_cmd", "sent"},
                    {},
                    {}});
  groups.push_back({"actuators", "glidetrack.Actuators",
                    "The inputs achieved after range and rate limits: m0 [kg], rp1 [m], delta, gamma [rad]",
                    {"m0", "rp1", "delta", "gamma"},
                    {},
                    {}});
  groups.push_back({"failsafe", "glidetrack.Failsafe",
                    "The failsafe code (0: none) and its name (docs/robot.md, \"Failsafe\"), and the link",
                    {"failsafe", "connected", "owed"},
                    {},
                    {"failsafe"}});
  groups.push_back({"measurements", "glidetrack.Measurements",
                    "What the sensors delivered (null where no valid reply or sample arrived) and each reply's status",
                    {"imu_phi", "imu_theta", "imu_psi", "depth_meas", "tag_count", "tag_x", "tag_y", "tag_z", "tag_psi"},
                    {"meas_", "st_"},
                    {}});
  groups.push_back({"timing", "glidetrack.Timing", "The control cycle's clocks and timing [s]",
                    {"t_clock", "t_wall", "late", "compute", "overrun", "skipped"},
                    {},
                    {}});

  for (const Group& g : groups) {
    bool complete = true;
    for (const std::string& r : g.required) complete = complete && at(r) != kNone;
    if (!complete) continue;
    std::vector<std::size_t> cols;
    for (const std::string& n : g.names) {
      const std::size_t i = at(n);
      if (i != kNone && !taken[i]) cols.push_back(i);
    }
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (taken[i]) continue;
      for (const std::string& p : g.prefixes)
        if (starts_with(columns[i], p)) {
          cols.push_back(i);
          break;
        }
    }
    if (cols.empty()) continue;
    for (std::size_t i : cols) taken[i] = true;
    add_flat(g.name, g.schema, g.description, cols);
    // The poses of the state and the estimate, for Foxglove's 3D panel.
    if (g.name == "state" || g.name == "estimate") {
      const std::vector<std::string>& s = g.name == "state" ? state : estimate;
      add_pose(g.name + "/pose", {at(s[0]), at(s[1]), at(s[2]), at(s[3]), at(s[4]), at(s[5])});
    }
  }
  std::vector<std::size_t> rest;
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (!taken[i]) rest.push_back(i);
  if (!rest.empty())
    add_flat("log", "glidetrack.LogColumns", "The log's other columns, under their names (docs/scenarios.md, \"log.csv\")",
             rest);
  text_.reserve(64 + 32 * columns.size());
}

void LogMcap::add_flat(const std::string& name, const std::string& schema, const std::string& description,
                       const std::vector<std::size_t>& cols) {
  Flat f;
  std::vector<std::string> keys = {"timestamp"};
  if (t_column_ != kNone) keys.emplace_back("t");
  Json props = Json::object();
  props["timestamp"] = time_schema("Log time: the run's start (Unix time where it is known) plus t");
  if (t_column_ != kNone) props["t"] = {{"type", "number"}, {"description", "Time since the start of the run [s]"}};
  for (std::size_t i : cols) {
    f.fields.push_back({"," + json_string(columns_[i]) + ":", i});
    props[columns_[i]] = number_or_null();
    keys.push_back(columns_[i]);
    if (columns_[i] == "failsafe") {
      f.failsafe_field = f.fields.size() - 1;
      props["reason"] = {{"type", {"string", "null"}}, {"description", "The failsafe's name; null where the code is NaN"}};
      keys.emplace_back("reason");
    }
  }
  const Json s = {{"title", schema}, {"description", description}, {"type", "object"}, {"properties", props},
                  {"required", keys}};
  const std::uint16_t schema_id = writer_.add_schema(schema, "jsonschema", json_text_compact(s));
  const std::string topic = settings_.prefix + "/" + name;
  f.id = writer_.add_channel(schema_id, topic, "json", {});
  topics_.push_back(topic);
  ids_.push_back(f.id);
  flat_.push_back(std::move(f));
}

void LogMcap::add_pose(const std::string& name, const std::array<std::size_t, 6>& at) {
  const std::uint16_t schema_id = writer_.add_schema("foxglove.PoseInFrame", "jsonschema", pose_schema());
  const std::string topic = settings_.prefix + "/" + name;
  Pose p;
  p.id = writer_.add_channel(schema_id, topic, "json", {});
  p.at = at;
  topics_.push_back(topic);
  ids_.push_back(p.id);
  poses_.push_back(p);
}

void LogMcap::write_row(const double* row, std::size_t n, std::uint64_t log_time) {
  if (n != n_columns_) throw std::invalid_argument("LogMcap::write_row: wrong number of values");
  for (const Flat& f : flat_) {
    begin_message(text_, log_time);
    if (t_column_ != kNone) {
      text_ += ",\"t\":";
      append_json_number(text_, row[t_column_]);
    }
    for (std::size_t k = 0; k < f.fields.size(); ++k) {
      const double v = row[f.fields[k].column];
      text_ += f.fields[k].key;
      append_json_number(text_, v);
      if (k != f.failsafe_field) continue;
      text_ += ",\"reason\":";
      if (std::isnan(v)) {
        text_ += "null";
      } else {
        const bool named = v >= 0.0 && v < static_cast<double>(settings_.failsafe_names.size()) && v == std::floor(v);
        text_ += '"';
        text_ += named ? settings_.failsafe_names[static_cast<std::size_t>(v)] : std::string_view("unknown");
        text_ += '"';
      }
    }
    text_ += '}';
    writer_.write_message(f.id, log_time, log_time, text_);
  }
  for (const Pose& p : poses_) {
    // q_IB of the ZYX Euler angles (model/attitude.h): (qw, qx, qy, qz).
    const Eigen::Vector4d q = quaternion_from_euler(row[p.at[3]], row[p.at[4]], row[p.at[5]]);
    begin_message(text_, log_time);
    text_ += ",\"frame_id\":\"ned\",\"pose\":{\"position\":{\"x\":";
    append_json_number(text_, row[p.at[0]]);
    text_ += ",\"y\":";
    append_json_number(text_, row[p.at[1]]);
    text_ += ",\"z\":";
    append_json_number(text_, row[p.at[2]]);
    text_ += "},\"orientation\":{\"x\":";
    append_json_number(text_, q[1]);
    text_ += ",\"y\":";
    append_json_number(text_, q[2]);
    text_ += ",\"z\":";
    append_json_number(text_, q[3]);
    text_ += ",\"w\":";
    append_json_number(text_, q[0]);
    text_ += "}}}";
    writer_.write_message(p.id, log_time, log_time, text_);
  }
}

McapEvents::McapEvents(MessageSink& writer, const std::string& prefix) : writer_(writer), topic_(prefix + "/events") {
  // foxglove.Log (github.com/foxglove/schemas), with its fields required.
  Json s = {{"title", "foxglove.Log"}, {"description", "A log message"}, {"type", "object"}};
  s["properties"]["timestamp"] = time_schema("Timestamp of log message");
  s["properties"]["level"] = {{"title", "foxglove.LogLevel"},
                              {"description", "Log level: 1 DEBUG, 2 INFO, 3 WARNING, 4 ERROR, 5 FATAL"},
                              {"type", "integer"},
                              {"enum", {0, 1, 2, 3, 4, 5}}};
  s["properties"]["message"] = {{"type", "string"}, {"description", "Log message"}};
  s["properties"]["name"] = {{"type", "string"}, {"description", "Process or node name"}};
  s["properties"]["file"] = {{"type", "string"}, {"description", "Filename"}};
  s["properties"]["line"] = {{"type", "integer"}, {"minimum", 0}, {"description", "Line number in the file"}};
  s["required"] = {"timestamp", "level", "message", "name", "file", "line"};
  const std::uint16_t schema_id = writer_.add_schema("foxglove.Log", "jsonschema", json_text_compact(s));
  id_ = writer_.add_channel(schema_id, topic_, "json", {});
}

void McapEvents::write(std::uint64_t log_time, McapLogLevel level, std::string_view text, std::string_view name,
                       std::string_view file, long line) {
  begin_message(text_, log_time);
  text_ += ",\"level\":";
  append_uint(text_, static_cast<std::uint64_t>(level));
  text_ += ",\"message\":";
  text_ += json_string(std::string(text));
  text_ += ",\"name\":";
  text_ += json_string(std::string(name));
  text_ += ",\"file\":";
  text_ += json_string(std::string(file));
  text_ += ",\"line\":";
  append_uint(text_, line > 0 ? static_cast<std::uint64_t>(line) : 0u);
  text_ += '}';
  writer_.write_message(id_, log_time, log_time, text_);
}

std::uint16_t write_ned_frame(MessageSink& writer, std::uint64_t log_time) {
  // foxglove.FrameTransform (github.com/foxglove/schemas): the child frame's pose in the parent.
  Json s = {{"title", "foxglove.FrameTransform"},
            {"description", "A transform between two reference frames in 3D space"},
            {"type", "object"}};
  s["properties"]["timestamp"] = time_schema("Timestamp of transform");
  s["properties"]["parent_frame_id"] = {{"type", "string"}, {"description", "Name of the parent frame"}};
  s["properties"]["child_frame_id"] = {{"type", "string"}, {"description", "Name of the child frame"}};
  s["properties"]["translation"] =
      object_schema("foxglove.Vector3", "Translation component of the transform", {"x", "y", "z"});
  s["properties"]["rotation"] =
      object_schema("foxglove.Quaternion", "Rotation component of the transform", {"x", "y", "z", "w"});
  s["required"] = {"timestamp", "parent_frame_id", "child_frame_id", "translation", "rotation"};
  const std::uint16_t schema_id = writer.add_schema("foxglove.FrameTransform", "jsonschema", json_text_compact(s));
  const std::uint16_t id = writer.add_channel(schema_id, "/tf", "json", {});
  // NED in ENU: the half turn about (1, 1, 0)/sqrt(2), R = [0 1 0; 1 0 0; 0 0 -1].
  std::string text;
  begin_message(text, log_time);
  text += ",\"parent_frame_id\":\"world\",\"child_frame_id\":\"ned\",\"translation\":{\"x\":0,\"y\":0,\"z\":0},"
          "\"rotation\":{\"x\":";
  append_json_number(text, std::sqrt(0.5));
  text += ",\"y\":";
  append_json_number(text, std::sqrt(0.5));
  text += ",\"z\":0,\"w\":0}}";
  writer.write_message(id, log_time, log_time, text);
  return id;
}

}  // namespace glidetrack
