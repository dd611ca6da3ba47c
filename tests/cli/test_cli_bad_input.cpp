// SPDX-License-Identifier: BSD-3-Clause
// Bad scenario and vehicle files given to the real CLI: exit code 2, and a message on stderr
// that names the file, the line and the key path ("FILE:LINE: key.path: expected ..., got ...").
#include <gtest/gtest.h>

#include "cli_run.h"

using namespace glidetrack::testing_cli;

namespace {

const std::string kSource = GLIDETRACK_SOURCE_DIR;
const std::string kVehicle = kSource + "/config/vehicles/miniglider.yaml";

// One edit of a good file: replace `find` by `replace`; the error is expected at the key
// path `key_path`, on the line that holds `marker` in the edited file.
struct BadEdit {
  const char* name;
  std::string find;
  std::string replace;
  std::string key_path;
  std::string marker;
};

std::string apply(const std::string& text, const BadEdit& e) {
  const std::size_t at = text.find(e.find);
  if (at == std::string::npos) {
    ADD_FAILURE() << e.name << ": '" << e.find << "' not in the base file";
    return text;
  }
  std::string out = text;
  out.replace(at, e.find.size(), e.replace);
  return out;
}

// The straight-glide scenario, with its vehicle path made absolute so it can live anywhere.
std::string base_scenario() {
  std::string s = read_text(kSource + "/config/scenarios/straight_glide.yaml");
  const std::string rel = "vehicle: ../vehicles/miniglider.yaml";
  s.replace(s.find(rel), rel.size(), "vehicle: " + kVehicle);
  return s;
}

void expect_rejected(const CliResult& r, const std::string& file, int line, const std::string& key_path) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string where = file + ":" + std::to_string(line) + ": " + key_path + ": expected ";
  EXPECT_NE(r.err.find(where), std::string::npos) << "stderr should contain '" << where << "' but is:\n" << r.err;
}

const BadEdit kScenarioEdits[] = {
    {"missing key", "  step: 0.01                       # [s]\n", "", "integration.step", "integration:"},
    {"unknown key", "  method: rk4", "  substeps: 4\n  method: rk4", "integration.substeps", "substeps:"},
    {"wrong type", "step: 0.01", "step: [0.01]", "integration.step", "step:"},
    {"non-physical value", "duration: 600.0", "duration: -600.0", "duration", "duration:"},
    {"non-finite value", "duration: 600.0", "duration: .nan", "duration", "duration:"},
    {"non-increasing schedule time", "  - {t: 0.0, m0: 0.02, rp1: 0.02, delta: 0.0}",
     "  - {t: 0.0, m0: 0.02, rp1: 0.02, delta: 0.0}\n  - {t: 30.0, m0: 0.02, rp1: 0.02, delta: 0.1}\n"
     "  - {t: 30.0, m0: 0.02, rp1: 0.02, delta: 0.2}",
     "inputs[2].t", "{t: 30.0, m0: 0.02, rp1: 0.02, delta: 0.2}"},
    {"schedule not starting at 0", "{t: 0.0, m0: 0.02", "{t: 1.0, m0: 0.02", "inputs[0].t", "{t: 1.0"},
    {"input outside the actuator range", "steady_glide: {m0: 0.02,", "steady_glide: {m0: 0.03,",
     "initial_state.steady_glide.m0", "steady_glide:"},
    {"no steady glide for the inputs", "steady_glide: {m0: 0.02, rp1: 0.02}", "steady_glide: {m0: 0.02, rp1: 0.0}",
     "initial_state.steady_glide", "steady_glide:"},
    {"unknown integrator", "method: rk4", "method: euler", "integration.method", "method:"},
    {"control period not a multiple of the step", "control_period: 0.1 ", "control_period: 0.015 ",
     "control_period", "control_period:"},
    {"limits with min above max", "duration: 600.0", "duration: 600.0\nactuator_limits: {delta: {min: 1.0, max: -1.0}}",
     "actuator_limits.delta.max", "actuator_limits:"},
};

