// SPDX-License-Identifier: BSD-3-Clause
// Why a run ended, as run.json's "stop_reason" and every result type say it.
#pragma once

namespace glidetrack {

enum class StopReason {
  kCompleted,     ///< "completed": the run went its full length
  kNonFinite,     ///< "non_finite": the state or a command turned non-finite, the run stopped there
  kInterrupted,   ///< "interrupted": SIGINT or SIGTERM stopped it
  kWriteError,    ///< "write_error": a log or report could not be written
  kFailsafe,      ///< "failsafe": the robot runtime's failsafe ended the mission
  kClock,         ///< "clock": the robot runtime's clock was implausible
  kNoConnection,  ///< "no_connection": no robot server answered
  kMissionComplete,  ///< "mission_complete": the mission's last waypoint and loiter are done
  kInfeasible,    ///< "infeasible": the vehicle made no progress against the current
};

/// The name run.json gives the reason, e.g. "non_finite".
const char* to_string(StopReason r);

}  // namespace glidetrack
