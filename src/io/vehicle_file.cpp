// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/io/vehicle_file.h"

#include "glidetrack/io/csv_log.h"
#include "glidetrack/util/format.h"

#include <cstdio>
#include <fstream>
#include <map>
#include <vector>
#include <stdexcept>

namespace glidetrack {

namespace {

// One parameter of the file: where it sits, its unit, and the field it fills.
struct Field {
  const char* section;
  const char* key;
  const char* unit;
  const char* comment;
  double& (*ref)(VehicleParams&);
};

#define GT_FIELD(section, key, unit, comment, expr) \
  Field { section, key, unit, comment, [](VehicleParams& p) -> double& { return expr; } }

const Field kFields[] = {
    GT_FIELD("mass", "m1", "kg", "diagonal of M incl. added mass", p.m1),
    GT_FIELD("mass", "m2", "kg", "", p.m2),
    GT_FIELD("mass", "m3", "kg", "", p.m3),
    GT_FIELD("mass", "m_bar", "kg", "movable point mass", p.m_bar),
    GT_FIELD("mass", "m_w", "kg", "offset point mass (r_w = [0, 0, r_w3])", p.m_w),
    GT_FIELD("mass", "r_w3", "m", "body-z position of m_w", p.r_w3),
    GT_FIELD("inertia", "J1", "kg m^2", "diagonal of J", p.J1),
    GT_FIELD("inertia", "J2", "kg m^2", "", p.J2),
    GT_FIELD("inertia", "J3", "kg m^2", "", p.J3),
    GT_FIELD("environment", "g", "m/s^2", "gravitational acceleration", p.g),
    GT_FIELD("environment", "rho", "kg/m^3", "water density", p.rho),
    GT_FIELD("hydrodynamics", "S", "m^2", "reference area of Eq. (4)", p.S),
    GT_FIELD("hydrodynamics", "C_D0", "1", "drag at zero incidence", p.hydro.C_D0),
    GT_FIELD("hydrodynamics", "C_D_alpha", "rad^-2", "drag growth with alpha^2", p.hydro.C_D_alpha),
    GT_FIELD("hydrodynamics", "C_D_delta", "rad^-2", "drag growth with delta^2", p.hydro.C_D_delta),
    GT_FIELD("hydrodynamics", "C_Fs_beta", "rad^-1", "side force per sideslip", p.hydro.C_Fs_beta),
    GT_FIELD("hydrodynamics", "C_Fs_delta", "rad^-1", "side force per tail angle", p.hydro.C_Fs_delta),
    GT_FIELD("hydrodynamics", "C_L0", "1", "lift at zero incidence", p.hydro.C_L0),
    GT_FIELD("hydrodynamics", "C_L_alpha", "rad^-1", "lift slope", p.hydro.C_L_alpha),
    GT_FIELD("hydrodynamics", "C_MR_beta", "m/rad", "roll moment per sideslip", p.hydro.C_MR_beta),
    GT_FIELD("hydrodynamics", "C_M0", "m", "pitch moment at zero incidence", p.hydro.C_M0),
    GT_FIELD("hydrodynamics", "C_MP_alpha", "m/rad", "pitch moment per alpha", p.hydro.C_MP_alpha),
    GT_FIELD("hydrodynamics", "C_MY_beta", "m/rad", "yaw moment per sideslip", p.hydro.C_MY_beta),
    GT_FIELD("hydrodynamics", "C_MY_delta", "m/rad", "yaw moment per tail angle", p.hydro.C_MY_delta),
    GT_FIELD("hydrodynamics", "K_q1", "m s/rad", "roll damping", p.hydro.K_q1),
    GT_FIELD("hydrodynamics", "K_q2", "m s/rad", "pitch damping", p.hydro.K_q2),
    GT_FIELD("hydrodynamics", "K_q3", "m s/rad", "yaw damping", p.hydro.K_q3),
    GT_FIELD("actuator_map", "m0_c", "1", "pump position giving m0 = 0 (Sec. 5.1)", p.actuator_map.m0_c),
    GT_FIELD("actuator_map", "m0_s", "kg", "m0 = (mu - m0_c) * m0_s", p.actuator_map.m0_s),
    GT_FIELD("actuator_map", "rp1_c", "1", "slider position giving rp1 = 0", p.actuator_map.rp1_c),
    GT_FIELD("actuator_map", "rp1_s", "m", "rp1 = (mu - rp1_c) * rp1_s", p.actuator_map.rp1_s),
};

#undef GT_FIELD

const char* const kSections[] = {"mass", "inertia", "environment", "hydrodynamics", "actuator_map"};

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

}  // namespace

VehicleParams read_vehicle(const ConfigNode& node) {
  VehicleParams p;
  node.allow_keys({"name", "mass", "inertia", "environment", "hydrodynamics", "actuator_map"});
  p.name = node.get_string("name");
  std::map<std::string, ConfigNode> value_nodes;  // field key -> its "value" node, for validation errors
  for (const char* section : kSections) {
    const ConfigNode s = node.at(section);
    if (!s.is_map()) s.fail("expected a map of parameters, got " + s.describe());
    std::vector<std::string> section_keys;
    for (const Field& f : kFields)
      if (std::string(f.section) == section) section_keys.emplace_back(f.key);
    s.allow_keys(section_keys);
    for (const Field& f : kFields) {
      if (std::string(f.section) != section) continue;
      const ConfigNode q = s.at(f.key);
      if (!q.is_map()) q.fail(std::string("expected {value: NUMBER, unit: ") + f.unit + "}, got " + q.describe());
      q.allow_keys({"value", "unit"});
      const ConfigNode unit = q.at("unit");
      if (!unit.is_scalar() || unit.as_string() != f.unit)
        unit.fail(std::string("expected the unit '") + f.unit + "', got " + unit.describe());
      f.ref(p) = q.get_double("value");
      value_nodes.emplace(f.key, q.at("value"));
    }
  }
  node.finish();
  // Physical checks live in validate(); its message starts with the field name.
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    const std::string full = e.what();
    const std::string msg = full.substr(0, full.find(", got"));
    const std::string field = msg.substr(0, msg.find(' '));
    const auto it = value_nodes.find(field);
    const ConfigNode& at = it != value_nodes.end() ? it->second : node;
    at.fail("expected a physical value, got " + at.describe() + " (" + msg + ")");
  }
  return p;
}

VehicleParams load_vehicle_file(const std::string& path) { return read_vehicle(ConfigNode::load_file(path)); }

std::string vehicle_file_text(const VehicleParams& p) {
  VehicleParams copy = p;  // Field::ref needs a mutable object
  std::string out;
  out += "# Vehicle parameters of the gliding robotic fish model (paper Eq. 2, Eq. 4, Table 1).\n";
  out += "# Each entry is {value, unit}; the unit must be exactly the one written here.\n";
  out += "name: " + quoted(p.name) + "\n";
  for (const char* section : kSections) {
    out += std::string(section) + ":\n";
    for (const Field& f : kFields) {
      if (std::string(f.section) != section) continue;
      std::string line =
          std::string("  ") + f.key + ": {value: " + shortest_decimal(f.ref(copy)) + ", unit: " + f.unit + "}";
      if (*f.comment) {
        if (line.size() < 48) line.append(48 - line.size(), ' ');
        line += std::string("  # ") + f.comment;
      }
      out += line + "\n";
    }
  }
  return out;
}

void write_vehicle_file(const VehicleParams& p, const std::string& path) { write_text_file(path, vehicle_file_text(p)); }

}  // namespace glidetrack
