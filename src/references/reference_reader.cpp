// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/references/reference_reader.h"

#include <cmath>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <string>
#include <vector>

#include "glidetrack/io/value_bounds.h"
#include "glidetrack/references/linear_glide.h"
#include "glidetrack/references/lissajous.h"
#include "glidetrack/references/paper_references.h"
#include "glidetrack/references/sinusoidal.h"
#include "glidetrack/references/waypoints.h"
#include "glidetrack/util/constants.h"
#include "glidetrack/util/format.h"

namespace glidetrack {

namespace {

constexpr double kHalfPi = kPi / 2;

std::string seconds(double t) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.9g s", t);
  return buf;
}

// AXIS = {offset, rate, cos, sin, omega, phase}, every key optional (0).
SinusoidAxis read_axis(const ConfigNode& node) {
  if (!node.is_map()) node.fail("expected a map with keys offset, rate, cos, sin, omega, phase");
  SinusoidAxis a;
  // Bounded where read, so every sample of the reference (and each error against it) is finite.
  a.offset = node.get_bounded_or("offset", 0.0, kMaxDistance, "m (rad for theta)");
  a.rate = node.get_bounded_or("rate", 0.0, kMaxSpeed, "m/s (rad/s for theta)");
  a.cos_amplitude = node.get_bounded_or("cos", 0.0, kMaxDistance, "m (rad for theta)");
  a.sin_amplitude = node.get_bounded_or("sin", 0.0, kMaxDistance, "m (rad for theta)");
  a.omega = node.has("omega") ? node.get_non_negative("omega") : 0.0;
  if (!(a.omega <= kMaxAngularFrequency))
    node.at("omega").fail("expected a number of magnitude at most " + shortest_decimal(kMaxAngularFrequency) +
                          " rad/s, got " + node.at("omega").describe());
  a.phase = node.get_bounded_or("phase", 0.0, kMaxPhase, "rad");
  node.finish();
  return a;
}

SinusoidAxis read_optional_axis(const ConfigNode& node, const std::string& key) {
  return node.has(key) ? read_axis(node.at(key)) : SinusoidAxis{};
}

void check_pitch_axis(const ConfigNode& node, const std::string& key, const SinusoidAxis& a) {
  if (!(a.bound() < kHalfPi))
    (node.has(key) ? node.at(key) : node)
        .fail("expected theta_d to stay inside (-pi/2, pi/2) rad: rate 0 and |offset| + sqrt(cos^2 + sin^2) < pi/2");
}

std::unique_ptr<Reference> read_linear(const ConfigNode& node, const std::string& name) {
  LinearGlideParams p;
  p.p0 = node.get_vector3("p0", kMaxDistance, "m");
  p.velocity = node.get_vector3("velocity", kMaxSpeed, "m/s");
  p.theta = node.get_double("theta");
  if (!(std::abs(p.theta) < kHalfPi)) node.at("theta").fail("expected |theta| < pi/2 rad");
  return std::make_unique<LinearGlide>(p, name);
}

std::unique_ptr<Reference> read_sinusoidal(const ConfigNode& node, const std::string& name) {
  SinusoidAxes axes;
  axes[0] = read_optional_axis(node, "x");
  axes[1] = read_optional_axis(node, "y");
  axes[2] = read_optional_axis(node, "z");
  axes[3] = read_optional_axis(node, "theta");
  check_pitch_axis(node, "theta", axes[3]);
  return std::make_unique<SinusoidalReference>(axes, name);
}

std::unique_ptr<Reference> read_lissajous(const ConfigNode& node, const std::string& name) {
  LissajousParams p;
  const std::vector<double> c = node.get_vector("centre", 2, kMaxDistance, "m");
  const std::vector<double> a = node.get_vector("amplitude", 2, kMaxDistance, "m");
  p.centre = {c[0], c[1]};
  p.amplitude = {a[0], a[1]};
  p.omega = node.get_non_negative("omega");
  if (!(p.omega <= kMaxAngularFrequency))
    node.at("omega").fail("expected a number of magnitude at most " + shortest_decimal(kMaxAngularFrequency) +
                          " rad/s, got " + node.at("omega").describe());
  p.phase = node.get_bounded_or("phase", 0.0, kMaxPhase, "rad");
  p.z = read_optional_axis(node, "z");
  p.theta = read_optional_axis(node, "theta");
  check_pitch_axis(node, "theta", p.theta);
  return std::make_unique<LissajousReference>(p, name);
}

std::unique_ptr<Reference> read_waypoints(const ConfigNode& node, const std::string& name) {
  const ConfigNode points_node = node.at("points");
  if (!points_node.is_sequence()) points_node.fail("expected a sequence of [t, x, y, z, theta] rows");
  const std::vector<ConfigNode> rows = points_node.elements();
  if (rows.size() < 2)
    points_node.fail("expected at least 2 waypoints, got " + std::to_string(rows.size()));
  std::vector<Waypoint> points;
  points.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ConfigNode& row = rows[i];
    if (!row.is_sequence()) row.fail("expected [t, x, y, z, theta] (theta in rad)");
    const std::vector<ConfigNode> values = row.elements();
    if (values.size() != 5)
      row.fail("expected 5 numbers [t, x, y, z, theta] (theta in rad), got " + std::to_string(values.size()));
    Waypoint w;
    w.t = values[0].as_double();
    if (!(std::abs(w.t) <= kMaxReferenceTime))
      values[0].fail("expected a time of magnitude at most " + shortest_decimal(kMaxReferenceTime) + " s, got " +
                     values[0].describe());
    for (int k = 0; k < 4; ++k) w.P[k] = values[static_cast<std::size_t>(k) + 1].as_double();
    for (int k = 0; k < 3; ++k)
      if (!(std::abs(w.P[k]) <= kMaxDistance))
        values[static_cast<std::size_t>(k) + 1].fail("expected a position of magnitude at most " +
                                                     shortest_decimal(kMaxDistance) + " m, got " +
                                                     values[static_cast<std::size_t>(k) + 1].describe());
    if (!(std::abs(w.P[3]) < kHalfPi)) values[4].fail("expected |theta| < pi/2 rad");
    if (i > 0 && !(w.t > points.back().t))
      values[0].fail("expected times strictly increasing: " + seconds(w.t) + " after " + seconds(points.back().t));
    // Closer waypoints make the spline's slopes overflow (1e-300 s apart: infinite velocity).
    if (i > 0 && !(w.t - points.back().t >= kMinWaypointSpacing))
      values[0].fail("expected waypoints at least " + shortest_decimal(kMinWaypointSpacing) + " s apart, got " +
                     seconds(w.t) + " after " + seconds(points.back().t));
    points.push_back(w);
  }
  SplineEndConditions ends;
  const std::string kind = node.has("end_condition") ? node.get_choice("end_condition", {"clamped", "natural"}) : "clamped";
  ends.kind = kind == "natural" ? SplineEnd::kNatural : SplineEnd::kClamped;
  for (const char* key : {"start_velocity", "end_velocity"}) {
    if (!node.has(key)) continue;
    if (ends.kind == SplineEnd::kNatural)
      node.at(key).fail(std::string(key) + " applies to end_condition: clamped only");
    const std::vector<double> v = node.get_vector(key, 4, kMaxSpeed, "m/s (rad/s for theta)");
    (std::string(key) == "start_velocity" ? ends.start_velocity : ends.end_velocity) = Eigen::Vector4d(v[0], v[1], v[2], v[3]);
  }
  try {
    return std::make_unique<WaypointReference>(std::move(points), ends, name);
  } catch (const std::invalid_argument& e) {
    // The points themselves were checked above; what is left is the spline leaving |theta| < pi/2.
    std::string why = e.what();
    const std::string prefix = "waypoint reference: ";
    if (why.rfind(prefix, 0) == 0) why.erase(0, prefix.size());
    points_node.fail("expected a spline whose |theta_d| stays below pi/2 between the waypoints, got one where " + why);
  }
}

