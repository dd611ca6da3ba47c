// SPDX-License-Identifier: BSD-3-Clause
// glidetrack feasibility (--reference NAME | --reference-file FILE.yaml) --duration S
//                        [--vehicle FILE] [--step S]
// Reports where a reference asks for more than the vehicle can fly in steady glide within
// the Sec. 4.1 input limits (references/feasibility.h). Exit 0 if feasible throughout, 1 if
// not, 2 on bad input. --quiet prints nothing.
#include <iostream>

#include "cli_support.h"
#include "command_registry.h"
#include "data_dir.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/references/feasibility.h"
#include "glidetrack/references/paper_references.h"
#include "glidetrack/references/reference_reader.h"
#include "glidetrack/util/format.h"

namespace glidetrack::app {
namespace {

struct FeasibilityOptions {
  std::string name;
  std::string file;
  std::string vehicle;
  double duration = 600.0;
  double step = 0.5;
  bool quiet = false;
};

int run_feasibility(const FeasibilityOptions& opt) {
  const VehicleParams vehicle =
      load_vehicle_file(resolve_config(opt.vehicle.empty() ? "miniglider" : opt.vehicle, "vehicles", "--vehicle"));
  std::unique_ptr<Reference> ref;
  if (!opt.file.empty()) {
    ref = read_reference(ConfigNode::load_file(opt.file));
  } else {
    try {
      ref = make_named_reference(opt.name);
    } catch (const std::invalid_argument& e) {
      std::cerr << "error: --reference: " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  // One sample (about 200 bytes) every step: bounded before anything is allocated.
  if (!(opt.duration / opt.step <= kMaxFeasibilitySamples))
    throw CLI::ValidationError("--duration",
                               "expected at most " + std::to_string(static_cast<long>(kMaxFeasibilitySamples)) +
                                   " samples (--duration / --step), got " + shortest_decimal(opt.duration) + " s / " +
                                   shortest_decimal(opt.step) + " s");
  FeasibilitySettings s;
  s.t_end = opt.duration;
  s.dt = opt.step;
  const FeasibilityReport r = check_feasibility(GliderModel(vehicle), ActuatorLimits::paper(), *ref, s);
  if (!opt.quiet) {
    std::cout << r.summary;
    if (!r.summary.empty() && r.summary.back() != '\n') std::cout << "\n";
  }
  return r.feasible() ? kExitOk : kExitFailure;
}

std::function<int()> setup(CLI::App& app) {
  auto opt = std::make_shared<FeasibilityOptions>();
  CLI::App* sub = app.add_subcommand("feasibility", "Check whether a reference can be flown in steady glide within the limits");
  auto* named = sub->add_option("--reference", opt->name, "A named reference: linear_glide, sawtooth, eq21, eq22, pringle, ellipse");
  auto* file = sub->add_option("--reference-file", opt->file, "A reference file (docs/references.md)")->check(CLI::ExistingFile);
  named->excludes(file);
  file->excludes(named);
  sub->add_option("--duration", opt->duration, "Checked time span from t = 0 [s]")->check(finite_positive());
  sub->add_option("--step", opt->step, "Sample spacing [s]")->check(finite_positive());
  sub->add_option("--vehicle", opt->vehicle, "Vehicle file or shipped vehicle name")->default_str("miniglider");
  add_quiet_flag(sub, opt->quiet)->description("print nothing; the exit code says whether the reference can be flown");
  return [opt]() {
    if (opt->name.empty() && opt->file.empty()) {
      std::cerr << "error: give --reference NAME or --reference-file FILE\n";
      return kExitBadInput;
    }
    return run_feasibility(*opt);
  };
}

RegisterCommand reg("feasibility", setup);

}  // namespace
}  // namespace glidetrack::app
