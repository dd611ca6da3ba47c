// SPDX-License-Identifier: BSD-3-Clause
// The robot runtime and the simulated server against hostile peers on loopback: implausible
// clock replies, a server that closes before answering, idle connections that fill the
// server, a stall without end, a flood of held-back replies, a log that cannot be written.
// Each case ends promptly with the documented outcome; none hangs or grows without bound.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/resource.h>
#include <sys/socket.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <csignal>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "glidetrack/io/csv_log.h"
#include "glidetrack/robot/robot_config.h"
#include "glidetrack/robot/robot_runtime.h"
#include "robot_configs.h"
#include "robot_pipeline.h"

using namespace glidetrack;
using namespace glidetrack::test;

namespace {

// A robot server that answers R,clock, with a given line, every sensor read with a fixed
// plausible reply, and records the commands. It can close its first connections at once, give
// another actuator-position reply, and stall (read on, answer nothing) after `stall_after`
// replies on each connection.
// Lines are handled in order, so once a served connection has been closed by the peer every
// command sent on it has been recorded: tests wait for that, not for a wall-clock time.
class ScriptedServer {
 public:
  explicit ScriptedServer(std::string clock_reply, int close_first = 0, std::string inputs_reply = "44.5,44.6,0",
                          long stall_after = -1)
      : listener_(TcpListener::loopback(0)),
        clock_(std::move(clock_reply)),
        close_first_(close_first),
        inputs_(std::move(inputs_reply)),
        stall_after_(stall_after) {
    thread_ = std::thread([this] { serve(); });
  }
  ~ScriptedServer() {
    quit_.store(true);
    thread_.join();
  }
  int port() const { return listener_.port(); }
  int connections() const { return connections_.load(); }
  /// Waits until `n` served connections have ended (a hang guard bounds the wait).
  bool wait_until_ended(int n) const {
    const double guard = monotonic_now() + 60.0 * time_scale();
    while (ended_.load() < n) {
      if (monotonic_now() > guard) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return true;
  }
  std::vector<std::string> commands() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return commands_;
  }

