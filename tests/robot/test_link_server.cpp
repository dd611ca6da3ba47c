// The runtime's link (robot_link.h) against the simulated robot server (sim_server.h), both in
// this process on loopback: measurements, commands, the shared clock, and every fault.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "glidetrack/robot/robot_link.h"
#include "robot_test_util.h"

using namespace glidetrack;
using glidetrack::test::ServerThread;
using glidetrack::test::time_scale;

namespace {

Vector12 at_rest(double depth) {
  Vector12 x = Vector12::Zero();
  x[kZ] = depth;
  return x;
}

SimServerSettings stepped() {
  SimServerSettings s;
  s.stepped = true;
  return s;
}

LinkSettings link_to(int port, double io_timeout = 0.2) {
  LinkSettings l;
  l.port = port;
  l.io_timeout = io_timeout * time_scale();
  l.connect_timeout = 2.0 * time_scale();
  l.send_timeout = 0.5 * time_scale();
  return l;
}

// Sends one raw line on its own connection (fault injection), then gives the server a moment.
void send_raw(int port, const std::string& line) {
  std::string err;
  TcpStream s = TcpStream::connect("127.0.0.1", port, 2.0, err);
  ASSERT_TRUE(s.valid()) << err;
  ASSERT_EQ(s.send_all(line, monotonic_now() + 1.0), IoStatus::kOk);
  std::this_thread::sleep_for(std::chrono::duration<double>(0.15 * time_scale()));
}

ActuatorWiring wiring() {
  ActuatorWiring w;
  w.map = miniglider_params().actuator_map;
  return w;
}

}  // namespace

TEST(LinkServer, ReadsReportTheTrueStateWithNoiseFreeSensors) {
  // Given the robot at rest, level, at 0.5 m with neutral inputs (an equilibrium) and noise-free sensors
  ServerThread srv(at_rest(0.5), Input{}, stepped());
  const TextProtocol protocol;
  RobotLink link(protocol, link_to(srv.port()));
  std::string err;
  ASSERT_TRUE(link.connect(2.0, err)) << err;
  // When every channel is read
  SensorFrame f;
  ASSERT_EQ(link.read_sensors(kAllChannels, f), IoStatus::kOk);
  // Then each reply is the truth
  for (int i = 0; i < kNumSensorChannels; ++i) EXPECT_EQ(f.status[static_cast<std::size_t>(i)], ReplyStatus::kOk) << i;
  EXPECT_DOUBLE_EQ(f.depth, 0.5);
  EXPECT_EQ(f.rpy, Eigen::Vector3d::Zero());
  EXPECT_EQ(f.w_B, Eigen::Vector3d::Zero());
  EXPECT_NEAR(f.inputs.mass_pct, 44.5, 1e-6);
  EXPECT_NEAR(f.inputs.pump_pct, 44.6, 1e-6);
  for (int i = 0; i < f.n_tags; ++i) {
    EXPECT_NEAR((f.tags[static_cast<std::size_t>(i)].p_I - Eigen::Vector3d(0, 0, 0.5)).norm(), 0.0, 1e-6);
    EXPECT_NEAR(f.tags[static_cast<std::size_t>(i)].psi, 0.0, 1e-6);
  }
  EXPECT_EQ(link.owed(), 0);
}

TEST(LinkServer, SteppedClockAdvancesOnlyOnSteps) {
  ServerThread srv(at_rest(0.5), Input{}, stepped());
  const TextProtocol protocol;
  RobotLink link(protocol, link_to(srv.port()));
  std::string err;
  ASSERT_TRUE(link.connect(2.0, err)) << err;
  ServerClock c;
  ASSERT_EQ(link.query_clock(c, 2.0 * time_scale()), IoStatus::kOk);
  EXPECT_EQ(c.t, 0.0);
  EXPECT_TRUE(c.stepped);
  for (int i = 0; i < 5; ++i) ASSERT_EQ(link.send_step(0.1), IoStatus::kOk);
  std::this_thread::sleep_for(std::chrono::duration<double>(0.1 * time_scale()));
  ASSERT_EQ(link.query_clock(c, 2.0 * time_scale()), IoStatus::kOk);
  EXPECT_NEAR(c.t, 0.5, 1e-12);
}

