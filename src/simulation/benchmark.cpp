// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/simulation/benchmark.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "glidetrack/io/scenario_file.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/model/steady_glide.h"
#include "glidetrack/model/vehicle_parameters.h"
#include "glidetrack/references/linear_glide.h"
#include "glidetrack/references/lissajous.h"
#include "glidetrack/references/sinusoidal.h"
#include "glidetrack/references/waypoints.h"
#include "glidetrack/simulation/study.h"
#include "glidetrack/util/parallel.h"
#include "glidetrack/util/random.h"

namespace glidetrack {

double nearest_rank_quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double rank = std::ceil(q * static_cast<double>(v.size()));
  const std::size_t i = static_cast<std::size_t>(std::max(1.0, rank)) - 1;
  return v[std::min(i, v.size() - 1)];
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const char* const kFamilyNames[kReferenceFamilies] = {"straight",  "yoyo",         "sawtooth", "helix",
                                                      "waypoints", "figure_eight", "ellipse"};

std::string fmt(double v, int digits) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// --- The case generator -----------------------------------------------------------------
//
// Glide angles of the shapes that are meant to be flyable are drawn steeper than the flattest
// steady glide of the Table 1 vehicle (32.9 deg descending, 38.6 deg climbing,
// docs/references.md), and their pitch is the pitch of that steady glide on the controllers'
// model, so that a reference asks for a pose the model can hold while flying it.
constexpr double kDescentMin = 36.0 * kDeg, kDescentMax = 55.0 * kDeg;
constexpr double kClimbMin = 41.0 * kDeg, kClimbMax = 55.0 * kDeg;
constexpr double kStartDepth = 1.0;  // [m] the shallowest point of the open-water shapes
constexpr double kTankDepth = 0.5;   // [m] the mean depth of the tank-scale shapes
constexpr double kTurnHalfWidth = 8.0;  // [s] a yo-yo or waypoint path turns within twice this

// Pitch of the steady glide at glide angle gamma (< 0 descending) and speed V; gamma itself
// (alpha = 0) where the model has none.
double steady_pitch(const GliderModel& model, double gamma, double V) {
  const SteadyGlideResult r = inverse_steady_glide(model, gamma, V);
  return r ? r.glide->theta : gamma;
}

double draw_descent(Rng& rng) { return -rng.uniform(kDescentMin, kDescentMax); }
double draw_climb(Rng& rng) { return rng.uniform(kClimbMin, kClimbMax); }
const char* turn_name(double sense) { return sense > 0 ? "right" : "left"; }  // NED: +psi turns right

std::string text(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string text(const char* format, ...) {
  char buf[256];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return buf;
}

struct Drawn {
  std::shared_ptr<const Reference> reference;
  std::string description;
};

Drawn draw_straight(const GliderModel& model, Rng& rng, double T) {
  const double psi = rng.uniform(0.0, 2 * kPi);
  const bool descending = rng.uniform() < 0.5;
  const double gamma = descending ? draw_descent(rng) : draw_climb(rng);
  const double V = rng.uniform(0.03, 0.06);
  const double u = V * std::cos(gamma), w = -V * std::sin(gamma);  // horizontal speed, depth rate
  LinearGlideParams p;
  p.p0 = Eigen::Vector3d(0.0, 0.0, descending ? kStartDepth : kStartDepth - w * T);
  p.velocity = Eigen::Vector3d(u * std::cos(psi), u * std::sin(psi), w);
  p.theta = steady_pitch(model, gamma, V);
  return {std::make_shared<LinearGlide>(p, "straight"),
          text("straight %s at %.1f deg and %.3f m/s heading %.0f deg", descending ? "descent" : "climb",
               std::abs(gamma) / kDeg, V, psi / kDeg)};
}

// A path of straight glide legs at constant velocity and pitch. Each leg turns into the next
// within kTurnHalfWidth either side of their junction, by a C2 blend of velocity and pitch; the
// path is sampled every kKnotSpacing s as the waypoints of a C2 spline (references/waypoints.h).
// The shallowest point of the path is at depth `top`.
struct Leg {
  double duration = 0.0;                          // [s]
  Eigen::Vector3d v = Eigen::Vector3d::Zero();    // [m/s], NED
  double theta = 0.0;                             // [rad]
};

std::shared_ptr<const Reference> legs_reference(const std::vector<Leg>& legs, double top, const char* name) {
  constexpr double kKnotSpacing = 2.0;   // [s]
  constexpr double kIntegrationStep = 0.02;  // [s]
  double shortest = kInf, total = 0.0;
  std::vector<double> junction;
  for (const Leg& l : legs) {
    shortest = std::min(shortest, l.duration);
    total += l.duration;
    junction.push_back(total);
  }
  junction.pop_back();
  const double h = std::min(kTurnHalfWidth, shortest / 4.0);
  auto velocity_pitch = [&](double t, Eigen::Vector3d& v, double& th) {
    std::size_t i = 0;
    while (i < junction.size() && t >= junction[i]) ++i;
    v = legs[i].v;
    th = legs[i].theta;
    for (std::size_t j = 0; j < junction.size(); ++j) {
      if (std::abs(t - junction[j]) >= h) continue;
      const double x = (t - junction[j] + h) / (2 * h);
      const double S = x * x * x * (10.0 + x * (-15.0 + 6.0 * x));  // C2 from 0 to 1
      v = legs[j].v + S * (legs[j + 1].v - legs[j].v);
      th = legs[j].theta + S * (legs[j + 1].theta - legs[j].theta);
    }
  };
  std::vector<Waypoint> pts;
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), v0, v1;
  double th = 0.0;
  const long knots = static_cast<long>(std::ceil(total / kKnotSpacing));
  const int sub = static_cast<int>(std::lround(kKnotSpacing / kIntegrationStep));
  for (long k = 0; k <= knots; ++k) {
    const double t = std::min(total, static_cast<double>(k) * kKnotSpacing);
    if (k > 0) {  // trapezoidal integration of the velocity from the previous knot
      const double t0 = pts.back().t, dt = (t - t0) / sub;
      for (int i = 0; i < sub; ++i) {
        velocity_pitch(t0 + i * dt, v0, th);
        velocity_pitch(t0 + (i + 1) * dt, v1, th);
        p += 0.5 * dt * (v0 + v1);
      }
    }
    velocity_pitch(t, v0, th);
    Waypoint w;
    w.t = t;
    w.P << p, th;
    pts.push_back(w);
  }
  double z_min = kInf;
  for (const Waypoint& w : pts) z_min = std::min(z_min, w.P[2]);
  for (Waypoint& w : pts) w.P[2] += top - z_min;
  SplineEndConditions ends;
  ends.start_velocity << legs.front().v, 0.0;
  ends.end_velocity << legs.back().v, 0.0;
  return std::make_shared<WaypointReference>(pts, ends, name);
}

// A yo-yo: descending and climbing legs at constant horizontal speed and heading.
Drawn draw_yoyo(const GliderModel& model, Rng& rng, double T) {
  const double psi = rng.uniform(0.0, 2 * kPi);
  const double u = rng.uniform(0.025, 0.04);
  const double gd = draw_descent(rng), ga = draw_climb(rng);
  const double period = rng.uniform(200.0, 500.0);
  const bool start_down = rng.uniform() < 0.5;
  const double td = period * std::tan(ga) / (std::tan(-gd) + std::tan(ga));  // descent leg [s]
  const double amplitude = u * std::tan(-gd) * td;
  const Leg down{td, Eigen::Vector3d(u * std::cos(psi), u * std::sin(psi), u * std::tan(-gd)),
                 steady_pitch(model, gd, u / std::cos(gd))};
  const Leg up{period - td, Eigen::Vector3d(u * std::cos(psi), u * std::sin(psi), -u * std::tan(ga)),
               steady_pitch(model, ga, u / std::cos(ga))};
  std::vector<Leg> legs;
  double t = 0.0;
  for (bool d = start_down; t < T; d = !d) {
    legs.push_back(d ? down : up);
    t += legs.back().duration;
  }
  return {legs_reference(legs, kStartDepth, "yoyo"),
          text("yoyo period %.0f s depth %.2f m descent %.1f deg climb %.1f deg at %.3f m/s heading %.0f deg", period,
               amplitude, -gd / kDeg, ga / kDeg, u, psi / kDeg)};
}

// The sawtooth-like profile of Sec. 4.2 (Fig. 5), with its period, amplitude, speed and
// heading drawn: z_d = z0 - A cos(w t), theta_d = -theta_A sin(w t).
Drawn draw_sawtooth(const GliderModel& model, Rng& rng, double) {
  const double psi = rng.uniform(0.0, 2 * kPi);
  const double u = rng.uniform(0.02, 0.04);
  const double period = rng.uniform(120.0, 360.0);
  const double A = rng.uniform(0.5, 3.0);
  const double omega = 2 * kPi / period;
  const double gamma_max = std::atan2(A * omega, u);
  const double theta_a =
      std::min(std::abs(steady_pitch(model, -gamma_max, std::hypot(u, A * omega))), 70.0 * kDeg);
  SinusoidAxes ax;
  ax[0].rate = u * std::cos(psi);
  ax[1].rate = u * std::sin(psi);
  ax[2].offset = kStartDepth + A;
  ax[2].cos_amplitude = -A;
  ax[2].omega = omega;
  ax[3].sin_amplitude = -theta_a;
  ax[3].omega = omega;
  return {std::make_shared<SinusoidalReference>(ax, "sawtooth"),
          text("sawtooth period %.0f s amplitude %.2f m at %.3f m/s heading %.0f deg", period, A, u, psi / kDeg)};
}

Drawn draw_helix(const GliderModel& model, Rng& rng, double) {
  const double R = rng.uniform(3.0, 12.0);
  const double u = rng.uniform(0.025, 0.045);
  const double sense = rng.uniform() < 0.5 ? 1.0 : -1.0;
  const double phase = rng.uniform(0.0, 2 * kPi);
  const double gd = draw_descent(rng);
  const double omega = u / R;
  SinusoidAxes ax;
  ax[0].cos_amplitude = R;
  ax[0].omega = omega;
  ax[0].phase = phase;
  ax[1].sin_amplitude = sense * R;
  ax[1].omega = omega;
  ax[1].phase = phase;
  ax[2].offset = kStartDepth;
  ax[2].rate = u * std::tan(-gd);
  ax[3].offset = steady_pitch(model, gd, u / std::cos(gd));
  return {std::make_shared<SinusoidalReference>(ax, "helix"),
          text("helix radius %.1f m sink %.4f m/s (%.1f deg) at %.3f m/s turning %s", R, u * std::tan(-gd), -gd / kDeg,
               u, turn_name(sense))};
}

// Legs of equal duration, each turning by 20-120 deg to either side and descending or climbing.
Drawn draw_waypoints(const GliderModel& model, Rng& rng, double T) {
  const int n = 3 + static_cast<int>(rng.uniform() * 3.0);
  const double u = rng.uniform(0.025, 0.04);
  double psi = rng.uniform(0.0, 2 * kPi);
  std::vector<Leg> legs;
  int climbs = 0, turns_right = 0;
  for (int i = 0; i < n; ++i) {
    if (i > 0) {
      const double turn = rng.uniform(20.0, 120.0) * kDeg * (rng.uniform() < 0.5 ? 1.0 : -1.0);
      turns_right += turn > 0 ? 1 : 0;
      psi += turn;
    }
    const bool climb = i > 0 && rng.uniform() < 0.4;
    climbs += climb ? 1 : 0;
    const double gamma = climb ? draw_climb(rng) : draw_descent(rng);
    legs.push_back({T / n, Eigen::Vector3d(u * std::cos(psi), u * std::sin(psi), -u * std::tan(gamma)),
                    steady_pitch(model, gamma, u / std::cos(gamma))});
  }
  return {legs_reference(legs, kStartDepth, "waypoints"),
          text("waypoints %d legs of %.0f s at %.3f m/s with %d right and %d left turns and %d climbs", n, T / n, u,
               turns_right, n - 1 - turns_right, climbs)};
}

// The depth and pitch of the tank experiments (Eq. 21, 22): a yo-yo about kTankDepth,
// nose down exactly while descending.
void draw_tank_depth(Rng& rng, SinusoidAxis& z, SinusoidAxis& theta) {
  const double Az = rng.uniform(0.1, 0.3);
  const double omega = 2 * kPi / rng.uniform(60.0, 120.0);
  z.offset = kTankDepth;
  z.cos_amplitude = -Az;
  z.omega = omega;
  theta.sin_amplitude = -rng.uniform(20.0, 35.0) * kDeg;
  theta.omega = omega;
}

Drawn draw_figure_eight(const GliderModel&, Rng& rng, double) {
  LissajousParams p;
  const double sx = rng.uniform() < 0.5 ? 1.0 : -1.0, sy = rng.uniform() < 0.5 ? 1.0 : -1.0;
  p.amplitude = Eigen::Vector2d(sx * rng.uniform(1.0, 1.8), sy * rng.uniform(0.8, 1.4));
  const double period = rng.uniform(360.0, 600.0);
  p.omega = 2 * kPi / period;
  p.phase = rng.uniform(0.0, 2 * kPi);
  draw_tank_depth(rng, p.z, p.theta);
  return {std::make_shared<LissajousReference>(p, "figure_eight"),
          text("figure-eight %.2f x %.2f m period %.0f s", std::abs(p.amplitude[0]) * 2, std::abs(p.amplitude[1]),
               period)};
}

Drawn draw_ellipse(const GliderModel&, Rng& rng, double) {
  const double a = rng.uniform(1.0, 1.8), b = rng.uniform(0.6, 1.2);
  const double tilt = rng.uniform(0.0, kPi);
  const double sense = rng.uniform() < 0.5 ? 1.0 : -1.0;
  const double period = rng.uniform(240.0, 540.0);
  const double phase = rng.uniform(0.0, 2 * kPi);
  SinusoidAxes ax;
  // [x; y] = R(tilt) [a cos(w t + phase); sense b sin(w t + phase)]
  ax[0] = {0.0, 0.0, a * std::cos(tilt), -sense * b * std::sin(tilt), 2 * kPi / period, phase};
  ax[1] = {0.0, 0.0, a * std::sin(tilt), sense * b * std::cos(tilt), 2 * kPi / period, phase};
  draw_tank_depth(rng, ax[2], ax[3]);
  return {std::make_shared<SinusoidalReference>(ax, "ellipse"),
          text("ellipse %.2f x %.2f m tilted %.0f deg period %.0f s turning %s", 2 * a, 2 * b, tilt / kDeg, period,
               turn_name(sense))};
}

bool is_hydrodynamic(const std::string& name) { return name.rfind("C_", 0) == 0 || name.rfind("K_q", 0) == 0; }

// The spread of the factor of one parameter (0 for fields that are not drawn).
double spread_of(const CaseDraws& d, const std::string& name) {
  if (is_hydrodynamic(name)) return d.hydrodynamics;
  if (name == "m1" || name == "m2" || name == "m3" || name == "m_bar") return d.masses;
  if (name == "J1" || name == "J2" || name == "J3") return d.inertias;
  if (name == "m_w") return d.m_w;
  if (name == "r_w3") return d.r_w3;
  return 0.0;
}

// --- Statistics -----------------------------------------------------------------------------

double quantile(std::vector<double> v, double q) { return nearest_rank_quantile(std::move(v), q); }

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  long n = 0;
  for (double x : v)
    if (std::isfinite(x)) s += x, ++n;
  return n > 0 ? s / static_cast<double>(n) : kNaN;
}

