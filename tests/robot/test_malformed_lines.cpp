// SPDX-License-Identifier: BSD-3-Clause
// 10^5 random and malformed reply lines fed to the whole runtime (link, parser, estimator,
// controller, failsafe, command formatting) by a hostile fake server: nothing crashes and no
// command with a non-finite or out-of-range value is ever sent.
//
// The server says its clock is stepped, so the runtime's link is in lock step and every read
// waits for its reply: the lines are the same, in the same order, however fast the machine
// runs. Only a hang guard bounds the wall-clock time.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "glidetrack/robot/failsafe.h"
#include "glidetrack/robot/robot_runtime.h"
#include "glidetrack/util/random.h"
#include "robot_pipeline.h"

using namespace glidetrack;
using namespace glidetrack::test;

namespace {

// One random reply: plausible, extreme, non-finite or malformed.
std::string random_reply(Rng& rng, bool allow_non_finite) {
  const double u = rng.uniform();
  auto num = [&](double lo, double hi) { return std::to_string(rng.uniform(lo, hi)); };
  auto extreme = [&]() -> std::string {
    static const char* v[] = {"1e308", "-1e308", "1e-308", "4.9e-324", "-0", "1.7976931348623157e308", "1e19", "-1e19"};
    return v[static_cast<int>(rng.uniform() * 8.0) % 8];
  };
  std::string s;
  const int n = 1 + static_cast<int>(rng.uniform() * 6.0);  // 1, 3 or 1+6k numbers fit some channel
  if (u < 0.30) {  // plausible values, shapes of every channel
    const int shape = static_cast<int>(rng.uniform() * 4.0);
    if (shape == 0) return num(0.0, 1.2);
    if (shape == 1) return num(-3.2, 3.2) + "," + num(-1.5, 1.5) + "," + num(-3.2, 3.2);
    if (shape == 2) return num(0.0, 100.0) + "," + num(0.0, 100.0) + "," + num(-110.0, 110.0) + ",";
    const int k = static_cast<int>(rng.uniform() * 3.0);
    s = std::to_string(k);
    for (int i = 0; i < k; ++i)
      s += "," + std::to_string(i) + "," + num(0.1, 4.0) + "," + num(-2.3, 2.3) + "," + num(-1.5, 1.5) + "," +
           num(0.0, 1.2) + "," + num(-3.2, 3.2);
    return s;
  }
  if (u < 0.45) {  // extreme but finite
    for (int i = 0; i < (n > 3 ? 3 : n); ++i) s += (i ? "," : "") + extreme();
    return s;
  }
  if (u < 0.50 && allow_non_finite) {
    static const char* v[] = {"nan", "inf", "-inf", "NaN", "infinity", "nan(0x1)"};
    for (int i = 0; i < 3; ++i) s += (i ? "," : "") + (rng.uniform() < 0.5 ? std::string(v[i % 6]) : num(-1, 1));
    return s;
  }
  if (u < 0.60) {  // wrong counts
    for (int i = 0; i < n + 3; ++i) s += (i ? "," : "") + num(-10, 10);
    return s;
  }
  if (u < 0.65) return "not available";
  if (u < 0.70) return "";
  if (u < 0.72) return std::string(5000, '9');  // overlong
  // random bytes (no newline: one reply stays one line; embedded CR and NUL allowed)
  const int len = static_cast<int>(rng.uniform() * 60.0);
  for (int i = 0; i < len; ++i) {
    char c = static_cast<char>(static_cast<int>(rng.uniform() * 256.0));
    if (c == '\n') c = '\r';
    s.push_back(c);
  }
  return s;
}

// A server that answers every read with a random line and checks every command.
class HostileServer {
 public:
  HostileServer(long target_lines, bool allow_non_finite)
      : listener_(TcpListener::loopback(0)), target_(target_lines), allow_nan_(allow_non_finite) {
    thread_ = std::thread([this] { serve(); });
  }
  ~HostileServer() {
    quit_.store(true);
    thread_.join();
  }
  int port() const { return listener_.port(); }
  long lines_sent() const { return sent_.load(); }
  long commands() const { return commands_.load(); }
  long bad_commands() const { return bad_.load(); }
  const std::atomic<int>& stop_flag() const { return stop_; }

