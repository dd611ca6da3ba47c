// SPDX-License-Identifier: BSD-3-Clause
// Where timestamped messages on channels go: an MCAP file (io/mcap_writer.h) or the live
// clients of the telemetry server (robot/telemetry_server.h). A producer of messages -- a
// log's rows as channels (loop/log_mcap.h) -- writes to either through this interface, so a
// run looks the same in Foxglove whether it was recorded or is watched live.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace glidetrack {

/// A Map<string, string> of the MCAP specification, in the order given.
using McapKeyValues = std::vector<std::pair<std::string, std::string>>;

class MessageSink {
 public:
  virtual ~MessageSink() = default;
  /// A schema (its name, encoding such as "jsonschema", and text); returns its id (1, 2, ...).
  virtual std::uint16_t add_schema(std::string_view name, std::string_view encoding, std::string_view data) = 0;
  /// A channel of messages on `topic`, encoded as message_encoding (e.g. "json"), of the
  /// schema schema_id (0 for none); returns its id (1, 2, ...).
  virtual std::uint16_t add_channel(std::uint16_t schema_id, std::string_view topic,
                                    std::string_view message_encoding, const McapKeyValues& metadata) = 0;
  /// One message on a channel: log_time and publish_time in nanoseconds, data in the
  /// channel's encoding (copied).
  virtual void write_message(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time,
                             std::string_view data) = 0;
};

}  // namespace glidetrack
