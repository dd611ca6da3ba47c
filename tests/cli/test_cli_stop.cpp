// SPDX-License-Identifier: BSD-3-Clause
// Runs that stop early: SIGINT/SIGTERM end simulate, study, identify, benchmark, path-benchmark
// and mission with every log row complete, run.json saying stop_reason "interrupted", and exit
// 128 + the signal; a log that cannot be written (file-size limit, as on a full disk) ends the
// run with exit 1, the log valid to its last complete row and stop_reason "write_error".
//
// Timing is used only to wait until a run is under way and as a hang guard: the verdicts are
// the exit code, the files and their contents.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <regex>
#include <string>
#include <thread>

#include "cli_run.h"

using namespace glidetrack::testing_cli;

namespace {

const std::string kSource = GLIDETRACK_SOURCE_DIR;

double time_scale() {
  const char* s = std::getenv("GLIDETRACK_TEST_TIME_SCALE");
  const double v = s ? std::atof(s) : 1.0;
  return v >= 1.0 ? v : 1.0;
}

// The CLI as a child process in `dir`, stdout and stderr to files there, optionally with a
// file-size limit [bytes] (SIGXFSZ ignored, so writes past it fail with EFBIG).
class Cli {
 public:
  Cli(const std::vector<std::string>& args, const std::string& dir, rlim_t file_size_limit = RLIM_INFINITY)
      : dir_(dir) {
    std::vector<std::string> argv_s = {GLIDETRACK_CLI};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_ = fork();
    if (pid_ == 0) {
      if (chdir(dir.c_str()) != 0) _exit(126);
      const int out = open("stdout.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = open("stderr.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (out < 0 || err < 0) _exit(126);
      dup2(out, 1);
      dup2(err, 2);
      if (file_size_limit != RLIM_INFINITY) {
        signal(SIGXFSZ, SIG_IGN);
        rlimit r{file_size_limit, file_size_limit};
        setrlimit(RLIMIT_FSIZE, &r);
      }
      execv(argv[0], argv.data());
      _exit(127);
    }
  }
  ~Cli() {
    if (pid_ > 0 && code_ == -2) {
      kill(pid_, SIGKILL);
      int st = 0;
      waitpid(pid_, &st, 0);
    }
  }
  void signal_it(int sig) { kill(pid_, sig); }
  /// Waits (bounded) until the process catches `sig` (its handler installed: the SigCgt mask of
  /// /proc/PID/status), so a signal sent then cannot end it by the default action instead.
  bool wait_until_catching(int sig, double timeout_s) const {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    const std::string status = "/proc/" + std::to_string(pid_) + "/status";
    while (std::chrono::steady_clock::now() < end) {
      std::ifstream in(status);
      std::string line;
      while (std::getline(in, line))
        if (line.rfind("SigCgt:", 0) == 0) {
          const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
          if (mask & (1ULL << (sig - 1))) return true;
        }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }
  /// Exit code (128 + N for signal N), or -1 if still running after the hang guard.
  int wait(double hang_guard_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(hang_guard_s);
    while (code_ == -2 && std::chrono::steady_clock::now() < end) {
      int st = 0;
      if (waitpid(pid_, &st, WNOHANG) == pid_) code_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      else std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return code_ == -2 ? -1 : code_;
  }
  std::string err() const { return read_text(dir_ + "/stderr.txt"); }

 private:
  std::string dir_;
  pid_t pid_ = -1;
  int code_ = -2;
};

// Waits (bounded) until `path` holds at least `bytes` bytes.
bool wait_for_bytes(const std::string& path, std::uintmax_t bytes, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    std::error_code ec;
    if (std::filesystem::file_size(path, ec) >= bytes && !ec) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// Every line of a CSV log has the header's number of fields and ends with a newline.
// Returns the number of rows.
long complete_rows(const std::string& path) {
  const std::string text = read_text(path);
  EXPECT_FALSE(text.empty()) << path;
  if (text.empty()) return 0;
  EXPECT_EQ(text.back(), '\n') << path << " ends in a torn row";
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const long fields = std::count(line.begin(), line.end(), ',') + 1;
  long rows = 0;
  while (std::getline(in, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ',') + 1, fields) << path << " row " << rows + 1;
    ++rows;
  }
  return rows;
}

long json_long(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": ([0-9]+)"))) return -1;
  return std::stol(m[1].str());
}

std::string long_scenario(const std::string& duration) {
  std::string s = read_text(kSource + "/config/scenarios/straight_glide.yaml");
  s.replace(s.find("../vehicles/"), 12, kSource + "/config/vehicles/");
  s.replace(s.find("duration: 600.0"), 15, "duration: " + duration);
  return s;
}

}  // namespace