std::string percent(double share) { return fmt(100.0 * share, 1) + " %"; }

}  // namespace

const char* to_string(ReferenceFamily family) { return kFamilyNames[static_cast<int>(family)]; }

const char* to_string(Split split) { return split == Split::kTrain ? "train" : "test"; }

Split split_from_string(const std::string& name) {
  if (name == "train") return Split::kTrain;
  if (name == "test") return Split::kTest;
  throw std::invalid_argument("expected a split train or test, got '" + name + "'");
}

const SplitSettings& split_settings(const BenchmarkSpec& spec, Split split) {
  return split == Split::kTrain ? spec.train : spec.test;
}

BenchmarkSpec read_benchmark(const ConfigNode& root) {
  root.allow_keys({"kind", "name", "description", "vehicle", "controller_presets", "controllers", "baselines",
                   "simulation", "initial_v_body", "metrics", "splits", "families", "start", "perturbation", "current",
                   "feasibility", "report"});
  BenchmarkSpec s;
  s.file = root.file();
  root.get_choice("kind", {"benchmark"});
  s.name = root.get_string("name");
  s.description = root.get_string_or("description", "");
  s.vehicle = load_vehicle_file(root.get_file("vehicle"));

  const ConfigNode sim = root.at("simulation");
  sim.allow_keys({"duration", "integration", "control_period", "control_rate", "actuator_limits"});
  s.sim = read_simulation_settings(sim);
  sim.finish();
  if (root.has("initial_v_body")) s.initial_v_B = root.get_vector3("initial_v_body");

  const ConfigNode metrics = root.at("metrics");
  metrics.allow_keys({"xi_c"});
  s.metric_errors.c = metrics.get_double("xi_c", 0.0, kPi / 2 - 1e-9);
  metrics.finish();

  const std::string presets_path = root.get_file("controller_presets");
  const ConfigNode presets = ConfigNode::load_file(presets_path);
  const std::vector<std::string> names = read_controller_names(root.at("controllers"), presets, presets_path);
  s.controllers = read_controller_presets(presets, names, s.sim.limits);
  if (root.has("baselines")) {
    const ConfigNode b = root.at("baselines");
    for (const ConfigNode& e : b.elements()) {
      const std::string n = e.as_string();
      if (std::find(names.begin(), names.end(), n) == names.end())
        e.fail("expected one of the benchmark's controllers, got '" + n + "'");
      if (std::find(s.baselines.begin(), s.baselines.end(), n) != s.baselines.end())
        e.fail("expected each baseline once, got '" + n + "' again");
      s.baselines.push_back(n);
    }
    if (s.baselines.empty()) b.fail("expected at least one controller name, got an empty sequence");
  }

  const ConfigNode splits = root.at("splits");
  splits.allow_keys({"train", "test"});
  for (Split sp : {Split::kTrain, Split::kTest}) {
    const ConfigNode n = splits.at(to_string(sp));
    n.allow_keys({"seed", "cases"});
    SplitSettings& st = sp == Split::kTrain ? s.train : s.test;
    st.seed = static_cast<std::uint64_t>(n.get_int("seed", 0, std::numeric_limits<long>::max()));
    st.cases = n.get_int("cases", 1, kMaxBenchmarkCases);
    n.finish();
  }
  if (s.train.seed == s.test.seed)
    splits.at("test").at("seed").fail("expected a seed other than the train split's (" + std::to_string(s.train.seed) +
                                      "), so that the splits are disjoint");
  splits.finish();

  const ConfigNode fam = root.at("families");
  std::vector<std::string> fam_keys(kFamilyNames, kFamilyNames + kReferenceFamilies);
  fam.allow_keys(fam_keys);
  double total_weight = 0.0;
  for (int i = 0; i < kReferenceFamilies; ++i) {
    FamilySettings& f = s.families[static_cast<std::size_t>(i)];
    f.duration = s.sim.duration;
    f.weight = 0.0;
    if (!fam.has(kFamilyNames[i])) continue;
    const ConfigNode n = fam.at(kFamilyNames[i]);
    n.allow_keys({"weight", "duration"});
    f.weight = n.get_non_negative("weight");
    if (n.has("duration")) {
      f.duration = n.get_positive("duration");
      SimulationSettings check = s.sim;
      check.duration = f.duration;
      try {
        validate(check);
        const double periods = f.duration / s.sim.control_period;
        if (std::abs(periods - std::round(periods)) > 1e-9 * periods)
          throw std::invalid_argument("the duration must be a whole number of control periods");
      } catch (const std::invalid_argument& e) {
        n.at("duration").fail(std::string("expected a valid run length: ") + e.what());
      }
    }
    n.finish();
    total_weight += f.weight;
  }
  if (!(total_weight > 0.0)) fam.fail("expected at least one family with a weight > 0");
  fam.finish();

  CaseDraws& d = s.draws;
  const ConfigNode start = root.at("start");
  start.allow_keys({"offset", "depth_offset", "heading_error"});
  d.offset = start.get_non_negative("offset");
  d.depth_offset = start.get_non_negative("depth_offset");
  d.heading_error = start.get_double("heading_error", 0.0, kPi);
  start.finish();
  const ConfigNode pert = root.at("perturbation");
  pert.allow_keys({"hydrodynamics", "masses", "inertias", "m_w", "r_w3"});
  d.hydrodynamics = pert.get_double("hydrodynamics", 0.0, 0.9);
  d.masses = pert.get_double("masses", 0.0, 0.9);
  d.inertias = pert.get_double("inertias", 0.0, 0.9);
  d.m_w = pert.get_double("m_w", 0.0, 0.9);
  d.r_w3 = pert.get_double("r_w3", 0.0, 0.9);
  pert.finish();
  const ConfigNode cur = root.at("current");
  cur.allow_keys({"probability", "speed"});
  d.current_probability = cur.get_double("probability", 0.0, 1.0);
  d.current_speed = cur.get_double("speed", 0.0, 1.0);
  cur.finish();
  if (d.current_speed > 0.0 && d.current_probability > 0.0 && s.sim.integrator != IntegratorKind::kRk4)
    cur.at("speed").fail("expected 0 with the dopri5 integrator (a water current needs rk4)");

  const ConfigNode feas = root.at("feasibility");
  feas.allow_keys({"step", "max_flagged_share", "pitch_tolerance", "theta_margin"});
  s.feasibility.dt = feas.get_positive("step");
  s.max_flagged_share = feas.get_double("max_flagged_share", 0.0, 1.0);
  s.feasibility.pitch_tolerance = feas.get_double_or("pitch_tolerance", s.feasibility.pitch_tolerance);
  s.feasibility.theta_margin = feas.get_double_or("theta_margin", s.feasibility.theta_margin);
  feas.finish();

  const ConfigNode rep = root.at("report");
  rep.allow_keys({"worst_cases"});
  s.worst_cases = static_cast<int>(rep.get_int("worst_cases", 0, 20));
  rep.finish();
  root.finish();
  return s;
}

