// SPDX-License-Identifier: BSD-3-Clause
// MCAP files, written to the MCAP specification, major version 0 (https://mcap.dev/spec): the
// container of timestamped messages that Foxglove opens and PlotJuggler loads. A writer is
// used incrementally -- open, add schemas and channels, write messages, close -- so a live
// recorder can write as a run goes. The file it writes is
//
//   Magic Header
//   { Schema | Channel | Metadata | Chunk MessageIndex... }      data section, in writing order
//   DataEnd(data_section_crc)
//   Schema... Channel... Statistics ChunkIndex... MetadataIndex...   summary section
//   SummaryOffset...                                                 one per group above
//   Footer(summary_start, summary_offset_start, summary_crc) Magic
//
// Messages go into uncompressed chunks (compression ""), each followed by one MessageIndex
// per channel it holds, and each chunk is listed in the summary by a ChunkIndex: an indexed
// reader (McapIndexedReader of @mcap/core, Foxglove) finds messages through the chunk indexes
// only, so unchunked messages would be invisible to it. Schema, Channel and Metadata records
// are written outside the chunks, before any message that refers to them, and repeated in
// the summary. Statistics hold the message count per channel and the first and last log
// time. Every CRC of the specification is filled: each chunk's (its records), the data
// section's (from the first byte of the file up to DataEnd) and the summary's (from the
// summary's start up to the Footer's summary_crc).
//
// Integers are little-endian whatever the machine. Times are MCAP Timestamps: uint64
// nanoseconds since an epoch that the file's user states (glidetrack export: Unix time where
// the run recorded its start, else time since the start; loop/log_mcap.h).
//
// Write errors are never ignored: a failed write (disk full, I/O error, file-size limit)
// throws LogWriteError (io/csv_log.h) naming the file, and the file is cut back to its last
// complete record, where an MCAP reader that reads without the index (and `mcap recover`)
// finds every chunk written before. A chunk reaches the file when it is full (chunk_bytes)
// or at flush(); so a live recorder bounds what a crash can lose by calling flush() as often
// as it likes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "glidetrack/io/crc32.h"
#include "glidetrack/io/message_sink.h"

namespace glidetrack {


struct McapWriterSettings {
  /// Header.profile: "" as no well-known profile (ros1, ros2) covers JSON messages.
  std::string profile;
  /// Header.library: the writer's name and version; "" for "glidetrack <version>".
  std::string library;
  /// A chunk is ended and written once its records reach this many bytes [bytes]. Larger
  /// chunks cost readers less per chunk; smaller ones reach the file sooner. In [1, 2^30].
  std::size_t chunk_bytes = std::size_t{1} << 20;
};

class McapWriter : public MessageSink {
 public:
  /// Creates `path` (replacing it) and writes the magic and the Header at once. Throws
  /// std::runtime_error if it cannot be opened, LogWriteError if it cannot be written, and
  /// std::invalid_argument for settings out of range.
  McapWriter(const std::string& path, McapWriterSettings settings = {});
  /// close()s the file if it is open; an error here is not reported (call close() to see it).
  ~McapWriter() override;
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// Adds a Schema record and returns its id (1, 2, ...). A schema identical to one added
  /// before (name, encoding and data) returns that one's id. `encoding` is a well-known schema
  /// encoding, e.g. "jsonschema", and `data` the schema in it.
  std::uint16_t add_schema(std::string_view name, std::string_view encoding, std::string_view data) override;
  /// Adds a Channel record and returns its id (1, 2, ...). schema_id: an id add_schema() gave, or
  /// 0 for none; message_encoding: e.g. "json". std::invalid_argument for an unknown schema id
  /// or past 65535 channels.
  std::uint16_t add_channel(std::uint16_t schema_id, std::string_view topic, std::string_view message_encoding,
                            const McapKeyValues& metadata = {}) override;
  /// Adds a Metadata record (e.g. what the file was made from), indexed in the summary.
  void add_metadata(std::string_view name, const McapKeyValues& metadata);

  /// Appends a Message record to the open chunk. log_time, publish_time: MCAP Timestamps [ns];
  /// data: the message in its channel's encoding. Copies `data`; allocates nothing once the
  /// chunk and its index have grown to their working size, and writes to the file only when
  /// the chunk is full. std::invalid_argument for an unknown channel; LogWriteError if writing
  /// a full chunk fails (or failed before).
  void write_message(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time,
                     std::string_view data) override;
  /// Ends the open chunk, if it holds a message, and writes it with its message indexes.
  /// LogWriteError on failure.
  void flush();
  /// flush(), then writes DataEnd, the summary, the summary offsets, the Footer and the closing
  /// magic, and closes the file. LogWriteError if any of it fails. Further calls do nothing.
  void close();

  std::uint64_t messages() const { return message_count_; }
  /// Messages on channel `channel_id` so far (0 for an unknown channel).
  std::uint64_t messages(std::uint16_t channel_id) const;
  /// Bytes in the file so far.
  std::uint64_t bytes_written() const { return offset_; }
  const std::string& path() const { return path_; }

 private:
  struct Channel {
    std::string record;  // the whole Channel record, opcode and length included, for the summary
    std::uint64_t messages = 0;
    std::uint32_t sequence = 0;
    std::vector<std::pair<std::uint64_t, std::uint64_t>> index;  // (log_time, offset in chunk) of the open chunk
  };
  struct Schema {
    std::string name, encoding, data;
    std::string record;
  };

  void write_bytes(const void* data, std::size_t n);  // to the file; updates offset_ and the CRCs
  void write_record(const std::string& record);       // a whole record, committed at its end
  void write_chunk();
  void check_open() const;
  [[noreturn]] void fail(int err);

  std::string path_;
  int fd_ = -1;
  McapWriterSettings settings_;
  bool failed_ = false;
  std::string error_;

  std::uint64_t offset_ = 0;     // bytes written to the file
  std::uint64_t committed_ = 0;  // offset of the end of the last complete record
  Crc32 data_crc_;               // of every byte written, up to DataEnd
  Crc32 summary_crc_;            // of the summary, once summary_start_ is set
  std::uint64_t summary_start_ = 0;

  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;  // channel id = index + 1
  std::vector<std::string> metadata_indexes_;  // MetadataIndex records for the summary
  std::vector<std::string> chunk_indexes_;     // ChunkIndex records for the summary

  // The open chunk: its records, first and last log time, and the channels it holds.
  std::vector<unsigned char> chunk_;
  std::uint64_t chunk_start_time_ = 0, chunk_end_time_ = 0;
  std::vector<std::uint16_t> chunk_channels_;
  std::string scratch_;  // the chunk's header and message indexes as they are written

  std::uint64_t message_count_ = 0;
  std::uint64_t start_time_ = 0, end_time_ = 0;
  std::uint32_t chunk_count_ = 0;
};

}  // namespace glidetrack