TEST(CliStop, SigtermEndsSimulateWithCompleteRowsAndRunJson) {
  TempDir dir;
  write_text(dir.file("s.yaml"), long_scenario("100000"));
  Cli cli({"simulate", "s.yaml", "--out", "out"}, dir.path());
  ASSERT_TRUE(wait_for_bytes(dir.file("out/log.csv"), 200000, 60.0 * time_scale())) << cli.err();
  cli.signal_it(SIGTERM);
  EXPECT_EQ(cli.wait(60.0 * time_scale()), 143) << cli.err();
  const std::string info = read_text(dir.file("out/run.json"));
  EXPECT_NE(info.find("\"stop_reason\": \"interrupted\""), std::string::npos) << info;
  const long rows = complete_rows(dir.file("out/log.csv"));
  EXPECT_GT(rows, 100);
  EXPECT_EQ(json_long(info, "control_steps"), rows);
  EXPECT_EQ(json_long(info, "log_rows"), rows);
}

TEST(CliStop, SigintEndsAStudyWithEveryLogCompleteAndRunJson) {
  TempDir dir;
  Cli cli({"study", kSource + "/config/studies/paper_simulation.yaml", "--out", "out", "--no-plots", "--threads", "2"},
          dir.path());
  ASSERT_TRUE(wait_for_bytes(dir.file("out/linear/proposed/log.csv"), 100000, 120.0 * time_scale())) << cli.err();
  cli.signal_it(SIGINT);
  EXPECT_EQ(cli.wait(60.0 * time_scale()), 130) << cli.err();
  const std::string info = read_text(dir.file("out/run.json"));
  EXPECT_NE(info.find("\"stop_reason\": \"interrupted\""), std::string::npos) << info;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir.file("out")))
    if (e.path().filename() == "log.csv" && std::filesystem::file_size(e.path()) > 0) complete_rows(e.path().string());
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/table.md")));
}

TEST(CliStop, SigtermEndsIdentifyWithRunJson) {
  TempDir dir;
  std::string run = read_text(kSource + "/tests/data/identification/quick_synthetic.yaml");
  run = std::regex_replace(run, std::regex("\\.\\./\\.\\./\\.\\./"), kSource + "/");
  run = std::regex_replace(run, std::regex("max_iterations: 5"), "max_iterations: 100000\n  stagnation_iterations: 0");
  write_text(dir.file("run.yaml"), run);
  Cli cli({"identify", "run.yaml", "--out", "out", "--no-plots", "--threads", "2"}, dir.path());
  // Under way: the second synthetic log is being written, and the swarm of 10^5 iterations
  // follows it (stderr is not a terminal, so there is no progress line to wait for).
  ASSERT_TRUE(wait_for_bytes(dir.file("out/logs/spiral.csv"), 1, 120.0 * time_scale())) << cli.err();
  cli.signal_it(SIGTERM);
  EXPECT_EQ(cli.wait(60.0 * time_scale()), 143) << cli.err();
  const std::string info = read_text(dir.file("out/run.json"));
  EXPECT_NE(info.find("\"stop_reason\": \"interrupted\""), std::string::npos) << info;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/vehicle.yaml")));
}

TEST(CliStop, AFullDiskEndsSimulateWithExitOneAndTheLogValidToItsLastRow) {
  // The file-size limit makes a write fail with EFBIG part-way through a buffer, as ENOSPC
  // does on a full disk.
  TempDir dir;
  write_text(dir.file("s.yaml"), long_scenario("600.0"));
  Cli cli({"simulate", "s.yaml", "--out", "out"}, dir.path(), 100000);
  EXPECT_EQ(cli.wait(120.0 * time_scale()), 1) << cli.err();
  EXPECT_NE(cli.err().find("cannot write out/log.csv: File too large"), std::string::npos) << cli.err();
  const long rows = complete_rows(dir.file("out/log.csv"));
  EXPECT_GT(rows, 10);
  EXPECT_LT(rows, 6001);
  EXPECT_LE(std::filesystem::file_size(dir.file("out/log.csv")), 100000u);
  const std::string info = read_text(dir.file("out/run.json"));
  EXPECT_NE(info.find("\"stop_reason\": \"write_error\""), std::string::npos) << info;
  EXPECT_EQ(json_long(info, "log_rows"), rows);
  EXPECT_EQ(json_long(info, "control_steps"), rows);
  EXPECT_EQ(cli.err().find("wrote"), std::string::npos);
}