 private:
  void serve() {
    const double end = monotonic_now() + 120.0 * time_scale();
    while (!quit_.load() && monotonic_now() < end) {
      TcpStream c = listener_.accept();
      if (!c.valid()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      if (connections_.fetch_add(1) < close_first_) continue;  // closed on the spot
      long replies = 0;
      for (;;) {
        LineResult k;
        std::string_view line;
        const IoStatus s = c.read_line(k, line, monotonic_now() + 0.05);
        if (quit_.load()) return;
        if (s == IoStatus::kTimeout) continue;
        if (s != IoStatus::kOk) break;
        if (k != LineResult::kLine) continue;
        const std::string l(line);
        std::string reply;
        if (l == "R,clock,") reply = clock_;
        else if (l == "R,depth,") reply = "0.15";
        else if (l == "R,rpy_rad,") reply = "0,0,0.6947382761967033";
        else if (l == "R,gyroComp_rad,") reply = "0,0,0";
        else if (l == "R,tags,") reply = "0";
        else if (l == "R,inputs,") reply = inputs_;
        else if (l.rfind("S,inputsPos,", 0) == 0) {
          const std::lock_guard<std::mutex> lock(mutex_);
          commands_.push_back(l);
          continue;
        } else {
          continue;  // steps
        }
        if (stall_after_ >= 0 && replies >= stall_after_) continue;  // stalled: reads on, answers nothing
        ++replies;
        reply += "\n";
        if (c.send_all(reply, monotonic_now() + 1.0) != IoStatus::kOk) break;
      }
      ended_.fetch_add(1);
    }
  }

  TcpListener listener_;
  std::string clock_;
  int close_first_;
  std::string inputs_;
  long stall_after_;
  std::atomic<int> connections_{0}, ended_{0};
  std::atomic<bool> quit_{false};
  mutable std::mutex mutex_;
  std::vector<std::string> commands_;
  std::thread thread_;
};

LinkSettings link_to(int port) {
  LinkSettings l;
  l.port = port;
  l.io_timeout = 0.05 * time_scale();
  l.connect_timeout = 2.0 * time_scale();
  l.send_timeout = 0.5 * time_scale();
  return l;
}

RuntimeSettings server_clock(double duration, int attempts = 0) {
  RuntimeSettings rs;
  rs.clock = ClockSource::kServer;
  rs.duration = duration;
  rs.reconnect_attempts = attempts;
  rs.reconnect_interval = 0.05;
  return rs;
}

// A failsafe that no late reply triggers: the verdicts of these runs must not depend on speed.
FailsafeSettings no_sensor_timeout() {
  FailsafeSettings fs;
  fs.sensor_timeout = 1e6;
  fs.tank = paper_tank().geometry;
  return fs;
}

// The command line of the safe state with the Miniglider's wiring and the default decimals.
std::string safe_command() {
  const Pipeline p;
  char buf[128];
  const TextProtocol protocol;
  const std::size_t n = protocol.format_command(p.cycle.safe_actuators(), buf, sizeof buf);
  return std::string(buf, n - 1);
}

}  // namespace

TEST(HostilePeers, ServerClockRepliesAreCheckedForPlausibility) {
  EXPECT_EQ(check_server_clock(ServerClock{0.0, 1.0, true}), "");
  EXPECT_EQ(check_server_clock(ServerClock{12.5, 10.0, false}), "");
  for (const ServerClock& c : {ServerClock{1e308, 1.0, true}, ServerClock{-1e308, 1.0, true},
                               ServerClock{0.0, 1e-300, false}, ServerClock{0.0, 1e308, false},
                               ServerClock{2e9, 1.0, true}, ServerClock{0.0, 1e4, false}})
    EXPECT_NE(check_server_clock(c).find("implausible server clock"), std::string::npos) << c.t << " " << c.speed;
}

TEST(HostilePeers, ImplausibleClockRepliesEndTheRunAtOnceWithTheSafeStateCommanded) {
  // The four replies of the audit: they froze mission time (the run never ended and the log
  // grew without bound) or made the deadline grid loop forever.
  for (const char* reply : {"1e308,1,1", "-1e308,1,1", "0,1e-300,0", "0,1e308,0"}) {
    ScriptedServer srv(reply);
    Pipeline p;
    const TextProtocol protocol;
    RobotLink link(protocol, link_to(srv.port()));
    RobotRuntime runtime(link, p.cycle, server_clock(60.0));
    std::atomic<int> stop{0};
    State x0;
    x0.x = eq21_launch();
    const RuntimeResult r = runtime.run(x0, Input{}, stop);
    EXPECT_FALSE(r.completed) << reply;
    EXPECT_EQ(r.failsafe, FailsafeReason::kClock) << reply;
    EXPECT_EQ(r.cycles, 0) << reply;
    EXPECT_NE(r.message.find("implausible server clock"), std::string::npos) << reply << ": " << r.message;
    // The runtime has closed the link after its command: once the server has seen the end,
    // it has seen every command
    ASSERT_TRUE(srv.wait_until_ended(1)) << reply;
    const std::vector<std::string> commands = srv.commands();
    ASSERT_EQ(commands.size(), 1u) << reply;
    EXPECT_EQ(commands.front(), safe_command()) << reply;
  }
}

TEST(HostilePeers, RunRobotExitsOneOnAnImplausibleClockAndSaysSoInRunJson) {
  ScriptedServer srv("0,1e308,0");
  const std::string dir = fresh_dir("clock_cli");
  RunOptions ro;
  ro.duration = 60.0;
  write_file(dir + "/run.yaml", run_yaml(ro));
  Child run({"run-robot", dir + "/run.yaml", "--port", std::to_string(srv.port()), "--out", dir + "/run", "--quiet"},
            dir + "/run.out");
  // A hang guard only: the run ends at connection.
  EXPECT_EQ(run.wait(60.0 * time_scale()), 1) << read_text(dir + "/run.out");
  const std::string info = read_text(dir + "/run/run.json");
  EXPECT_NE(info.find("\"stop_reason\": \"clock\""), std::string::npos) << info;
  EXPECT_NE(info.find("implausible server clock: speed 1e+308"), std::string::npos) << info;
  EXPECT_NE(read_text(dir + "/run.out").find("implausible server clock"), std::string::npos);
}

TEST(HostilePeers, TheDeadlineGridJumpsAnyDistanceInConstantTime) {
  // A clock 1e308 s ahead made advance() count periods one by one, deaf to SIGTERM.
  DeadlineGrid g(0.0, 0.1);
  const long skipped = g.advance(1e308);
  EXPECT_EQ(g.index(), DeadlineGrid::kMaxIndex);
  EXPECT_EQ(skipped, DeadlineGrid::kMaxIndex - 1);
  EXPECT_EQ(g.advance(1e308), 0);  // saturated: no further index
  DeadlineGrid h(0.0, 0.1);
  EXPECT_EQ(h.advance(std::nan("")), 0);
  EXPECT_EQ(h.index(), 1);
  // Far but representable jumps land on the first deadline ahead, exactly as before.
  DeadlineGrid f(0.0, 0.1);
  EXPECT_EQ(f.advance(12345.67), 123456);
  EXPECT_GE(f.deadline(), 12345.67 - 1e-9);
  EXPECT_LT(f.deadline_of(f.index() - 1), 12345.67 - 1e-10);
}

TEST(HostilePeers, TheRuntimeRetriesAServerThatClosesBeforeAnsweringTheClock) {
  // A full server accepts and closes: this was reported as "server reports no clock", exit 1.
  ScriptedServer srv("0,1,1", 2);
  Pipeline p(no_sensor_timeout());  // a late reply on a loaded machine must not end this run
  const TextProtocol protocol;
  RobotLink link(protocol, link_to(srv.port()));
  RobotRuntime runtime(link, p.cycle, server_clock(0.5, 3));
  std::atomic<int> stop{0};
  State x0;
  x0.x = eq21_launch();
  const RuntimeResult r = runtime.run(x0, Input{}, stop);
  EXPECT_TRUE(r.completed) << r.message;
  EXPECT_EQ(r.cycles, 6);
  EXPECT_EQ(srv.connections(), 3);
}

TEST(HostilePeers, IdleConnectionsCannotLockTheRuntimeOut) {
  SimServerSettings settings;
  settings.max_clients = 4;
  ServerThread srv(eq21_launch(), Input{}, settings);
  std::vector<TcpStream> idle;
  std::string err;
  for (int i = 0; i < 4; ++i) {
    idle.push_back(TcpStream::connect("127.0.0.1", srv.port(), 2.0 * time_scale(), err));
    ASSERT_TRUE(idle.back().valid()) << err;
  }
  // Silent for longer than kIdleEvictionTime (a lower bound: waiting longer changes nothing)
  std::this_thread::sleep_for(std::chrono::duration<double>(kIdleEvictionTime + 0.5));
  const TextProtocol protocol;
  RobotLink link(protocol, link_to(srv.port()));
  ASSERT_TRUE(link.connect(2.0 * time_scale(), err)) << err;
  ServerClock c;
  EXPECT_EQ(link.query_clock(c, 60.0 * time_scale()), IoStatus::kOk);  // a hang guard
  srv.stop();
  EXPECT_EQ(srv.server().stats().connections, 5);
  EXPECT_LE(srv.server().clients(), 4);
}

TEST(HostilePeers, AStallWithoutEndIsRefusedAndTheServerKeepsAnswering) {
  ServerThread srv(eq21_launch(), Input{}, SimServerSettings{});
  std::string err;
  {
    TcpStream s = TcpStream::connect("127.0.0.1", srv.port(), 2.0 * time_scale(), err);
    ASSERT_TRUE(s.valid()) << err;
    ASSERT_EQ(s.send_all("F,stall,1e308,\nF,dropout,61,\n", monotonic_now() + 1.0), IoStatus::kOk);
  }
  const TextProtocol protocol;
  RobotLink link(protocol, link_to(srv.port()));
  ASSERT_TRUE(link.connect(2.0 * time_scale(), err)) << err;
  ServerClock c;
  EXPECT_EQ(link.query_clock(c, 60.0 * time_scale()), IoStatus::kOk);  // a hang guard
  // In lock step the read waits for its replies: a busy server thread cannot make them late
  link.set_lock_step(true);
  SensorFrame f;
  ASSERT_EQ(link.read_sensors(kAllChannels, f), IoStatus::kOk);
  EXPECT_TRUE(f.ok(SensorChannel::kDepth));
  srv.stop();
  EXPECT_EQ(srv.server().stats().faults, 0);
  EXPECT_GE(srv.server().stats().invalid_lines, 2);
}

TEST(HostilePeers, RepliesHeldBackByADelayFaultAreBounded) {
  // Under a delay fault every read queued a reply: a client that kept reading grew the
  // queue without bound (6 -> 97 MB). The server is polled here, in this thread, so every
  // line sent has been seen when the queue is measured.
  const GliderModel model(miniglider_params());
  ActuatorWiring wiring;
  wiring.map = model.params().actuator_map;
  SimRobotServer server(model, wiring, SensorConfig{}.noise_free(), paper_tank(), 1, eq21_launch(), Input{},
                        SimServerSettings{}, 0);
  std::string err;
  TcpStream s = TcpStream::connect("127.0.0.1", server.port(), 2.0, err);
  ASSERT_TRUE(s.valid()) << err;
  std::string flood = "F,delay,30,30,\n";  // every reply held back 30 s, for 30 s
  for (int i = 0; i < 2000; ++i) flood += "R,depth,\n";
  ASSERT_EQ(s.send_all(flood, monotonic_now() + 2.0), IoStatus::kOk);
  std::size_t most = 0;
  for (int i = 0; i < 200; ++i) {
    server.poll_once(0.005);
    most = std::max(most, server.pending_replies());
  }
  EXPECT_EQ(most, kMaxPendingReplies);
  EXPECT_EQ(server.pending_replies(), kMaxPendingReplies);
  EXPECT_EQ(server.stats().faults, 1);
}

TEST(HostilePeers, ASubnormalPlantStepIsRefused) {
  // server.step: 1e-320 passed validation (the ratio was inf, the comparison NaN), and the
  // first S,step,0.1, then spun forever.
  SimServerSettings s;
  s.dt = 1e-320;
  EXPECT_THROW(validate(s), std::invalid_argument);
  s.dt = 0.01;
  s.speed = 1e308;
  EXPECT_THROW(validate(s), std::invalid_argument);
  s.speed = 1.0;
  s.faults.push_back(FaultSpec{FaultKind::kStall, 1.0, 1e308, 0.0});
  EXPECT_THROW(validate(s), std::invalid_argument);
  SimOptions so;
  std::string text = sim_yaml(so);
  text.replace(text.find("step: 0.01"), 10, "step: 1e-320");
  try {
    read_sim_robot_config(ConfigNode::parse(text, "sim.yaml"));
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "server.step");
    EXPECT_NE(e.expectation().find("expected a number in [0.0001, 1]"), std::string::npos) << e.what();
  }
}