BenchmarkCase generate_case(const BenchmarkSpec& spec, Split split, long index) {
  Rng rng = Rng::stream(split_settings(spec, split).seed, static_cast<std::uint64_t>(index));
  const GliderModel model(spec.vehicle);
  BenchmarkCase c;
  c.index = index;
  char id[40];
  std::snprintf(id, sizeof id, "%s-%06ld", to_string(split), index);
  c.id = id;

  // The family, by weight.
  double total = 0.0;
  for (const FamilySettings& f : spec.families) total += f.weight;
  const double pick = rng.uniform() * total;
  double acc = 0.0;
  int family = kReferenceFamilies - 1;
  while (family > 0 && spec.families[static_cast<std::size_t>(family)].weight == 0.0) --family;
  for (int i = 0; i < kReferenceFamilies; ++i) {
    acc += spec.families[static_cast<std::size_t>(i)].weight;
    if (pick < acc && spec.families[static_cast<std::size_t>(i)].weight > 0.0) {
      family = i;
      break;
    }
  }
  c.family = static_cast<ReferenceFamily>(family);
  const double T = spec.families[static_cast<std::size_t>(family)].duration;
  Drawn drawn;
  switch (c.family) {
    case ReferenceFamily::kStraight: drawn = draw_straight(model, rng, T); break;
    case ReferenceFamily::kYoyo: drawn = draw_yoyo(model, rng, T); break;
    case ReferenceFamily::kSawtooth: drawn = draw_sawtooth(model, rng, T); break;
    case ReferenceFamily::kHelix: drawn = draw_helix(model, rng, T); break;
    case ReferenceFamily::kWaypoints: drawn = draw_waypoints(model, rng, T); break;
    case ReferenceFamily::kFigureEight: drawn = draw_figure_eight(model, rng, T); break;
    case ReferenceFamily::kEllipse: drawn = draw_ellipse(model, rng, T); break;
  }
  c.reference = drawn.reference;
  c.description = drawn.description;

  // The start: off P_d(0) horizontally and in depth, level, heading off the reference's.
  const CaseDraws& d = spec.draws;
  const ReferenceSample r0 = c.reference->sample(0.0);
  const double bearing = rng.uniform(0.0, 2 * kPi);
  c.offset = d.offset * rng.uniform();
  c.depth_offset = rng.uniform(-d.depth_offset, d.depth_offset);
  c.heading_error = rng.uniform(-d.heading_error, d.heading_error);
  const double psi_ref = std::hypot(r0.P_dot[0], r0.P_dot[1]) > 0.0 ? std::atan2(r0.P_dot[1], r0.P_dot[0]) : 0.0;
  c.run.sim = spec.sim;
  c.run.sim.duration = T;
  c.run.metric_errors = spec.metric_errors;
  c.run.x0 = Vector12::Zero();
  c.run.x0[kX] = r0.P[0] + c.offset * std::cos(bearing);
  c.run.x0[kY] = r0.P[1] + c.offset * std::sin(bearing);
  c.run.x0[kZ] = r0.P[2] + c.depth_offset;
  c.run.x0[kPsi] = psi_ref + c.heading_error;
  c.run.x0.segment<3>(6) = spec.initial_v_B;

  // The plant: every parameter of its group scaled by its own factor.
  for (const VehicleParameterInfo& info : identifiable_parameters()) {
    const double r = spread_of(d, info.name);
    const double factor = 1.0 + r * rng.uniform(-1.0, 1.0);
    if (r > 0.0) c.perturbation.scale.emplace_back(info.name, factor);
  }
  c.plant = perturbed(spec.vehicle, c.perturbation);

  // A steady, horizontal current in a random direction.
  if (rng.uniform() < d.current_probability) {
    c.current_speed = d.current_speed * rng.uniform();
    const double dir = rng.uniform(0.0, 2 * kPi);
    c.run.sim.current_I = Eigen::Vector3d(c.current_speed * std::cos(dir), c.current_speed * std::sin(dir), 0.0);
  }
  return c;
}

