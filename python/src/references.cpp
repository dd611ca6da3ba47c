// SPDX-License-Identifier: BSD-3-Clause
// References P_d(t) = [x_d, y_d, z_d, theta_d]: the named ones, the parametric families,
// waypoint tables, any type a reference file can name, and Python subclasses of Reference.
#include "bindings.h"
#include "glidetrack/io/config_reader.h"
#include "glidetrack/references/linear_glide.h"
#include "glidetrack/references/lissajous.h"
#include "glidetrack/references/paper_references.h"
#include "glidetrack/references/reference_reader.h"
#include "glidetrack/references/sinusoidal.h"
#include "glidetrack/references/waypoints.h"

namespace glidetrack::python {

namespace {

ReferenceSample to_sample(const py::object& r) {
  if (py::isinstance<ReferenceSample>(r)) return r.cast<ReferenceSample>();
  const py::tuple t = py::tuple(r);
  if (t.size() != 3)
    throw py::type_error("Reference.sample() must return a ReferenceSample or (P, P_dot, P_ddot), got " +
                         std::string(py::str(py::type::of(r).attr("__name__"))));
  ReferenceSample s;
  s.P = t[0].cast<Eigen::Vector4d>();
  s.P_dot = t[1].cast<Eigen::Vector4d>();
  s.P_ddot = t[2].cast<Eigen::Vector4d>();
  return s;
}

// A reference written in Python: sample(t) is the subclass's; name() defaults to the class name.
class PyReference : public Reference {
 public:
  ReferenceSample sample(double t) const override {
    py::gil_scoped_acquire gil;
    const py::function f = py::get_override(static_cast<const Reference*>(this), "sample");
    if (!f) throw py::type_error("a glidetrack.Reference subclass must define sample(self, t)");
    try {
      return to_sample(f(t));
    } catch (py::error_already_set& e) {
      add_note(e, simulated_time_note(std::string(py::str(py::type::of(py::cast(this, py::return_value_policy::reference))
                                                              .attr("__name__"))) + ".sample()", t));
      throw;
    }
  }
  std::string name() const override {
    py::gil_scoped_acquire gil;
    if (const py::function f = py::get_override(static_cast<const Reference*>(this), "name")) return f().cast<std::string>();
    return py::str(py::type::of(py::cast(this, py::return_value_policy::reference)).attr("__name__"));
  }
};

// Python mappings and sequences as YAML flow text (JSON is YAML), for the file reader.
std::string yaml_text(const py::object& spec) {
  if (py::isinstance<py::str>(spec)) return spec.cast<std::string>();
  const py::object json = py::module_::import("json");
  const py::object np = py::module_::import("numpy");
  // numpy arrays and scalars become lists and floats.
  const py::object default_fn = py::cpp_function([np](const py::object& o) -> py::object {
    if (py::hasattr(o, "tolist")) return o.attr("tolist")();
    throw py::type_error("cannot write " + std::string(py::str(py::type::of(o).attr("__name__"))) + " in a reference");
  });
  return json.attr("dumps")(spec, py::arg("default") = default_fn).cast<std::string>();
}

// A copy of a reference's parameters as a read-only array: writing to it would change nothing.
template <class M>
py::object read_only(const M& value) {
  py::object array = py::cast(value);
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

SinusoidAxis make_axis(double offset, double rate, double cos_a, double sin_a, double omega, double phase) {
  SinusoidAxis a;
  a.offset = offset;
  a.rate = rate;
  a.cos_amplitude = cos_a;
  a.sin_amplitude = sin_a;
  a.omega = omega;
  a.phase = phase;
  return a;
}

}  // namespace

void bind_references(py::module_& m) {
  copyable(py::class_<ReferenceSample>(m, "ReferenceSample", "P_d = [x_d, y_d, z_d, theta_d] [m, rad] and its derivatives.")
      .def(py::init([](const Eigen::Vector4d& P, const Eigen::Vector4d& P_dot, const Eigen::Vector4d& P_ddot) {
             return ReferenceSample{P, P_dot, P_ddot};
           }),
           py::arg("P") = Eigen::Vector4d::Zero(), py::arg("P_dot") = Eigen::Vector4d::Zero(),
           py::arg("P_ddot") = Eigen::Vector4d::Zero())
      .def_readwrite("P", &ReferenceSample::P, "P_d = [x_d, y_d, z_d, theta_d] [m, rad]")
      .def_readwrite("P_dot", &ReferenceSample::P_dot, "its time derivative [m/s, rad/s]")
      .def_readwrite("P_ddot", &ReferenceSample::P_ddot, "its second time derivative [m/s^2, rad/s^2]")
      .def("__repr__", [](const ReferenceSample& s) {
        return "ReferenceSample(P=" + std::string(py::repr(py::cast(s.P))) + ")";
      }));

  py::class_<Reference, PyReference, std::shared_ptr<Reference>>(
      m, "Reference",
      "A reference trajectory. Subclass it in Python: define sample(self, t) returning a ReferenceSample "
      "(or (P, P_dot, P_ddot)), optionally name(self); call super().__init__().")
      .def(py::init<>())
      .def("sample", &Reference::sample, py::arg("t"), "P_d, P_dot_d and P_ddot_d at time t [s].")
      .def("name", &Reference::name)
      .def(
          "sample_many",
          [](const Reference& r, const Eigen::VectorXd& t) {
            Eigen::MatrixX4d P(t.size(), 4), Pd(t.size(), 4), Pdd(t.size(), 4);
            for (Eigen::Index i = 0; i < t.size(); ++i) {
              const ReferenceSample s = r.sample(t[i]);
              P.row(i) = s.P.transpose();
              Pd.row(i) = s.P_dot.transpose();
              Pdd.row(i) = s.P_ddot.transpose();
            }
            return py::make_tuple(P, Pd, Pdd);
          },
          py::arg("t"), "(P, P_dot, P_ddot), each of shape (len(t), 4), at the times t [s].");

  py::class_<LinearGlide, Reference, std::shared_ptr<LinearGlide>>(m, "LinearGlide", "P_d = [p0 + velocity t, theta].")
      .def(py::init([](const Eigen::Vector3d& p0, const Eigen::Vector3d& v, double theta, const std::string& name) {
             return std::make_shared<LinearGlide>(LinearGlideParams{p0, v, theta}, name);
           }),
           py::arg("p0"), py::arg("velocity"), py::arg("theta"), py::arg("name") = "linear")
      .def_property_readonly("p0", [](const LinearGlide& r) { return read_only(r.params().p0); }, "position at t = 0 [m], NED (read-only)")
      .def_property_readonly("velocity", [](const LinearGlide& r) { return read_only(r.params().velocity); }, "velocity [m/s], NED (read-only)")
      .def_property_readonly("theta", [](const LinearGlide& r) { return r.params().theta; }, "pitch theta_d [rad]");

  copyable(py::class_<SinusoidAxis>(m, "SinusoidAxis",
                           "f(t) = offset + rate t + cos_amplitude cos(omega t + phase) + sin_amplitude sin(omega t + phase).")
      .def(py::init(&make_axis), py::arg("offset") = 0.0, py::arg("rate") = 0.0, py::arg("cos") = 0.0,
           py::arg("sin") = 0.0, py::arg("omega") = 0.0, py::arg("phase") = 0.0)
      .def_readwrite("offset", &SinusoidAxis::offset, "value at t = 0 without the sinusoid [m or rad, the component's unit]")
      .def_readwrite("rate", &SinusoidAxis::rate, "linear rate [m/s or rad/s]")
      .def_readwrite("cos_amplitude", &SinusoidAxis::cos_amplitude, "amplitude of the cosine [m or rad]")
      .def_readwrite("sin_amplitude", &SinusoidAxis::sin_amplitude, "amplitude of the sine [m or rad]")
      .def_readwrite("omega", &SinusoidAxis::omega, "angular frequency [rad/s]")
      .def_readwrite("phase", &SinusoidAxis::phase, "phase [rad]")
      .def("evaluate", &SinusoidAxis::evaluate, py::arg("t"), "[f, f_dot, f_ddot] at t [s]."));

  py::class_<SinusoidalReference, Reference, std::shared_ptr<SinusoidalReference>>(
      m, "SinusoidalReference", "One SinusoidAxis per component x, y, z, theta.")
      .def(py::init([](const SinusoidAxis& x, const SinusoidAxis& y, const SinusoidAxis& z, const SinusoidAxis& th,
                       const std::string& name) { return std::make_shared<SinusoidalReference>(SinusoidAxes{x, y, z, th}, name); }),
           py::arg("x") = SinusoidAxis{}, py::arg("y") = SinusoidAxis{}, py::arg("z") = SinusoidAxis{},
           py::arg("theta") = SinusoidAxis{}, py::arg("name") = "sinusoidal")
      .def_property_readonly("axes", [](const SinusoidalReference& r) {
        const SinusoidAxes& a = r.axes();
        return py::make_tuple(a[0], a[1], a[2], a[3]);
      }, "the SinusoidAxis of x, y, z, theta [m, rad] (frozen copies: the reference is immutable)");

  py::class_<LissajousReference, Reference, std::shared_ptr<LissajousReference>>(
      m, "LissajousReference", "x_d = x0 + Ax cos(a), y_d = y0 + Ay cos(a) sin(a), a = omega t + phase (Eq. 22).")
      .def(py::init([](const Eigen::Vector2d& centre, const Eigen::Vector2d& amplitude, double omega, double phase,
                       const SinusoidAxis& z, const SinusoidAxis& theta, const std::string& name) {
             return std::make_shared<LissajousReference>(LissajousParams{centre, amplitude, omega, phase, z, theta}, name);
           }),
           py::arg("centre"), py::arg("amplitude"), py::arg("omega"), py::arg("phase") = 0.0,
           py::arg("z") = SinusoidAxis{}, py::arg("theta") = SinusoidAxis{}, py::arg("name") = "lissajous");

  py::class_<WaypointReference, Reference, std::shared_ptr<WaypointReference>>(
      m, "WaypointReference", "A C2 cubic spline through rows [t, x, y, z, theta]; holds the end points outside.")
      .def(py::init([](const Eigen::MatrixXd& points, const std::string& end_condition,
                       const Eigen::Vector4d& start_velocity, const Eigen::Vector4d& end_velocity, const std::string& name) {
             if (points.cols() != 5) throw py::value_error("expected waypoints of shape (n, 5): rows [t, x, y, z, theta]");
             std::vector<Waypoint> w(static_cast<std::size_t>(points.rows()));
             for (Eigen::Index i = 0; i < points.rows(); ++i) {
               w[static_cast<std::size_t>(i)].t = points(i, 0);
               w[static_cast<std::size_t>(i)].P = points.block<1, 4>(i, 1).transpose();
             }
             SplineEndConditions ends;
             if (end_condition == "natural") ends.kind = SplineEnd::kNatural;
             else if (end_condition != "clamped") throw py::value_error("expected end_condition 'clamped' or 'natural'");
             ends.start_velocity = start_velocity;
             ends.end_velocity = end_velocity;
             return std::make_shared<WaypointReference>(std::move(w), ends, name);
           }),
           py::arg("points"), py::arg("end_condition") = "clamped", py::arg("start_velocity") = Eigen::Vector4d::Zero(),
           py::arg("end_velocity") = Eigen::Vector4d::Zero(), py::arg("name") = "waypoints")
      .def_property_readonly("points",
                             [](const WaypointReference& r) {
                               Eigen::MatrixXd p(static_cast<Eigen::Index>(r.points().size()), 5);
                               for (std::size_t i = 0; i < r.points().size(); ++i) {
                                 const Eigen::Index k = static_cast<Eigen::Index>(i);
                                 p(k, 0) = r.points()[i].t;
                                 p.block<1, 4>(k, 1) = r.points()[i].P.transpose();
                               }
                               return read_only(p);
                             }, "the waypoints, rows [t [s], x, y, z [m], theta [rad]] (read-only)")
      .def_property_readonly("max_abs_theta", &WaypointReference::max_abs_theta, "largest |theta_d| of the spline [rad]");

  m.def("named_reference_names", &named_reference_names,
        "linear_glide, sawtooth (Sec. 4.2), eq21, eq22 (Sec. 5.4), pringle, ellipse.");
  m.def(
      "named_reference", [](const std::string& name) { return std::shared_ptr<Reference>(make_named_reference(name)); },
      py::arg("name"), "One of the named references; ValueError on an unknown name.");
  m.def(
      "reference",
      [](const py::object& spec, const std::string& source) {
        const ConfigNode root = ConfigNode::parse(yaml_text(spec), source);
        std::shared_ptr<Reference> r = read_reference(root);
        root.finish();
        return r;
      },
      py::arg("spec"), py::arg("source") = "<reference>",
      "A reference as a reference file writes it (docs/references.md): a dict such as "
      "{'type': 'waypoints', 'points': [[0, 0, 0, 0, 0], [60, 3, 0, 1, -0.3]]}, or its YAML text. Every type a "
      "study file accepts, registered ones included. ConfigError naming the key on bad input.");
  m.def(
      "load_reference",
      [](const std::string& path, const std::string& key) {
        const ConfigNode root = ConfigNode::load_file(path);
        std::shared_ptr<Reference> r = read_reference(key.empty() ? root : root.at(key));
        return r;
      },
      py::arg("path"), py::arg("key") = "", "The reference of a YAML file (the whole file, or the map at `key`).");
}

}  // namespace glidetrack::python
