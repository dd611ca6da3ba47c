// SPDX-License-Identifier: BSD-3-Clause
// Live telemetry (robot/telemetry_server.h): the channels a log maps
// onto, the Foxglove WebSocket protocol as a client sees it, clients that stall, crowd in or
// vanish, and the publisher's side that must never wait or allocate. The protocol is checked
// against a client nobody here wrote in tests/telemetry (ctest telemetry.*).
#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "glidetrack/robot/robot_runtime.h"
#include "glidetrack/io/mcap_writer.h"
#include "glidetrack/loop/log_mcap.h"
#include "glidetrack/robot/failsafe.h"
#include "glidetrack/robot/telemetry_server.h"
#include "robot_configs.h"
#include "robot_test_util.h"

using namespace glidetrack;
using namespace glidetrack::test;
namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;
using nlohmann::json;

namespace {

std::vector<double> runtime_row(double t) {
  std::vector<double> row(runtime_log_columns().size());
  for (std::size_t i = 0; i < row.size(); ++i) row[i] = t + 1.0 / 3.0 + 0.01 * static_cast<double>(i);
  return row;
}

// A Foxglove client on Beast, every wait bounded.
class Client {
 public:
  explicit Client(int port, bool subprotocol = true) : ws_(ioc_) {
    ws_.next_layer().connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
    if (subprotocol)
      ws_.set_option(websocket::stream_base::decorator(
          [](websocket::request_type& r) { r.set(http::field::sec_websocket_protocol, "foxglove.websocket.v1"); }));
    beast::error_code ec;
    bool done = false;
    ws_.async_handshake("127.0.0.1", "/", [&](beast::error_code e) {
      ec = e;
      done = true;
    });
    run_until(done, 10.0);
    handshake_ok_ = done && !ec;
  }
  bool open() const { return handshake_ok_; }
  // The next message within timeout_s: false if none came (or the connection closed).
  bool read(std::string& text, bool& binary, double timeout_s = 10.0) {
    beast::flat_buffer b;
    beast::error_code ec;
    bool done = false;
    ws_.async_read(b, [&](beast::error_code e, std::size_t) {
      ec = e;
      done = true;
    });
    run_until(done, timeout_s);
    if (!done) {
      beast::error_code ignored;
      ws_.next_layer().cancel(ignored);
      run_until(done, 1.0);
      return false;
    }
    if (ec) return false;
    binary = ws_.got_binary();
    text = beast::buffers_to_string(b.data());
    return true;
  }
  json read_json() {
    std::string s;
    bool binary = true;
    if (!read(s, binary) || binary) return json();
    return json::parse(s, nullptr, false);
  }
  void send(const std::string& s) {
    ws_.text(true);
    beast::error_code ec;
    ws_.write(net::buffer(s), ec);
  }
  // serverInfo and advertise; subscribes to topics (all if empty) with id = channel id + 100.
  std::map<std::string, int> handshake_and_subscribe(const std::set<std::string>& topics = {}) {
    std::map<std::string, int> ids;
    const json info = read_json();
    if (info.value("op", "") != "serverInfo") return ids;
    const json adv = read_json();
    if (adv.value("op", "") != "advertise") return ids;
    json subs = json::array();
    for (const json& c : adv["channels"]) {
      ids[c["topic"]] = c["id"];
      if (topics.empty() || topics.count(c["topic"])) subs.push_back({{"id", c["id"].get<int>() + 100}, {"channelId", c["id"]}});
    }
    send(json{{"op", "subscribe"}, {"subscriptions", subs}}.dump());
    return ids;
  }
  // Closes the TCP connection with a reset, without the WebSocket close handshake.
  void vanish() {
    beast::error_code ec;
    ws_.next_layer().set_option(net::socket_base::linger(true, 0), ec);
    ws_.next_layer().close(ec);
  }