TEST(CliStop, ALogOnDevFullIsAFailedRunNotASuccess) {
  TempDir dir;
  write_text(dir.file("s.yaml"), long_scenario("600.0"));
  std::filesystem::create_directories(dir.file("out"));
  std::filesystem::create_symlink("/dev/full", dir.file("out/log.csv"));
  Cli cli({"simulate", "s.yaml", "--out", "out"}, dir.path());
  EXPECT_EQ(cli.wait(60.0 * time_scale()), 1) << cli.err();
  EXPECT_NE(cli.err().find("No space left on device"), std::string::npos) << cli.err();
  EXPECT_EQ(read_text(dir.file("stdout.txt")).find("wrote"), std::string::npos);
  const std::string info = read_text(dir.file("out/run.json"));
  EXPECT_NE(info.find("\"stop_reason\": \"write_error\""), std::string::npos) << info;
  EXPECT_EQ(json_long(info, "control_steps"), 0);
}

TEST(CliStop, SigintEndsABenchmarkWithRunJsonAndNoPartialReport) {
  TempDir dir;
  Cli cli({"benchmark", kSource + "/config/benchmarks/tracking.yaml", "--out", "out", "--no-plots", "--threads", "2"},
          dir.path());
  // Under way: the output directory is made after the signal handlers are installed, and the
  // 500 cases of the test split take minutes.
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(60.0 * time_scale());
  while (!std::filesystem::is_directory(dir.file("out")) && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(std::filesystem::is_directory(dir.file("out"))) << cli.err();
  cli.signal_it(SIGINT);
  EXPECT_EQ(cli.wait(60.0 * time_scale()), 130) << cli.err();
  const std::string info = read_text(dir.file("out/run.json"));
  EXPECT_NE(info.find("\"stop_reason\": \"interrupted\""), std::string::npos) << info;
  EXPECT_NE(info.find("summary.md and cases.csv not written"), std::string::npos) << info;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/summary.md")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/cases.csv")));
}

TEST(CliStop, SigtermEndsAPathBenchmarkWithRunJsonAndNoPartialReport) {
  TempDir dir;
  Cli cli({"path-benchmark", kSource + "/config/benchmarks/paths_miniglider.yaml", "--out", "out", "--threads", "2"},
          dir.path());
  // Under way: the 60 missions of the test split take tens of seconds.
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(60.0 * time_scale());
  while (!std::filesystem::is_directory(dir.file("out")) && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(std::filesystem::is_directory(dir.file("out"))) << cli.err();
  cli.signal_it(SIGTERM);
  EXPECT_EQ(cli.wait(60.0 * time_scale()), 143) << cli.err();
  const std::string info = read_text(dir.file("out/run.json"));
  EXPECT_NE(info.find("\"stop_reason\": \"interrupted\""), std::string::npos) << info;
  EXPECT_NE(info.find("report.md and cases.csv not written"), std::string::npos) << info;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/report.md")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/cases.csv")));
}

TEST(CliStop, SigintEndsAMissionWithEveryLogCompleteAndRunJson) {
  TempDir dir;
  Cli cli({"mission", kSource + "/config/missions/seawing_survey.yaml", "--out", "out", "--no-plots"}, dir.path());
  // Under way: the first law's log has rows.
  ASSERT_TRUE(wait_for_bytes(dir.file("out/alos/log.csv"), 1 << 16, 60.0 * time_scale())) << cli.err();
  cli.signal_it(SIGINT);
  EXPECT_EQ(cli.wait(60.0 * time_scale()), 130) << cli.err();
  EXPECT_GT(complete_rows(dir.file("out/alos/log.csv")), 0);
  const std::string info = read_text(dir.file("out/run.json"));
  EXPECT_NE(info.find("\"stop_reason\": \"interrupted\""), std::string::npos) << info;
}

TEST(CliStop, SigtermEndsFeasibilityAtItsNextPoll) {
  // Given a check of 10^6 samples (an equilibrium solve each: seconds of work),
  TempDir dir;
  Cli cli({"feasibility", "--reference", "eq21", "--duration", "1000000", "--step", "1"}, dir.path());
  ASSERT_TRUE(cli.wait_until_catching(SIGTERM, 60.0 * time_scale())) << cli.err();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  // when SIGTERM arrives, then the check stops at its next poll with exit 143, having
  // handled the signal (its message), well before it would have finished.
  // The check polls every 1024 samples; the time from signal to exit is reported, not judged
  // (a loaded machine may stretch it).
  const auto sent = std::chrono::steady_clock::now();
  cli.signal_it(SIGTERM);
  EXPECT_EQ(cli.wait(60.0 * time_scale()), 143) << cli.err();
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  RecordProperty("seconds_from_signal_to_exit", std::to_string(took));
  std::printf("feasibility exited %.3f s after SIGTERM\n", took);
  EXPECT_NE(cli.err().find("interrupted by signal 15"), std::string::npos) << cli.err();
}
