// SPDX-License-Identifier: BSD-3-Clause
// A reference and a controller of one's own, named in a study file like the built-in ones
// (docs/extending.md). The program registers two types before it reads any file:
//   - reference type `helix`: a descending circle at constant pitch;
//   - controller type `my_controller`: PD loops around a trim input.
// Then examples/data/extending_study.yaml names them (`type: helix`, and a preset with
// `type: my_controller` in examples/data/extending_controllers.yaml), and the study runs as
// `glidetrack study` runs one. It checks that every run completes, that the PD loop holds the
// helix's depth to within 5 cm RMS, and that a misspelt key of the new type is reported with
// file, line and key path as for any built-in type.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "glidetrack/control/controller_config.h"
#include "glidetrack/control/tracking_errors.h"
#include "glidetrack/io/config_reader.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/references/reference_reader.h"
#include "glidetrack/simulation/study.h"
#include "glidetrack/util/constants.h"

namespace {

using namespace glidetrack;

// P_d(t) = [c_x + R sin(w t), c_y - R cos(w t), z0 + rate t, theta], w = 2 pi / period: it starts
// at (c_x, c_y - R) heading along +x and turns toward +y. Immutable, as every Reference.
class HelixReference final : public Reference {
 public:
  HelixReference(Eigen::Vector2d centre, double radius, double period, double z0, double rate, double theta)
      : c_(centre), r_(radius), w_(2.0 * kPi / period), z0_(z0), rate_(rate), theta_(theta) {}

  ReferenceSample sample(double t) const override {
    const double s = std::sin(w_ * t), c = std::cos(w_ * t);
    ReferenceSample out;
    out.P << c_.x() + r_ * s, c_.y() - r_ * c, z0_ + rate_ * t, theta_;
    out.P_dot << r_ * w_ * c, r_ * w_ * s, rate_, 0.0;
    out.P_ddot << -r_ * w_ * w_ * s, r_ * w_ * w_ * c, 0.0, 0.0;
    return out;
  }
  std::string name() const override { return "helix"; }

 private:
  Eigen::Vector2d c_;
  double r_, w_, z0_, rate_, theta_;
};

struct PdGains {
  double kp = 0.0, kd = 0.0;
};

struct MyControllerConfig {
  std::string name;
  Input trim;
  PdGains depth, pitch;
  double heading_kp = 0.0;
  ErrorSettings errors;
};

// m0 = trim + PD(e_z), rp1 = trim - PD(e_theta), delta = -kp e_psi (the signs of pid.h), clamped
// to the actuator ranges. Holds its previous errors only; compute() allocates nothing.
class MyController final : public Controller {
 public:
  MyController(MyControllerConfig config, const ActuatorLimits& limits) : config_(std::move(config)), limits_(limits) {}

  Input compute(const State& s, const ReferenceSample& ref, double t, const ControlContext& ctx) override {
    const Vector12& x = s.x;
    const TrackingErrors e = tracking_errors(x[kX], x[kY], x[kZ], x[kTheta], x[kPsi], ref.P[0], ref.P[1], ref.P[2],
                                             ref.P[3], config_.errors);
    const double dt = has_previous_ ? t - last_t_ : ctx.period;
    const double de_z = has_previous_ && dt > 0.0 ? (e.e_z - last_e_z_) / dt : 0.0;
    const double de_theta = has_previous_ && dt > 0.0 ? (e.e_theta - last_e_theta_) / dt : 0.0;
    has_previous_ = true;
    last_t_ = t;
    last_e_z_ = e.e_z;
    last_e_theta_ = e.e_theta;
    Input u;
    u.m0 = config_.trim.m0 + config_.depth.kp * e.e_z + config_.depth.kd * de_z;
    u.rp1 = config_.trim.rp1 - (config_.pitch.kp * e.e_theta + config_.pitch.kd * de_theta);
    u.delta = -config_.heading_kp * e.e_psi;
    return clamp_to_range(limits_, u);
  }
  void reset() override { has_previous_ = false; }
  std::unique_ptr<Controller> clone() const override { return std::make_unique<MyController>(*this); }
  std::string name() const override { return config_.name; }

