// SPDX-License-Identifier: BSD-3-Clause
// glidetrack make-force-table VEHICLE --out DIR [--speeds 0.2,0.4] [--alpha-max A]
//     [--beta-max B] [--delta-max D] [--points N] [--mixed] [--force-noise SIGMA_N]
//     [--moment-noise SIGMA_NM] [--seed S] [--quiet]
// Writes DIR/force_table.csv (as every command, --out is a directory).
// Writes a table of static hydrodynamic loads of Eq. (4) (zero body rates) for the vehicle's
// coefficients, in the format `fit-coefficients` reads: the paper's one-variable-at-a-time
// sweeps of alpha, beta and delta (default) or, with --mixed, every combination. Optional
// Gaussian noise on forces [N] and moments [N m], seeded. Defaults: identification/force_table.h.
#include <filesystem>
#include <iostream>

#include "cli_support.h"
#include "command_registry.h"
#include "data_dir.h"
#include "glidetrack/identification/force_table.h"
#include "glidetrack/io/vehicle_file.h"

namespace glidetrack::app {
namespace {

struct MakeTableOptions {
  std::string vehicle;
  std::string out;
  ForceSweepSpec spec;
  bool mixed = false;
  bool quiet = false;
};

int run_make_table(MakeTableOptions opt) {
  const VehicleParams vehicle = load_vehicle_file(resolve_config(opt.vehicle, "vehicles", "vehicle"));
  if (opt.mixed) opt.spec.kind = SweepKind::kGrid;
  const double n_rows = force_table_rows(opt.spec);
  if (n_rows > kMaxForceTableRows)
    throw CLI::ValidationError("--points", "expected a table of at most 1000000 rows (speeds x points^3 with --mixed, "
                                           "speeds x 3 points without), got " +
                                               std::to_string(static_cast<long>(n_rows)) + " rows");
  try {
    validate(opt.spec);
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  const std::string table = (prepare_output_dir(opt.out) / "force_table.csv").string();
  check_output_file(table, "--out");
  const std::vector<ForceSample> rows = generate_force_table(vehicle, opt.spec);
  write_force_table(rows, table);
  if (!opt.quiet) std::cout << "wrote " << rows.size() << " rows to " << table << "\n";
  return kExitOk;
}

std::function<int()> setup(CLI::App& app) {
  auto opt = std::make_shared<MakeTableOptions>();
  CLI::App* sub = app.add_subcommand("make-force-table", "Write a synthetic static force table from a vehicle file");
  sub->add_option("vehicle", opt->vehicle, "Vehicle file, or the name of a shipped vehicle (e.g. miniglider)")->required();
  sub->add_option("--out", opt->out, "Output directory, for force_table.csv")->required();
  sub->add_option("--speeds", opt->spec.speeds, "Flow speeds [m/s]")
      ->delimiter(',')
      ->check(number_in(0.0, kMaxSweepSpeed, "a speed in (0, 100] m/s"));
  const CLI::Validator angle = number_in(0.0, kMaxSweepAngle, "an angle in (0, pi/2] rad");
  sub->add_option("--alpha-max", opt->spec.alpha_max, "Sweep alpha over [-A, A] [rad]")->check(angle);
  sub->add_option("--beta-max", opt->spec.beta_max, "Sweep beta over [-B, B] [rad]")->check(angle);
  sub->add_option("--delta-max", opt->spec.delta_max, "Sweep delta over [-D, D] [rad]")->check(angle);
  sub->add_option("--points", opt->spec.points, "Points per swept angle (>= 3)")->check(CLI::Range(3, 1000));
  sub->add_flag("--mixed", opt->mixed, "Every (alpha, beta, delta) combination instead of one-at-a-time sweeps");
  sub->add_option("--force-noise", opt->spec.force_noise, "Noise standard deviation on D, Fs, L [N]")
      ->check(finite_non_negative());
  sub->add_option("--moment-noise", opt->spec.moment_noise, "Noise standard deviation on M1, M2, M3 [N m]")
      ->check(finite_non_negative());
  add_seed_option(sub, opt->spec.seed, "the noise");
  add_quiet_flag(sub, opt->quiet);
  return [opt]() { return run_make_table(*opt); };
}

static RegisterCommand reg("make-force-table", setup);

}  // namespace
}  // namespace glidetrack::app
