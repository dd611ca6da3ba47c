// SPDX-License-Identifier: BSD-3-Clause
// Helpers of the robot tests: an in-process simulated server on its own thread, child
// processes of the CLI, and timeouts scaled for slow targets (qemu).
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "glidetrack/estimation/tank.h"
#include "glidetrack/model/glider_model.h"
#include "glidetrack/robot/sim_server.h"

extern char** environ;

namespace glidetrack::test {

/// Factor for every wall-clock timeout and bound (GLIDETRACK_TEST_TIME_SCALE, default 1;
/// scripts/cross_aarch64.sh sets it for emulation).
inline double time_scale() {
  const char* s = std::getenv("GLIDETRACK_TEST_TIME_SCALE");
  const double v = s ? std::atof(s) : 1.0;
  return v >= 1.0 ? v : 1.0;
}

inline std::string source_path(const std::string& rel) { return std::string(GLIDETRACK_SOURCE_DIR) + "/" + rel; }

inline Tank paper_tank() { return load_tank(source_path("config/tanks/paper_tank.yaml")); }

/// A SimRobotServer serving on its own thread until destroyed.
class ServerThread {
 public:
  ServerThread(const Vector12& x0, const Input& u0, SimServerSettings settings, bool noise = false,
               std::uint64_t seed = 1)
      : model_(miniglider_params()) {
    ActuatorWiring wiring;
    wiring.map = model_.params().actuator_map;
    SensorConfig sensors;
    if (!noise) sensors = sensors.noise_free();
    server_ = std::make_unique<SimRobotServer>(model_, wiring, sensors, paper_tank(), seed, x0, u0, std::move(settings), 0);
    thread_ = std::thread([this] { server_->run(stop_, 600.0 * time_scale()); });
  }
  ~ServerThread() { stop(); }
  void stop() {
    stop_.store(true);
    if (thread_.joinable()) thread_.join();
  }
  int port() const { return server_->port(); }
  /// Only after stop().
  const SimRobotServer& server() const { return *server_; }

 private:
  GliderModel model_;
  std::unique_ptr<SimRobotServer> server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

/// A child process of the CLI; killed (SIGKILL) if still running when destroyed.
class Child {
 public:
  /// Starts GLIDETRACK_CLI with args (through GLIDETRACK_TEST_EMULATOR if set), stdout and
  /// stderr to `log_path`.
  Child(const std::vector<std::string>& args, const std::string& log_path) {
    std::vector<std::string> argv;
    if (const char* emu = std::getenv("GLIDETRACK_TEST_EMULATOR"); emu && *emu) argv.emplace_back(emu);
    argv.emplace_back(GLIDETRACK_CLI);
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    if (posix_spawn(&pid_, cargv[0], &fa, nullptr, cargv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  ~Child() {
    if (pid_ > 0 && !done_) {
      ::kill(pid_, SIGKILL);
      int st = 0;
      ::waitpid(pid_, &st, 0);
    }
  }
  bool started() const { return pid_ > 0; }
  void signal(int sig) {
    if (pid_ > 0 && !done_) ::kill(pid_, sig);
  }
  /// Exit code, or -1 if it is still running after timeout_s (wall clock; 0 checks once), or
  /// 128 + signal.
  int wait(double timeout_s) {
    if (done_) return code_;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
      int st = 0;
      const pid_t r = ::waitpid(pid_, &st, WNOHANG);
      if (r == pid_) {
        done_ = true;
        code_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
        return code_;
      }
      if (std::chrono::steady_clock::now() >= end) return -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

 private:
  pid_t pid_ = -1;
  bool done_ = false;
  int code_ = -1;
};

inline std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// Lines in a file (0 if it cannot be read).
inline long count_lines(const std::string& path) {
  std::ifstream f(path);
  long n = 0;
  std::string line;
  while (std::getline(f, line)) ++n;
  return n;
}

/// Waits (bounded) for a file holding a port number written by sim-robot --port-file.
inline int wait_for_port_file(const std::string& path, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    std::ifstream f(path);
    int port = 0;
    if (f >> port && port > 0) return port;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return 0;
}

/// A fresh empty directory under the build tree's temp area.
inline std::string fresh_dir(const std::string& name) {
  const std::string dir = std::string(::testing::TempDir()) + "glidetrack_robot_" + name + "_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace glidetrack::test
