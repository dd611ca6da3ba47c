// SPDX-License-Identifier: BSD-3-Clause
// Controllers: the proposed and baseline backstepping designs, PID, every preset of a preset
// file by name, and Python subclasses of Controller.
#include <cstdint>
#include <optional>

#include "bindings.h"
#include "glidetrack/control/backstepping.h"
#include "glidetrack/control/controller_config.h"
#include "glidetrack/control/pid.h"
#include "glidetrack/io/config_reader.h"

namespace glidetrack::python {

namespace {

Input to_input(const py::handle& r) {
  if (py::isinstance<Input>(r)) return r.cast<Input>();
  const py::tuple t = py::tuple(py::reinterpret_borrow<py::object>(r));
  if (t.size() != 3)
    throw py::type_error("Controller.compute() must return a glidetrack.Input or (m0, rp1, delta), got " +
                         std::string(py::str(py::type::of(r).attr("__name__"))));
  return {t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>()};
}

// A controller written in Python. compute(self, x, ref, t, ctx) gets the 12-state x as a numpy
// array, the ReferenceSample, the time [s] and the ControlContext, and returns an Input or
// (m0, rp1, delta). reset(self) and name(self) are optional.
class PyController : public Controller {
 public:
  Input compute(const State& x, const ReferenceSample& ref, double t, const ControlContext& ctx) override {
    py::gil_scoped_acquire gil;
    const py::function f = py::get_override(static_cast<const Controller*>(this), "compute");
    if (!f) throw py::type_error("a glidetrack.Controller subclass must define compute(self, x, ref, t, ctx)");
    try {
      return to_input(f(x.x, ref, t, ctx));
    } catch (py::error_already_set& e) {
      // The exception leaves through the C++ loop as it is; the note says when in the run it came.
      add_note(e, simulated_time_note(class_name() + ".compute()", t));
      throw;
    }
  }
  void reset() override {
    py::gil_scoped_acquire gil;
    if (const py::function f = py::get_override(static_cast<const Controller*>(this), "reset")) f();
  }
  std::string name() const override {
    py::gil_scoped_acquire gil;
    if (const py::function f = py::get_override(static_cast<const Controller*>(this), "name")) return f().cast<std::string>();
    return class_name();
  }
  /// A copy in the same state: copy.deepcopy of the Python object (its attributes deep-copied),
  /// held by C++.
  std::unique_ptr<Controller> clone() const override;

 private:
  std::string class_name() const {
    return py::str(py::type::of(py::cast(this, py::return_value_policy::reference)).attr("__name__"));
  }
};

// A Python controller owned by C++ (what PyController::clone() returns): it keeps the Python
// object alive and forwards every call to it.
class HeldPyController final : public Controller {
 public:
  explicit HeldPyController(py::object obj) : obj_(std::move(obj)), c_(obj_.cast<Controller*>()) {}
  HeldPyController(const HeldPyController&) = delete;
  HeldPyController& operator=(const HeldPyController&) = delete;
  ~HeldPyController() override {
    py::gil_scoped_acquire gil;
    obj_ = py::object();
  }
  Input compute(const State& x, const ReferenceSample& ref, double t, const ControlContext& ctx) override {
    return c_->compute(x, ref, t, ctx);
  }
  void reset() override { c_->reset(); }
  std::unique_ptr<Controller> clone() const override { return c_->clone(); }
  std::string name() const override { return c_->name(); }