 private:
  void run_until(bool& done, double timeout_s) {
    ioc_.restart();
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s * time_scale());
    while (!done && std::chrono::steady_clock::now() < end) ioc_.run_for(std::chrono::milliseconds(20));
  }
  net::io_context ioc_;
  websocket::stream<tcp::socket> ws_;
  bool handshake_ok_ = false;
};

struct Data {
  std::uint32_t subscription = 0;
  std::uint64_t stamp = 0;
  json message;
};

bool parse_data(const std::string& frame, Data& d) {
  if (frame.size() < 13 || frame[0] != 0x01) return false;
  d.subscription = 0;
  d.stamp = 0;
  for (int i = 0; i < 4; ++i) d.subscription |= static_cast<std::uint32_t>(static_cast<unsigned char>(frame[1 + i])) << (8 * i);
  for (int i = 0; i < 8; ++i) d.stamp |= static_cast<std::uint64_t>(static_cast<unsigned char>(frame[5 + i])) << (8 * i);
  d.message = json::parse(frame.substr(13), nullptr, false);
  return !d.message.is_discarded();
}

// Waits (bounded) until pred() holds.
template <class Pred>
bool eventually(Pred pred, double timeout_s = 10.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s * time_scale());
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return pred();
}

TelemetrySettings loopback() {
  TelemetrySettings s;
  s.port = 0;
  s.state_is_estimate = true;  // the runtime's log
  return s;
}

std::string http_get(int port, const std::string& target, int& status) {
  net::io_context ioc;
  beast::tcp_stream stream(ioc);
  stream.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
  http::request<http::empty_body> req(http::verb::get, target, 11);
  req.set(http::field::host, "127.0.0.1");
  http::write(stream, req);
  beast::flat_buffer b;
  http::response<http::string_body> res;
  http::read(stream, b, res);
  status = static_cast<int>(res.result_int());
  return res.body();
}

}  // namespace

// --- The channels are those of glidetrack export --------------------------------------------

TEST(TelemetryServer, AdvertisesTheChannelsAndSchemasThatExportWritesToMcap) {
  // Given the runtime log's channels as LogMcap writes them into an MCAP file
  const std::string dir = fresh_dir("telemetry_channels");
  McapWriter writer(dir + "/log.mcap");
  LogMcapSettings ls;
  ls.state_is_estimate = true;
  ls.failsafe_names = failsafe_reason_names();
  const LogMcap recorded(writer, runtime_log_columns(), ls);
  const McapEvents events(writer, "");
  // When a client asks the telemetry server of the same log for its channels
  TelemetrySettings s = loopback();
  TelemetryServer server(s, ActuatorLimits::paper());
  server.begin(runtime_log_columns());
  Client client(server.port());
  ASSERT_TRUE(client.open());
  const json info = client.read_json();
  const json adv = client.read_json();
  // Then they are the same topics, in the same order, each JSON with a JSON Schema
  ASSERT_EQ(adv.value("op", ""), "advertise");
  std::vector<std::string> topics;
  for (const json& c : adv["channels"]) {
    topics.push_back(c["topic"]);
    EXPECT_EQ(c["encoding"], "json");
    EXPECT_EQ(c["schemaEncoding"], "jsonschema");
    EXPECT_FALSE(json::parse(c["schema"].get<std::string>(), nullptr, false).is_discarded()) << c["topic"];
  }
  std::vector<std::string> expected = recorded.topics();
  expected.push_back(events.topic());
  EXPECT_EQ(topics, expected);
  // and serverInfo carries the actuator limits for the page
  const json limits = json::parse(info["metadata"]["actuator_limits"].get<std::string>());
  EXPECT_EQ(limits["m0"]["max"].get<double>(), ActuatorLimits::paper().m0.max);
}

// --- The server ---------------------------------------------------------------------------