const BadEdit kVehicleEdits[] = {
    {"missing key", "  C_L0: {value: 0.588, unit: \"1\"}               # lift at zero incidence\n", "",
     "hydrodynamics.C_L0", "hydrodynamics:"},
    {"unknown key", "  m3: {value: 8.291, unit: kg}", "  m3: {value: 8.291, unit: kg}\n  m4: {value: 1.0, unit: kg}",
     "mass.m4", "m4:"},
    {"wrong type", "m1: {value: 15.011, unit: kg}", "m1: {value: heavy, unit: kg}", "mass.m1.value", "m1:"},
    {"non-physical value", "m1: {value: 15.011, unit: kg}", "m1: {value: -15.011, unit: kg}", "mass.m1.value", "m1:"},
    {"non-finite value", "rho: {value: 992.2,", "rho: {value: .inf,", "environment.rho.value", "rho:"},
    {"wrong unit", "J1: {value: 0.801, unit: kg m^2}", "J1: {value: 0.801, unit: g cm^2}", "inertia.J1.unit", "J1:"},
    {"value without unit", "m2: {value: 6.077, unit: kg}", "m2: 6.077", "mass.m2", "m2:"},
};

}  // namespace

TEST(CliBadInput, EveryBadScenarioIsRejectedWithFileLineAndKey) {
  const std::string base = base_scenario();
  for (const BadEdit& e : kScenarioEdits) {
    SCOPED_TRACE(e.name);
    // Given the straight-glide scenario with one bad edit
    TempDir dir;
    const std::string text = apply(base, e);
    const std::string file = dir.file("bad_scenario.yaml");
    write_text(file, text);
    // When it is simulated
    const CliResult r = run_cli({"simulate", file, "--out", dir.file("out")}, dir);
    // Then the CLI exits with 2 and names the file, the line and the key; nothing was run
    expect_rejected(r, file, line_of(text, e.marker), e.key_path);
    EXPECT_FALSE(std::filesystem::exists(dir.file("out/log.csv")));
  }
}

TEST(CliBadInput, EveryBadVehicleFileIsRejectedByGlideAndBySimulate) {
  const std::string base = read_text(kVehicle);
  for (const BadEdit& e : kVehicleEdits) {
    SCOPED_TRACE(e.name);
    // Given the Miniglider file with one bad edit, and a scenario that uses it
    TempDir dir;
    const std::string text = apply(base, e);
    const std::string vehicle = dir.file("bad_vehicle.yaml");
    write_text(vehicle, text);
    std::string scenario = base_scenario();
    scenario.replace(scenario.find(kVehicle), kVehicle.size(), "bad_vehicle.yaml");
    write_text(dir.file("scenario.yaml"), scenario);
    const int line = line_of(text, e.marker);
    // When the steady glide is asked for with that vehicle
    // Then the CLI exits with 2 and names the vehicle file, the line and the key
    expect_rejected(run_cli({"glide", "--m0", "0.02", "--rp1", "0.02", "--vehicle", vehicle}, dir), vehicle, line,
                    e.key_path);
    // and the same happens when a scenario names the vehicle (relative to the scenario)
    expect_rejected(run_cli({"simulate", dir.file("scenario.yaml"), "--out", dir.file("out")}, dir), vehicle, line,
                    e.key_path);
  }
}

