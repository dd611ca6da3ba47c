// SPDX-License-Identifier: BSD-3-Clause
// glidetrack glide --m0 KG --rp1 M [--vehicle FILE]
// glidetrack glide --inverse --glide-angle RAD --speed MPS [--vehicle FILE]
// Prints the steady straight glide (model/steady_glide.h) for given inputs, or the inputs
// for a given glide, in SI units with angles also in degrees. Exit 1 if no equilibrium exists.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli_support.h"
#include "command_registry.h"
#include "data_dir.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/model/steady_glide.h"
#include "glidetrack/util/constants.h"
#include "glidetrack/util/format.h"

namespace glidetrack::app {
namespace {

// Largest residual of derivative() accepted as an equilibrium [m/s^2, rad/s^2]; solutions sit
// at round-off (about 1e-15) for inputs of the vehicle's scale.
constexpr double kMaxGlideResidual = 1e-6;

struct GlideOptions {
  double m0 = NAN, rp1 = NAN, glide_angle = NAN, speed = NAN;
  bool inverse = false;
  std::string vehicle;
  CLI::Option* m0_opt = nullptr;
  CLI::Option* rp1_opt = nullptr;
};

void print_line(const char* name, double v, const char* unit) { std::printf("  %-12s %.9g %s\n", name, v, unit); }
void print_angle(const char* name, double v) {
  std::printf("  %-12s %.9g rad (%.6g deg)\n", name, v, v * kDegPerRad);
}

void require_finite(double v, const char* option) {
  if (!std::isfinite(v)) throw CLI::ValidationError(option, "expected a finite number");
}

int run_glide(const GlideOptions& opt) {
  const VehicleParams params =
      opt.vehicle.empty() ? miniglider_params() : load_vehicle_file(resolve_config(opt.vehicle, "vehicles", "--vehicle"));
  const std::string source = opt.vehicle.empty() ? "built-in Table 1 values" : opt.vehicle;
  const GliderModel model(params);
  SteadyGlideResult r;
  if (opt.inverse) {
    require_finite(opt.glide_angle, "--glide-angle");
    require_finite(opt.speed, "--speed");
    if (!(opt.speed > 0.0)) throw CLI::ValidationError("--speed", "expected a speed > 0");
    r = inverse_steady_glide(model, opt.glide_angle, opt.speed);
  } else {
    if (opt.m0_opt->count() == 0 || opt.rp1_opt->count() == 0) {
      std::cerr << "error: glide needs --m0 and --rp1, or --inverse with --glide-angle and --speed\n";
      return kExitBadInput;
    }
    require_finite(opt.m0, "--m0");
    require_finite(opt.rp1, "--rp1");
    // Net buoyancy is weight minus buoyancy: its size cannot exceed the vehicle's mass.
    const bool rigid = params.mass_model == MassModel::kRigidBody;
    const double mass = rigid ? params.rigid.hull_mass + params.rigid.movable_mass : params.m1;
    if (!(std::abs(opt.m0) <= mass))
      throw CLI::ValidationError("--m0", std::string("expected a net buoyancy with |m0| <= ") +
                                             (rigid ? "hull + movable mass = " : "m1 = ") +
                                             significant(mass, 9, kInMessage) + " kg (the vehicle's mass), got " +
                                             significant(opt.m0, 9, kInMessage));
    r = solve_steady_glide(model, opt.m0, opt.rp1);
  }
  if (r && !(r.glide->residual <= kMaxGlideResidual)) {
    r.reason = "the solver found no equilibrium to round-off (residual " +
               significant(r.glide->residual, 9, kInMessage) + " m/s^2, more than " +
               significant(kMaxGlideResidual, 9, kInMessage) + ")";
    r.glide.reset();
  }
  if (!r) {
    std::cerr << "error: " << r.reason << "\n";
    return kExitFailure;
  }
  const SteadyGlide& g = *r.glide;
  // An inverse answer is an equilibrium of the model, not yet one the vehicle can hold: its
  // inputs must lie in the actuators' ranges.
  if (opt.inverse) {
    struct Channel {
      const char* name;
      double value;
      ChannelLimits range;
      const char* unit;
    };
    for (const Channel& c : {Channel{"m0", g.m0, params.actuators.m0, "kg"}, Channel{"rp1", g.rp1, params.actuators.rp1, "m"}}) {
      if (c.value >= c.range.min && c.value <= c.range.max) continue;
      std::cerr << "error: the glide at " << significant(opt.glide_angle, 9, kInMessage) << " rad and "
                << significant(opt.speed, 9, kInMessage) << " m/s needs " << c.name << " = "
                << significant(c.value, 9, kInMessage) << " " << c.unit << ", outside the actuator range ["
                << significant(c.range.min, 9, kInMessage) << ", " << significant(c.range.max, 9, kInMessage) << "] "
                << c.unit << " of " << params.name << " (" << source << ")\n";
      return kExitFailure;
    }
  }
  std::printf("steady glide of %s (%s), delta = 0\n", params.name.c_str(), source.c_str());
  print_line("m0", g.m0, "kg");
  print_line("rp1", g.rp1, "m");
  print_line("V", g.V, "m/s");
  print_angle("theta", g.theta);
  print_angle("alpha", g.alpha);
  print_angle("glide angle", g.glide_angle);
  std::printf("  %-12s [%.9g, %.9g, %.9g] m/s\n", "v_b", g.v_B[0], g.v_B[1], g.v_B[2]);
  print_line("residual", g.residual, "(max |v_dot| [m/s^2], |w_dot| [rad/s^2])");
  const std::string lon = " (largest real eigenvalue " + significant(g.max_real_eigenvalue_longitudinal, 4, kInMessage) + " 1/s)";
  const std::string all = " (largest real eigenvalue " + significant(g.max_real_eigenvalue, 4, kInMessage) + " 1/s)";
  if (g.stable)
    std::printf("  %-12s stable%s\n", "stability", all.c_str());
  else if (g.stable_longitudinal)
    std::printf("  %-12s stable in the vertical plane%s; the lateral motion is not%s\n", "stability", lon.c_str(),
                all.c_str());
  else
    std::printf("  %-12s unstable%s\n", "stability", all.c_str());
  return kExitOk;
}

std::function<int()> setup(CLI::App& app) {
  auto opt = std::make_shared<GlideOptions>();
  CLI::App* cmd = app.add_subcommand("glide", "Steady straight glide for given inputs, or inputs for a given glide");
  opt->m0_opt =
      cmd->add_option("--m0", opt->m0, "net buoyancy m0 [kg]; > 0 sinks")->check(finite_number())->default_str("");
  opt->rp1_opt = cmd->add_option("--rp1", opt->rp1, "movable-mass position rp1 [m]")
                     ->check(finite_below(10.0, "a position with |rp1| < 10 m"))
                     ->default_str("");
  CLI::Option* inv = cmd->add_flag("--inverse", opt->inverse, "solve for m0, rp1 from --glide-angle and --speed");
  CLI::Option* ga = cmd->add_option("--glide-angle", opt->glide_angle, "glide angle theta - alpha [rad]; < 0 descends")
                        ->check(finite_below(kPi / 2, "a glide angle in (-pi/2, pi/2) rad"))
                        ->default_str("");
  CLI::Option* sp = cmd->add_option("--speed", opt->speed, "speed V [m/s]")
                        ->check(number_in(0.0, 100.0, "a speed in (0, 100] m/s"))
                        ->default_str("");
  cmd->add_option("--vehicle", opt->vehicle, "vehicle file or shipped vehicle name (default: the built-in Miniglider, Table 1)");
  inv->needs(ga)->needs(sp)->excludes(opt->m0_opt)->excludes(opt->rp1_opt);
  ga->needs(inv);
  sp->needs(inv);
  return [opt] { return run_glide(*opt); };
}

static RegisterCommand reg("glide", setup);

}  // namespace
}  // namespace glidetrack::app