 private:
  MyControllerConfig config_;
  ActuatorLimits limits_;
  bool has_previous_ = false;
  double last_t_ = 0.0, last_e_z_ = 0.0, last_e_theta_ = 0.0;
};

PdGains read_pd(const ConfigNode& n) {
  n.allow_keys({"kp", "kd"});
  PdGains g{n.get_non_negative("kp"), n.get_non_negative("kd")};
  n.finish();
  return g;
}

// The readers check every key where it is written, so a bad value is reported as for a
// built-in type: file, line, key path, what was expected.
void register_types() {
  register_reference_type("helix", [](const ConfigNode& node) -> std::unique_ptr<Reference> {
    node.allow_keys({"type", "centre", "radius", "period", "z0", "descent_rate", "theta"});
    const std::vector<double> c = node.get_vector("centre", 2);
    const double theta = node.get_double("theta", -1.5, 1.5);
    return std::make_unique<HelixReference>(Eigen::Vector2d(c[0], c[1]), node.get_positive("radius"),
                                            node.get_positive("period"), node.get_double_or("z0", 0.0),
                                            node.get_double("descent_rate"), theta);
  });
  register_controller_type("my_controller", [](const ConfigNode& node, const std::string& name,
                                               const ActuatorLimits& limits) -> ControllerFactory {
    node.allow_keys({"type", "trim", "depth", "pitch", "heading"});
    MyControllerConfig cfg;
    cfg.name = name;
    const ConfigNode trim = node.at("trim");
    trim.allow_keys({"m0", "rp1"});
    cfg.trim.m0 = trim.get_double("m0", limits.m0.min, limits.m0.max);
    cfg.trim.rp1 = trim.get_double("rp1", limits.rp1.min, limits.rp1.max);
    trim.finish();
    cfg.depth = read_pd(node.at("depth"));
    cfg.pitch = read_pd(node.at("pitch"));
    const ConfigNode heading = node.at("heading");
    heading.allow_keys({"kp"});
    cfg.heading_kp = heading.get_non_negative("kp");
    heading.finish();
    // The factory holds the configuration read here, and makes one controller per run.
    return [cfg, limits](const GliderModel&) { return std::make_unique<MyController>(cfg, limits); };
  });
}

}  // namespace

int main() {
  register_types();
  const std::string dir = std::string(GLIDETRACK_SOURCE_DIR) + "/examples/data/";
  const SimulationStudy study = read_simulation_study(ConfigNode::load_file(dir + "extending_study.yaml"));
  const std::vector<StudyRun> runs = run_study(study, "", 2);
  bool ok = true;
  std::printf("%-8s %-8s %10s %10s %10s\n", "ref", "ctl", "e_z [m]", "e_rho [m]", "e_theta");
  for (const StudyRun& r : runs) {
    const TrackingMetrics& m = r.result.metrics;
    const bool completed = r.result.run.reason == StopReason::kCompleted;
    std::printf("%-8s %-8s %10.4f %10.4f %10.4f%s\n", r.trajectory.c_str(), r.controller.c_str(), m.e_z, m.e_rho,
                m.e_theta, completed ? "" : "  (stopped)");
    ok = ok && completed && std::isfinite(m.e_rho);
    if (r.trajectory == "helix" && r.controller == "my_pd") ok = ok && m.e_z < 0.05;
  }

  // A misspelt key of the registered type: the message names the file, the line, the key it
  // expected and the misspelt one.
  const std::string bad =
      "controllers:\n  my_pd:\n    type: my_controller\n    trim: {m0: 0.02, rp1: 0.0}\n"
      "    depth: {kp: 1.0, kq: 10.0}\n    pitch: {kp: 1.0, kd: 2.0}\n    heading: {kp: 1.0}\n";
  try {
    read_controller_presets(ConfigNode::parse(bad, "bad.yaml"), {"my_pd"}, ActuatorLimits::paper());
    std::printf("a misspelt key was accepted\n");
    ok = false;
  } catch (const ConfigError& e) {
    std::printf("bad preset: %s\n", e.what());
    ok = ok && e.file() == "bad.yaml" && e.line() == 5 && e.key_path() == "controllers.my_pd.depth.kd" &&
         std::string(e.what()).find("'kq'") != std::string::npos;
  }
  std::printf("%s\n", ok ? "checks passed" : "CHECKS FAILED");
  return ok ? 0 : 1;
}
