// SPDX-License-Identifier: BSD-3-Clause
// The model layer: vehicle parameters and files, the glider model of Eq. (2), the steady-glide
// solver and its inverse, actuator limits, tracking errors.
#include <sstream>

#include "bindings.h"
#include "glidetrack/actuators/actuators.h"
#include "glidetrack/control/backstepping.h"
#include "glidetrack/control/tracking_errors.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/model/glider_model.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/model/steady_glide.h"
#include "glidetrack/model/vehicle_parameters.h"

namespace glidetrack::python {

namespace {

// c is a setting of the backstepping preset (its key `c`), kept in the error settings.
std::string c_doc() {
  for (const ParamRow& r : param_rows<BacksteppingConfig>())
    if (r.attribute == "errors.c") return detail::setting_doc(r);
  return {};
}

std::string repr_input(const Input& u) {
  std::ostringstream o;
  o.precision(17);
  o << "Input(m0=" << u.m0 << ", rp1=" << u.rp1 << ", delta=" << u.delta;
  if (u.gamma != 0.0) o << ", gamma=" << u.gamma;
  o << ")";
  return o.str();
}

// The glide or, when none exists, NoSteadyGlideError with the solver's reason.
SteadyGlide glide_or_raise(const SteadyGlideResult& r) {
  if (r) return *r.glide;
  static py::object error = py::module_::import("glidetrack._glidetrack").attr("NoSteadyGlideError");
  PyErr_SetString(error.ptr(), r.reason.c_str());
  throw py::error_already_set();
}

}  // namespace

void bind_model(py::module_& m) {
  py::list names;
  for (const char* n : kStateNames) names.append(n);
  m.attr("STATE_NAMES") = names;
  m.attr("NoSteadyGlideError") = py::reinterpret_steal<py::object>(
      PyErr_NewExceptionWithDoc("glidetrack.NoSteadyGlideError",
                                "No steady glide exists for the inputs (or for the glide asked for).",
                                PyExc_RuntimeError, nullptr));

  copyable(py::class_<Input>(m, "Input",
                             "The inputs: m0 [kg] (> 0 sinks), rp1 [m] (> 0 forward), delta [rad] (the tail), "
                             "gamma [rad] (the roll of the movable mass, for gliders that turn by it).")
      .def(py::init([](double m0, double rp1, double delta, double gamma) { return Input{m0, rp1, delta, gamma}; }),
           py::arg("m0") = 0.0, py::arg("rp1") = 0.0, py::arg("delta") = 0.0, py::arg("gamma") = 0.0)
      .def_readwrite("m0", &Input::m0, "net buoyancy [kg], > 0 sinks")
      .def_readwrite("rp1", &Input::rp1, "movable-mass shift along body x [m], > 0 forward")
      .def_readwrite("delta", &Input::delta, "tail angle [rad]")
      .def_readwrite("gamma", &Input::gamma, "roll of the movable mass about body x [rad]")
      .def("__iter__", [](const Input& u) { return py::iter(py::make_tuple(u.m0, u.rp1, u.delta)); },
           "m0, rp1, delta (a glider that turns by its rolling mass has gamma besides)")
      .def("__eq__", [](const Input& a, const Input& b) {
        return a.m0 == b.m0 && a.rp1 == b.rp1 && a.delta == b.delta && a.gamma == b.gamma;
      })
      .def("__repr__", &repr_input));

  copyable(py::class_<HydroCoefficients>(m, "HydroCoefficients", "Hydrodynamic coefficients of Eq. (4) / Eq. (20).")
      .def(py::init<>())
#define GT_FIELD(f, doc) .def_readwrite(#f, &HydroCoefficients::f, doc)
      GT_FIELD(C_D0, "drag at zero angle of attack [-]") GT_FIELD(C_D_alpha, "drag per alpha^2 [rad^-2]")
      GT_FIELD(C_D_delta, "drag per delta^2 [rad^-2]") GT_FIELD(C_Fs_beta, "side force per beta [rad^-1]")
      GT_FIELD(C_Fs_delta, "side force per delta [rad^-1]") GT_FIELD(C_L0, "lift at zero angle of attack [-]")
      GT_FIELD(C_L_alpha, "lift per alpha [rad^-1]") GT_FIELD(C_MR_beta, "roll moment per beta [m/rad]")
      GT_FIELD(C_M0, "pitch moment at zero angle of attack [m]") GT_FIELD(C_MP_alpha, "pitch moment per alpha [m/rad]")
      GT_FIELD(C_MY_beta, "yaw moment per beta [m/rad]") GT_FIELD(C_MY_delta, "yaw moment per delta [m/rad]")
      GT_FIELD(K_q1, "roll damping per w1 [m s/rad]") GT_FIELD(K_q2, "pitch damping per w2 [m s/rad]")
      GT_FIELD(K_q3, "yaw damping per w3 [m s/rad]"));
#undef GT_FIELD

  copyable(py::class_<ActuatorMap>(m, "ActuatorMap", "Sec. 5.1 maps: value = (mu - centre) * scale.")
      .def(py::init<>())
      .def_readwrite("m0_c", &ActuatorMap::m0_c, "pump position giving m0 = 0 [-]")
      .def_readwrite("m0_s", &ActuatorMap::m0_s, "m0 per unit of pump position [kg]")
      .def_readwrite("rp1_c", &ActuatorMap::rp1_c, "slider position giving rp1 = 0 [-]")
      .def_readwrite("rp1_s", &ActuatorMap::rp1_s, "rp1 per unit of slider position [m]"));

  py::class_<VehicleParams>(m, "VehicleParams", "Rigid-body, added-mass and environment parameters (Table 1), SI units.")
      .def(py::init<>())
#define GT_FIELD(f, doc) .def_readwrite(#f, &VehicleParams::f, doc)
      GT_FIELD(name, "free-text vehicle name [-]") GT_FIELD(m1, "M[0, 0], mass along body x incl. added mass [kg]")
      GT_FIELD(m2, "M[1, 1], mass along body y incl. added mass [kg]")
      GT_FIELD(m3, "M[2, 2], mass along body z incl. added mass [kg]")
      GT_FIELD(J1, "J[0, 0], roll inertia incl. added inertia [kg m^2]")
      GT_FIELD(J2, "J[1, 1], pitch inertia incl. added inertia [kg m^2]")
      GT_FIELD(J3, "J[2, 2], yaw inertia incl. added inertia [kg m^2]") GT_FIELD(m_bar, "movable point mass [kg]")
      GT_FIELD(m_w, "stationary offset point mass [kg]") GT_FIELD(r_w3, "body-z offset of m_w, > 0 below O [m]")
      GT_FIELD(g, "gravitational acceleration [m/s^2]") GT_FIELD(rho, "water density [kg/m^3]")
      GT_FIELD(S, "reference area [m^2]") GT_FIELD(hydro, "hydrodynamic coefficients of Eq. (4) [-, rad^-1, m/rad]")
      GT_FIELD(actuator_map, "the Sec. 5.1 actuator maps [kg, m]")
      GT_FIELD(actuators, "ranges, rates and lags of the vehicle's actuators [kg, m, rad and per s]")
      GT_FIELD(length, "hull length [m]") GT_FIELD(source, "where the numbers come from [-]")
#undef GT_FIELD
      .def_property_readonly(
          "mass_model",
          [](const VehicleParams& p) { return p.mass_model == MassModel::kRigidBody ? "rigid_body" : "lumped"; },
          "'lumped' (the paper's Eq. 2) or 'rigid_body' (hull, movable mass and full added-mass matrix) [-]")
      .def("__getitem__",
           [](const VehicleParams& p, const std::string& name) { return vehicle_parameter(p, vehicle_parameter_index(name)); },
           "A field by name (m1, J2, C_D0, K_q2, ...), as identification and vehicle files name them.")
      .def("__setitem__", [](VehicleParams& p, const std::string& name,
                             double v) { vehicle_parameter(p, vehicle_parameter_index(name)) = v; })
      .def("validate", [](const VehicleParams& p) { validate(p); },
           "ValueError naming the first non-finite or non-physical field.")
      .def("to_yaml", &vehicle_file_text, "The vehicle-file text; load_vehicle() of it gives the same numbers.")
      .def("__copy__", [](const VehicleParams& p) { return p; })
      .def("__deepcopy__", [](const VehicleParams& p, py::dict) { return p; }, py::arg("memo"));
  m.def("miniglider_params", &miniglider_params, "The Table 1 parameters of the Miniglider.");
  m.def(
      "load_vehicle", [](const std::string& path) { return load_vehicle_file(resolve_config(path, "vehicles")); },
      py::arg("path"), "Reads a vehicle file, or a shipped one by name (e.g. 'miniglider'); ConfigError on bad input.");
  m.def("write_vehicle", &write_vehicle_file, py::arg("params"), py::arg("path"));
  m.def("identifiable_parameters", [] {
    py::list out;
    for (const VehicleParameterInfo& i : identifiable_parameters()) out.append(py::make_tuple(i.name, i.unit));
    return out;
  }, "(name, unit) of every named vehicle field, in vehicle-file order.");

  copyable(py::class_<ChannelLimits>(m, "ChannelLimits",
                                     "Range [min, max], rate limit and lag of one input channel.")
      .def(py::init([](double lo, double hi, double rate, double tau) { return ChannelLimits{lo, hi, rate, tau}; }),
           py::arg("min"), py::arg("max"), py::arg("rate"), py::arg("time_constant") = 0.0)
      .def_readwrite("min", &ChannelLimits::min, "lowest value [kg, m or rad, the input's unit]")
      .def_readwrite("max", &ChannelLimits::max, "highest value [kg, m or rad, the input's unit]")
      .def_readwrite("rate", &ChannelLimits::rate, "maximum |d/dt|, infinite for none [kg/s, m/s or rad/s, the input's unit per s]")
      .def_readwrite("time_constant", &ChannelLimits::time_constant, "first-order lag toward the command [s], 0 for none")
      .def_readwrite("used", &ChannelLimits::used, "False for an actuator the vehicle does not have [-]"));
  copyable(py::class_<ActuatorLimits>(m, "ActuatorLimits",
                                      "Limits of m0 [kg, kg/s], rp1 [m, m/s], delta [rad, rad/s] and gamma [rad, rad/s].")
      .def(py::init(&ActuatorLimits::paper), "The Sec. 4.1 limits.")
      .def_static("paper", &ActuatorLimits::paper)
      .def_readwrite("m0", &ActuatorLimits::m0, "net buoyancy [kg, kg/s]")
      .def_readwrite("rp1", &ActuatorLimits::rp1, "movable-mass position [m, m/s]")
      .def_readwrite("delta", &ActuatorLimits::delta, "tail angle [rad, rad/s]")
      .def_readwrite("gamma", &ActuatorLimits::gamma, "roll of the movable mass [rad, rad/s]")
      .def("validate", [](const ActuatorLimits& l) { validate(l); }));
  m.def("actuator_step", &actuator_step, py::arg("limits"), py::arg("achieved"), py::arg("command"), py::arg("dt"),
        "The achieved inputs after dt [s] moving toward the command within range and rate limits.");

  py::class_<InputAffineAccel>(m, "InputAffineAccel", "[v_dot; w_dot] = drift + B [m0, rp1, delta, delta^2] (Eq. 5).")
      .def_readonly("drift", &InputAffineAccel::drift, "[v_dot; w_dot] at zero input [m/s^2, rad/s^2]")
      .def_readonly("B", &InputAffineAccel::B, "input matrix, 6 x 4, columns m0, rp1, delta, delta^2 [per kg, m, rad, rad^2]");

  py::class_<GliderModel, std::shared_ptr<GliderModel>>(m, "GliderModel",
                                                        "The 6-DOF model of Eq. (2); immutable, state of Eq. (1).")
      .def(py::init<const VehicleParams&>(), py::arg("params") = miniglider_params())
      .def_property_readonly("params", &GliderModel::params,
                             "the vehicle's parameters [SI units] (a frozen copy: the model is immutable)")
      .def(
          "derivative",
          [](const GliderModel& g, const Vector12& x, const Input& u, const Eigen::Vector3d& current) {
            Vector12 dx;
            g.derivative(x, u, current, dx);
            return dx;
          },
          py::arg("x"), py::arg("u"), py::arg("current") = Eigen::Vector3d::Zero(),
          "dX/dt of Eq. (2) for the 12-state x and input u, optionally in a uniform current [m/s, NED].")
      .def("input_affine", &GliderModel::input_affine, py::arg("x"), py::arg("at") = Input{},
           "the Eq. (5) split of the accelerations at state x (for a rigid body, with the mass matrix at inputs `at`)")
      .def(
          "loads",
          [](const GliderModel& g, const Vector12& x, double delta) {
            const HydroLoads l = g.loads(x, delta);
            py::dict d;
            d["D"] = l.D, d["Fs"] = l.Fs, d["L"] = l.L, d["M1"] = l.M1, d["M2"] = l.M2, d["M3"] = l.M3;
            return d;
          },
          py::arg("x"), py::arg("delta"), "Hydrodynamic loads {D, Fs, L [N], M1, M2, M3 [N m]} of Eq. (4).");

  py::class_<SteadyGlide>(m, "SteadyGlide", "A steady straight glide (delta = 0) of the model.")
      .def_readonly("V", &SteadyGlide::V, "speed |v_B| [m/s]")
      .def_readonly("theta", &SteadyGlide::theta, "pitch, < 0 nose down [rad]")
      .def_readonly("alpha", &SteadyGlide::alpha, "angle of attack atan2(v3, v1) [rad]")
      .def_readonly("glide_angle", &SteadyGlide::glide_angle, "theta - alpha, < 0 descending [rad]")
      .def_readonly("v_B", &SteadyGlide::v_B, "body velocity [v1, 0, v3] [m/s]")
      .def_readonly("m0", &SteadyGlide::m0, "net buoyancy [kg]")
      .def_readonly("rp1", &SteadyGlide::rp1, "movable-mass position [m]")
      .def_readonly("residual", &SteadyGlide::residual, "max |v_dot| [m/s^2], |w_dot| [rad/s^2] at the solution")
      .def_readonly("stable", &SteadyGlide::stable, "every eigenvalue of the attitude/velocity Jacobian in the open left half plane [-]")
      .def_readonly("max_real_eigenvalue", &SteadyGlide::max_real_eigenvalue, "largest real part of those eigenvalues [1/s]")
      .def_readonly("stable_longitudinal", &SteadyGlide::stable_longitudinal, "the same for the longitudinal block [theta, v1, v3, w2] [-]")
      .def_readonly("max_real_eigenvalue_longitudinal", &SteadyGlide::max_real_eigenvalue_longitudinal, "largest real part of the longitudinal eigenvalues [1/s]")
      .def_readonly("n_equilibria", &SteadyGlide::n_equilibria, "equilibria found in |alpha| <= alpha_max [-]")
      .def("state", &SteadyGlide::state, py::arg("p_I") = Eigen::Vector3d::Zero(), py::arg("psi") = 0.0)
      .def("input", &SteadyGlide::input)
      .def("velocity_I", &SteadyGlide::velocity_I, py::arg("psi") = 0.0)
      .def("check_within_limits", &check_within_limits, py::arg_v("limits", ActuatorLimits::paper(), "ActuatorLimits.paper()"),
           "'' if the inputs are within the limits, else which is not.");
  m.def(
      "solve_steady_glide",
      [](const GliderModel& g, double m0, double rp1, double alpha_max, int scan_points) {
        return glide_or_raise(solve_steady_glide(g, m0, rp1, {alpha_max, scan_points}));
      },
      py::arg("model"), py::arg("m0"), py::arg("rp1"), py::arg("alpha_max") = 0.6, py::arg("scan_points") = 600,
      "The equilibrium glide for m0 [kg] and rp1 [m]; NoSteadyGlideError with the reason if none exists.");
  m.def(
      "inverse_steady_glide",
      [](const GliderModel& g, double glide_angle, double V, double alpha_max, int scan_points) {
        return glide_or_raise(inverse_steady_glide(g, glide_angle, V, {alpha_max, scan_points}));
      },
      py::arg("model"), py::arg("glide_angle"), py::arg("V"), py::arg("alpha_max") = 0.6, py::arg("scan_points") = 600,
      "The inputs (m0, rp1) of a steady glide at glide angle [rad] and speed V [m/s].");

  py::class_<ErrorSettings> errors(m, "ErrorSettings", "Settings of the tracking errors (Eqs. 6-8, Sec. 4.1).");
  bind_params(copyable(errors.def(py::init<>())
                           .def_readwrite("c", &ErrorSettings::c, c_doc().c_str())
                           .def_readwrite("regularise", &ErrorSettings::regularise,
                                          "regularise e_psi near e_rho = 0 (Sec. 4.1); always on in a run [-]")));
  py::class_<TrackingErrors>(m, "TrackingErrors", "Errors of Eqs. (6)-(8), desired minus actual.")
      .def_readonly("e_x", &TrackingErrors::e_x, "x_d - x, Eq. (6) [m]")
      .def_readonly("e_y", &TrackingErrors::e_y, "y_d - y, Eq. (6) [m]")
      .def_readonly("e_z", &TrackingErrors::e_z, "z_d - z, Eq. (6) [m]")
      .def_readonly("e_theta", &TrackingErrors::e_theta, "theta_d - theta, Eq. (6) [rad]")
      .def_readonly("e_rho", &TrackingErrors::e_rho, "planar error magnitude, Eq. (7) [m]")
      .def_readonly("eta", &TrackingErrors::eta, "direction of the planar error atan2(e_y, e_x), Eq. (7) [rad]")
      .def_readonly("e_psi", &TrackingErrors::e_psi, "eta - psi, regularised when e_rho < eps0, Eq. (7) [rad]")
      .def_readonly("xi", &TrackingErrors::xi, "Eq. (8) with theta_g ~= theta [rad]");
  m.def(
      "tracking_errors",
      [](const Vector12& x, const Eigen::Vector4d& P, const ErrorSettings& s) {
        return tracking_errors(x[kX], x[kY], x[kZ], x[kTheta], x[kPsi], P[0], P[1], P[2], P[3], s);
      },
      py::arg("x"), py::arg("P"), py::arg("settings") = ErrorSettings{},
      "Tracking errors of state x (12) against the reference point P = [x_d, y_d, z_d, theta_d].");
  m.def("wrap_angle", &wrap_angle, py::arg("angle"), "The angle wrapped to (-pi, pi].");
}

}  // namespace glidetrack::python