FeasibilityLabel label_case(const BenchmarkSpec& spec, const BenchmarkCase& c) {
  FeasibilitySettings fs = spec.feasibility;
  fs.t_begin = 0.0;
  fs.t_end = c.run.sim.duration;
  const FeasibilityReport rep = check_feasibility(GliderModel(c.plant), spec.sim.limits, *c.reference, fs);
  FeasibilityLabel label;
  const double checked = static_cast<double>(rep.samples.size()) * fs.dt;
  label.flagged_share = checked > 0.0 ? std::min(1.0, rep.flagged_time / checked) : 0.0;
  label.feasible = label.flagged_share <= spec.max_flagged_share;
  label.issue = "none";
  double most = 0.0;
  for (FeasibilityIssue issue :
       {FeasibilityIssue::kNoSteadyGlide, FeasibilityIssue::kM0Range, FeasibilityIssue::kRp1Range,
        FeasibilityIssue::kM0Rate, FeasibilityIssue::kRp1Rate, FeasibilityIssue::kPitchNearVertical,
        FeasibilityIssue::kPitchMismatch}) {
    const double t = rep.time_with(issue);
    if (t > most) {
      most = t;
      label.issue = to_string(issue);
    }
  }
  return label;
}

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  auto whole = [&](const std::string& s) {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
      throw std::invalid_argument("expected a shard I/N with whole numbers 1 <= I <= N, got '" + text + "'");
    return std::stol(s);
  };
  if (slash == std::string::npos)
    throw std::invalid_argument("expected a shard I/N with whole numbers 1 <= I <= N, got '" + text + "'");
  Shard s{whole(text.substr(0, slash)), whole(text.substr(slash + 1))};
  if (!(s.number >= 1 && s.number <= s.count))
    throw std::invalid_argument("expected a shard I/N with whole numbers 1 <= I <= N, got '" + text + "'");
  return s;
}