TEST(HostilePeers, TheRuntimeSocketSendsAtOnceAndAcknowledgesAtOnce) {
  // A server that writes each reply on its own without TCP_NODELAY holds the next reply until
  // the previous one is acknowledged (Nagle); with delayed ACKs (40 ms) most replies missed
  // the 30 ms read window. The runtime's socket acknowledges at once after every send and
  // receive, and sends without delay itself.
  TcpListener l = TcpListener::loopback(0);
  std::string err;
  TcpStream c = TcpStream::connect("127.0.0.1", l.port(), 2.0, err);
  ASSERT_TRUE(c.valid()) << err;
  TcpStream server;
  for (int i = 0; i < 2000 && !server.valid(); ++i) {
    server = l.accept();
    if (!server.valid()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_TRUE(server.valid());
  auto option = [&](int name) {
    int v = -1;
    socklen_t len = sizeof v;
    EXPECT_EQ(getsockopt(c.fd(), IPPROTO_TCP, name, &v, &len), 0);
    return v;
  };
  EXPECT_EQ(option(TCP_NODELAY), 1);
  ASSERT_EQ(c.send_all("R,depth,\n", monotonic_now() + 1.0), IoStatus::kOk);
  EXPECT_EQ(option(TCP_QUICKACK), 1);
  ASSERT_EQ(server.send_all("0.5\n", monotonic_now() + 1.0), IoStatus::kOk);
  LineResult k;
  std::string_view line;
  ASSERT_EQ(c.read_line(k, line, monotonic_now() + 2.0 * time_scale()), IoStatus::kOk);
  EXPECT_EQ(line, "0.5");
  EXPECT_EQ(option(TCP_QUICKACK), 1);
}

TEST(HostilePeers, ALogThatCannotBeWrittenEndsTheRunWithTheSafeStateCommanded) {
  // The log may grow to 64 KiB (RLIMIT_FSIZE; the write past it fails with EFBIG, as on a
  // full disk); the runtime then latches failsafe log_write, ends the run, commands the safe
  // state, and the log holds every complete row.
  ScriptedServer srv("0,1,1");
  const std::string dir = fresh_dir("log_write");
  Pipeline p(no_sensor_timeout());  // only the log may end this run
  const TextProtocol protocol;
  RobotLink link(protocol, link_to(srv.port()));
  RobotRuntime runtime(link, p.cycle, server_clock(600.0));
  runtime.open_log(dir + "/log.csv");
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  auto* previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 64 * 1024;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::atomic<int> stop{0};
  State x0;
  x0.x = eq21_launch();
  const RuntimeResult r = runtime.run(x0, Input{}, stop);
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous);
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.failsafe, FailsafeReason::kLogWrite);
  EXPECT_NE(r.message.find("File too large"), std::string::npos) << r.message;
  EXPECT_GT(r.cycles, 10);
  EXPECT_LT(r.cycles, 600);
  link.disconnect("run over");  // once the server has seen the end, it has seen every command
  ASSERT_TRUE(srv.wait_until_ended(1));
  ASSERT_FALSE(srv.commands().empty());
  EXPECT_EQ(srv.commands().back(), safe_command());
  // Every row of the log is complete.
  const CsvTable log = read_csv(dir + "/log.csv");
  EXPECT_GT(log.rows.size(), 10u);
  EXPECT_LT(log.rows.size(), static_cast<std::size_t>(r.cycles));
}