TEST(LinkServer, AHeavyCommandSinksTheRobotAtThePumpRateLimit) {
  // Given the robot at rest at 0.5 m
  ServerThread srv(at_rest(0.5), Input{}, stepped());
  const TextProtocol protocol(TextProtocolSettings{6, 2});
  RobotLink link(protocol, link_to(srv.port()));
  std::string err;
  ASSERT_TRUE(link.connect(2.0, err)) << err;
  const ActuatorWiring w = wiring();
  // When m0 = +10 g is commanded and the server advances 2 s
  ASSERT_EQ(link.send_command(to_robot(w, Input{0.010, 0.0, 0.0})), IoStatus::kOk);
  for (int i = 0; i < 20; ++i) ASSERT_EQ(link.send_step(0.1), IoStatus::kOk);
  SensorFrame f;
  ASSERT_EQ(link.read_sensors(kAllChannels, f), IoStatus::kOk);
  // Then the pump has moved at its rate limit (1.72 g/s -> 3.44 g) and the robot sinks
  ASSERT_TRUE(f.ok(SensorChannel::kInputs));
  EXPECT_NEAR(from_robot(w, f.inputs).m0, 2.0 * 1.72e-3, 1e-8);
  ASSERT_TRUE(f.ok(SensorChannel::kDepth));
  EXPECT_GT(f.depth, 0.5);
  srv.stop();
  EXPECT_EQ(srv.server().stats().commands, 1);
  EXPECT_EQ(srv.server().stats().steps, 20);
}

TEST(LinkServer, ReplyFaultsShowAsTheirStatusAndEndWithTheirDuration) {
  ServerThread srv(at_rest(0.5), Input{}, stepped());
  const TextProtocol protocol;
  RobotLink link(protocol, link_to(srv.port()));
  std::string err;
  ASSERT_TRUE(link.connect(2.0, err)) << err;
  SensorFrame f;
  const ChannelMask depth = channel_bit(SensorChannel::kDepth);

  send_raw(srv.port(), "F,dropout,0.3,\n");
  ASSERT_EQ(link.read_sensors(depth, f), IoStatus::kOk);
  EXPECT_EQ(f.at(SensorChannel::kDepth), ReplyStatus::kNotAvailable);
  // Reply faults last in server time: three steps of 0.1 s end this one
  for (int i = 0; i < 3; ++i) link.send_step(0.1);
  ASSERT_EQ(link.read_sensors(depth, f), IoStatus::kOk);
  EXPECT_EQ(f.at(SensorChannel::kDepth), ReplyStatus::kOk);

  send_raw(srv.port(), "F,nan,0.1,\n");
  ASSERT_EQ(link.read_sensors(kAllChannels, f), IoStatus::kOk);
  for (int i = 0; i < kNumSensorChannels; ++i)
    EXPECT_EQ(f.status[static_cast<std::size_t>(i)], ReplyStatus::kNonFinite) << i;
  link.send_step(0.1);

  send_raw(srv.port(), "F,garbage,0.1,\n");
  ASSERT_EQ(link.read_sensors(kAllChannels, f), IoStatus::kOk);
  for (int i = 0; i < kNumSensorChannels; ++i)
    EXPECT_EQ(f.status[static_cast<std::size_t>(i)], ReplyStatus::kMalformed) << i;
  EXPECT_EQ(link.owed(), 0);  // garbage is still one line per read
}

