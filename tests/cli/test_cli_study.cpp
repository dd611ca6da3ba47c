// SPDX-License-Identifier: BSD-3-Clause
// `glidetrack study`: bad experiment inputs (tag layout, sensor noise, unknown keys) exit 2
// with the file, key path and line; a short simulation study writes its files.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <regex>

#include "cli_run.h"
#include "glidetrack/io/json.h"
#include "glidetrack/io/sha256.h"

using namespace glidetrack::testing_cli;

namespace {

std::string src(const std::string& rel) { return std::string(GLIDETRACK_SOURCE_DIR) + "/" + rel; }

// An experiment study in `dir` whose tank and sensor files are local copies, edited by `edit`.
std::string experiment_with(const TempDir& dir, const std::string& tank_text, const std::string& sensor_text) {
  std::string study = read_text(src("config/studies/paper_experiment.yaml"));
  auto replace = [&](const std::string& a, const std::string& b) { study = std::regex_replace(study, std::regex(a), b); };
  replace("\\.\\./vehicles/", src("config/vehicles/"));
  replace("\\.\\./controllers/", src("config/controllers/"));
  replace("\\.\\./sensors/estimator\\.yaml", src("config/sensors/estimator.yaml"));
  replace("\\.\\./tanks/paper_tank\\.yaml", "tank.yaml");
  replace("\\.\\./sensors/default\\.yaml", "sensors.yaml");
  write_text(dir.file("tank.yaml"), tank_text);
  write_text(dir.file("sensors.yaml"), sensor_text);
  write_text(dir.file("study.yaml"), study);
  return dir.file("study.yaml");
}

}  // namespace

TEST(CliStudy, DuplicateTagIdIsABadInput) {
  TempDir dir;
  const std::string tank = std::regex_replace(read_text(src("config/tanks/paper_tank.yaml")),
                                              std::regex("\\{id: 1,"), "{id: 0,");
  const std::string study = experiment_with(dir, tank, read_text(src("config/sensors/default.yaml")));
  const CliResult r = run_cli({"study", study, "--out", dir.file("out"), "--no-plots"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("tank.yaml:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("tags[1].id"), std::string::npos) << r.err;
}

TEST(CliStudy, NegativeSensorNoiseIsABadInput) {
  TempDir dir;
  const std::string sensors = std::regex_replace(read_text(src("config/sensors/default.yaml")),
                                                 std::regex("position_sigma0: 0\\.01"), "position_sigma0: -0.01");
  const std::string study = experiment_with(dir, read_text(src("config/tanks/paper_tank.yaml")), sensors);
  const CliResult r = run_cli({"study", study, "--out", dir.file("out"), "--no-plots"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("sensors.yaml:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("camera.noise.position_sigma0"), std::string::npos) << r.err;
}

TEST(CliStudy, ShortSimulationStudyWritesTableRmsLogsAndFigures) {
  TempDir dir;
  std::string study = read_text(src("config/studies/paper_simulation.yaml"));
  study = std::regex_replace(study, std::regex("\\.\\./"), src("config/"));
  study = std::regex_replace(study, std::regex("duration: 600\\.0"), "duration: 30.0");
  write_text(dir.file("study.yaml"), study);
  const CliResult r = run_cli({"study", dir.file("study.yaml"), "--out", dir.file("out")}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* png : {"out/linear.png", "out/sawtooth.png"}) {
    const std::string bytes = read_text(dir.file(png));
    ASSERT_GT(bytes.size(), 10000u) << png;
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << png;
  }
  const glidetrack::Json rms = glidetrack::Json::parse(read_text(dir.file("out/rms.json")));
  EXPECT_TRUE(rms["linear"]["proposed"]["e_z"].is_number());
  EXPECT_TRUE(rms["sawtooth"]["pid"]["completed"].get<bool>());
  EXPECT_NE(read_text(dir.file("out/table.md")).find("(3.4910)"), std::string::npos);
  const std::string log = read_text(dir.file("out/sawtooth/pid/log.csv"));
  EXPECT_EQ(log.substr(0, log.find('\n')),
            "t,x,y,z,phi,theta,psi,v1,v2,v3,w1,w2,w3,m0,rp1,delta,m0_cmd,rp1_cmd,delta_cmd,x_d,y_d,z_d,theta_d,e_rho,e_z,"
            "e_theta,xi,e_psi,euler_limit");
  // run.json names the study kind, the build, and every file the study read with its hash
  const glidetrack::Json run = glidetrack::Json::parse(read_text(dir.file("out/run.json")));
  EXPECT_EQ(run["kind"].get<std::string>(), "simulation");
  EXPECT_EQ(run["runs"].get<int>(), 16);  // 2 references x 8 controllers
  // and the vehicle's actuators, whose ranges the figures draw: the Sec. 4.1 limits, in SI units
  EXPECT_EQ(run["actuators"].dump(),
            R"({"m0":{"unit":"kg","min":-0.0279,"max":0.0225,"rate":0.00172,"time_constant":0},)"
            R"("rp1":{"unit":"m","min":-0.0555,"max":0.0445,"rate":0.0125,"time_constant":0},)"
            R"("delta":{"unit":"rad","min":-1.92,"max":1.92,"rate":1.05,"time_constant":0}})");
  EXPECT_EQ(run["plots"].get<std::string>(), "written");
  // and how long each run was: its log's rows and last time, summed and maxed for the study
  ASSERT_EQ(run["run_results"].size(), 16u) << run.dump();
  long rows = 0;
  for (const auto& one : run["run_results"]) {
    const std::string text = read_text(dir.file("out/" + one["log"].get<std::string>()));
    const long n = static_cast<long>(std::count(text.begin(), text.end(), '\n')) - 1;
    EXPECT_EQ(one["control_steps"].get<long>(), n) << one.dump();
    EXPECT_EQ(one["control_steps"].get<long>(), 3001) << one.dump();  // t = 0, 0.01, ..., 30 s
    EXPECT_DOUBLE_EQ(one["t_end"].get<double>(), 30.0) << one.dump();
    EXPECT_EQ(one["stop_reason"].get<std::string>(), "completed");
    rows += n;
  }
  EXPECT_EQ(run["control_steps"].get<long>(), rows);
  EXPECT_DOUBLE_EQ(run["t_end"].get<double>(), 30.0);
  for (const char* key : {"git_commit", "build_type", "compiler"}) EXPECT_FALSE(run[key].get<std::string>().empty()) << key;
  std::map<std::string, std::string> hashes;
  for (const auto& f : run["input_files"]) hashes[f["path"].get<std::string>()] = f["sha256"].get<std::string>();
  for (const std::string& file :
       {dir.file("study.yaml"), src("config/vehicles/miniglider.yaml"), src("config/controllers/simulation.yaml")}) {
    ASSERT_TRUE(hashes.count(file)) << file << " not in " << run["input_files"].dump();
    EXPECT_EQ(hashes[file], glidetrack::sha256_file_hex(file)) << file;
  }
}

TEST(CliFeasibility, LinearGlideIsFlyableAndEq21IsNot) {
  TempDir dir;
  const CliResult ok = run_cli({"feasibility", "--reference", "linear_glide"}, dir);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("flyable in steady glide within the limits"), std::string::npos) << ok.out;
  const CliResult bad = run_cli({"feasibility", "--reference", "eq21", "--duration", "420"}, dir);
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.out.find("no steady glide"), std::string::npos) << bad.out;
  const CliResult unknown = run_cli({"feasibility", "--reference", "nope"}, dir);
  EXPECT_EQ(unknown.exit_code, 2);
}