// A family reader: reads the family's keys and the optional `name` (default: the type), and
// reports a constructor's std::invalid_argument at the map.
ReferenceReader family(const std::string& type, std::unique_ptr<Reference> (*read)(const ConfigNode&, const std::string&)) {
  return [type, read](const ConfigNode& node) -> std::unique_ptr<Reference> {
    const std::string name = node.get_string_or("name", type);
    try {
      return read(node, name);
    } catch (const std::invalid_argument& e) {
      node.fail(e.what());
    }
  };
}

struct Registry {
  std::mutex mutex;
  std::vector<std::pair<std::string, ReferenceReader>> types;  // in the order `type:` lists them
};

Registry& registry() {
  static Registry* r = [] {
    auto* reg = new Registry;  // never destroyed: readers may run during static destruction
    for (const std::string& n : named_reference_names())
      reg->types.emplace_back(n, [n](const ConfigNode&) { return make_named_reference(n); });
    reg->types.emplace_back("linear", family("linear", read_linear));
    reg->types.emplace_back("sinusoidal", family("sinusoidal", read_sinusoidal));
    reg->types.emplace_back("lissajous", family("lissajous", read_lissajous));
    reg->types.emplace_back("waypoints", family("waypoints", read_waypoints));
    return reg;
  }();
  return *r;
}

}  // namespace

void register_reference_type(const std::string& type, ReferenceReader reader) {
  if (type.empty()) throw std::invalid_argument("a reference type needs a name");
  if (!reader) throw std::invalid_argument("reference type '" + type + "' has no reader");
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& t : r.types)
    if (t.first == type) throw std::invalid_argument("reference type '" + type + "' is already registered");
  r.types.emplace_back(type, std::move(reader));
}

std::vector<std::string> reference_type_names() {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& t : r.types) names.push_back(t.first);
  return names;
}

std::unique_ptr<Reference> read_reference(const ConfigNode& node) {
  if (!node.is_map()) node.fail("expected a map with a key 'type'");
  const std::string type = node.get_choice("type", reference_type_names());
  ReferenceReader reader;
  {
    Registry& r = registry();
    const std::lock_guard<std::mutex> lock(r.mutex);
    for (const auto& t : r.types)
      if (t.first == type) reader = t.second;
  }
  std::unique_ptr<Reference> ref = reader(node);
  if (!ref) node.fail("expected the reader of type '" + type + "' to make a reference");
  node.finish();
  return ref;
}

}  // namespace glidetrack