std::vector<long> shard_cases(long cases, const Shard& shard) {
  std::vector<long> v;
  for (long k = shard.number - 1; k < cases; k += shard.count) v.push_back(k);
  return v;
}

ControllerOutcome fly_case(const BenchmarkSpec& spec, const BenchmarkCase& c, const ControllerSpec& controller,
                           const std::string& log_dir) {
  const GliderModel model(spec.vehicle);
  const GliderModel plant(c.plant);
  std::unique_ptr<Controller> law = make_controller(controller, model);
  std::unique_ptr<CsvLog> log;
  if (!log_dir.empty()) {
    const std::filesystem::path dir = std::filesystem::path(log_dir) / controller.name;
    std::filesystem::create_directories(dir);
    log = std::make_unique<CsvLog>((dir / "log.csv").string(), tracking_log_columns());
  }
  const TrackingResult t = run_tracking(plant, *law, *c.reference, c.run, log.get());
  if (log) log->close();
  ControllerOutcome o;
  o.e_rho = t.metrics.e_rho;
  o.e_z = t.metrics.e_z;
  o.final_e_rho = t.metrics.final_e_rho;
  o.max_e_rho = t.metrics.max_e_rho;
  o.completed = t.run.reason == StopReason::kCompleted;
  o.euler_limit_samples = t.run.euler_limit_samples;
  o.tail_at_limit = t.actuators.delta.at_limit;
  o.tail_travel = t.actuators.delta.travel_per_minute;
  o.rp1_travel = t.actuators.rp1.travel_per_minute;
  o.m0_travel = t.actuators.m0.travel_per_minute;
  return o;
}

CaseResult run_case(const BenchmarkSpec& spec, const BenchmarkCase& c, const std::string& log_dir) {
  CaseResult r;
  r.index = c.index;
  r.id = c.id;
  r.family = c.family;
  r.description = c.description;
  r.label = label_case(spec, c);
  r.offset = c.offset;
  r.depth_offset = c.depth_offset;
  r.heading_error = c.heading_error;
  r.current_speed = c.current_speed;
  for (const ControllerSpec& cs : spec.controllers) r.outcomes.push_back(fly_case(spec, c, cs, log_dir));
  return r;
}

std::vector<CaseResult> run_benchmark(const BenchmarkSpec& spec, Split split, const std::vector<long>& indices,
                                      int threads, const std::function<void()>& on_case_done) {
  std::vector<CaseResult> results(indices.size());
  parallel_for(indices.size(), threads, [&](std::size_t i) {
    results[i] = run_case(spec, generate_case(spec, split, indices[i]));
    if (on_case_done) on_case_done();
  });
  return results;
}

// --- Partial results ------------------------------------------------------------------------

namespace {

constexpr const char* kShardFormat = "glidetrack benchmark shard 1";

Json outcome_json(const ControllerOutcome& o) {
  return {{"e_rho", o.e_rho},
          {"e_z", o.e_z},
          {"final_e_rho", o.final_e_rho},
          {"max_e_rho", o.max_e_rho},
          {"completed", o.completed},
          {"euler_limit_samples", o.euler_limit_samples},
          {"tail_at_limit", o.tail_at_limit},
          {"tail_travel", o.tail_travel},
          {"rp1_travel", o.rp1_travel},
          {"m0_travel", o.m0_travel}};
}

// Reads one field of a shard file, naming the file and the key path on a mismatch.
struct ShardReader {
  const std::string& file;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ConfigError(file, 0, key, "expected " + what);
  }
  const Json& at(const Json& j, const std::string& key, const std::string& path) const {
    if (!j.is_object() || !j.contains(key)) fail(path + (path.empty() ? "" : ".") + key, "a key '" + key + "'");
    return j.at(key);
  }
  double number(const Json& j, const std::string& key, const std::string& path) const {
    const Json& v = at(j, key, path);
    if (v.is_null()) return kNaN;  // NaN and infinities are written as null
    if (!v.is_number()) fail(path + "." + key, "a number");
    return v.get<double>();
  }
  long integer(const Json& j, const std::string& key, const std::string& path) const {
    const Json& v = at(j, key, path);
    if (!v.is_number_integer()) fail(path + "." + key, "an integer");
    return v.get<long>();
  }
  bool boolean(const Json& j, const std::string& key, const std::string& path) const {
    const Json& v = at(j, key, path);
    if (!v.is_boolean()) fail(path + "." + key, "true or false");
    return v.get<bool>();
  }
  std::string string(const Json& j, const std::string& key, const std::string& path) const {
    const Json& v = at(j, key, path);
    if (!v.is_string()) fail(path + "." + key, "a string");
    return v.get<std::string>();
  }
};

}  // namespace

Json shard_json(const BenchmarkSpec& spec, const std::string& file_sha256, Split split, const Shard& shard,
                const std::vector<CaseResult>& results) {
  Json doc = Json::object();
  doc["format"] = kShardFormat;
  doc["benchmark"] = std::filesystem::absolute(spec.file).lexically_normal().string();
  doc["benchmark_sha256"] = file_sha256;
  doc["split"] = to_string(split);
  doc["seed"] = split_settings(spec, split).seed;
  doc["shard"] = {shard.number, shard.count};
  doc["cases"] = split_settings(spec, split).cases;
  Json names = Json::array();
  for (const ControllerSpec& c : spec.controllers) names.push_back(c.name);
  doc["controllers"] = names;
  Json rows = Json::array();
  for (const CaseResult& r : results) {
    Json outcomes = Json::array();
    for (const ControllerOutcome& o : r.outcomes) outcomes.push_back(outcome_json(o));
    rows.push_back({{"index", r.index},
                    {"id", r.id},
                    {"family", to_string(r.family)},
                    {"description", r.description},
                    {"feasible", r.label.feasible},
                    {"flagged_share", r.label.flagged_share},
                    {"issue", r.label.issue},
                    {"offset", r.offset},
                    {"depth_offset", r.depth_offset},
                    {"heading_error", r.heading_error},
                    {"current_speed", r.current_speed},
                    {"outcomes", outcomes}});
  }
  doc["results"] = rows;
  return doc;
}

