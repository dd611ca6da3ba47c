// SPDX-License-Identifier: BSD-3-Clause
// The robot runtime's log survives a kill (docs/robot.md, "Durable logs"), and so does its live
// MCAP recording up to its last chunk: every cycle's row
// reaches the kernel as the cycle ends, before the runtime steps the server on, so after
// `kill -9` in mid-mission the log holds a row for every control period that the server saw
// end, whole and as the server saw it.
//
// The witness is the server, not a clock. On a stepped clock the runtime writes cycle k's row and
// then sends the step that ends period k; the server counts the steps it handled (its summary
// when stopped, and one plant.csv row per period). So the log must hold at least as many rows as
// the server handled steps: the only row a kill may take is the one of the cycle it interrupted,
// whose step the server never got. No verdict depends on how fast either process runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <regex>
#include <thread>

#include "glidetrack/io/csv_log.h"
#include "robot_configs.h"

using namespace glidetrack;
using namespace glidetrack::test;

namespace {

constexpr double kPeriod = 0.1;

struct KilledRun {
  std::string dir;
  long server_steps = -1;   // steps the server handled (its summary)
  double server_t = NAN;    // its clock when stopped [s]
  double unix_before = 0.0, unix_after = 0.0;  // the system clock around the runtime's life
  bool torn_tail = false;   // the log ended inside a row (see below)
};

double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// Flies a long mission on a stepped clock and kills the runtime with SIGKILL once its log holds
// `rows` rows; then stops the server and reads its count of steps. fsync_every: the runtime's
// --fsync-every.
KilledRun kill_after(const std::string& name, long rows, long fsync_every) {
  KilledRun k;
  k.dir = fresh_dir(name);
  SimOptions so;
  write_file(k.dir + "/sim.yaml", sim_yaml(so));
  RunOptions ro;
  ro.duration = 1000.0;  // 10^4 cycles: far more than any kill below waits for
  write_file(k.dir + "/run.yaml", run_yaml(ro));
  // Not --quiet: the server's summary, printed when it stops, counts its steps.
  Child sim({"sim-robot", k.dir + "/sim.yaml", "--port", "0", "--port-file", k.dir + "/port", "--out", k.dir + "/sim",
             "--lifetime", std::to_string(300.0 * time_scale())},
            k.dir + "/sim.out");
  const int port = wait_for_port_file(k.dir + "/port", 30.0 * time_scale());
  EXPECT_GT(port, 0) << read_text(k.dir + "/sim.out");
  if (port == 0) return k;
  k.unix_before = unix_now();
  Child run({"run-robot", k.dir + "/run.yaml", "--port", std::to_string(port), "--out", k.dir + "/run", "--quiet",
             "--fsync-every", std::to_string(fsync_every), "--mcap"},
            k.dir + "/run.out");
  // Rows show in the file while the mission flies (header + rows lines); a hang guard only.
  const auto guard = std::chrono::steady_clock::now() + std::chrono::duration<double>(120.0 * time_scale());
  while (count_lines(k.dir + "/run/log.csv") < rows + 1 && std::chrono::steady_clock::now() < guard &&
         run.wait(0.0) == -1)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_EQ(run.wait(0.0), -1) << "the runtime ended before the kill: " << read_text(k.dir + "/run.out");
  run.signal(SIGKILL);
  EXPECT_EQ(run.wait(30.0 * time_scale()), 128 + SIGKILL);
  k.unix_after = unix_now();
  // The server handles a connection's lines in order up to its close: once it has logged the
  // runtime's connection closing, every step the runtime sent is counted.
  const auto guard2 = std::chrono::steady_clock::now() + std::chrono::duration<double>(60.0 * time_scale());
  while (read_text(k.dir + "/sim/events.log").find("client disconnected (0 open)") == std::string::npos &&
         std::chrono::steady_clock::now() < guard2)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(30.0 * time_scale()), 0);
  std::smatch m;
  const std::string out = read_text(k.dir + "/sim.out");
  if (std::regex_search(out, m, std::regex("stopped at t = ([0-9.e+-]+) s;.* ([0-9]+) steps"))) {
    k.server_t = std::stod(m[1].str());
    k.server_steps = std::stol(m[2].str());
  }
  EXPECT_GE(k.server_steps, 0) << out;
  // The kernel copies a write page by page, and a kill between the two pages of one row's write
  // leaves the start of that row without its newline (docs/robot.md tells readers to drop such
  // a line). That row is the interrupted cycle's, whose step the server never got.
  const std::string log_path = k.dir + "/run/log.csv";
  const std::string text = read_text(log_path);
  if (!text.empty() && text.back() != '\n') {
    k.torn_tail = true;
    write_file(log_path, text.substr(0, text.rfind('\n') + 1));
  }
  return k;
}