 private:
  void serve() {
    Rng rng(12345);
    while (!quit_.load()) {
      TcpStream c = listener_.accept();
      if (!c.valid()) {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        continue;
      }
      for (;;) {
        LineResult k;
        std::string_view line;
        const IoStatus s = c.read_line(k, line, monotonic_now() + 0.2);
        if (quit_.load()) return;
        if (s == IoStatus::kTimeout) continue;
        if (s != IoStatus::kOk) break;
        if (k != LineResult::kLine) continue;
        const std::string l(line);
        std::string reply;
        if (l == "R,clock,") {
          reply = "0,1,1";  // a stepped server at t = 0, so the runtime runs flat out
        } else if (l.rfind("R,", 0) == 0) {
          reply = random_reply(rng, allow_nan_);
          if (sent_.fetch_add(1) + 1 >= target_) stop_.store(1);
        } else if (l.rfind("S,inputsPos,", 0) == 0) {
          const ServerRequest r = parse_request(l);
          commands_.fetch_add(1);
          const bool ok = r.kind == RequestKind::kSetInputs && r.finite && r.actuators.mass_pct >= 0.0 &&
                          r.actuators.mass_pct <= 100.0 && r.actuators.pump_pct >= 0.0 &&
                          r.actuators.pump_pct <= 100.0 && std::abs(r.actuators.servo_deg) <= 115.0;
          if (!ok) bad_.fetch_add(1);
          continue;
        } else {
          continue;  // steps
        }
        reply += "\n";
        if (c.send_all(reply, monotonic_now() + 1.0) != IoStatus::kOk) break;
      }
    }
  }

  TcpListener listener_;
  long target_;
  bool allow_nan_;
  std::atomic<long> sent_{0}, commands_{0}, bad_{0};
  std::atomic<int> stop_{0};
  std::atomic<bool> quit_{false};
  std::thread thread_;
};

// A guard against a hang, not a time window: far beyond the few seconds the lines take.
double hang_guard() { return 800.0; }

// Runs the runtime against the server, restarting it after each failsafe, until the server
// has sent its lines. Returns the number of runs.
long feed(HostileServer& srv, const FailsafeSettings& fs) {
  long runs = 0;
  const std::vector<std::string> reasons = failsafe_reason_names();
  std::vector<long> by_reason(reasons.size(), 0);
  const double end = monotonic_now() + hang_guard();
  Pipeline p(fs);  // each run resets the estimator, the controller and the failsafe
  const TextProtocol protocol;
  while (srv.stop_flag().load() == 0) {
    if (monotonic_now() > end) {
      ADD_FAILURE() << "hang: " << srv.lines_sent() << " lines after " << hang_guard() << " s";
      break;
    }
    LinkSettings ls;
    ls.port = srv.port();
    ls.connect_timeout = 60.0;  // also the wait for the clock reply: the server thread may be busy
    RobotLink link(protocol, ls);
    RuntimeSettings rs;
    rs.clock = ClockSource::kServer;
    // Longer than any run here (each ends at a failsafe within the 10^4 cycles its lines allow);
    // the runtime reserves its timing statistics for the whole duration.
    rs.duration = 1e4;
    rs.reconnect_attempts = 0;
    RobotRuntime runtime(link, p.cycle, rs);
    State x0;
    x0.x = eq21_launch();
    const RuntimeResult r = runtime.run(x0, Input{}, srv.stop_flag());
    EXPECT_GT(r.cycles, 0);
    const auto code = static_cast<std::size_t>(r.failsafe);
    EXPECT_LT(code, by_reason.size());
    if (code < by_reason.size()) ++by_reason[code];
    ++runs;
  }
  std::printf("failsafe reasons over %ld runs:", runs);
  for (std::size_t i = 0; i < by_reason.size(); ++i)
    if (by_reason[i]) std::printf(" %s %ld", reasons[i].c_str(), by_reason[i]);
  std::printf("\n");
  return runs;
}

}  // namespace

TEST(MalformedLines, HundredThousandHostileLinesNeverYieldANonFiniteCommand) {
  // Given a server that answers 5 * 10^4 reads with random lines, NaN and infinity included,
  // and the default failsafe (each latch ends a run; the runtime is then started again)
  long runs_a = 0, runs_b = 0;
  {
    HostileServer srv(50000, true);
    FailsafeSettings fs;
    fs.hold = 0.0;
    runs_a = feed(srv, fs);
    EXPECT_GE(srv.lines_sent(), 50000);
    EXPECT_GT(srv.commands(), 0);
    EXPECT_EQ(srv.bad_commands(), 0);
  }
  // And 5 * 10^4 more without non-finite values, with a failsafe that lets everything finite
  // through, so the estimator and controller compute on every hostile cycle
  {
    HostileServer srv(50000, false);
    FailsafeSettings fs;
    fs.sensor_timeout = 1e9;
    fs.tank_margin = 1e300;
    fs.hold = 0.0;
    runs_b = feed(srv, fs);
    EXPECT_GE(srv.lines_sent(), 50000);
    EXPECT_GT(srv.commands(), 9000);  // ~1 command per 5 replies
    EXPECT_EQ(srv.bad_commands(), 0);
  }
  std::printf("runtime restarts after a failsafe: %ld with non-finite lines, %ld without\n", runs_a, runs_b);
}
