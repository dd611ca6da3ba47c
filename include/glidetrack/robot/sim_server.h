// SPDX-License-Identifier: BSD-3-Clause
// The simulated robot server: the text protocol of text_protocol.h on 127.0.0.1, backed by the
// plant of every loop (loop/plant_simulator.h: the model, rate- and range-limited actuators, RK4
// of the quaternion plant at a fixed step) and the sensor models of estimation/ (SensorSuite:
// rates, latencies, seeded noise, AprilTag camera).
//
// Shared clock (docs/robot.md, "Shared clock"). The server owns simulated time t:
//   stepped      t advances only on S,step,<dt>, -- the client paces the run, as fast as both
//                sides compute; lines are handled in order, so the reads that follow a step
//                see the state after it. Deterministic: in-process and two-process runs of
//                the same pipeline see the plant at the same instants.
//   free-running t = speed * (wall-clock time since start); speed 1 is real time.
// R,clock, tells a client which, so it can put its own clock on the server's.
//
// Sensor sampling (server.sampling):
//   on_read      a read at time t calls SensorSuite::sample(t, x(t)) once per distinct t, as an
//                in-process loop sampling once per control cycle does; a tags reply reports the
//                newest camera frame not yet reported.
//   every_step   the sensors sample the plant after every plant step (and at the start), as the
//                experiment study's sensors do (simulation/experiment.h); a tags reply reports
//                every fix that arrived since the last tags reply (up to kMaxTagFixes). With it
//                a stepped run flies the mission of an experiment study's trial.
// Depth and IMU replies hold the newest sample in both.
//
// The server is single-threaded (one poll loop); run() returns when `stop` becomes true or the
// wall-clock lifetime ends.
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "glidetrack/estimation/sensor_suite.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/robot/runtime_observer.h"
#include "glidetrack/loop/plant_simulator.h"
#include "glidetrack/model/glider_model.h"
#include "glidetrack/robot/actuator_wiring.h"
#include "glidetrack/robot/faults.h"
#include "glidetrack/robot/tcp.h"
#include "glidetrack/robot/text_protocol.h"
#include "glidetrack/util/random.h"

namespace glidetrack {

/// Limits of the simulated server (docs/robot.md, "Limits").
inline constexpr double kMinServerStep = 1e-4;      ///< plant step [s]: a step request costs at most 1e5 RK4 steps
inline constexpr double kMaxServerStep = 1.0;       ///< plant step [s]
inline constexpr double kMinServerSpeed = 1e-3;     ///< free-running clock speed
inline constexpr double kMaxServerSpeed = 1e3;
inline constexpr double kMaxFaultDuration = 60.0;   ///< longest fault [s]: no client can disable the server for longer
inline constexpr std::size_t kMaxPendingReplies = 256;  ///< held-back replies per client (delay fault)
inline constexpr double kIdleEvictionTime = 1.0;    ///< a full server closes a client silent this long [s, wall]
inline constexpr double kMaxCatchUpSteps = 1e5;     ///< plant steps per poll when a free clock is behind

enum class SensorSampling { kOnRead, kEveryStep };

struct SimServerSettings {
  bool stepped = true;        ///< clock mode (see above)
  SensorSampling sampling = SensorSampling::kOnRead;  ///< when the sensors sample the plant (see above)
  double speed = 1.0;         ///< free-running: server seconds per wall second, > 0
  double dt = 0.01;           ///< plant integration step [s], > 0
  int reply_digits = 9;       ///< significant digits of the numbers in replies, 1..17
  double log_period = 0.1;    ///< plant log interval [s], > 0; a multiple of dt
  std::vector<FaultSpec> faults;  ///< schedule, in server time
  std::uint64_t seed = 1;     ///< garbage lines (the sensors have their own seed)
  int max_clients = 4;        ///< concurrent connections, >= 1
};

/// Throws std::invalid_argument on a bad value.
void validate(const SimServerSettings& s);

/// Counters since start.
struct SimServerStats {
  long connections = 0;
  long lines = 0;
  long reads = 0;
  long commands = 0;           ///< S,inputsPos applied
  long commands_rejected = 0;  ///< S,inputsPos with a non-finite value (never applied)
  long steps = 0;
  long invalid_lines = 0;
  long faults = 0;             ///< faults started
};

class SimRobotServer {
 public:
  /// The server copies everything it is given. Listens on 127.0.0.1:port (0: a free port).
  SimRobotServer(const GliderModel& model, const ActuatorWiring& wiring, const SensorConfig& sensors,
                 const Tank& tank, std::uint64_t sensor_seed, const Vector12& x0, const Input& u0,
                 SimServerSettings settings, int port);
  ~SimRobotServer();
  SimRobotServer(const SimRobotServer&) = delete;
  SimRobotServer& operator=(const SimRobotServer&) = delete;