ShardFile read_shard_json(const std::string& path) {
  // Read no more than the file holds: the reader reserves its limit.
  constexpr std::uintmax_t kMaxShardFileBytes = std::uintmax_t{1} << 34;
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::is_regular_file(path, ec) ? std::filesystem::file_size(path, ec) : 0;
  if (size > kMaxShardFileBytes)
    throw ConfigError(path, 0, "", "expected a shard file of at most " + std::to_string(kMaxShardFileBytes) + " bytes");
  const std::string bytes = read_input_file(path, static_cast<std::size_t>(std::max<std::uintmax_t>(size, 1)), "a shard file");
  ShardFile s;
  s.path = path;
  const ShardReader in{path};
  Json doc;
  try {
    doc = Json::parse(bytes);
  } catch (const std::exception& e) {
    in.fail("", std::string("a shard.json written by glidetrack benchmark --shard (") + e.what() + ")");
  }
  if (!doc.is_object() || !doc.contains("format") || doc["format"] != kShardFormat)
    in.fail("format", std::string("'") + kShardFormat + "'");
  s.benchmark_file = in.string(doc, "benchmark", "");
  s.benchmark_sha256 = in.string(doc, "benchmark_sha256", "");
  try {
    s.split = split_from_string(in.string(doc, "split", ""));
  } catch (const std::invalid_argument& e) {
    in.fail("split", "train or test");
  }
  const Json& seed = in.at(doc, "seed", "");
  if (!seed.is_number_unsigned()) in.fail("seed", "a whole number >= 0");
  s.seed = seed.get<std::uint64_t>();
  const Json& sh = in.at(doc, "shard", "");
  if (!sh.is_array() || sh.size() != 2 || !sh[0].is_number_integer() || !sh[1].is_number_integer())
    in.fail("shard", "[I, N]");
  s.shard = {sh[0].get<long>(), sh[1].get<long>()};
  if (!(s.shard.number >= 1 && s.shard.number <= s.shard.count && s.shard.count <= kMaxBenchmarkCases))
    in.fail("shard", "[I, N] with 1 <= I <= N <= " + std::to_string(kMaxBenchmarkCases));
  s.cases = in.integer(doc, "cases", "");
  if (!(s.cases >= 1 && s.cases <= kMaxBenchmarkCases))
    in.fail("cases", "a case count from 1 to " + std::to_string(kMaxBenchmarkCases));
  const Json& names = in.at(doc, "controllers", "");
  if (!names.is_array()) in.fail("controllers", "a list of controller names");
  for (const Json& n : names) {
    if (!n.is_string()) in.fail("controllers", "a list of controller names");
    s.controllers.push_back(n.get<std::string>());
  }
  const Json& rows = in.at(doc, "results", "");
  if (!rows.is_array()) in.fail("results", "a list of case results");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string p = "results[" + std::to_string(i) + "]";
    const Json& j = rows[i];
    CaseResult r;
    r.index = in.integer(j, "index", p);
    r.id = in.string(j, "id", p);
    const std::string fam = in.string(j, "family", p);
    const auto* f = std::find_if(std::begin(kFamilyNames), std::end(kFamilyNames),
                                 [&](const char* n) { return fam == n; });
    if (f == std::end(kFamilyNames)) in.fail(p + ".family", "a reference family");
    r.family = static_cast<ReferenceFamily>(f - std::begin(kFamilyNames));
    r.description = in.string(j, "description", p);
    r.label.feasible = in.boolean(j, "feasible", p);
    r.label.flagged_share = in.number(j, "flagged_share", p);
    r.label.issue = in.string(j, "issue", p);
    r.offset = in.number(j, "offset", p);
    r.depth_offset = in.number(j, "depth_offset", p);
    r.heading_error = in.number(j, "heading_error", p);
    r.current_speed = in.number(j, "current_speed", p);
    const Json& outs = in.at(j, "outcomes", p);
    if (!outs.is_array() || outs.size() != s.controllers.size())
      in.fail(p + ".outcomes", "one outcome per controller (" + std::to_string(s.controllers.size()) + ")");
    for (std::size_t k = 0; k < outs.size(); ++k) {
      const std::string q = p + ".outcomes[" + std::to_string(k) + "]";
      const Json& o = outs[k];
      ControllerOutcome c;
      c.e_rho = in.number(o, "e_rho", q);
      c.e_z = in.number(o, "e_z", q);
      c.final_e_rho = in.number(o, "final_e_rho", q);
      c.max_e_rho = in.number(o, "max_e_rho", q);
      c.completed = in.boolean(o, "completed", q);
      c.euler_limit_samples = in.integer(o, "euler_limit_samples", q);
      c.tail_at_limit = in.number(o, "tail_at_limit", q);
      c.tail_travel = in.number(o, "tail_travel", q);
      c.rp1_travel = in.number(o, "rp1_travel", q);
      c.m0_travel = in.number(o, "m0_travel", q);
      r.outcomes.push_back(c);
    }
    s.results.push_back(std::move(r));
  }
  return s;
}

std::vector<CaseResult> merge_shards(const std::vector<ShardFile>& shards) {
  if (shards.empty()) throw std::invalid_argument("expected at least one shard directory");
  const ShardFile& first = shards.front();
  std::vector<const ShardFile*> by_number(static_cast<std::size_t>(first.shard.count), nullptr);
  for (const ShardFile& s : shards) {
    auto mismatch = [&](const std::string& key, const std::string& what) {
      throw ConfigError(s.path, 0, key, "expected " + what + " as in " + first.path);
    };
    if (s.benchmark_sha256 != first.benchmark_sha256) mismatch("benchmark_sha256", "the same benchmark file");
    if (s.split != first.split) mismatch("split", std::string("the split ") + to_string(first.split));
    if (s.seed != first.seed) mismatch("seed", "the seed " + std::to_string(first.seed));
    if (s.controllers != first.controllers) mismatch("controllers", "the same controllers");
    if (s.shard.count != first.shard.count) mismatch("shard", "the shard count " + std::to_string(first.shard.count));
    if (s.cases != first.cases) mismatch("cases", "the case count " + std::to_string(first.cases));
    const ShardFile*& slot = by_number[static_cast<std::size_t>(s.shard.number - 1)];
    if (slot)
      throw ConfigError(s.path, 0, "shard",
                        "expected each shard once, got shard " + std::to_string(s.shard.number) + " again (first in " +
                            slot->path + ")");
    slot = &s;
  }
  for (std::size_t i = 0; i < by_number.size(); ++i)
    if (!by_number[i])
      throw ConfigError(first.path, 0, "shard",
                        "expected all " + std::to_string(first.shard.count) + " shards, shard " + std::to_string(i + 1) +
                            "/" + std::to_string(first.shard.count) + " is missing");
  std::vector<CaseResult> all(static_cast<std::size_t>(first.cases));
  for (const ShardFile* s : by_number) {
    const std::vector<long> expected = shard_cases(first.cases, s->shard);
    if (s->results.size() != expected.size())
      throw ConfigError(s->path, 0, "results",
                        "expected " + std::to_string(expected.size()) + " case results, got " +
                            std::to_string(s->results.size()));
    for (std::size_t i = 0; i < expected.size(); ++i) {
      if (s->results[i].index != expected[i])
        throw ConfigError(s->path, 0, "results[" + std::to_string(i) + "].index",
                          "case " + std::to_string(expected[i]) + ", got " + std::to_string(s->results[i].index));
      all[static_cast<std::size_t>(expected[i])] = s->results[i];
    }
  }
  return all;
}

