// SPDX-License-Identifier: BSD-3-Clause
// The runtime's hot path allocates nothing: reads over the link, the control cycle (estimator,
// controller, failsafe checks, actuator maps) and the command on the wire. This file replaces
// the global operator new of test_robot (tests/support/counting_allocator.h); the counter
// sees every thread, so the server side here is a loop that allocates nothing either.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "glidetrack/robot/robot_link.h"
#include "glidetrack/robot/robot_runtime.h"
#include "glidetrack/robot/telemetry_server.h"
#include "robot_pipeline.h"
#include "support/counting_allocator.h"

using namespace glidetrack;
using namespace glidetrack::test;

namespace {

// Answers every read with a fixed plausible reply; ignores commands. Allocates nothing after
// the accept.
void canned_server(TcpListener& listener, const std::atomic<bool>& quit) {
  TcpStream c;
  while (!quit.load() && !c.valid()) {
    c = listener.accept();
    if (!c.valid()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  while (!quit.load()) {
    LineResult k;
    std::string_view line;
    const IoStatus s = c.read_line(k, line, monotonic_now() + 0.05);
    if (s == IoStatus::kTimeout) continue;
    if (s != IoStatus::kOk) return;
    const char* reply = nullptr;
    if (line == "R,depth,") reply = "0.15\n";
    else if (line == "R,rpy_rad,") reply = "0.001,-0.02,0.6947\n";
    else if (line == "R,gyroComp_rad,") reply = "0,0.001,-0.002\n";
    else if (line == "R,tags,") reply = "1,3,2.5,-1.0,-1.0,0.15,0.6947\n";
    else if (line == "R,inputs,") reply = "44.5,44.6,0\n";
    if (reply) c.send_all(std::string_view(reply, std::strlen(reply)), monotonic_now() + 1.0);
  }
}

}  // namespace

TEST(RobotAllocation, CounterSeesAnAllocation) {
  AllocationCounter c;
  std::string* s = new std::string(100, 'x');
  delete s;
  EXPECT_GE(c.count(), 1);
}

TEST(RobotAllocation, ReadEstimateControlAndCommandAllocateNothing) {
  // Given the pipeline, a link and a server, all set up before the window
  TcpListener listener = TcpListener::loopback(0);
  std::atomic<bool> quit{false};
  std::thread server([&] { canned_server(listener, quit); });
  Pipeline p;
  const TextProtocol protocol;
  LinkSettings ls;
  ls.port = listener.port();
  RobotLink link(protocol, ls);
  link.set_lock_step(true);  // every read waits for its replies, however the threads are scheduled
  std::string err;
  ASSERT_TRUE(link.connect(2.0, err)) << err;
  State x0;
  x0.x = eq21_launch();
  p.cycle.reset(x0, Input{});
  SensorFrame frame;
  ASSERT_EQ(link.read_sensors(kAllChannels, frame), IoStatus::kOk);  // warm up
  p.cycle.step(0.0, 0.0, frame, true);
  link.send_command(p.cycle.safe_actuators());
  // When 500 cycles run
  long allocations = 0;
  int ok = 0;
  {
    AllocationCounter c;
    for (int k = 1; k <= 500; ++k) {
      if (link.read_sensors(kAllChannels, frame) != IoStatus::kOk) break;
      ok += frame.ok(SensorChannel::kDepth) && frame.ok(SensorChannel::kTags);
      const RobotCycleResult& r = p.cycle.step(0.1 * k, 0.1, frame, true);
      link.send_command(r.actuators);
    }
    allocations = c.count();
  }
  quit.store(true);
  server.join();
  // Then every cycle was answered and controlled, and nothing was allocated
  EXPECT_EQ(ok, 500);
  EXPECT_FALSE(p.failsafe.active()) << p.failsafe.message();
  EXPECT_EQ(allocations, 0);
}

TEST(TelemetryServer, PublishingARowAllocatesNothing) {
  // Given a server whose channels are set up (no client: the server thread drains the ring)
  TelemetrySettings s;
  s.port = 0;
  TelemetryServer server(s, ActuatorLimits::paper());
  server.begin(runtime_log_columns());
  const std::vector<double> row(runtime_log_columns().size(), 0.25);
  server.row(row.data(), row.size());
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  // When 1000 rows are published (events, a few per run, are not the hot loop)
  long allocations = 0;
  {
    AllocationCounter c;
    for (int k = 0; k < 1000; ++k) {
      server.row(row.data(), row.size());
    }
    allocations = c.count();
  }
  EXPECT_EQ(allocations, 0);
}