  int port() const { return listener_.port(); }

  /// Writes the plant log (base log columns and the server's own) to path, each row to the
  /// file as it is logged (LogPolicy::write_every_row).
  void open_log(const std::string& path);
  /// Event lines ("t=... fault dropout for 1 s") go to this file and to stderr if `echo`.
  void open_events(const std::string& path, bool echo);
  /// Hands every row of the plant log (at log_period, whether or not a log is open) and every
  /// event to o as well (live telemetry of the truth); o must outlive the server.
  void add_observer(RowObserver& o);

  /// Starts a fault now (F line semantics).
  void inject(FaultKind kind, double duration, double value);

  /// Serves until stop is true or max_wall seconds have passed.
  void run(const std::atomic<bool>& stop, double max_wall);
  /// Also stops when stop_signal is non-zero (a signal handler's stop request).
  void run(const std::atomic<bool>& stop, const std::atomic<int>& stop_signal, double max_wall);
  /// One iteration of the loop, waiting at most max_wait seconds for I/O.
  void poll_once(double max_wait);

  double time() const { return t_; }
  const Vector12& state() const { return plant_.state(); }
  const Input& achieved() const { return plant_.achieved(); }
  const Input& command() const { return plant_.command(); }
  const SimServerStats& stats() const { return stats_; }
  int clients() const;
  /// Replies held back (delay fault) over every client; at most kMaxPendingReplies each.
  std::size_t pending_replies() const;

 private:
  struct Client {
    TcpStream stream;
    struct Pending {
      double release;  // wall-clock [s]
      std::string bytes;
    };
    std::deque<Pending> pending;
    double last_line = 0.0;  // wall-clock time of the last line received (or of the connection)
  };

  void advance_to(double t_target);
  // Free-running clock: advances the plant toward speed * wall time, at most kMaxCatchUpSteps.
  void catch_up(double now);
  void plant_step(double h);
  void maybe_log();
  void start_fault(const FaultSpec& f);
  void expire_faults();
  bool active(FaultKind k) const;
  void handle_line(Client& c, std::string_view line);
  void reply(Client& c, std::string_view bytes);
  void sample_sensors();
  // Holds a sample: the newest IMU and depth, and the camera's fixes not yet reported.
  void hold(const MeasurementBundle& y);
  std::size_t format_channel(SensorChannel ch, char* buf, std::size_t cap);
  std::size_t garbage_line(char* buf, std::size_t cap);
  void event(const std::string& text);
  void flush_pending(double now);

  struct PlantLog;
  static PlantSettings plant_settings(const SimServerSettings& s, const ActuatorWiring& w);

  GliderModel model_;
  ActuatorWiring wiring_;
  SensorSuite sensors_;
  SimServerSettings settings_;
  PlantSimulator plant_;  // of model_, with the wiring's actuator limits
  TcpListener listener_;
  std::vector<std::unique_ptr<Client>> clients_;

  double t_ = 0.0;
  RobotActuators command_raw_;
  double wall0_ = 0.0;
  long log_index_ = 0;

  // Lazily sampled sensors.
  bool sampled_ = false;
  double t_sampled_ = 0.0;
  ImuSample imu_;
  DepthSample depth_;
  CameraFrame camera_;  // newest frame not yet reported
  bool camera_pending_ = false;

  // Faults: end time per kind (server time or wall time), < 0 when inactive.
  double fault_end_[kNumFaultKinds];
  double delay_ = 0.0;
  std::size_t next_scheduled_ = 0;
  std::vector<FaultSpec> schedule_;

  Rng garbage_rng_;
  SimServerStats stats_;
  std::unique_ptr<PlantLog> plant_log_;
  std::unique_ptr<CsvLog> log_;
  std::vector<RowObserver*> observers_;
  std::FILE* events_ = nullptr;
  bool echo_events_ = false;
};

}  // namespace glidetrack
