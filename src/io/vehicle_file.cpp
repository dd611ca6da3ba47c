// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/io/vehicle_file.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>
#include <vector>

#include "glidetrack/io/csv_log.h"
#include "glidetrack/model/glider_model.h"
#include "glidetrack/util/format.h"

namespace glidetrack {

namespace {

// One scalar parameter of a section: its key, unit, comment and the field it fills.
struct Field {
  const char* key;
  const char* unit;
  const char* comment;
  double& (*ref)(VehicleParams&);
};

#define GT_FIELD(key, unit, comment, expr) \
  Field { key, unit, comment, [](VehicleParams& p) -> double& { return expr; } }

// The paper's lumped model (MassModel::kLumped).
const Field kLumpedMass[] = {
    GT_FIELD("m1", "kg", "diagonal of M incl. added mass", p.m1),
    GT_FIELD("m2", "kg", "", p.m2),
    GT_FIELD("m3", "kg", "", p.m3),
    GT_FIELD("m_bar", "kg", "movable point mass", p.m_bar),
    GT_FIELD("m_w", "kg", "offset point mass (r_w = [0, 0, r_w3])", p.m_w),
    GT_FIELD("r_w3", "m", "body-z position of m_w", p.r_w3),
};
const Field kLumpedInertia[] = {
    GT_FIELD("J1", "kg m^2", "diagonal of J", p.J1),
    GT_FIELD("J2", "kg m^2", "", p.J2),
    GT_FIELD("J3", "kg m^2", "", p.J3),
};
const Field kEnvironment[] = {
    GT_FIELD("g", "m/s^2", "gravitational acceleration", p.g),
    GT_FIELD("rho", "kg/m^3", "water density", p.rho),
};
const Field kActuatorMap[] = {
    GT_FIELD("m0_c", "1", "pump position giving m0 = 0 (Sec. 5.1)", p.actuator_map.m0_c),
    GT_FIELD("m0_s", "kg", "m0 = (mu - m0_c) * m0_s", p.actuator_map.m0_s),
    GT_FIELD("rp1_c", "1", "slider position giving rp1 = 0", p.actuator_map.rp1_c),
    GT_FIELD("rp1_s", "m", "rp1 = (mu - rp1_c) * rp1_s", p.actuator_map.rp1_s),
};
// Eq. (4): loads 0.5 rho V^2 S C.
const Field kCoefficients[] = {
    GT_FIELD("S", "m^2", "reference area of Eq. (4)", p.S),
    GT_FIELD("C_D0", "1", "drag at zero incidence", p.hydro.C_D0),
    GT_FIELD("C_D_alpha", "rad^-2", "drag growth with alpha^2", p.hydro.C_D_alpha),
    GT_FIELD("C_D_delta", "rad^-2", "drag growth with delta^2", p.hydro.C_D_delta),
    GT_FIELD("C_Fs_beta", "rad^-1", "side force per sideslip", p.hydro.C_Fs_beta),
    GT_FIELD("C_Fs_delta", "rad^-1", "side force per tail angle", p.hydro.C_Fs_delta),
    GT_FIELD("C_L0", "1", "lift at zero incidence", p.hydro.C_L0),
    GT_FIELD("C_L_alpha", "rad^-1", "lift slope", p.hydro.C_L_alpha),
    GT_FIELD("C_MR_beta", "m/rad", "roll moment per sideslip", p.hydro.C_MR_beta),
    GT_FIELD("C_M0", "m", "pitch moment at zero incidence", p.hydro.C_M0),
    GT_FIELD("C_MP_alpha", "m/rad", "pitch moment per alpha", p.hydro.C_MP_alpha),
    GT_FIELD("C_MY_beta", "m/rad", "yaw moment per sideslip", p.hydro.C_MY_beta),
    GT_FIELD("C_MY_delta", "m/rad", "yaw moment per tail angle", p.hydro.C_MY_delta),
    GT_FIELD("K_q1", "m s/rad", "roll damping", p.hydro.K_q1),
    GT_FIELD("K_q2", "m s/rad", "pitch damping", p.hydro.K_q2),
    GT_FIELD("K_q3", "m s/rad", "yaw damping", p.hydro.K_q3),
};
// Leonard & Graver's dimensional form: loads K V^2, read into Eq. (4) with S = 1 m^2 as
// C = 2 K / rho. No tail terms: the gliders described this way steer without one.
struct DimensionalField {
  const char* key;
  const char* unit;
  const char* comment;
  double HydroCoefficients::*coefficient;
};
const DimensionalField kDimensional[] = {
    {"K_D0", "kg/m", "drag D = (K_D0 + K_D alpha^2) V^2", &HydroCoefficients::C_D0},
    {"K_D", "kg/(m rad^2)", "", &HydroCoefficients::C_D_alpha},
    {"K_L0", "kg/m", "lift L = (K_L0 + K_alpha alpha) V^2", &HydroCoefficients::C_L0},
    {"K_alpha", "kg/(m rad)", "", &HydroCoefficients::C_L_alpha},
    {"K_beta", "kg/(m rad)", "side force K_beta beta V^2", &HydroCoefficients::C_Fs_beta},
    {"K_MR", "kg/rad", "roll moment (K_MR beta + K_p w1) V^2", &HydroCoefficients::C_MR_beta},
    {"K_p", "kg s/rad", "", &HydroCoefficients::K_q1},
    {"K_M0", "kg", "pitch moment (K_M0 + K_M alpha + K_q w2) V^2", &HydroCoefficients::C_M0},
    {"K_M", "kg/rad", "", &HydroCoefficients::C_MP_alpha},
    {"K_q", "kg s/rad", "", &HydroCoefficients::K_q2},
    {"K_MY", "kg/rad", "yaw moment (K_MY beta + K_r w3) V^2", &HydroCoefficients::C_MY_beta},
    {"K_r", "kg s/rad", "", &HydroCoefficients::K_q3},
};
// The rigid body (MassModel::kRigidBody).
const Field kBodyScalars[] = {
    GT_FIELD("hull_mass", "kg", "m_h", p.rigid.hull_mass),
    GT_FIELD("volume", "m^3", "displaced volume", p.rigid.volume),
};
const Field kAddedMass[] = {
    GT_FIELD("X_udot", "kg", "", p.rigid.added_mass.X_udot),
    GT_FIELD("Y_vdot", "kg", "", p.rigid.added_mass.Y_vdot),
    GT_FIELD("Z_wdot", "kg", "", p.rigid.added_mass.Z_wdot),
    GT_FIELD("K_pdot", "kg m^2", "", p.rigid.added_mass.K_pdot),
    GT_FIELD("M_qdot", "kg m^2", "", p.rigid.added_mass.M_qdot),
    GT_FIELD("N_rdot", "kg m^2", "", p.rigid.added_mass.N_rdot),
    GT_FIELD("Y_rdot", "kg m", "= N_vdot", p.rigid.added_mass.Y_rdot),
    GT_FIELD("Z_qdot", "kg m", "= M_wdot", p.rigid.added_mass.Z_qdot),
};

#undef GT_FIELD

// The actuators: each with its range, and optionally a rate limit and a lag.
struct Channel {
  const char* key;
  const char* unit;
  ChannelLimits ActuatorLimits::*limits;
};
const Channel kChannels[] = {
    {"buoyancy", "kg", &ActuatorLimits::m0},
    {"shifting_mass", "m", &ActuatorLimits::rp1},
    {"tail", "rad", &ActuatorLimits::delta},
    {"rolling_mass", "rad", &ActuatorLimits::gamma},
};

std::string quoted(const std::string& text) {
  std::string q = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      q += '\\';
      q += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      q += esc;
    } else {
      q += c;
    }
  }
  return q + "\"";
}

