// SPDX-License-Identifier: BSD-3-Clause
// The VehicleParams fields by name: the rigid-body and added-mass values of Table 1 (m1..m3,
// J1..J3, m_bar, m_w, r_w3) and every hydrodynamic coefficient of Eq. (4), including the
// damping terms K_q1..3. Names are the field names of VehicleParams / HydroCoefficients, which
// are also the keys of the vehicle files (io/vehicle_file.h). Trajectory identification
// (Sec. 5.2) estimates these fields, and a perturbed plant (simulation/plant.h) scales them.
#pragma once

#include <string>
#include <vector>

#include "glidetrack/model/vehicle_params.h"

namespace glidetrack {

/// Which vehicles a field describes.
enum class ParameterScope {
  kHydrodynamic,  ///< every vehicle: the coefficients of Eq. (4)
  kLumped,        ///< MassModel::kLumped: m1..m3, J1..J3, m_bar, m_w, r_w3
  kRigidBody,     ///< MassModel::kRigidBody: the added masses, the hull's inertia and centre of mass
};

/// One named field.
struct VehicleParameterInfo {
  const char* name;    ///< e.g. "K_q2"
  const char* unit;    ///< e.g. "m s/rad"
  bool must_be_positive;  ///< validate(VehicleParams) requires > 0 (masses, inertias)
  ParameterScope scope = ParameterScope::kHydrodynamic;
  bool must_be_non_negative = false;  ///< validate requires >= 0 (m_w, the diagonal added masses)
  /// A tail term of Eq. (4) (C_D_delta, C_Fs_delta, C_MY_delta): it multiplies delta, so it acts
  /// only on a vehicle with a tail.
  bool tail_term = false;
};

/// Whether the field describes a vehicle of this mass model.
bool describes(const VehicleParameterInfo& info, MassModel model);

/// Whether the field changes the motion of `vehicle`: it describes its mass model, and a tail
/// term needs a tail. A field that does not act cannot be seen in any log of that vehicle.
bool acts_on(const VehicleParameterInfo& info, const VehicleParams& vehicle);

/// Every identifiable field: the paper's lumped fields and the coefficients in vehicle-file
/// order, then the rigid-body fields (rigid.added_mass.*, hull_J1..3 of rigid.hull_inertia,
/// hull_com_z of rigid.hull_com).
const std::vector<VehicleParameterInfo>& identifiable_parameters();

/// Index of `name` in identifiable_parameters(); throws std::invalid_argument listing the
/// valid names if there is no such field.
int vehicle_parameter_index(const std::string& name);

/// The field with that index, for reading or writing. Allocates nothing.
double& vehicle_parameter(VehicleParams& p, int index);
double vehicle_parameter(const VehicleParams& p, int index);

/// The names joined with ", ", for messages.
std::string identifiable_parameter_list();

}  // namespace glidetrack