// --- The report -----------------------------------------------------------------------------

std::vector<double> ratios_to_best_other(const CaseResult& r, const std::vector<int>& among) {
  const std::size_t n = r.outcomes.size();
  auto error = [&](std::size_t i) {
    const ControllerOutcome& o = r.outcomes[i];
    return o.completed && std::isfinite(o.e_rho) ? o.e_rho : kInf;
  };
  std::vector<double> ratios(n, kNaN);
  for (std::size_t i = 0; i < n; ++i) {
    double best = kInf;
    bool any = false;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      if (!among.empty() && std::find(among.begin(), among.end(), static_cast<int>(j)) == among.end()) continue;
      any = true;
      best = std::min(best, error(j));
    }
    if (!any || (std::isinf(best) && std::isinf(error(i)))) continue;
    ratios[i] = best == 0.0 ? (error(i) == 0.0 ? 1.0 : kInf) : error(i) / best;
  }
  return ratios;
}

std::vector<long> worst_cases(const BenchmarkSpec& spec, const std::vector<CaseResult>& results) {
  std::vector<long> picked;
  for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
    std::vector<std::pair<double, long>> order;
    for (const CaseResult& r : results) {
      if (!r.label.feasible) continue;
      const double q = ratios_to_best_other(r)[c];
      if (!std::isnan(q)) order.emplace_back(q, r.index);
    }
    // Largest ratio first; ties by case index, so the pick is the same on every machine.
    std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    for (std::size_t k = 0; k < order.size() && k < static_cast<std::size_t>(spec.worst_cases); ++k)
      picked.push_back(order[k].second);
  }
  std::sort(picked.begin(), picked.end());
  picked.erase(std::unique(picked.begin(), picked.end()), picked.end());
  return picked;
}

