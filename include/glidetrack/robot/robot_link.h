// SPDX-License-Identifier: BSD-3-Clause
// The runtime's connection to a robot server: one TCP stream and a RobotProtocol.
//
// Replies carry no request id, so the link counts them: every read owes one reply line, and
// replies arrive in the order of the reads. A reply that misses its cycle's read window is
// still owed; when it arrives later it is recognised by the count and dropped, so a late
// reply is never taken for the answer to a newer read. If more than max_owed replies are
// owed (a stalled or broken server), the link closes itself and must be reconnected.
//
// Lock-step mode (a stepped simulated server, docs/robot.md "Shared clock"): the server's time
// moves only on S,step, so a slow reply is not a late one. Reads then wait for every reply and
// sends for the socket, up to lock_step_timeout, instead of the read window and the send
// timeout: no timeout can change what the runtime sees, however slow either side runs. A server
// that stays silent for lock_step_timeout has broken the lock step; the link closes.
#pragma once

#include <array>
#include <limits>
#include <string>

#include "glidetrack/robot/robot_protocol.h"
#include "glidetrack/robot/tcp.h"

namespace glidetrack {

struct LinkSettings {
  std::string host = "127.0.0.1";  ///< robot server address
  int port = 5005;                 ///< robot server port, 1..65535
  double connect_timeout = 1.0;    ///< longest wait for one connection attempt [s, wall clock], > 0
  double io_timeout = 0.03;        ///< read window of one cycle: all replies must arrive within it [s, wall], > 0
  double send_timeout = 0.02;      ///< longest wait to hand one write to the socket [s, wall], > 0
  int max_owed = 64;               ///< replies owed before the link is declared broken, >= 1
  double lock_step_timeout = 60.0; ///< lock-step mode: longest wait for a reply or a send [s, wall], > 0
};

/// Throws std::invalid_argument on a bad port or a non-positive timeout.
void validate(const LinkSettings& s);

/// Counters since construction.
struct LinkStats {
  long lines = 0;             ///< reply lines received
  long overlong = 0;          ///< lines dropped for exceeding kMaxLineBytes
  long late_dropped = 0;      ///< replies that arrived after their read window
  long unsolicited = 0;       ///< lines that arrived while nothing was owed
  long read_timeouts = 0;     ///< replies missing at the end of a read window
  long commands_sent = 0;
  long commands_refused = 0;  ///< commands the protocol refused to format (non-finite)
  long connects = 0;
  long disconnects = 0;       ///< connections lost or closed by the link
};

class RobotLink {
 public:
  /// The link keeps a reference to the protocol, which must outlive it.
  RobotLink(const RobotProtocol& protocol, LinkSettings settings);

  /// One connection attempt, waiting at most timeout_s [s]. Clears the owed count.
  bool connect(double timeout_s, std::string& error);
  void disconnect(const std::string& why);
  bool connected() const { return stream_.valid(); }

  /// Lock-step mode on or off (see above); off (real time) by default.
  void set_lock_step(bool on) { lock_step_ = on; }
  bool lock_step() const { return lock_step_; }

  /// No read, send or connection attempt waits past this monotonic time [s] (monotonic_now);
  /// infinite by default. The failsafe hold sets it, so a stalling server cannot stretch the
  /// hold in wall-clock time. A read cut short by it is a timeout, never a lost lock step.
  void set_wall_deadline(double monotonic_s) { wall_deadline_ = monotonic_s; }
  double wall_deadline() const { return wall_deadline_; }

  /// Sends the reads of `channels` in one write and waits until every reply has arrived or
  /// the read window (io_timeout) has passed. Each requested channel's status in `frame` is
  /// set (kTimeout for a missing reply); the others are kNotRequested. Returns kOk, or
  /// kClosed / kError when the connection is gone (the link is then disconnected). In lock-step
  /// mode it waits for every reply up to lock_step_timeout, and a reply still missing then
  /// disconnects the link (kError).
  IoStatus read_sensors(ChannelMask channels, SensorFrame& frame);

  /// Sends an actuator command; a command the protocol refuses (non-finite) is not sent and
  /// returns kError without dropping the link.
  IoStatus send_command(const RobotActuators& a);

  /// Stepped simulated servers: advances the server clock by dt [s].
  IoStatus send_step(double dt);

  /// Asks for the server clock and waits up to timeout_s [s] for the reply. kTimeout if the
  /// server gave none; kError if the reply is not a clock (a real robot server).
  IoStatus query_clock(ServerClock& out, double timeout_s);

  long owed() const { return owed_; }
  const LinkStats& stats() const { return stats_; }
  /// Why the link last failed, for the event log.
  const std::string& last_error() const { return last_error_; }
  const LinkSettings& settings() const { return settings_; }

 private:
  IoStatus send(std::string_view bytes);
  // Reads one line until the deadline; drops the link on kClosed / kError.
  IoStatus next_line(LineResult& kind, std::string_view& line, double deadline);

  const RobotProtocol& protocol_;
  LinkSettings settings_;
  TcpStream stream_;
  long owed_ = 0;
  bool lock_step_ = false;
  double wall_deadline_ = std::numeric_limits<double>::infinity();
  LinkStats stats_;
  std::string last_error_;
  std::array<char, 512> tx_{};
};

}  // namespace glidetrack