// A {value, unit} pair whose unit must be `unit` exactly; returns the value node.
ConfigNode quantity(const ConfigNode& q, const char* unit) {
  if (!q.is_map()) q.fail(std::string("expected {value: ..., unit: ") + unit + "}, got " + q.describe());
  q.allow_keys({"value", "unit"});
  const ConfigNode u = q.at("unit");
  if (!u.is_scalar() || u.as_string() != unit)
    u.fail(std::string("expected the unit '") + unit + "', got " + u.describe());
  const ConfigNode value = q.at("value");
  q.finish();
  return value;
}

double scalar(const ConfigNode& section, const char* key, const char* unit) {
  return quantity(section.at(key), unit).as_double();
}

Eigen::Vector3d vector3(const ConfigNode& section, const char* key, const char* unit) {
  const ConfigNode v = quantity(section.at(key), unit);
  const std::vector<ConfigNode> e = v.elements();
  if (e.size() != 3) v.fail("expected 3 numbers [x, y, z], got " + v.describe());
  return {e[0].as_double(), e[1].as_double(), e[2].as_double()};
}

// Reads the fields of one section; `where` records each value node for validation messages.
template <std::size_t N>
void read_fields(const ConfigNode& s, const Field (&fields)[N], VehicleParams& p,
                 std::map<std::string, ConfigNode>& where, std::vector<std::string> extra_keys = {}) {
  if (!s.is_map()) s.fail("expected a map of parameters, got " + s.describe());
  for (const Field& f : fields) extra_keys.emplace_back(f.key);
  s.allow_keys(extra_keys);
  for (const Field& f : fields) {
    const ConfigNode v = quantity(s.at(f.key), f.unit);
    f.ref(p) = v.as_double();
    where.emplace(f.key, v);
  }
}