namespace {

std::vector<int> baseline_indices(const BenchmarkSpec& spec) {
  std::vector<int> idx;
  for (const std::string& b : spec.baselines)
    for (std::size_t i = 0; i < spec.controllers.size(); ++i)
      if (spec.controllers[i].name == b) idx.push_back(static_cast<int>(i));
  return idx;
}

std::string joined(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

void controller_tables(std::ostringstream& o, const BenchmarkSpec& spec, const std::vector<const CaseResult*>& cases) {
  const std::size_t nc = spec.controllers.size();
  const std::vector<int> base = baseline_indices(spec);
  std::vector<std::vector<double>> e(nc), ratio(nc), ratio_base(nc), tail_lim(nc), tail_trav(nc), rp1_trav(nc),
      m0_trav(nc);
  std::vector<long> wins(nc, 0), nonfinite(nc, 0), euler(nc, 0), ranked(nc, 0), wins_base(nc, 0), ranked_base(nc, 0);
  for (const CaseResult* r : cases) {
    const std::vector<double> q = ratios_to_best_other(*r);
    const std::vector<double> qb = base.empty() ? std::vector<double>(nc, kNaN) : ratios_to_best_other(*r, base);
    for (std::size_t c = 0; c < nc; ++c) {
      const ControllerOutcome& out = r->outcomes[c];
      e[c].push_back(out.completed ? out.e_rho : kInf);
      if (!out.completed) ++nonfinite[c];
      if (out.euler_limit_samples > 0) ++euler[c];
      if (!std::isnan(q[c])) {
        ratio[c].push_back(q[c]);
        ++ranked[c];
        if (q[c] < 1.0) ++wins[c];
      }
      const bool is_base = std::find(base.begin(), base.end(), static_cast<int>(c)) != base.end();
      if (!is_base && !std::isnan(qb[c])) {
        ratio_base[c].push_back(qb[c]);
        ++ranked_base[c];
        if (qb[c] < 1.0) ++wins_base[c];
      }
      tail_lim[c].push_back(out.tail_at_limit);
      tail_trav[c].push_back(out.tail_travel);
      rp1_trav[c].push_back(out.rp1_travel * 1e3);
      m0_trav[c].push_back(out.m0_travel * 1e3);
    }
  }
  auto share = [](long k, long n) { return n > 0 ? percent(static_cast<double>(k) / static_cast<double>(n)) : "n/a"; };

  o << "RMS e_ρ [m] over the run (a run that turned non-finite counts as inf):\n\n"
    << "| controller | median | p90 | worst | mean of finite |\n|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < nc; ++c)
    o << "| " << spec.controllers[c].name << " | " << fmt(quantile(e[c], 0.5), 3) << " | "
      << fmt(quantile(e[c], 0.9), 3) << " | " << fmt(quantile(e[c], 1.0), 3) << " | " << fmt(mean_of(e[c]), 3)
      << " |\n";
  o << "\nRatio of RMS e_ρ to the best other controller on the same case (< 1: the controller wins the case):\n\n"
    << "| controller | median | p90 | worst | wins |\n|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < nc; ++c)
    o << "| " << spec.controllers[c].name << " | " << fmt(quantile(ratio[c], 0.5), 3) << " | "
      << fmt(quantile(ratio[c], 0.9), 3) << " | " << fmt(quantile(ratio[c], 1.0), 3) << " | "
      << share(wins[c], ranked[c]) << " |\n";
  if (!base.empty()) {
    o << "\nRatio of RMS e_ρ to min(" << joined(spec.baselines, ", ") << ") on the same case:\n\n"
      << "| controller | median | p90 | worst | wins |\n|---|---|---|---|---|\n";
    for (std::size_t c = 0; c < nc; ++c) {
      if (std::find(base.begin(), base.end(), static_cast<int>(c)) != base.end()) continue;
      o << "| " << spec.controllers[c].name << " | " << fmt(quantile(ratio_base[c], 0.5), 3) << " | "
        << fmt(quantile(ratio_base[c], 0.9), 3) << " | " << fmt(quantile(ratio_base[c], 1.0), 3) << " | "
        << share(wins_base[c], ranked_base[c]) << " |\n";
    }
  }
  const long n = static_cast<long>(cases.size());
  o << "\nFailures, and actuator use (median over the cases; tail share: mean share of control steps with δ at a "
       "range limit):\n\n"
    << "| controller | non-finite | Euler-angle limit | tail at a limit | tail travel [rad/min] | r_p1 travel [mm/min] "
       "| m0 travel [g/min] |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < nc; ++c)
    o << "| " << spec.controllers[c].name << " | " << nonfinite[c] << " (" << share(nonfinite[c], n) << ") | "
      << euler[c] << " (" << share(euler[c], n) << ") | " << percent(mean_of(tail_lim[c])) << " | "
      << fmt(quantile(tail_trav[c], 0.5), 2) << " | " << fmt(quantile(rp1_trav[c], 0.5), 2) << " | "
      << fmt(quantile(m0_trav[c], 0.5), 3) << " |\n";

  o << "\nMedian ratio to the best other controller, by family:\n\n| family | cases |";
  for (const ControllerSpec& c : spec.controllers) o << " " << c.name << " |";
  o << "\n|---|---|";
  for (std::size_t c = 0; c < nc; ++c) o << "---|";
  o << "\n";
  for (int f = 0; f < kReferenceFamilies; ++f) {
    std::vector<std::vector<double>> q(nc);
    long k = 0;
    for (const CaseResult* r : cases) {
      if (static_cast<int>(r->family) != f) continue;
      ++k;
      const std::vector<double> rq = ratios_to_best_other(*r);
      for (std::size_t c = 0; c < nc; ++c) q[c].push_back(rq[c]);
    }
    if (k == 0) continue;
    o << "| " << kFamilyNames[f] << " | " << k << " |";
    for (std::size_t c = 0; c < nc; ++c) o << " " << fmt(quantile(q[c], 0.5), 3) << " |";
    o << "\n";
  }
}

}  // namespace

std::string benchmark_summary(const BenchmarkSpec& spec, Split split, const std::vector<CaseResult>& results) {
  const SplitSettings& st = split_settings(spec, split);
  std::vector<const CaseResult*> feasible, infeasible;
  for (const CaseResult& r : results) (r.label.feasible ? feasible : infeasible).push_back(&r);
  std::vector<std::string> names;
  for (const ControllerSpec& c : spec.controllers) names.push_back(c.name);
  std::ostringstream o;
  o << "# " << spec.name << ": " << to_string(split) << " split\n\n";
  if (!spec.description.empty()) o << spec.description << "\n\n";
  o << results.size() << " cases drawn from seed " << st.seed << "; controllers " << joined(names, ", ")
    << ", every " << fmt(spec.sim.control_period, 3) << " s on the true state, RK4 at " << fmt(spec.sim.dt, 3)
    << " s. Benchmark file `" << std::filesystem::path(spec.file).filename().string()
    << "`; the cases are in cases.csv.\n\n"
    << "A case is feasible when the steady-glide check (docs/references.md) flags at most "
    << percent(spec.max_flagged_share) << " of its run, with its own plant: " << feasible.size() << " of "
    << results.size() << " cases are, " << infeasible.size() << " are not and are reported separately below.\n";
  o << "\n## Feasible cases (" << feasible.size() << ")\n\n";
  if (feasible.empty()) o << "None.\n";
  else controller_tables(o, spec, feasible);
  o << "\n## Infeasible cases (" << infeasible.size() << ")\n\n";
  if (infeasible.empty()) {
    o << "None.\n";
  } else {
    std::map<std::string, long> issues;
    for (const CaseResult* r : infeasible) ++issues[r->label.issue];
    o << "Issue covering most of the run:";
    bool first = true;
    for (const auto& [issue, k] : issues) o << (first ? " " : ", ") << issue << " " << k, first = false;
    o << ".\n\n";
    controller_tables(o, spec, infeasible);
  }
  const std::vector<long> worst = worst_cases(spec, results);
  o << "\n## Worst feasible cases\n\n";
  if (worst.empty()) {
    o << "None.\n";
  } else {
    o << "For each controller its " << spec.worst_cases
      << " feasible cases with the largest ratio to the best other controller; their paths are in worst_cases.png "
         "and their logs under worst/.\n\n| case | family | ";
    for (const ControllerSpec& c : spec.controllers) o << c.name << " e_ρ [m] | ";
    o << "shape |\n|---|---|";
    for (std::size_t c = 0; c < spec.controllers.size(); ++c) o << "---|";
    o << "---|\n";
    for (long k : worst) {
      const CaseResult& r = results[static_cast<std::size_t>(k)];
      o << "| " << r.id << " | " << to_string(r.family) << " | ";
      for (const ControllerOutcome& out : r.outcomes) o << (out.completed ? fmt(out.e_rho, 3) : "non-finite") << " | ";
      o << r.description << " |\n";
    }
  }
  return o.str();
}

std::string benchmark_cases_csv(const BenchmarkSpec& spec, Split split, const std::vector<CaseResult>& results) {
  const std::vector<int> base = baseline_indices(spec);
  std::ostringstream o;
  o << "split,case,id,family,feasible,flagged_share,issue,offset,depth_offset,heading_error,current_speed,controller,"
       "completed,euler_limit_samples,e_rho,e_z,final_e_rho,max_e_rho,ratio_best_other,ratio_baselines,"
       "tail_at_limit,tail_travel_per_min,rp1_travel_per_min,m0_travel_per_min,description\n";
  for (const CaseResult& r : results) {
    const std::vector<double> q = ratios_to_best_other(r);
    const std::vector<double> qb =
        base.empty() ? std::vector<double>(r.outcomes.size(), kNaN) : ratios_to_best_other(r, base);
    for (std::size_t c = 0; c < r.outcomes.size(); ++c) {
      const ControllerOutcome& x = r.outcomes[c];
      const bool is_base = std::find(base.begin(), base.end(), static_cast<int>(c)) != base.end();
      auto num = [](double v) { return std::isnan(v) ? std::string() : std::isinf(v) ? std::string("inf") : json_number(v); };
      o << to_string(split) << "," << r.index << "," << r.id << "," << to_string(r.family) << ","
        << (r.label.feasible ? 1 : 0) << "," << num(r.label.flagged_share) << "," << r.label.issue << ","
        << num(r.offset) << "," << num(r.depth_offset) << "," << num(r.heading_error) << "," << num(r.current_speed)
        << "," << spec.controllers[c].name << "," << (x.completed ? 1 : 0) << "," << x.euler_limit_samples << ","
        << num(x.e_rho) << "," << num(x.e_z) << "," << num(x.final_e_rho) << "," << num(x.max_e_rho) << ","
        << num(q[c]) << "," << (is_base ? std::string() : num(qb[c])) << "," << num(x.tail_at_limit) << ","
        << num(x.tail_travel) << "," << num(x.rp1_travel) << "," << num(x.m0_travel) << ",\"" << r.description
        << "\"\n";
    }
  }
  return o.str();
}

}  // namespace glidetrack