TEST(LinkServer, LateRepliesAreDroppedAndNeverTakenForNewerOnes) {
  // Given replies delayed by 0.3 s for 0.6 s, and a read window of 0.05 s
  ServerThread srv(at_rest(0.5), Input{}, stepped());
  const TextProtocol protocol;
  RobotLink link(protocol, link_to(srv.port(), 0.05));
  std::string err;
  ASSERT_TRUE(link.connect(2.0, err)) << err;
  // Link faults last in wall-clock time, so they are scaled with the other bounds.
  const double k = time_scale();
  send_raw(srv.port(), "F,delay," + std::to_string(0.6 * k + 0.15 * k) + "," + std::to_string(0.3 * k) + ",\n");
  // When the runtime keeps reading every 0.1 s
  SensorFrame f;
  int timeouts = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(1.5 * k);
  while (std::chrono::steady_clock::now() < end) {
    ASSERT_EQ(link.read_sensors(channel_bit(SensorChannel::kDepth) | channel_bit(SensorChannel::kAttitude), f),
              IoStatus::kOk);
    if (f.at(SensorChannel::kDepth) == ReplyStatus::kTimeout) ++timeouts;
    // Then any reply taken is the right channel's: depth 0.5, attitude zero -- never a swap
    if (f.ok(SensorChannel::kDepth)) {
      EXPECT_DOUBLE_EQ(f.depth, 0.5);
    }
    if (f.ok(SensorChannel::kAttitude)) {
      EXPECT_EQ(f.rpy, Eigen::Vector3d::Zero());
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(0.1 * k));
  }
  EXPECT_GT(timeouts, 0);
  EXPECT_GT(link.stats().late_dropped, 0);
  // And once the delay is over, reads are answered in their window again
  ASSERT_EQ(link.read_sensors(kAllChannels, f), IoStatus::kOk);
  EXPECT_TRUE(f.ok(SensorChannel::kDepth));
  EXPECT_TRUE(f.ok(SensorChannel::kInputs));
}

TEST(LinkServer, DisconnectClosesTheLinkAndRefusesReconnectsForItsDuration) {
  ServerThread srv(at_rest(0.5), Input{}, stepped());
  const TextProtocol protocol;
  RobotLink link(protocol, link_to(srv.port()));
  std::string err;
  ASSERT_TRUE(link.connect(2.0, err)) << err;
  const double k = time_scale();
  send_raw(srv.port(), "F,disconnect," + std::to_string(1.0 * k) + ",\n");
  SensorFrame f;
  const IoStatus s = link.read_sensors(kAllChannels, f);
  EXPECT_TRUE(s == IoStatus::kClosed || s == IoStatus::kError);
  EXPECT_FALSE(link.connected());
  // A reconnect during the fault is accepted by the kernel and closed by the server
  if (link.connect(2.0, err)) {
    EXPECT_NE(link.read_sensors(kAllChannels, f), IoStatus::kOk);
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(1.0 * k));
  ASSERT_TRUE(link.connect(2.0, err)) << err;
  EXPECT_EQ(link.read_sensors(kAllChannels, f), IoStatus::kOk);
  EXPECT_TRUE(f.ok(SensorChannel::kDepth));
}

TEST(LinkServer, AStalledServerOwesRepliesUntilTheLinkGivesUp) {
  // Given a stall longer than the link tolerates (max_owed = 10 replies)
  ServerThread srv(at_rest(0.5), Input{}, stepped());
  const TextProtocol protocol;
  LinkSettings ls = link_to(srv.port(), 0.02);
  ls.max_owed = 10;
  RobotLink link(protocol, ls);
  std::string err;
  ASSERT_TRUE(link.connect(2.0, err)) << err;
  send_raw(srv.port(), "F,stall,5,\n");
  // When reads go unanswered
  SensorFrame f;
  IoStatus s = IoStatus::kOk;
  int reads = 0;
  for (; reads < 20 && s == IoStatus::kOk; ++reads) {
    s = link.read_sensors(kAllChannels, f);
    if (s == IoStatus::kOk) {
      EXPECT_EQ(f.at(SensorChannel::kDepth), ReplyStatus::kTimeout);
    }
  }
  // Then the link closes itself after owing more than 10 replies (3 reads of 5)
  EXPECT_EQ(s, IoStatus::kClosed);
  EXPECT_EQ(reads, 3);
  EXPECT_FALSE(link.connected());
  send_raw(srv.port(), "F,clear,\n");  // queued behind the stall; the server ends with the test
}