void read_hydrodynamics(const ConfigNode& s, VehicleParams& p, std::map<std::string, ConfigNode>& where) {
  if (!s.is_map()) s.fail("expected a map of coefficients, got " + s.describe());
  const std::string form = s.has("form") ? s.get_choice("form", {"coefficients", "dimensional"}) : "coefficients";
  // A key of the other form is a mix-up of the two, not a misspelling.
  std::vector<std::string> others;
  if (form == "coefficients")
    for (const DimensionalField& f : kDimensional) others.emplace_back(f.key);
  else
    for (const Field& f : kCoefficients) others.emplace_back(f.key);
  for (const std::string& k : others) {
    if (s.has(k))
      s.at(k).fail("expected the " + std::string(form == "coefficients" ? "paper's coefficients C (form: coefficients)"
                                                                          : "dimensional coefficients K (form: dimensional)") +
                   ", got " + k + " of the other form; one vehicle file uses one form");
  }
  if (form == "coefficients") {
    read_fields(s, kCoefficients, p, where, {"form"});
    s.finish();
    return;
  }
  std::vector<std::string> keys = {"form"};
  for (const DimensionalField& f : kDimensional) keys.emplace_back(f.key);
  s.allow_keys(keys);
  p.S = 1.0;
  p.hydro = HydroCoefficients{};
  for (const DimensionalField& f : kDimensional) {
    const ConfigNode v = quantity(s.at(f.key), f.unit);
    p.hydro.*f.coefficient = 2.0 * v.as_double() / p.rho;
    where.emplace(f.key, v);
  }
  s.finish();
}

void read_actuators(const ConfigNode& s, VehicleParams& p) {
  if (!s.is_map()) s.fail("expected a map of actuators (buoyancy, shifting_mass, tail, rolling_mass), got " + s.describe());
  s.allow_keys({"buoyancy", "shifting_mass", "tail", "rolling_mass"});
  const bool rigid = p.mass_model == MassModel::kRigidBody;
  for (const Channel& c : kChannels) {
    ChannelLimits& l = p.actuators.*c.limits;
    l = ChannelLimits{};
    l.used = s.has(c.key);
    if (!l.used) continue;
    const ConfigNode a = s.at(c.key);
    if (!a.is_map()) a.fail("expected the actuator's {min, max, rate, time_constant}, got " + a.describe());
    std::vector<std::string> keys = {"min", "max", "rate", "time_constant"};
    const bool shift = std::string(c.key) == "shifting_mass", ballast = std::string(c.key) == "buoyancy";
    if (rigid && shift) keys.insert(keys.end(), {"mass", "rest", "inertia"});
    if (rigid && ballast) keys.emplace_back("position");
    a.allow_keys(keys);
    const std::string rate_unit = std::string(c.unit) + "/s";
    l.min = scalar(a, "min", c.unit);
    l.max = scalar(a, "max", c.unit);
    if (!(l.min < l.max)) a.at("max").fail("expected max > min, got " + a.at("max").describe());
    l.rate = a.has("rate") ? scalar(a, "rate", rate_unit.c_str()) : std::numeric_limits<double>::infinity();
    if (!(l.rate > 0.0)) a.at("rate").fail("expected a rate limit > 0, got " + a.at("rate").describe());
    l.time_constant = a.has("time_constant") ? scalar(a, "time_constant", "s") : 0.0;
    if (!(l.time_constant >= 0.0)) a.at("time_constant").fail("expected a time constant >= 0 s");
    if (rigid && shift) {
      p.rigid.movable_mass = scalar(a, "mass", "kg");
      p.rigid.movable_rest = vector3(a, "rest", "m");
      p.rigid.movable_inertia = a.has("inertia") ? vector3(a, "inertia", "kg m^2") : Eigen::Vector3d::Zero();
    }
    if (rigid && ballast && a.has("position")) p.rigid.ballast_position = vector3(a, "position", "m");
    a.finish();
  }
  if (!p.actuators.m0.used) s.fail("expected the actuator buoyancy: every glider sinks and climbs by it");
  if (!p.actuators.rp1.used) s.fail("expected the actuator shifting_mass: every glider pitches by it");
  s.finish();
}

