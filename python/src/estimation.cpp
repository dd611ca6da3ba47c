// SPDX-License-Identifier: BSD-3-Clause
// The estimation pipeline of Sec. 5.3: sensors in a tank, the AprilTag/depth Kalman filter, the
// model-based velocity observer, and the estimator that combines them.
#include <sstream>

#include "bindings.h"
#include "glidetrack/estimation/estimator.h"
#include "glidetrack/estimation/paper_estimator.h"
#include "glidetrack/estimation/model_ekf.h"
#include "glidetrack/estimation/sensor_models.h"
#include "glidetrack/estimation/sensor_suite.h"
#include "glidetrack/estimation/tag_kalman_filter.h"
#include "glidetrack/estimation/tank.h"
#include "glidetrack/estimation/velocity_observer.h"

namespace glidetrack::python {

void bind_estimation(py::module_& m) {
  py::class_<TagFix>(m, "TagFix", "Pose of the robot from one detected AprilTag.")
      .def(py::init<>())
      .def_readwrite("tag_id", &TagFix::tag_id, "the AprilTag's id, -1 for none [-]")
      .def_readwrite("range", &TagFix::range, "camera-to-tag distance [m]")
      .def_readwrite("p_I", &TagFix::p_I, "position of the body origin O [m], NED")
      .def_readwrite("psi", &TagFix::psi, "yaw of the body [rad], in (-pi, pi]");
  py::class_<CameraFrame>(m, "CameraFrame", "One processed camera frame: fixes[0:count].")
      .def(py::init<>())
      .def_readwrite("valid", &CameraFrame::valid, "a frame arrived this cycle [-]")
      .def_readwrite("t", &CameraFrame::t, "time stamp [s]; the content reflects the truth at t - latency")
      .def_property(
          "fixes",
          [](const CameraFrame& f) {
            return std::vector<TagFix>(f.fixes.begin(), f.fixes.begin() + std::max(0, std::min(f.count, kMaxTagFixes)));
          },
          [](CameraFrame& f, const std::vector<TagFix>& fixes) {
            if (fixes.size() > static_cast<std::size_t>(kMaxTagFixes))
              throw py::value_error("expected at most " + std::to_string(kMaxTagFixes) + " tag fixes");
            f.count = static_cast<int>(fixes.size());
            std::copy(fixes.begin(), fixes.end(), f.fixes.begin());
          },
          "the tag fixes of the frame [m, rad] (a copy; assign a list to change them)");
  py::class_<ImuSample>(m, "ImuSample")
      .def(py::init<>())
      .def_readwrite("valid", &ImuSample::valid, "a sample arrived this cycle [-]")
      .def_readwrite("t", &ImuSample::t, "time stamp [s]")
      .def_readwrite("euler", &ImuSample::euler, "ZYX roll, pitch, yaw [rad]; yaw in (-pi, pi]")
      .def_readwrite("w_B", &ImuSample::w_B, "body angular velocity [rad/s]");
  py::class_<DepthSample>(m, "DepthSample")
      .def(py::init<>())
      .def_readwrite("valid", &DepthSample::valid, "a sample arrived this cycle [-]")
      .def_readwrite("t", &DepthSample::t, "time stamp [s]")
      .def_readwrite("z", &DepthSample::z, "depth of the body origin [m], down positive");
  py::class_<MeasurementBundle>(m, "MeasurementBundle", "Whatever arrived during one estimator cycle.")
      .def(py::init<>())
      .def_readwrite("imu", &MeasurementBundle::imu, "the latest IMU sample [rad, rad/s]")
      .def_readwrite("depth", &MeasurementBundle::depth, "the latest depth sample [m]")
      .def_readwrite("camera", &MeasurementBundle::camera, "the camera frame [m, rad]");

  py::class_<Tank>(m, "Tank", "The tank and its AprilTags (config/tanks).")
      .def("__repr__", [](const Tank& t) {
        std::ostringstream o;
        o << "Tank(length=" << t.geometry.length << ", width=" << t.geometry.width << ", depth=" << t.geometry.depth
          << ", tags=" << t.tags.size() << ")";
        return o.str();
      });
  m.def(
      "load_tank", [](const std::string& path) { return load_tank(resolve_config(path, "tanks")); }, py::arg("path"),
      "A tank file, or a shipped one by name (e.g. 'paper_tank').");
  // Every setting is an attribute documented from its declaration (ParamSchema, estimation/*.h).
  py::class_<PinholeIntrinsics> intrinsics(m, "PinholeIntrinsics", "Pinhole calibration of the camera.");
  bind_params(
      copyable(intrinsics.def(py::init<>())
                   .def("horizontal_fov", &PinholeIntrinsics::horizontal_fov, "full horizontal field of view [rad]")
                   .def("vertical_fov", &PinholeIntrinsics::vertical_fov, "full vertical field of view [rad]")));
  py::class_<CameraParams> camera(m, "CameraParams", "The camera with AprilTag localisation (sensor_models.h).");
  bind_params(copyable(camera.def(py::init<>())));
  py::class_<ImuParams> imu(m, "ImuParams", "The IMU: attitude and body rates.");
  bind_params(copyable(imu.def(py::init<>())));
  py::class_<PressureParams> pressure(m, "PressureParams", "The pressure sensor: depth.");
  bind_params(copyable(pressure.def(py::init<>())));
  py::class_<SensorConfig> sensors(m, "SensorConfig",
                                   "Rates, latencies and noise of the camera, IMU and pressure sensor.");
  bind_params(
      copyable(sensors.def(py::init<>())
                   .def("noise_free", &SensorConfig::noise_free,
                        "The same with every noise, bias and dropout zero (rates, latencies, geometry kept).")));
  m.def(
      "load_sensor_config", [](const std::string& path) { return load_sensor_config(resolve_config(path, "sensors")); },
      py::arg("path"), "A sensor file, or a shipped one by name (e.g. 'default').");
  py::class_<SensorSuite>(m, "SensorSuite", "The three sensor streams of Sec. 5.1 with seeded noise.")
      .def(py::init<const SensorConfig&, Tank, std::uint64_t>(), py::arg("config"), py::arg("tank"), py::arg("seed"))
      .def("reset", &SensorSuite::reset, py::arg("seed"))
      .def(
          "sample", [](SensorSuite& s, double t, const Vector12& x) { return s.sample(t, x); }, py::arg("t"),
          py::arg("x"), "Records the truth x at t [s]; the samples that came due since the previous call (a copy).")
      .def_property_readonly("history_clamped", &SensorSuite::history_clamped, "samples whose delayed truth lay before the recorded history, so the oldest recorded state was used [-]");

  py::class_<TagKalmanParams> kf_params(m, "TagKalmanParams",
                                        "Settings of the tag and depth Kalman filter of Sec. 5.3.");
  bind_params(copyable(kf_params.def(py::init<>())));
  py::class_<TagKalmanFilter> kf(m, "TagKalmanFilter",
                                 "The 8-state filter of Sec. 5.3: s = [x, y, z, psi, x_dot, y_dot, z_dot, psi_dot].");
  py::enum_<TagKalmanFilter::Update>(kf, "Update")
      .value("ACCEPTED", TagKalmanFilter::Update::kAccepted)
      .value("REJECTED_GATE", TagKalmanFilter::Update::kRejectedGate)
      .value("REJECTED_NON_FINITE", TagKalmanFilter::Update::kRejectedNonFinite);
  kf.def(py::init<const TagKalmanParams&>(), py::arg_v("params", TagKalmanParams{}, "TagKalmanParams()"))
      .def("reset", &TagKalmanFilter::reset, py::arg("p_I"), py::arg("psi"))
      .def("predict", &TagKalmanFilter::predict, py::arg("dt"))
      .def("update_tag", &TagKalmanFilter::update_tag, py::arg("p_I"), py::arg("psi"))
      .def("update_depth", &TagKalmanFilter::update_depth, py::arg("z"))
      .def_property_readonly("x", &TagKalmanFilter::x, "the filter state [m, rad, m/s, rad/s]: x, y, z, psi and their rates")
      .def_property_readonly("P", &TagKalmanFilter::P, "the state covariance [m^2, rad^2, ...], 8 x 8")
      .def_property_readonly("last_nis", &TagKalmanFilter::last_nis, "normalised innovation squared of the last update [-]");

  py::class_<VelocityObserverParams> observer_params(m, "VelocityObserverParams",
                                                     "Settings of the velocity observer of Sec. 5.3.");
  bind_params(copyable(observer_params.def(py::init<>())));
  py::class_<ObserverInput>(m, "ObserverInput", "What the velocity observer reads at one step.")
      .def(py::init<>())
      .def_readwrite("euler", &ObserverInput::euler, "roll, pitch (IMU), yaw (estimate) [rad]")
      .def_readwrite("w_B", &ObserverInput::w_B, "body rates (IMU) [rad/s]")
      .def_readwrite("m0", &ObserverInput::m0, "net buoyancy [kg]")
      .def_readwrite("delta", &ObserverInput::delta, "tail angle [rad]")
      .def_readwrite("z_start", &ObserverInput::z_start, "measured depth at the start of the step [m]")
      .def_readwrite("z_end", &ObserverInput::z_end, "measured depth at the end of the step [m]")
      .def_readwrite("depth_valid", &ObserverInput::depth_valid, "false: no depth, the correction terms are off [-]");
  py::class_<VelocityObserver>(m, "VelocityObserver", "The model-based velocity observer of Sec. 5.3 (copies the model).")
      .def(py::init<const GliderModel&, const VelocityObserverParams&>(), py::arg("model"),
           py::arg_v("params", VelocityObserverParams{}, "VelocityObserverParams()"))
      .def("reset", &VelocityObserver::reset, py::arg("v_B"), py::arg("b_I"))
      .def("derivative", &VelocityObserver::derivative, py::arg("s"), py::arg("input"), py::arg("z"))
      .def("step", &VelocityObserver::step, py::arg("input"), py::arg("dt"))
      .def("set_planar_position", &VelocityObserver::set_planar_position, py::arg("p_xy"))
      .def_property_readonly("v_B", &VelocityObserver::v_B, "estimated body velocity [m/s]")
      .def_property_readonly("b_I", &VelocityObserver::b_I, "estimated position [m], NED")
      .def_property_readonly("state", &VelocityObserver::state, "the observer state [m, m/s]");

  py::enum_<EstimatorKind>(m, "EstimatorKind", "The paper's pipeline, or the EKF on the model (model_ekf.h).")
      .value("PAPER", EstimatorKind::kPaper)
      .value("MODEL_EKF", EstimatorKind::kModelEkf);
  py::class_<ModelEkfParams> ekf_params(m, "ModelEkfParams", "Settings of the EKF on the Eq. (2) model (model_ekf.h).");
  bind_params(copyable(ekf_params.def(py::init<>())));
  py::class_<EstimatorParams> estimator_params(m, "EstimatorParams", "An estimator file's settings.");
  bind_params(copyable(estimator_params.def(py::init<>())));
  m.def(
      "load_estimator_params",
      [](const std::string& path) { return load_estimator_params(resolve_config(path, "sensors")); }, py::arg("path"),
      "An estimator file, or a shipped one by name (e.g. 'estimator').");
  py::class_<EstimatorHealth>(m, "EstimatorHealth")
      .def_readonly("tags_fresh", &EstimatorHealth::tags_fresh, "a fix was accepted within tag_timeout (the reset pose counts) [-]")
      .def_readonly("dead_reckoning", &EstimatorHealth::dead_reckoning, "planar position from the observer, yaw from the IMU [-]")
      .def_readonly("imu_stale", &EstimatorHealth::imu_stale, "no finite IMU sample within imu_timeout (or none yet) [-]")
      .def_readonly("depth_stale", &EstimatorHealth::depth_stale, "no finite depth within depth_timeout (or none yet) [-]")
      .def_readonly("tags_accepted", &EstimatorHealth::tags_accepted, "fixes fused this cycle [-]")
      .def_readonly("tags_gated", &EstimatorHealth::tags_gated, "fixes rejected by the innovation gate this cycle [-]")
      .def_readonly("nonfinite_total", &EstimatorHealth::nonfinite_total, "samples or fixes rejected as non-finite since reset [-]")
      .def_property_readonly("stale", &EstimatorHealth::stale, "dead reckoning, or the IMU or depth is stale [-]");
  py::class_<Estimate>(m, "Estimate")
      .def_readonly("t", &Estimate::t, "time of the estimate [s]")
      .def_property_readonly(
          "x",
          [](const Estimate& e) {
            py::object x = py::cast(e.x.x);
            x.attr("setflags")(py::arg("write") = false);  // a copy: writing to it would change nothing
            return x;
          },
          "the 12-state estimate [m, rad, m/s, rad/s] in STATE_NAMES order (read-only)")
      .def_readonly("sigma", &Estimate::sigma, "filter std. dev. of x, y, z [m], psi [rad]")
      .def_readonly("current_I", &Estimate::current_I, "estimated water current [m/s] (MODEL_EKF; else 0)")
      .def_readonly("health", &Estimate::health, "the estimator's health flags this cycle [-]");
  py::class_<Estimator>(m, "Estimator",
                        "The estimator an estimator file names (Sec. 5.3): the paper's Kalman filter, velocity "
                        "observer and IMU, or the model EKF.")
      .def(py::init([](const GliderModel& model, const EstimatorParams& params) { return make_estimator(model, params); }),
           py::arg("model"), py::arg_v("params", EstimatorParams{}, "EstimatorParams()"))
      .def(
          "reset",
          [](Estimator& e, const Vector12& x, double t0) {
            State s;
            s.x = x;
            e.reset(s, t0);
          },
          py::arg("x"), py::arg("t0") = 0.0)
      .def("update", &Estimator::update, py::arg("y"), py::arg("u"), py::arg("dt"),
           py::return_value_policy::copy, "One estimator cycle; returns the Estimate.")
      .def_property_readonly("estimate", &Estimator::estimate, py::return_value_policy::copy, "the latest Estimate (a copy) [m, rad, m/s, rad/s]")
      .def_property_readonly(
          "yaw_offset",
          [](const Estimator& e) -> py::object {
            if (const auto* p = dynamic_cast<const PaperEstimator*>(&e)) return py::float_(p->yaw_offset());
            return py::none();
          },
          "IMU yaw offset psi_kf - psi_imu the paper's pipeline has learned [rad]; None for the model EKF");
}

}  // namespace glidetrack::python