TEST(HostilePeers, ActuatorPositionsOutsideTheirRangesAreAFault) {
  // Given a server whose R,inputs, reply puts the pump at -500 %, the mass at 1000 % and the
  // servo at 720 deg (delta = 12.57 rad)
  ScriptedServer srv("0,1,1", 0, "-500,1000,720");
  Pipeline p(no_sensor_timeout());
  const TextProtocol protocol;
  RobotLink link(protocol, link_to(srv.port()));
  RobotRuntime runtime(link, p.cycle, server_clock(60.0));
  std::atomic<int> stop{0};
  State x0;
  x0.x = eq21_launch();
  // When the run starts
  const RuntimeResult r = runtime.run(x0, Input{}, stop);
  // Then the first cycle latches failsafe actuator_out_of_range, naming the channel, and the
  // estimator never ran on the reported positions: the achieved tail stays in its range
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.failsafe, FailsafeReason::kActuatorOutOfRange);
  EXPECT_EQ(r.failsafe_time, 0.0);
  EXPECT_NE(r.message.find("outside its physical range: m0 ="), std::string::npos) << r.message;
  link.disconnect("run over");
  ASSERT_TRUE(srv.wait_until_ended(1));
  ASSERT_FALSE(srv.commands().empty());
  EXPECT_EQ(srv.commands().back(), safe_command());
}