void expect_complete_to_the_kill(const KilledRun& k, long rows_waited) {
  // Then the log parses with the project's reader, one row per period from t = 0 without a gap
  const CsvTable log = read_csv(k.dir + "/run/log.csv");
  const CsvTable plant = read_csv(k.dir + "/sim/plant.csv");
  const long n = static_cast<long>(log.rows.size());
  ASSERT_GE(n, rows_waited);
  const int c_t = log.column("t"), c_clock = log.column("t_clock"), c_unix = log.column("t_unix");
  ASSERT_GE(c_unix, 0);
  for (long i = 0; i < n; ++i) {
    const auto& row = log.rows[static_cast<std::size_t>(i)];
    EXPECT_NEAR(row[static_cast<std::size_t>(c_t)], kPeriod * static_cast<double>(i), 1e-9) << "row " << i;
  }
  // And it holds a row for every period the server saw end: at most the interrupted cycle is lost
  EXPECT_GE(n, k.server_steps) << "the server handled " << k.server_steps << " steps";
  EXPECT_NEAR(k.server_t, kPeriod * static_cast<double>(k.server_steps), 1e-3);  // printed to 6 digits
  ASSERT_EQ(static_cast<long>(plant.rows.size()), k.server_steps + 1);  // t = 0 and one per step
  const double t_last = log.rows.back()[static_cast<std::size_t>(c_clock)];
  EXPECT_GE(t_last, k.server_t - kPeriod - 1e-9) << "the log ends before the last period before the kill";
  // And each row is the cycle the server saw: the command it logged is the one the server applied
  // over the next period (sent with 2 decimals and whole degrees)
  const int p_t = plant.column("t");
  const std::pair<const char*, double> channels[] = {
      {"mass_pct", 0.005}, {"pump_pct", 0.005}, {"servo_deg", 0.5}};
  for (long i = 0; i < std::min(n, k.server_steps); ++i) {
    const auto& row = log.rows[static_cast<std::size_t>(i)];
    const auto& next = plant.rows[static_cast<std::size_t>(i + 1)];
    ASSERT_NEAR(next[static_cast<std::size_t>(p_t)], row[static_cast<std::size_t>(c_clock)] + kPeriod, 1e-9);
    for (const auto& [name, tol] : channels)
      ASSERT_NEAR(row[static_cast<std::size_t>(log.column(name))],
                  next[static_cast<std::size_t>(plant.column(std::string(name) + "_cmd"))], tol + 1e-9)
          << name << " in row " << i;
  }
  // And every row carries its absolute time: the cycles' starts, in order, within the runtime's
  // life on the system clock (1 s of margin for a step of that clock)
  for (long i = 0; i < n; ++i) {
    const double u = log.rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(c_unix)];
    EXPECT_GE(u, k.unix_before - 1.0) << "row " << i;
    EXPECT_LE(u, k.unix_after + 1.0) << "row " << i;
    if (i > 0) {
      EXPECT_GT(u, log.rows[static_cast<std::size_t>(i - 1)][static_cast<std::size_t>(c_unix)]) << "row " << i;
    }
  }
  // And the event file, written line by line, says when the run started
  const std::string events = read_text(k.dir + "/run/events.log");
  EXPECT_TRUE(std::regex_search(events, std::regex(R"(run started at 20\d\d-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z)")))
      << events;
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back(), '\n');
  std::cout << "killed after " << n << " rows" << (k.torn_tail ? " and part of one more" : "") << "; the server saw "
            << k.server_steps << " periods end\n";
}

// The live MCAP recording (run-robot --mcap) after the kill: it has no summary, but from its
// magic on it is whole records up to at most one cut short, and a chunk for every second
// (10 rows) of log.csv but the last: what a reader without the index (`mcap recover`) reads.
void expect_mcap_to_the_kill(const KilledRun& k) {
  const std::string bytes = read_text(k.dir + "/run/log.mcap");
  const long rows = count_lines(k.dir + "/run/log.csv") - 1;
  ASSERT_GE(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89MCAP0\r\n", 8));
  std::size_t at = 8;
  long chunks = 0;
  bool footer = false;
  while (at + 9 <= bytes.size()) {
    const auto op = static_cast<unsigned char>(bytes[at]);
    std::uint64_t length = 0;
    for (int i = 0; i < 8; ++i) length |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + 1 + i])) << (8 * i);
    if (length > bytes.size() - at - 9) break;  // the record the kill cut short
    ASSERT_GE(op, 0x01) << "no record at byte " << at;
    ASSERT_LE(op, 0x0f) << "no record at byte " << at;
    chunks += op == 0x06;
    footer = footer || op == 0x02;
    at += 9 + length;
  }
  EXPECT_FALSE(footer) << "a killed recording has no footer";
  EXPECT_GE(chunks, rows / 10 - 1) << rows << " rows in log.csv";
}

}  // namespace

TEST(DurableLog, AKilledRuntimeKeepsARowForEveryPeriodTheServerSawEnd) {
  // Given run-robot flying against sim-robot on a stepped clock, when it is killed (SIGKILL) at
  // three points of a mission (the instant in its cycle is whatever the scheduler makes it),
  // its log not synced, synced every 10 rows and synced every row
  for (const auto& [rows, fsync_every] : {std::pair<long, long>{3, 0}, {57, 10}, {230, 1}}) {
    SCOPED_TRACE("killed after " + std::to_string(rows) + " rows, --fsync-every " + std::to_string(fsync_every));
    const KilledRun k = kill_after("kill9_" + std::to_string(rows), rows, fsync_every);
    expect_complete_to_the_kill(k, rows);
    expect_mcap_to_the_kill(k);
  }
}
