// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/model/vehicle_parameters.h"

#include <stdexcept>

namespace glidetrack {

namespace {

using Ref = double& (*)(VehicleParams&);

#define GT_PARAM(name, unit, sign, expr) \
  { {name, unit, sign == kPositive, kLumpedScope, sign == kNonNegative}, \
    [](VehicleParams& p) -> double& { return expr; } }
#define GT_HYDRO(name, unit, expr) \
  { {name, unit, false, ParameterScope::kHydrodynamic}, [](VehicleParams& p) -> double& { return expr; } }
#define GT_TAIL(name, unit, expr) \
  { {name, unit, false, ParameterScope::kHydrodynamic, false, true}, [](VehicleParams& p) -> double& { return expr; } }
#define GT_RIGID(name, unit, sign, expr) \
  { {name, unit, sign == kPositive, ParameterScope::kRigidBody, sign == kNonNegative}, \
    [](VehicleParams& p) -> double& { return expr; } }

constexpr ParameterScope kLumpedScope = ParameterScope::kLumped;

// The sign validate(VehicleParams) requires of a field.
enum Sign { kAny, kNonNegative, kPositive };

struct Entry {
  VehicleParameterInfo info;
  Ref ref;
};

const Entry kEntries[] = {
    GT_PARAM("m1", "kg", kPositive, p.m1),
    GT_PARAM("m2", "kg", kPositive, p.m2),
    GT_PARAM("m3", "kg", kPositive, p.m3),
    GT_PARAM("m_bar", "kg", kPositive, p.m_bar),
    GT_PARAM("m_w", "kg", kNonNegative, p.m_w),
    GT_PARAM("r_w3", "m", kAny, p.r_w3),
    GT_PARAM("J1", "kg m^2", kPositive, p.J1),
    GT_PARAM("J2", "kg m^2", kPositive, p.J2),
    GT_PARAM("J3", "kg m^2", kPositive, p.J3),
    GT_HYDRO("C_D0", "1", p.hydro.C_D0),
    GT_HYDRO("C_D_alpha", "rad^-2", p.hydro.C_D_alpha),
    GT_TAIL("C_D_delta", "rad^-2", p.hydro.C_D_delta),
    GT_HYDRO("C_Fs_beta", "rad^-1", p.hydro.C_Fs_beta),
    GT_TAIL("C_Fs_delta", "rad^-1", p.hydro.C_Fs_delta),
    GT_HYDRO("C_L0", "1", p.hydro.C_L0),
    GT_HYDRO("C_L_alpha", "rad^-1", p.hydro.C_L_alpha),
    GT_HYDRO("C_MR_beta", "m/rad", p.hydro.C_MR_beta),
    GT_HYDRO("C_M0", "m", p.hydro.C_M0),
    GT_HYDRO("C_MP_alpha", "m/rad", p.hydro.C_MP_alpha),
    GT_HYDRO("C_MY_beta", "m/rad", p.hydro.C_MY_beta),
    GT_TAIL("C_MY_delta", "m/rad", p.hydro.C_MY_delta),
    GT_HYDRO("K_q1", "m s/rad", p.hydro.K_q1),
    GT_HYDRO("K_q2", "m s/rad", p.hydro.K_q2),
    GT_HYDRO("K_q3", "m s/rad", p.hydro.K_q3),
    GT_RIGID("X_udot", "kg", kNonNegative, p.rigid.added_mass.X_udot),
    GT_RIGID("Y_vdot", "kg", kNonNegative, p.rigid.added_mass.Y_vdot),
    GT_RIGID("Z_wdot", "kg", kNonNegative, p.rigid.added_mass.Z_wdot),
    GT_RIGID("K_pdot", "kg m^2", kNonNegative, p.rigid.added_mass.K_pdot),
    GT_RIGID("M_qdot", "kg m^2", kNonNegative, p.rigid.added_mass.M_qdot),
    GT_RIGID("N_rdot", "kg m^2", kNonNegative, p.rigid.added_mass.N_rdot),
    GT_RIGID("Y_rdot", "kg m", kAny, p.rigid.added_mass.Y_rdot),
    GT_RIGID("Z_qdot", "kg m", kAny, p.rigid.added_mass.Z_qdot),
    GT_RIGID("hull_J1", "kg m^2", kPositive, p.rigid.hull_inertia[0]),
    GT_RIGID("hull_J2", "kg m^2", kPositive, p.rigid.hull_inertia[1]),
    GT_RIGID("hull_J3", "kg m^2", kPositive, p.rigid.hull_inertia[2]),
    GT_RIGID("hull_com_z", "m", kAny, p.rigid.hull_com[2]),
};

#undef GT_PARAM
#undef GT_HYDRO
#undef GT_TAIL
#undef GT_RIGID

constexpr int kCount = static_cast<int>(sizeof(kEntries) / sizeof(kEntries[0]));

}  // namespace

bool describes(const VehicleParameterInfo& info, MassModel model) {
  switch (info.scope) {
    case ParameterScope::kHydrodynamic: return true;
    case ParameterScope::kLumped: return model == MassModel::kLumped;
    case ParameterScope::kRigidBody: return model == MassModel::kRigidBody;
  }
  return false;
}

bool acts_on(const VehicleParameterInfo& info, const VehicleParams& vehicle) {
  return describes(info, vehicle.mass_model) && (!info.tail_term || vehicle.actuators.delta.used);
}

const std::vector<VehicleParameterInfo>& identifiable_parameters() {
  static const std::vector<VehicleParameterInfo> list = [] {
    std::vector<VehicleParameterInfo> v;
    for (const Entry& e : kEntries) v.push_back(e.info);
    return v;
  }();
  return list;
}

std::string identifiable_parameter_list() {
  std::string s;
  for (int i = 0; i < kCount; ++i) s += (i ? ", " : "") + std::string(kEntries[i].info.name);
  return s;
}

int vehicle_parameter_index(const std::string& name) {
  for (int i = 0; i < kCount; ++i)
    if (name == kEntries[i].info.name) return i;
  throw std::invalid_argument("'" + name + "' is not an identifiable vehicle parameter; expected one of " +
                              identifiable_parameter_list());
}

double& vehicle_parameter(VehicleParams& p, int index) {
  if (index < 0 || index >= kCount) throw std::out_of_range("vehicle parameter index out of range");
  return kEntries[index].ref(p);
}

double vehicle_parameter(const VehicleParams& p, int index) {
  return vehicle_parameter(const_cast<VehicleParams&>(p), index);
}

}  // namespace glidetrack