 private:
  py::object obj_;
  Controller* c_;
};

std::unique_ptr<Controller> PyController::clone() const {
  py::gil_scoped_acquire gil;
  py::object self = py::cast(this, py::return_value_policy::reference);
  return std::make_unique<HeldPyController>(py::module_::import("copy").attr("deepcopy")(self));
}

// copy.deepcopy of a controller: a Python subclass is made anew (its C++ part constructed) with
// its attributes deep-copied; a C++ controller is cloned, and the copy keeps the original (and so
// its model) alive.
py::object deep_copy(const py::object& self, py::dict memo) {
  Controller& c = self.cast<Controller&>();
  if (dynamic_cast<PyController*>(&c) == nullptr) {
    py::object copy = py::cast(std::shared_ptr<Controller>(c.clone()));
    py::detail::keep_alive_impl(copy, self);
    return copy;
  }
  const py::object cls = py::type::of(self);
  py::object copy = cls.attr("__new__")(cls);
  py::module_::import("glidetrack._glidetrack").attr("Controller").attr("__init__")(copy);
  memo[py::int_(reinterpret_cast<std::uintptr_t>(self.ptr()))] = copy;
  copy.attr("__dict__").attr("update")(py::module_::import("copy").attr("deepcopy")(self.attr("__dict__"), memo));
  return copy;
}

ConfigNode load_presets(const std::string& file) { return ConfigNode::load_file(resolve_config(file, "controllers")); }

// The limits given, or the actuators of the model's vehicle.
ActuatorLimits limits_or_vehicles(const std::optional<ActuatorLimits>& limits, const GliderModel& model) {
  return limits ? *limits : model.params().actuators;
}

std::shared_ptr<Controller> preset(const std::string& name, const GliderModel& model, const std::string& file,
                                   const std::optional<ActuatorLimits>& limits) {
  const ConfigNode root = load_presets(file);
  const std::vector<ControllerSpec> specs = read_controller_presets(root, {name}, limits_or_vehicles(limits, model));
  return std::shared_ptr<Controller>(make_controller(specs.front(), model));
}

}  // namespace

void bind_control(py::module_& m) {
  copyable(py::class_<ControlContext>(m, "ControlContext", "What a controller knows of the actuators when it computes.")
      .def(py::init([](const Input& achieved, double period) { return ControlContext{achieved, period}; }),
           py::arg("achieved") = Input{}, py::arg("period") = 0.01)
      .def_readwrite("achieved", &ControlContext::achieved, "actuator positions now [kg, m, rad]")
      .def_readwrite("period", &ControlContext::period, "time until the next control update [s]"));

  py::class_<Controller, PyController, std::shared_ptr<Controller>>(
      m, "Controller",
      "A tracking controller. Subclass it in Python: define compute(self, x, ref, t, ctx) returning an Input or "
      "(m0, rp1, delta) (x: the 12-state as a numpy array, ref: ReferenceSample, t [s], ctx: ControlContext), "
      "optionally reset(self) and name(self); call super().__init__().")
      .def(py::init<>())
      .def(
          "compute",
          [](Controller& c, const Vector12& x, const ReferenceSample& ref, double t, const ControlContext& ctx) {
            State s;
            s.x = x;
            return c.compute(s, ref, t, ctx);
          },
          py::arg("x"), py::arg("ref"), py::arg("t"), py::arg_v("ctx", ControlContext{}, "ControlContext()"),
          "Commanded inputs for the state estimate x (12) at time t [s].")
      .def("reset", &Controller::reset, "Clears integrators and filters before a new run.")
      .def("name", &Controller::name)
      .def("clone", [](const py::object& self) { return deep_copy(self, py::dict()); },
           "A copy in the same internal state (integrators, filters); computing with it leaves this one alone.")
      .def("__deepcopy__", &deep_copy, py::arg("memo"));

  // Every gain is an attribute documented from its declaration (ParamSchema, control/*.h).
  py::class_<BacksteppingGains> gains(m, "BacksteppingGains", "Gains of Eq. (10).");
  bind_params(copyable(gains.def(py::init<>())));
  py::class_<SideslipYawGains> sideslip(m, "SideslipYawGains", "Gains of the sideslip yaw channel.");
  bind_params(copyable(sideslip.def(py::init<>())));
  py::class_<TurnRateYawGains> turn_rate(m, "TurnRateYawGains",
                                         "Gains of the turn-rate yaw channel (docs/control.md).");
  bind_params(copyable(turn_rate.def(py::init<>())));
  py::class_<IntegralGains> integral_gains(m, "IntegralGains",
                                           "Integral action in depth and across the track (docs/control.md); 0: off.");
  bind_params(copyable(integral_gains.def(py::init<>()).def("active", &IntegralGains::active)));
  py::class_<GlidePathGains> glide_path(
      m, "GlidePathGains", "Glide-path scheduling and the sink-rate governor (docs/control.md); k_t = k_i = 0: off.");
  bind_params(copyable(glide_path.def(py::init<>()).def("active", &GlidePathGains::active)));
  py::class_<CurrentObserverGains> observer(m, "CurrentObserverGains",
                                            "The current observer (docs/control.md); time_constant = 0: off.");
  bind_params(copyable(observer.def(py::init<>()).def("active", &CurrentObserverGains::active)));
  py::enum_<BacksteppingLaw>(m, "BacksteppingLaw")
      .value("SIMPLIFIED", BacksteppingLaw::kSimplified)
      .value("FULL", BacksteppingLaw::kFull);
  py::enum_<YawChannel>(m, "YawChannel")
      .value("FAITHFUL", YawChannel::kFaithful)
      .value("SIDESLIP", YawChannel::kSideslip)
      .value("TURN_RATE", YawChannel::kTurnRate);
  py::class_<BacksteppingConfig> backstepping(
      m, "BacksteppingConfig", "The backstepping design: errors.c = pi/9 is the proposed one, 0 the baseline.");
  bind_params(copyable(backstepping.def(py::init<>())
                           .def_readwrite("name", &BacksteppingConfig::name, "the preset's name [-]")
                           .def_readwrite("limits", &BacksteppingConfig::limits,
                                          "the actuator limits the law knows as inputs (the vehicle's) [kg, m, rad]")));
  py::class_<BacksteppingController, Controller, std::shared_ptr<BacksteppingController>>(
      m, "BacksteppingController", "Backstepping controller of Sec. 3.1; keeps its model alive.")
      .def(py::init<const GliderModel&, BacksteppingConfig>(), py::arg("model"), py::arg_v("config", BacksteppingConfig{}, "BacksteppingConfig()"),
           py::keep_alive<1, 2>())
      .def_property_readonly("config", &BacksteppingController::config,
                             "its settings [-] (a frozen copy: the controller is built from them; make a new one to "
                             "change them)");

  py::class_<PidGains> pid_gains(m, "PidGains", "Gains of one PID loop, in its input's unit per its error's.");
  bind_params(copyable(pid_gains.def(py::init([](double kp, double ki, double kd) {
                                       return PidGains{kp, ki, kd};
                                     }),
                                     py::arg("kp") = 0.0, py::arg("ki") = 0.0, py::arg("kd") = 0.0)));
  py::class_<PidConfig> pid(m, "PidConfig", "PID of Sec. 4.1: e_psi -> delta, e_theta -> rp1, e_z -> m0.");
  bind_params(copyable(
      pid.def(py::init<>())
          .def_readwrite("name", &PidConfig::name, "the preset's name [-]")
          .def_readwrite("limits", &PidConfig::limits,
                         "the actuator limits the law knows as inputs (the vehicle's) [kg, m, rad]")));
  py::class_<PidController, Controller, std::shared_ptr<PidController>>(m, "PidController")
      .def(py::init<PidConfig>(), py::arg_v("config", PidConfig{}, "PidConfig()"))
      .def_property_readonly("config", &PidController::config,
                             "its settings [-] (a frozen copy: make a new controller to change them)");
  m.def("bounded_command", &bounded_command, py::arg("command"), py::arg("achieved"), py::arg("limits"),
        "What every built-in controller returns: each input finite and within its range; a non-finite one "
        "replaced by the achieved input (or 0).");
  m.def(
      "pid_update",
      [](const PidGains& g, const ChannelLimits& limits, double sign, double error, double error_delta, double dt,
         bool has_previous, double integral) {
        const double u = pid_update(g, limits, sign, error, error_delta, dt, has_previous, integral);
        return py::make_tuple(u, integral);
      },
      py::arg("gains"), py::arg("limits"), py::arg("sign"), py::arg("error"), py::arg("error_delta"), py::arg("dt"),
      py::arg("has_previous"), py::arg("integral"),
      "One PID update with conditional-integration anti-windup: (output, new integral).");

  m.def(
      "controller_preset_names",
      [](const std::string& file) {
        const ConfigNode root = load_presets(file);
        const ConfigNode all = root.at("controllers");
        if (!all.is_map()) all.fail("expected a map of named controllers, got " + all.describe());
        return all.keys();
      },
      py::arg("file") = "simulation",
      "The preset names of a preset file (a path, or a shipped one of config/controllers by name).");
  m.def("controller_preset", &preset, py::arg("name"), py::arg("model"), py::arg("file") = "simulation",
        py::arg("limits") = py::none(), py::keep_alive<0, 2>(),
        "The preset `name` of a preset file (e.g. 'proposed', 'baseline', 'pid') as a controller for `model`, "
        "which it keeps alive. ConfigError naming the file, key and line on bad input.");
  m.def(
      "controller_presets",
      [](const py::object& model_obj, const std::string& file, const std::optional<ActuatorLimits>& given) {
        const GliderModel& model = model_obj.cast<const GliderModel&>();
        const ActuatorLimits limits = limits_or_vehicles(given, model);
        const ConfigNode root = load_presets(file);
        const ConfigNode all = root.at("controllers");
        if (!all.is_map()) all.fail("expected a map of named controllers, got " + all.describe());
        py::dict out;
        for (const ControllerSpec& s : read_controller_presets(root, all.keys(), limits)) {
          py::object c = py::cast(std::shared_ptr<Controller>(make_controller(s, model)));
          py::detail::keep_alive_impl(c, model_obj);  // a controller may refer to its model
          out[py::str(s.name)] = c;
        }
        return out;
      },
      py::arg("model"), py::arg("file") = "simulation", py::arg("limits") = py::none(),
      "Every preset of a preset file, {name: controller}, in file order; limits: the actuators of the model's "
      "vehicle unless given.");
}

}  // namespace glidetrack::python