TEST(TelemetryServer, AClientGetsServerInfoTheChannelsAndEveryRowItSubscribedTo) {
  // Given a server whose run has begun, and a client that subscribes to /estimate
  TelemetryServer server(loopback(), ActuatorLimits::paper());
  server.begin(runtime_log_columns());
  Client client(server.port());
  ASSERT_TRUE(client.open());
  const auto ids = client.handshake_and_subscribe({"/estimate"});
  ASSERT_EQ(ids.count("/estimate"), 1u);
  ASSERT_TRUE(eventually([&] { return server.clients() == 1; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the subscription is read
  // When 50 rows are published
  for (int k = 0; k < 50; ++k) server.row(runtime_row(0.1 * k).data(), runtime_log_columns().size());
  // Then 50 message-data frames arrive on the subscription, in order, stamped t after the start
  std::uint64_t first = 0;
  for (int k = 0; k < 50; ++k) {
    std::string frame;
    bool binary = false;
    ASSERT_TRUE(client.read(frame, binary)) << "frame " << k;
    ASSERT_TRUE(binary);
    Data d;
    ASSERT_TRUE(parse_data(frame, d));
    EXPECT_EQ(d.subscription, static_cast<std::uint32_t>(ids.at("/estimate") + 100));
    EXPECT_EQ(d.message["t"].get<double>(), runtime_row(0.1 * k)[0]);
    if (k == 0) first = d.stamp;
    EXPECT_EQ(d.stamp - first, static_cast<std::uint64_t>(std::llround((runtime_row(0.1 * k)[0] - runtime_row(0)[0]) * 1e9)));
  }
  EXPECT_EQ(server.dropped(), 0u);
  EXPECT_EQ(server.ring_drops(), 0u);
}

TEST(TelemetryServer, EventsArriveAsFoxgloveLogMessages) {
  TelemetryServer server(loopback(), ActuatorLimits::paper());
  server.begin(runtime_log_columns());
  Client client(server.port());
  ASSERT_TRUE(client.open());
  client.handshake_and_subscribe({"/events"});
  ASSERT_TRUE(eventually([&] { return server.clients() == 1; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  server.event(2.5, "failsafe sensor_timeout: no depth reply for 0.5 s");
  std::string frame;
  bool binary = false;
  ASSERT_TRUE(client.read(frame, binary));
  Data d;
  ASSERT_TRUE(parse_data(frame, d));
  EXPECT_EQ(d.message["message"], "failsafe sensor_timeout: no depth reply for 0.5 s");
  EXPECT_EQ(d.message["level"], 4);  // ERROR
  // and a client that subscribes later is sent the run's events so far
  Client late(server.port());
  ASSERT_TRUE(late.open());
  late.handshake_and_subscribe({"/events"});
  ASSERT_TRUE(late.read(frame, binary));
  ASSERT_TRUE(parse_data(frame, d));
  EXPECT_EQ(d.message["message"], "failsafe sensor_timeout: no depth reply for 0.5 s");
}

TEST(TelemetryServer, ServesThePageItsScriptsAndNothingElse) {
  TelemetryServer server(loopback(), ActuatorLimits::paper());
  int status = 0;
  EXPECT_NE(http_get(server.port(), "/", status).find("glidetrack live"), std::string::npos);
  EXPECT_EQ(status, 200);
  EXPECT_NE(http_get(server.port(), "/live.js", status).find("foxglove.websocket.v1"), std::string::npos);
  EXPECT_EQ(status, 200);
  http_get(server.port(), "/uPlot.iife.min.js", status);
  EXPECT_EQ(status, 200);
  http_get(server.port(), "/../etc/passwd", status);
  EXPECT_EQ(status, 404);
}

TEST(TelemetryServer, AClientWithoutTheSubprotocolOrBeyondTheLimitIsRefused) {
  TelemetrySettings s = loopback();
  s.max_clients = 2;
  TelemetryServer server(s, ActuatorLimits::paper());
  EXPECT_FALSE(Client(server.port(), false).open());
  Client a(server.port()), b(server.port());
  ASSERT_TRUE(a.open());
  ASSERT_TRUE(b.open());
  ASSERT_TRUE(eventually([&] { return server.clients() == 2; }));
  EXPECT_FALSE(Client(server.port()).open());
}

TEST(TelemetryServer, ABadAddressOrAPortInUseIsRefusedWithTheAddress) {
  TelemetrySettings s = loopback();
  s.bind = "localhost:80";
  EXPECT_THROW(TelemetryServer(s, ActuatorLimits::paper()), std::runtime_error);
  TelemetryServer first(loopback(), ActuatorLimits::paper());
  s.bind = "127.0.0.1";
  s.port = first.port();
  try {
    TelemetryServer second(s, ActuatorLimits::paper());
    ADD_FAILURE() << "a second server listened on the same port";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(first.port())), std::string::npos) << e.what();
  }
}

TEST(TelemetryServer, AStalledClientLosesMessagesAndNeitherThePublisherNorAnotherClientWaits) {
  // Given a client that subscribes to everything and then never reads, and one that reads /timing
  TelemetrySettings s = loopback();
  s.queue_bytes = 1024 * 1024;  // 7000 of the reader's frames: slack for a slow (emulated) reader
  s.ring_rows = 1 << 15;
  TelemetryServer server(s, ActuatorLimits::paper());
  server.begin(runtime_log_columns());
  Client stalled(server.port());
  ASSERT_TRUE(stalled.open());
  stalled.handshake_and_subscribe();
  Client reader(server.port());
  ASSERT_TRUE(reader.open());
  reader.handshake_and_subscribe({"/timing"});
  ASSERT_TRUE(eventually([&] { return server.clients() == 2; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  // When 20000 rows (50 MB of messages for the stalled client) are published, 100 every 10 ms
  // (times the time scale of slow targets: the reader's share of each poll fits its queue)
  const int n = 20000;
  std::thread publisher([&] {
    for (int k = 0; k < n; ++k) {
      server.row(runtime_row(0.1 * k).data(), runtime_log_columns().size());
      if (k % 100 == 99) std::this_thread::sleep_for(std::chrono::duration<double>(0.01 * time_scale()));
    }
  });
  // Then the reader gets every one of them, in order
  int got = 0;
  for (; got < n; ++got) {
    std::string frame;
    bool binary = false;
    if (!reader.read(frame, binary)) break;
    Data d;
    ASSERT_TRUE(parse_data(frame, d));
    ASSERT_EQ(d.message["t"].get<double>(), runtime_row(0.1 * got)[0]);
  }
  publisher.join();  // returned: row() never waited for the stalled client
  EXPECT_EQ(got, n);
  EXPECT_EQ(server.ring_drops(), 0u);
  // and the stalled client's queue overflowed, its messages dropped
  EXPECT_GT(server.dropped(), 0u);
}

TEST(TelemetryServer, TenClientsAtOnceAndClientsThatVanishLeaveTheOthersWhole) {
  TelemetrySettings s = loopback();
  s.ring_rows = 1 << 12;
  TelemetryServer server(s, ActuatorLimits::paper());
  server.begin(runtime_log_columns());
  std::vector<std::unique_ptr<Client>> clients, vanishing;
  for (int i = 0; i < 10; ++i) {
    clients.push_back(std::make_unique<Client>(server.port()));
    ASSERT_TRUE(clients.back()->open());
    clients.back()->handshake_and_subscribe({"/estimate", "/timing"});
  }
  for (int i = 0; i < 4; ++i) {
    vanishing.push_back(std::make_unique<Client>(server.port()));
    ASSERT_TRUE(vanishing.back()->open());
    vanishing.back()->handshake_and_subscribe();
  }
  ASSERT_TRUE(eventually([&] { return server.clients() == 14; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const int n = 300;
  for (int k = 0; k < n; ++k) {
    server.row(runtime_row(0.1 * k).data(), runtime_log_columns().size());
    if (k == n / 2)
      for (auto& v : vanishing) v->vanish();  // mid-run, without a close handshake
    if (k % 20 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  for (auto& c : clients) {
    int state = 0, timing = 0;
    while (state + timing < 2 * n) {
      std::string frame;
      bool binary = false;
      if (!c->read(frame, binary)) break;
      Data d;
      ASSERT_TRUE(parse_data(frame, d));
      (d.message.contains("x") ? state : timing) += 1;
    }
    EXPECT_EQ(state, n);
    EXPECT_EQ(timing, n);
  }
  EXPECT_TRUE(eventually([&] { return server.clients() == 10; }));
  EXPECT_EQ(server.sessions(), 14u);
  EXPECT_EQ(server.dropped(), 0u);
}

// --- run-robot with telemetry, on the real clock -------------------------------------------

TEST(TelemetryRunRobot, KeepsItsPeriodAndItsLogWithTenClientsAStalledOneAndClientsThatVanish) {
  // Given a free-running simulated robot and run-robot serving telemetry for a 6 s mission
  const std::string dir = fresh_dir("telemetry_run");
  SimOptions so;
  so.clock = "free";
  RunOptions ro;
  ro.duration = 6.0;
  write_file(dir + "/sim.yaml", sim_yaml(so));
  write_file(dir + "/run.yaml", run_yaml(ro));
  Child sim({"sim-robot", dir + "/sim.yaml", "--port", "0", "--port-file", dir + "/port", "--lifetime", "120", "--quiet"},
            dir + "/sim.out");
  const int port = wait_for_port_file(dir + "/port", 30.0 * time_scale());
  ASSERT_GT(port, 0);
  Child run({"run-robot", dir + "/run.yaml", "--port", std::to_string(port), "--out", dir + "/run", "--quiet",
             "--telemetry-port", "0", "--telemetry-port-file", dir + "/telemetry_port"},
            dir + "/run.out");
  const int telemetry = wait_for_port_file(dir + "/telemetry_port", 30.0 * time_scale());
  ASSERT_GT(telemetry, 0);
  // When ten clients read /timing, one subscribes to everything and never reads, and three
  // vanish without a close handshake
  Client stalled(telemetry);
  ASSERT_TRUE(stalled.open());
  stalled.handshake_and_subscribe();
  std::vector<std::vector<double>> times(10);
  std::vector<std::thread> readers;
  for (int i = 0; i < 10; ++i)
    readers.emplace_back([&, i] {
      Client c(telemetry);
      if (!c.open()) return;
      c.handshake_and_subscribe({"/timing"});
      std::string frame;
      bool binary = false;
      while (c.read(frame, binary, 20.0)) {
        Data d;
        if (binary && parse_data(frame, d)) times[static_cast<std::size_t>(i)].push_back(d.message["t"].get<double>());
      }
    });
  for (int i = 0; i < 3; ++i) {
    Client v(telemetry);
    ASSERT_TRUE(v.open());
    v.handshake_and_subscribe();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    v.vanish();
  }
  const int code = run.wait(60.0 * time_scale());
  for (auto& r : readers) r.join();
  sim.signal(SIGTERM);
  sim.wait(10.0 * time_scale());
  // Then the mission completed with every cycle logged, none late by a period
  ASSERT_EQ(code, 0) << read_text(dir + "/run.out");
  const std::string log = read_text(dir + "/run/log.csv");
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1 + 61);
  const json record = json::parse(read_text(dir + "/run/run.json"));
  EXPECT_EQ(record["overruns"], 0);
  EXPECT_EQ(record["skipped_deadlines"], 0);
  EXPECT_LT(record["cycle_compute_max_s"].get<double>(), 0.1 * time_scale());
  EXPECT_EQ(record["telemetry_sessions"], 14);
  // and each reader got every row of the log from its first to the last, in order
  std::vector<double> log_t;
  std::istringstream lines(log);
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line)) log_t.push_back(std::stod(line.substr(0, line.find(','))));
  for (const auto& t : times) {
    ASSERT_FALSE(t.empty());
    const auto first = std::find(log_t.begin(), log_t.end(), t.front());
    ASSERT_NE(first, log_t.end());
    EXPECT_EQ(t, std::vector<double>(first, log_t.end()));
  }
}