void read_rigid_body(const ConfigNode& node, VehicleParams& p, std::map<std::string, ConfigNode>& where) {
  const ConfigNode b = node.at("body");
  read_fields(b, kBodyScalars, p, where, {"hull_com", "hull_inertia", "centre_of_buoyancy", "rotational_damping"});
  p.rigid.hull_com = vector3(b, "hull_com", "m");
  p.rigid.hull_inertia = vector3(b, "hull_inertia", "kg m^2");
  p.rigid.centre_of_buoyancy = vector3(b, "centre_of_buoyancy", "m");
  if (b.has("rotational_damping")) {
    const ConfigNode d = b.at("rotational_damping");
    if (!d.is_map()) d.fail("expected {linear, quadratic}, got " + d.describe());
    d.allow_keys({"linear", "quadratic"});
    p.rigid.damping_linear = vector3(d, "linear", "N m s/rad");
    p.rigid.damping_quadratic = vector3(d, "quadratic", "N m s^2/rad^2");
    d.finish();
  }
  b.finish();
  const ConfigNode am = node.at("added_mass");
  read_fields(am, kAddedMass, p, where);
  am.finish();
}

template <std::size_t N>
void write_fields(std::string& out, const char* section, const Field (&fields)[N], VehicleParams& p) {
  out += std::string(section) + ":\n";
  for (const Field& f : fields) {
    std::string line = std::string("  ") + f.key + ": {value: " + shortest_decimal(f.ref(p)) + ", unit: " + f.unit + "}";
    if (*f.comment) {
      if (line.size() < 48) line.append(48 - line.size(), ' ');
      line += std::string("  # ") + f.comment;
    }
    out += line + "\n";
  }
}

std::string vector_text(const Eigen::Vector3d& v) {
  return "[" + shortest_decimal(v[0]) + ", " + shortest_decimal(v[1]) + ", " + shortest_decimal(v[2]) + "]";
}

}  // namespace

VehicleParams read_vehicle(const ConfigNode& node) {
  VehicleParams p;
  const std::string model = node.get_choice("mass_model", {"lumped", "rigid_body"});
  p.mass_model = model == "rigid_body" ? MassModel::kRigidBody : MassModel::kLumped;
  const bool rigid = p.mass_model == MassModel::kRigidBody;
  std::vector<std::string> keys = {"name", "mass_model", "source", "length", "environment", "hydrodynamics", "actuators"};
  if (rigid)
    keys.insert(keys.end(), {"body", "added_mass"});
  else
    keys.insert(keys.end(), {"mass", "inertia", "actuator_map"});
  node.allow_keys(keys);
  p.name = node.get_string("name");
  p.source = node.get_string_or("source", "");
  if (node.has("length")) {
    const ConfigNode v = quantity(node.at("length"), "m");
    p.length = v.as_double();
    if (!(p.length > 0.0)) v.fail("expected a length > 0 m, got " + v.describe());
  }
  std::map<std::string, ConfigNode> where;  // field key -> its value node, for validation errors
  const ConfigNode env = node.at("environment");
  read_fields(env, kEnvironment, p, where);
  env.finish();
  if (rigid) {
    read_rigid_body(node, p, where);
  } else {
    const ConfigNode m = node.at("mass");
    read_fields(m, kLumpedMass, p, where);
    m.finish();
    const ConfigNode i = node.at("inertia");
    read_fields(i, kLumpedInertia, p, where);
    i.finish();
    const ConfigNode am = node.at("actuator_map");
    read_fields(am, kActuatorMap, p, where);
    am.finish();
  }
  read_hydrodynamics(node.at("hydrodynamics"), p, where);
  read_actuators(node.at("actuators"), p);
  node.finish();
  // Physical checks live in validate(); its message starts with the field name.
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    const std::string full = e.what();
    const std::string msg = full.substr(0, full.find(", got"));
    const std::string field = msg.substr(0, msg.find(' '));
    const auto it = where.find(field);
    const ConfigNode& at = it != where.end() ? it->second : node;
    at.fail("expected a physical value, got " + at.describe() + " (" + msg + ")");
  }
  if (rigid) {
    // The mass matrix must be positive definite wherever the actuators can be; it is least so at
    // the lowest net buoyancy, where the ballast is lightest.
    try {
      GliderModel{p};
    } catch (const std::invalid_argument& e) {
      const ConfigNode at = node.at("actuators").at("buoyancy").at("min");
      at.fail("expected a net buoyancy the vehicle can reach, got " + at.describe() + ": the ballast mass there is " +
              shortest_decimal(p.actuators.m0.min - p.dry_net_buoyancy()) + " kg and " + e.what());
    }
  }
  return p;
}