TEST(HostilePeers, AStalledSteppedServerCannotStretchTheFailsafeHoldInWallTime) {
  // Given a stepped server that answers 50 replies per connection and then stalls, and a link
  // that would wait 30 s for a lock-step reply; the failsafe latches in the first cycle (an
  // actuator reply out of range), so the 3 s hold is what follows
  ScriptedServer srv("0,1,1", 0, "-500,1000,720", 50);
  Pipeline p(no_sensor_timeout());
  const TextProtocol protocol;
  LinkSettings ls = link_to(srv.port());
  ls.lock_step_timeout = 30.0;
  RobotLink link(protocol, ls);
  RuntimeSettings rs = server_clock(60.0, 5);
  RobotRuntime runtime(link, p.cycle, rs);
  std::atomic<int> stop{0};
  State x0;
  x0.x = eq21_launch();
  // When the run goes on into the stall
  const double t0 = monotonic_now();
  const RuntimeResult r = runtime.run(x0, Input{}, stop);
  const double wall = monotonic_now() - t0;
  // Then the hold ends at its wall-clock bound (3 s + 1 s on an unpaced stepped clock), not
  // after the link's 30 s wait for the stalled reply, with fewer than the hold's 30 cycles run.
  // A slower machine only adds its scheduling delay to the 4 s, never the 26 s between them.
  const double bound = hold_wall_bound(3.0, true, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(bound, 4.0);
  EXPECT_EQ(r.failsafe, FailsafeReason::kActuatorOutOfRange);
  EXPECT_GE(wall, bound - 0.1);
  EXPECT_LT(wall, ls.lock_step_timeout) << wall << " s";
  std::printf("the hold ended %.2f s after the start (bound %.1f s)\n", wall, bound);
  EXPECT_LT(r.cycles, 31);
  EXPECT_NE(r.message.find("actuator_out_of_range"), std::string::npos) << r.message;
}

TEST(HostilePeers, TheHoldsWallClockBoundFollowsTheClock) {
  EXPECT_DOUBLE_EQ(hold_wall_bound(3.0, true, 1.0, 0.0), 3.0 + kHoldWallSlack);    // unpaced stepped
  EXPECT_DOUBLE_EQ(hold_wall_bound(3.0, true, 1.0, 2.0), 1.5 + kHoldWallSlack);    // paced at 2x
  EXPECT_DOUBLE_EQ(hold_wall_bound(3.0, false, 0.5, 0.0), 6.0 + kHoldWallSlack);   // free at half speed
  EXPECT_DOUBLE_EQ(hold_wall_bound(0.0, false, 1000.0, 0.0), kHoldWallSlack);
}

TEST(HostilePeers, ACycleDoesNotEstimateOnActuatorPositionsOutsideTheirRanges) {
  // Given a frame whose actuator positions are outside their ranges
  Pipeline p(no_sensor_timeout());
  State x0;
  x0.x = eq21_launch();
  p.cycle.reset(x0, Input{});
  SensorFrame frame;
  frame.reset_status();
  frame.inputs = RobotActuators{-500.0, 1000.0, 720.0};
  frame.at(SensorChannel::kInputs) = ReplyStatus::kOk;
  // When a cycle runs on it
  const RobotCycleResult& r = p.cycle.step(0.0, 0.0, frame, true);
  // Then it latches actuator_out_of_range and uses the actuator model, not the reply
  EXPECT_EQ(r.triggered, FailsafeReason::kActuatorOutOfRange);
  EXPECT_LE(std::abs(r.achieved.delta), ActuatorLimits::paper().delta.max);
  EXPECT_EQ(r.command.m0, ActuatorLimits::paper().m0.min);  // the safe state
  // And positions inside the ranges, rounded as a reply rounds them, are no fault
  EXPECT_EQ(actuator_reply_fault(Input{ActuatorLimits::paper().m0.max, 0.0, 1.921}, ActuatorLimits::paper()), "");
  EXPECT_NE(actuator_reply_fault(Input{0.0, 0.0, 12.57}, ActuatorLimits::paper()).find("delta = 12.57 rad"),
            std::string::npos);
  EXPECT_NE(actuator_reply_fault(Input{0.0, -0.2, 0.0}, ActuatorLimits::paper()).find("rp1"), std::string::npos);
}
