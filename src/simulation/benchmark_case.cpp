// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/simulation/benchmark_case.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <vector>

#include "glidetrack/model/steady_glide.h"
#include "glidetrack/model/vehicle_parameters.h"
#include "glidetrack/references/linear_glide.h"
#include "glidetrack/references/lissajous.h"
#include "glidetrack/references/sinusoidal.h"
#include "glidetrack/references/waypoints.h"
#include "glidetrack/util/constants.h"
#include "glidetrack/util/random.h"

namespace glidetrack {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Glide angles of the shapes that are meant to be flyable are drawn from the benchmark's
// ReferenceScale: by default steeper than the flattest steady glide of the Table 1 vehicle
// (32.9 deg descending, 38.6 deg climbing, docs/references.md). Their pitch is the pitch of
// that steady glide on the controllers' model, so that a reference asks for a pose the model
// can hold while flying it. Distances below are the Miniglider's, scaled by the benchmark's
// length_scale, speeds by its speed_scale and durations by their ratio.
constexpr double kStartDepth = 1.0;  // [m] the shallowest point of the open-water shapes
constexpr double kTankDepth = 0.5;   // [m] the mean depth of the tank-scale shapes
constexpr double kTurnHalfWidth = 8.0;  // [s] a yo-yo or waypoint path turns within twice this

// The benchmark's scale while a case is drawn.
struct Scale {
  const ReferenceScale& s;
  double length(double d) const { return s.length * d; }
  double speed(double v) const { return s.speed * v; }
  double time(double t) const { return s.length / s.speed * t; }
  double descent(Rng& rng) const { return -rng.uniform(s.descent_min, s.descent_max); }
  double climb(Rng& rng) const { return rng.uniform(s.climb_min, s.climb_max); }
};

// Pitch of the steady glide at glide angle gamma (< 0 descending) and speed V; gamma itself
// (alpha = 0) where the model has none.
double steady_pitch(const GliderModel& model, double gamma, double V) {
  const SteadyGlideResult r = inverse_steady_glide(model, gamma, V);
  return r ? r.glide->theta : gamma;
}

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

Drawn draw_straight(const GliderModel& model, const Scale& sc, Rng& rng, double T) {
  const double psi = rng.uniform(0.0, 2 * kPi);
  const bool descending = rng.uniform() < 0.5;
  const double gamma = descending ? sc.descent(rng) : sc.climb(rng);
  const double V = sc.speed(rng.uniform(0.03, 0.06));
  const double u = V * std::cos(gamma), w = -V * std::sin(gamma);  // horizontal speed, depth rate
  const double top = sc.length(kStartDepth);
  LinearGlideParams p;
  p.p0 = Eigen::Vector3d(0.0, 0.0, descending ? top : top - w * T);
  p.velocity = Eigen::Vector3d(u * std::cos(psi), u * std::sin(psi), w);
  p.theta = steady_pitch(model, gamma, V);
  return {std::make_shared<LinearGlide>(p, "straight"),
          text("straight %s at %.1f deg and %.3f m/s heading %.0f deg", descending ? "descent" : "climb",
               std::abs(gamma) / kRadPerDeg, V, psi / kRadPerDeg)};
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

std::shared_ptr<const Reference> legs_reference(const Scale& sc, const std::vector<Leg>& legs, double top,
                                                const char* name) {
  const double kKnotSpacing = sc.time(2.0);        // [s]
  const double kIntegrationStep = sc.time(0.02);   // [s]
  double shortest = kInf, total = 0.0;
  std::vector<double> junction;
  for (const Leg& l : legs) {
    shortest = std::min(shortest, l.duration);
    total += l.duration;
    junction.push_back(total);
  }
  junction.pop_back();
  const double h = std::min(sc.time(kTurnHalfWidth), shortest / 4.0);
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

// Descending and climbing legs in turn, the first `down` if start_down, until they last T.
std::vector<Leg> alternating(const Leg& down, const Leg& up, bool start_down, double T) {
  std::vector<Leg> legs;
  double t = 0.0;
  for (bool d = start_down; t < T; d = !d) {
    legs.push_back(d ? down : up);
    t += legs.back().duration;
  }
  return legs;
}

// A yo-yo: descending and climbing legs at constant horizontal speed and heading.
Drawn draw_yoyo(const GliderModel& model, const Scale& sc, Rng& rng, double T) {
  const double psi = rng.uniform(0.0, 2 * kPi);
  const double u = sc.speed(rng.uniform(0.025, 0.04));
  const double gd = sc.descent(rng), ga = sc.climb(rng);
  const double period = sc.time(rng.uniform(200.0, 500.0));
  const bool start_down = rng.uniform() < 0.5;
  const double td = period * std::tan(ga) / (std::tan(-gd) + std::tan(ga));  // descent leg [s]
  const double amplitude = u * std::tan(-gd) * td;
  const Leg down{td, Eigen::Vector3d(u * std::cos(psi), u * std::sin(psi), u * std::tan(-gd)),
                 steady_pitch(model, gd, u / std::cos(gd))};
  const Leg up{period - td, Eigen::Vector3d(u * std::cos(psi), u * std::sin(psi), -u * std::tan(ga)),
               steady_pitch(model, ga, u / std::cos(ga))};
  return {legs_reference(sc, alternating(down, up, start_down, T), sc.length(kStartDepth), "yoyo"),
          text("yoyo period %.0f s depth %.2f m descent %.1f deg climb %.1f deg at %.3f m/s heading %.0f deg", period,
               amplitude, -gd / kRadPerDeg, ga / kRadPerDeg, u, psi / kRadPerDeg)};
}

// The sawtooth-like profile of Sec. 4.2 (Fig. 5), with its period, amplitude, speed and
// heading drawn: z_d = z0 - A cos(w t), theta_d = -theta_A sin(w t).
Drawn draw_sawtooth(const GliderModel& model, const Scale& sc, Rng& rng, double) {
  const double psi = rng.uniform(0.0, 2 * kPi);
  const double u = sc.speed(rng.uniform(0.02, 0.04));
  const double period = sc.time(rng.uniform(120.0, 360.0));
  const double A = sc.length(rng.uniform(0.5, 3.0));
  const double omega = 2 * kPi / period;
  const double gamma_max = std::atan2(A * omega, u);
  const double theta_a =
      std::min(std::abs(steady_pitch(model, -gamma_max, std::hypot(u, A * omega))), 70.0 * kRadPerDeg);
  SinusoidAxes ax;
  ax[0].rate = u * std::cos(psi);
  ax[1].rate = u * std::sin(psi);
  ax[2].offset = sc.length(kStartDepth) + A;
  ax[2].cos_amplitude = -A;
  ax[2].omega = omega;
  ax[3].sin_amplitude = -theta_a;
  ax[3].omega = omega;
  return {std::make_shared<SinusoidalReference>(ax, "sawtooth"),
          text("sawtooth period %.0f s amplitude %.2f m at %.3f m/s heading %.0f deg", period, A, u, psi / kRadPerDeg)};
}

Drawn draw_helix(const GliderModel& model, const Scale& sc, Rng& rng, double) {
  const double R = sc.length(rng.uniform(3.0, 12.0));
  const double u = sc.speed(rng.uniform(0.025, 0.045));
  const double sense = rng.uniform() < 0.5 ? 1.0 : -1.0;
  const double phase = rng.uniform(0.0, 2 * kPi);
  const double gd = sc.descent(rng);
  const double omega = u / R;
  SinusoidAxes ax;
  ax[0].cos_amplitude = R;
  ax[0].omega = omega;
  ax[0].phase = phase;
  ax[1].sin_amplitude = sense * R;
  ax[1].omega = omega;
  ax[1].phase = phase;
  ax[2].offset = sc.length(kStartDepth);
  ax[2].rate = u * std::tan(-gd);
  ax[3].offset = steady_pitch(model, gd, u / std::cos(gd));
  return {std::make_shared<SinusoidalReference>(ax, "helix"),
          text("helix radius %.1f m sink %.4f m/s (%.1f deg) at %.3f m/s turning %s", R, u * std::tan(-gd),
               -gd / kRadPerDeg, u, turn_name(sense))};
}

// Legs of equal duration, each turning by 20-120 deg to either side and descending or climbing.
Drawn draw_waypoints(const GliderModel& model, const Scale& sc, Rng& rng, double T) {
  const int n = 3 + static_cast<int>(rng.uniform() * 3.0);
  const double u = sc.speed(rng.uniform(0.025, 0.04));
  double psi = rng.uniform(0.0, 2 * kPi);
  std::vector<Leg> legs;
  int climbs = 0, turns_right = 0;
  for (int i = 0; i < n; ++i) {
    if (i > 0) {
      const double turn = rng.uniform(20.0, 120.0) * kRadPerDeg * (rng.uniform() < 0.5 ? 1.0 : -1.0);
      turns_right += turn > 0 ? 1 : 0;
      psi += turn;
    }
    const bool climb = i > 0 && rng.uniform() < 0.4;
    climbs += climb ? 1 : 0;
    const double gamma = climb ? sc.climb(rng) : sc.descent(rng);
    legs.push_back({T / n, Eigen::Vector3d(u * std::cos(psi), u * std::sin(psi), -u * std::tan(gamma)),
                    steady_pitch(model, gamma, u / std::cos(gamma))});
  }
  return {legs_reference(sc, legs, sc.length(kStartDepth), "waypoints"),
          text("waypoints %d legs of %.0f s at %.3f m/s with %d right and %d left turns and %d climbs", n, T / n, u,
               turns_right, n - 1 - turns_right, climbs)};
}

// The depth and pitch of the tank experiments (Eq. 21, 22): a yo-yo about kTankDepth,
// nose down exactly while descending.
void draw_tank_depth(const Scale& sc, Rng& rng, SinusoidAxis& z, SinusoidAxis& theta) {
  const double Az = sc.length(rng.uniform(0.1, 0.3));
  const double omega = 2 * kPi / sc.time(rng.uniform(60.0, 120.0));
  z.offset = sc.length(kTankDepth);
  z.cos_amplitude = -Az;
  z.omega = omega;
  theta.sin_amplitude = -rng.uniform(20.0, 35.0) * kRadPerDeg;
  theta.omega = omega;
}

Drawn draw_figure_eight(const GliderModel&, const Scale& sc, Rng& rng, double) {
  LissajousParams p;
  const double sx = rng.uniform() < 0.5 ? 1.0 : -1.0, sy = rng.uniform() < 0.5 ? 1.0 : -1.0;
  p.amplitude = Eigen::Vector2d(sx * sc.length(rng.uniform(1.0, 1.8)), sy * sc.length(rng.uniform(0.8, 1.4)));
  const double period = sc.time(rng.uniform(360.0, 600.0));
  p.omega = 2 * kPi / period;
  p.phase = rng.uniform(0.0, 2 * kPi);
  draw_tank_depth(sc, rng, p.z, p.theta);
  return {std::make_shared<LissajousReference>(p, "figure_eight"),
          text("figure-eight %.2f x %.2f m period %.0f s", std::abs(p.amplitude[0]) * 2, std::abs(p.amplitude[1]),
               period)};
}

Drawn draw_ellipse(const GliderModel&, const Scale& sc, Rng& rng, double) {
  const double a = sc.length(rng.uniform(1.0, 1.8)), b = sc.length(rng.uniform(0.6, 1.2));
  const double tilt = rng.uniform(0.0, kPi);
  const double sense = rng.uniform() < 0.5 ? 1.0 : -1.0;
  const double period = sc.time(rng.uniform(240.0, 540.0));
  const double phase = rng.uniform(0.0, 2 * kPi);
  SinusoidAxes ax;
  // [x; y] = R(tilt) [a cos(w t + phase); sense b sin(w t + phase)]
  ax[0] = {0.0, 0.0, a * std::cos(tilt), -sense * b * std::sin(tilt), 2 * kPi / period, phase};
  ax[1] = {0.0, 0.0, a * std::sin(tilt), sense * b * std::cos(tilt), 2 * kPi / period, phase};
  draw_tank_depth(sc, rng, ax[2], ax[3]);
  return {std::make_shared<SinusoidalReference>(ax, "ellipse"),
          text("ellipse %.2f x %.2f m tilted %.0f deg period %.0f s turning %s", 2 * a, 2 * b, tilt / kRadPerDeg,
               period, turn_name(sense))};
}

// An ocean glider's dive cycle: from the top depth down by 50-200 m (the scale's dive_depth) at
// a drawn glide angle and back up at another, at one speed and heading, for the whole run.
Drawn draw_dive(const GliderModel& model, const Scale& sc, Rng& rng, double T) {
  const double psi = rng.uniform(0.0, 2 * kPi);
  const double V = sc.speed(rng.uniform(0.03, 0.06));
  const double gd = sc.descent(rng), ga = sc.climb(rng);
  const double D = rng.uniform(sc.s.dive_min, sc.s.dive_max);
  const Eigen::Vector2d dir(std::cos(psi), std::sin(psi));
  const double ud = V * std::cos(gd), ua = V * std::cos(ga);
  const Leg down{D / (V * std::sin(-gd)), Eigen::Vector3d(ud * dir[0], ud * dir[1], -V * std::sin(gd)),
                 steady_pitch(model, gd, V)};
  const Leg up{D / (V * std::sin(ga)), Eigen::Vector3d(ua * dir[0], ua * dir[1], -V * std::sin(ga)),
               steady_pitch(model, ga, V)};
  return {legs_reference(sc, alternating(down, up, true, T), sc.length(kStartDepth), "dive"),
          text("dive %.0f m descent %.1f deg climb %.1f deg at %.3f m/s heading %.0f deg", D, -gd / kRadPerDeg,
               ga / kRadPerDeg, V, psi / kRadPerDeg)};
}

bool is_hydrodynamic(const std::string& name) { return name.rfind("C_", 0) == 0 || name.rfind("K_q", 0) == 0; }

// The spread of the factor of one parameter (0 for fields that are not drawn).
double spread_of(const CaseDraws& d, const VehicleParameterInfo& info) {
  const std::string name = info.name;
  if (is_hydrodynamic(name)) return d.hydrodynamics;
  if (info.scope == ParameterScope::kRigidBody) {
    if (name.rfind("hull_J", 0) == 0) return d.inertias;
    if (name == "hull_com_z") return d.r_w3;
    return d.masses;  // the added masses
  }
  if (name == "m1" || name == "m2" || name == "m3" || name == "m_bar") return d.masses;
  if (name == "J1" || name == "J2" || name == "J3") return d.inertias;
  if (name == "m_w") return d.m_w;
  if (name == "r_w3") return d.r_w3;
  return 0.0;
}

}  // namespace

PlantPerturbation draw_perturbation(const VehicleParams& vehicle, const CaseDraws& d, Rng& rng) {
  PlantPerturbation p;
  for (const VehicleParameterInfo& info : identifiable_parameters()) {
    if (!describes(info, vehicle.mass_model)) continue;
    const double r = spread_of(d, info);
    const double factor = 1.0 + r * rng.uniform(-1.0, 1.0);
    if (r > 0.0) p.scale.emplace_back(info.name, factor);
  }
  return p;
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
  const Scale sc{spec.scale};
  Drawn drawn;
  switch (c.family) {
    case ReferenceFamily::kStraight: drawn = draw_straight(model, sc, rng, T); break;
    case ReferenceFamily::kYoyo: drawn = draw_yoyo(model, sc, rng, T); break;
    case ReferenceFamily::kSawtooth: drawn = draw_sawtooth(model, sc, rng, T); break;
    case ReferenceFamily::kHelix: drawn = draw_helix(model, sc, rng, T); break;
    case ReferenceFamily::kWaypoints: drawn = draw_waypoints(model, sc, rng, T); break;
    case ReferenceFamily::kFigureEight: drawn = draw_figure_eight(model, sc, rng, T); break;
    case ReferenceFamily::kEllipse: drawn = draw_ellipse(model, sc, rng, T); break;
    case ReferenceFamily::kDive: drawn = draw_dive(model, sc, rng, T); break;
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
  c.perturbation = draw_perturbation(spec.vehicle, d, rng);
  c.plant = perturbed(spec.vehicle, c.perturbation);

  // A steady, horizontal current in a random direction.
  if (rng.uniform() < d.current_probability) {
    c.current_speed = d.current_speed * rng.uniform();
    const double dir = rng.uniform(0.0, 2 * kPi);
    c.run.sim.current_I = Eigen::Vector3d(c.current_speed * std::cos(dir), c.current_speed * std::sin(dir), 0.0);
  }
  return c;
}

}  // namespace glidetrack