TEST(CliBadInput, YamlSyntaxErrorsReportTheParsersLine) {
  TempDir dir;
  std::string text = base_scenario();
  text.replace(text.find("step: 0.01"), 10, "step: [0.01");
  const std::string file = dir.file("syntax.yaml");
  write_text(file, text);
  const CliResult r = run_cli({"simulate", file, "--out", dir.file("out")}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(file + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("syntax error"), std::string::npos) << r.err;
}

TEST(CliBadInput, MissingFilesAndBadArgumentsExitWith2) {
  TempDir dir;
  CliResult r = run_cli({"simulate", dir.file("nowhere.yaml"), "--out", dir.file("out")}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir.file("nowhere.yaml")), std::string::npos) << r.err;
  r = run_cli({"simulate", kSource + "/config/scenarios/straight_glide.yaml"}, dir);  // no --out
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli({"glide", "--m0", "0.02"}, dir);  // no --rp1
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli({"glide", "--m0", "nan", "--rp1", "0.02"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli({"glide", "--inverse", "--glide-angle", "-0.7"}, dir);  // no --speed
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli({"glide", "--m0", "abc", "--rp1", "0.02"}, dir);
  EXPECT_EQ(r.exit_code, 2);
}

namespace {

const std::string kSeawing = kSource + "/config/vehicles/seawing.yaml";

const BadEdit kRigidVehicleEdits[] = {
    {"coefficient of the other form", "  K_D0: {value: 7.19, unit: kg/m}",
     "  K_D0: {value: 7.19, unit: kg/m}\n  C_D0: {value: 0.3, unit: \"1\"}", "hydrodynamics.C_D0", "C_D0:"},
    {"dimensional unit of another coefficient", "K_D: {value: 386.29, unit: kg/(m rad^2)}",
     "K_D: {value: 386.29, unit: kg/m}", "hydrodynamics.K_D.unit", "K_D:"},
    {"non-physical hull mass", "hull_mass: {value: 54.28, unit: kg}", "hull_mass: {value: -54.28, unit: kg}",
     "body.hull_mass.value", "hull_mass:"},
    {"a buoyancy the ballast cannot give", "    min: {value: -0.5, unit: kg}", "    min: {value: -70, unit: kg}",
     "actuators.buoyancy.min", "min: {value: -70"},
    {"movable mass without its mass", "    mass: {value: 11, unit: kg}\n", "", "actuators.shifting_mass.mass",
     "shifting_mass:"},
};

}  // namespace

TEST(CliBadInput, EveryBadRigidBodyVehicleFileIsRejectedAtItsKey) {
  const std::string base = read_text(kSeawing);
  for (const BadEdit& e : kRigidVehicleEdits) {
    SCOPED_TRACE(e.name);
    // Given Seawing's file with one bad edit
    TempDir dir;
    const std::string text = apply(base, e);
    const std::string vehicle = dir.file("bad_vehicle.yaml");
    write_text(vehicle, text);
    // When its steady glide is asked for, then the CLI exits 2 naming the file, line and key
    expect_rejected(run_cli({"glide", "--m0", "0.3", "--rp1", "0.02", "--vehicle", vehicle}, dir), vehicle,
                    line_of(text, e.marker), e.key_path);
  }
}

TEST(CliBadInput, AVehicleWithoutTheActuatorItsControllersSteerWithIsRefused) {
  // Given Seawing's benchmark flown by a Seawing without its rolling mass, so that nothing steers
  TempDir dir;
  std::string vehicle = read_text(kSeawing);
  vehicle.erase(vehicle.find("  rolling_mass:"));
  write_text(dir.file("seawing_no_roll.yaml"), vehicle);
  std::string bench = read_text(kSource + "/config/benchmarks/seawing.yaml");
  bench.replace(bench.find("vehicle: ../vehicles/seawing.yaml"), 33, "vehicle: seawing_no_roll.yaml");
  bench.replace(bench.find("../controllers/seawing.yaml"), 27, kSource + "/config/controllers/seawing.yaml");
  write_text(dir.file("bench.yaml"), bench);
  // When it is run, then it is refused before any case runs, at the first preset, with its line
  const CliResult r = run_cli({"benchmark", dir.file("bench.yaml"), "--out", dir.file("out"), "--quiet"}, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string presets = kSource + "/config/controllers/seawing.yaml";
  EXPECT_NE(r.err.find(presets + ":" + std::to_string(line_of(read_text(presets), "  proposed:")) +
                       ": controllers.proposed: expected a vehicle with a tail or a rolling mass"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/summary.md")));
  // and Seawing itself with the Miniglider's presets, whose sideslip channel steers with a tail,
  // is refused at that preset's yaw key
  bench = read_text(kSource + "/config/benchmarks/seawing.yaml");
  bench.replace(bench.find("vehicle: ../vehicles/seawing.yaml"), 33, "vehicle: " + kSeawing);
  bench.replace(bench.find("../controllers/seawing.yaml"), 27, kSource + "/config/controllers/experiment.yaml");
  write_text(dir.file("bench2.yaml"), bench);
  const CliResult r2 = run_cli({"benchmark", dir.file("bench2.yaml"), "--out", dir.file("out2"), "--quiet"}, dir);
  EXPECT_EQ(r2.exit_code, 2) << r2.err;
  EXPECT_NE(r2.err.find("controllers.proposed_sideslip.yaw: expected yaw: turn_rate"), std::string::npos) << r2.err;
}