VehicleParams load_vehicle_file(const std::string& path) { return read_vehicle(ConfigNode::load_file(path)); }

std::string vehicle_file_text(const VehicleParams& p) {
  VehicleParams copy = p;  // Field::ref needs a mutable object
  const bool rigid = p.mass_model == MassModel::kRigidBody;
  std::string out;
  out += "# Vehicle parameters of a glider (docs/vehicles.md): the paper's lumped model (Eq. 2, Eq. 4,\n";
  out += "# Table 1) or a rigid body. Each entry is {value, unit}; the unit must be exactly the one written here.\n";
  out += "name: " + quoted(p.name) + "\n";
  if (!p.source.empty()) out += "source: " + quoted(p.source) + "\n";
  out += std::string("mass_model: ") + (rigid ? "rigid_body" : "lumped") + "\n";
  if (p.length > 0.0) out += "length: {value: " + shortest_decimal(p.length) + ", unit: m}\n";
  if (rigid) {
    const RigidBodyParams& r = p.rigid;
    out += "body:\n";
    out += "  hull_mass: {value: " + shortest_decimal(r.hull_mass) + ", unit: kg}\n";
    out += "  hull_com: {value: " + vector_text(r.hull_com) + ", unit: m}\n";
    out += "  hull_inertia: {value: " + vector_text(r.hull_inertia) + ", unit: kg m^2}\n";
    out += "  volume: {value: " + shortest_decimal(r.volume) + ", unit: m^3}\n";
    out += "  centre_of_buoyancy: {value: " + vector_text(r.centre_of_buoyancy) + ", unit: m}\n";
    if (!r.damping_linear.isZero(0.0) || !r.damping_quadratic.isZero(0.0))
      out += "  rotational_damping: {linear: {value: " + vector_text(r.damping_linear) +
             ", unit: N m s/rad}, quadratic: {value: " + vector_text(r.damping_quadratic) + ", unit: N m s^2/rad^2}}\n";
    write_fields(out, "added_mass", kAddedMass, copy);
  } else {
    write_fields(out, "mass", kLumpedMass, copy);
    write_fields(out, "inertia", kLumpedInertia, copy);
  }
  write_fields(out, "environment", kEnvironment, copy);
  write_fields(out, "hydrodynamics", kCoefficients, copy);
  if (!rigid) write_fields(out, "actuator_map", kActuatorMap, copy);
  out += "actuators:\n";
  for (const Channel& c : kChannels) {
    const ChannelLimits& l = p.actuators.*c.limits;
    if (!l.used) continue;
    out += std::string("  ") + c.key + ":\n";
    out += std::string("    min: {value: ") + shortest_decimal(l.min) + ", unit: " + c.unit + "}\n";
    out += std::string("    max: {value: ") + shortest_decimal(l.max) + ", unit: " + c.unit + "}\n";
    if (std::isfinite(l.rate)) out += std::string("    rate: {value: ") + shortest_decimal(l.rate) + ", unit: " + c.unit + "/s}\n";
    if (l.time_constant > 0.0) out += "    time_constant: {value: " + shortest_decimal(l.time_constant) + ", unit: s}\n";
    if (rigid && std::string(c.key) == "shifting_mass") {
      out += "    mass: {value: " + shortest_decimal(p.rigid.movable_mass) + ", unit: kg}\n";
      out += "    rest: {value: " + vector_text(p.rigid.movable_rest) + ", unit: m}\n";
      out += "    inertia: {value: " + vector_text(p.rigid.movable_inertia) + ", unit: kg m^2}\n";
    }
    if (rigid && std::string(c.key) == "buoyancy" && !p.rigid.ballast_position.isZero(0.0))
      out += "    position: {value: " + vector_text(p.rigid.ballast_position) + ", unit: m}\n";
  }
  return out;
}

void write_vehicle_file(const VehicleParams& p, const std::string& path) { write_text_file(path, vehicle_file_text(p)); }

}  // namespace glidetrack
