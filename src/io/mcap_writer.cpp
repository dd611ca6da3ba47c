// SPDX-License-Identifier: BSD-3-Clause
// The records of the MCAP specification (https://mcap.dev/spec, "Records" and
// "Serialization"), each built as <opcode><uint64 content length><content>.
#include "glidetrack/io/mcap_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "glidetrack/io/csv_log.h"
#include "glidetrack/version.h"

namespace glidetrack {

namespace {

// The opcodes of the records written (spec, "Records").
enum Op : unsigned char {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// "0x89, M, C, A, P, 0x30, \r, \n": the major version 0.
constexpr unsigned char kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

// Little-endian fixed-width integers (spec, "Fixed-width types"), appended to a byte string.
template <typename T, typename Bytes>
void put(Bytes& out, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i) out.push_back(static_cast<typename Bytes::value_type>((v >> (8 * i)) & 0xFFu));
}
void put_u8(std::string& out, unsigned v) { out.push_back(static_cast<char>(v)); }
void put_u16(std::string& out, std::uint16_t v) { put(out, v); }
void put_u32(std::string& out, std::uint32_t v) { put(out, v); }
void put_u64(std::string& out, std::uint64_t v) { put(out, v); }

// String and Bytes with a uint32 length prefix.
void put_string(std::string& out, std::string_view s) {
  if (s.size() > 0xFFFFFFFFu) throw std::invalid_argument("MCAP: a string of more than 2^32 - 1 bytes");
  put_u32(out, static_cast<std::uint32_t>(s.size()));
  out.append(s.data(), s.size());
}

// Map<string, string>: a uint32 byte length, then the key and value strings.
void put_map(std::string& out, const McapKeyValues& map) {
  std::string entries;
  for (const auto& [k, v] : map) {
    put_string(entries, k);
    put_string(entries, v);
  }
  put_string(out, entries);
}

// <opcode><uint64 content length><content>.
std::string record(unsigned char opcode, const std::string& content) {
  std::string r;
  r.reserve(9 + content.size());
  put_u8(r, opcode);
  put_u64(r, content.size());
  r += content;
  return r;
}

// Bytes of a Message record before its data: opcode, length, channel_id, sequence, log_time,
// publish_time.
constexpr std::size_t kMessageHead = 1 + 8 + 2 + 4 + 8 + 8;
// Bytes of a Chunk record before its records: opcode, length, message_start_time,
// message_end_time, uncompressed_size, uncompressed_crc, compression "" and the records' length.
constexpr std::size_t kChunkHead = 1 + 8 + 8 + 8 + 8 + 4 + 4 + 8;

}  // namespace

McapWriter::McapWriter(const std::string& path, McapWriterSettings settings) : path_(path), settings_(std::move(settings)) {
  if (settings_.chunk_bytes < 1 || settings_.chunk_bytes > (std::size_t{1} << 30))
    throw std::invalid_argument("McapWriter: chunk_bytes must be in [1, 2^30]");
  if (settings_.library.empty()) settings_.library = std::string("glidetrack ") + GLIDETRACK_VERSION_STRING;
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open " + path + " for writing: " + std::strerror(errno));
  chunk_.reserve(settings_.chunk_bytes + 4096);
  std::string header;
  put_string(header, settings_.profile);
  put_string(header, settings_.library);
  // Written at once: a file that cannot be written fails before a run starts.
  try {
    write_bytes(kMagic, sizeof kMagic);
    write_record(record(kHeader, header));
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
}

McapWriter::~McapWriter() {
  if (fd_ < 0) return;
  if (!failed_) {
    try {
      close();
    } catch (const std::exception&) {
      // Reported by close() to callers that ask; the file is valid to its last record.
    }
  }
  if (fd_ >= 0) ::close(fd_);
}

void McapWriter::fail(int err) {
  // Cut the file back to its last complete record, so that it ends on a record boundary.
  if (::ftruncate(fd_, static_cast<off_t>(committed_)) != 0) {
    // Not a regular file (a pipe, /dev/full): nothing to cut back.
  }
  failed_ = true;
  error_ = "cannot write " + path_ + ": " + std::strerror(err);
  throw LogWriteError(error_);
}

void McapWriter::check_open() const {
  if (failed_) throw LogWriteError(error_);
  if (fd_ < 0) throw std::logic_error("McapWriter: " + path_ + " is closed");
}

void McapWriter::write_bytes(const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(fd_, p + done, n - done);
    if (w > 0) {
      done += static_cast<std::size_t>(w);
      continue;
    }
    if (w < 0 && errno == EINTR) continue;
    fail(w == 0 ? EIO : errno);
  }
  // The data section's CRC covers every byte before DataEnd, the summary's every byte from
  // summary_start on (spec, "Data End" and "Footer").
  if (summary_start_ == 0)
    data_crc_.update(p, n);
  else
    summary_crc_.update(p, n);
  offset_ += n;
}

void McapWriter::write_record(const std::string& r) {
  write_bytes(r.data(), r.size());
  committed_ = offset_;
}

std::uint16_t McapWriter::add_schema(std::string_view name, std::string_view encoding, std::string_view data) {
  check_open();
  for (std::size_t i = 0; i < schemas_.size(); ++i) {
    const Schema& s = schemas_[i];
    if (s.name == name && s.encoding == encoding && s.data == data) return static_cast<std::uint16_t>(i + 1);
  }
  if (schemas_.size() >= 0xFFFFu) throw std::invalid_argument("McapWriter: more than 65535 schemas");
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);  // 0 means "no schema"
  std::string content;
  put_u16(content, id);
  put_string(content, name);
  put_string(content, encoding);
  put_string(content, data);
  Schema s{std::string(name), std::string(encoding), std::string(data), record(kSchema, content)};
  write_record(s.record);
  schemas_.push_back(std::move(s));
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, std::string_view topic, std::string_view message_encoding,
                                      const McapKeyValues& metadata) {
  check_open();
  if (schema_id > schemas_.size())
    throw std::invalid_argument("McapWriter: channel '" + std::string(topic) + "' names schema " +
                                std::to_string(schema_id) + ", which was not added");
  if (channels_.size() >= 0xFFFFu) throw std::invalid_argument("McapWriter: more than 65535 channels");
  const auto id = static_cast<std::uint16_t>(channels_.size() + 1);
  std::string content;
  put_u16(content, id);
  put_u16(content, schema_id);
  put_string(content, topic);
  put_string(content, message_encoding);
  put_map(content, metadata);
  Channel c;
  c.record = record(kChannel, content);
  write_record(c.record);
  channels_.push_back(std::move(c));
  return id;
}

void McapWriter::add_metadata(std::string_view name, const McapKeyValues& metadata) {
  check_open();
  std::string content;
  put_string(content, name);
  put_map(content, metadata);
  const std::string r = record(kMetadata, content);
  const std::uint64_t at = offset_;
  write_record(r);
  std::string index;
  put_u64(index, at);
  put_u64(index, r.size());
  put_string(index, name);
  metadata_indexes_.push_back(record(kMetadataIndex, index));
}

std::uint64_t McapWriter::messages(std::uint16_t channel_id) const {
  return channel_id >= 1 && channel_id <= channels_.size() ? channels_[channel_id - 1u].messages : 0;
}

void McapWriter::write_message(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time,
                               std::string_view data) {
  check_open();
  if (channel_id < 1 || channel_id > channels_.size())
    throw std::invalid_argument("McapWriter: message on channel " + std::to_string(channel_id) + ", which was not added");
  Channel& c = channels_[channel_id - 1u];
  const bool first_in_chunk = chunk_.empty();  // the chunk holds Message records only
  if (c.index.empty()) chunk_channels_.push_back(channel_id);
  // The index holds the record's offset in the chunk's uncompressed records (spec, "Message Index").
  c.index.emplace_back(log_time, chunk_.size());
  put(chunk_, std::uint8_t{kMessage});
  put(chunk_, static_cast<std::uint64_t>(kMessageHead - 9 + data.size()));
  put(chunk_, channel_id);
  put(chunk_, c.sequence++);
  put(chunk_, log_time);
  put(chunk_, publish_time);
  chunk_.insert(chunk_.end(), data.begin(), data.end());

  if (first_in_chunk) {
    chunk_start_time_ = chunk_end_time_ = log_time;
  } else {
    chunk_start_time_ = std::min(chunk_start_time_, log_time);
    chunk_end_time_ = std::max(chunk_end_time_, log_time);
  }
  start_time_ = message_count_ == 0 ? log_time : std::min(start_time_, log_time);
  end_time_ = message_count_ == 0 ? log_time : std::max(end_time_, log_time);
  ++message_count_;
  ++c.messages;
  if (chunk_.size() >= settings_.chunk_bytes) write_chunk();
}

void McapWriter::write_chunk() {
  if (chunk_channels_.empty()) return;
  const std::uint64_t chunk_start = offset_;
  const std::uint32_t crc = crc32(chunk_.data(), chunk_.size());
  scratch_.clear();
  put_u8(scratch_, kChunk);
  put_u64(scratch_, kChunkHead - 9 + chunk_.size());
  put_u64(scratch_, chunk_start_time_);
  put_u64(scratch_, chunk_end_time_);
  put_u64(scratch_, chunk_.size());  // uncompressed_size
  put_u32(scratch_, crc);            // uncompressed_crc
  put_u32(scratch_, 0);              // compression: "" (none)
  put_u64(scratch_, chunk_.size());  // records, uint64 length-prefixed
  write_bytes(scratch_.data(), scratch_.size());
  write_bytes(chunk_.data(), chunk_.size());
  committed_ = offset_;
  const std::uint64_t chunk_length = offset_ - chunk_start;

  // One Message Index per channel in the chunk, right after it, in channel order.
  std::sort(chunk_channels_.begin(), chunk_channels_.end());
  scratch_.clear();
  std::string offsets;  // the ChunkIndex's message_index_offsets: channel id -> file offset
  for (std::uint16_t id : chunk_channels_) {
    Channel& c = channels_[id - 1u];
    put_u16(offsets, id);
    put_u64(offsets, offset_ + scratch_.size());
    put_u8(scratch_, kMessageIndex);
    put_u64(scratch_, 2 + 4 + 16 * c.index.size());
    put_u16(scratch_, id);
    put_u32(scratch_, static_cast<std::uint32_t>(16 * c.index.size()));
    for (const auto& [t, at] : c.index) {
      put_u64(scratch_, t);
      put_u64(scratch_, at);
    }
    c.index.clear();
  }
  const std::uint64_t index_length = scratch_.size();
  write_record(scratch_);

  std::string ci;
  put_u64(ci, chunk_start_time_);
  put_u64(ci, chunk_end_time_);
  put_u64(ci, chunk_start);
  put_u64(ci, chunk_length);
  put_string(ci, offsets);
  put_u64(ci, index_length);
  put_string(ci, "");            // compression
  put_u64(ci, chunk_.size());    // compressed_size: the records as stored
  put_u64(ci, chunk_.size());    // uncompressed_size
  chunk_indexes_.push_back(record(kChunkIndex, ci));
  ++chunk_count_;
  chunk_.clear();
  chunk_channels_.clear();
}

void McapWriter::flush() {
  check_open();
  write_chunk();
}

void McapWriter::close() {
  if (fd_ < 0 && !failed_) return;
  check_open();
  write_chunk();

  std::string data_end;
  put_u32(data_end, data_crc_.value());
  write_record(record(kDataEnd, data_end));

  // The summary, grouped by opcode (spec, "Summary Section"): the channels come before the
  // Statistics record, which counts messages per channel.
  summary_start_ = offset_;
  std::string summary_offsets;
  auto group = [&](unsigned char opcode, auto&& write_group) {
    const std::uint64_t start = offset_;
    write_group();
    if (offset_ == start) return;
    std::string so;
    put_u8(so, opcode);
    put_u64(so, start);
    put_u64(so, offset_ - start);
    summary_offsets += record(kSummaryOffset, so);
  };
  group(kSchema, [&] {
    for (const Schema& s : schemas_) write_record(s.record);
  });
  group(kChannel, [&] {
    for (const Channel& c : channels_) write_record(c.record);
  });
  group(kStatistics, [&] {
    std::string st;
    put_u64(st, message_count_);
    put_u16(st, static_cast<std::uint16_t>(schemas_.size()));
    put_u32(st, static_cast<std::uint32_t>(channels_.size()));
    put_u32(st, 0);  // attachments
    put_u32(st, static_cast<std::uint32_t>(metadata_indexes_.size()));
    put_u32(st, chunk_count_);
    put_u64(st, message_count_ ? start_time_ : 0);
    put_u64(st, message_count_ ? end_time_ : 0);
    std::string counts;
    for (std::size_t i = 0; i < channels_.size(); ++i) {
      put_u16(counts, static_cast<std::uint16_t>(i + 1));
      put_u64(counts, channels_[i].messages);
    }
    put_string(st, counts);
    write_record(record(kStatistics, st));
  });
  group(kChunkIndex, [&] {
    for (const std::string& r : chunk_indexes_) write_record(r);
  });
  group(kMetadataIndex, [&] {
    for (const std::string& r : metadata_indexes_) write_record(r);
  });
  const std::uint64_t summary_offset_start = summary_offsets.empty() ? 0 : offset_;
  if (!summary_offsets.empty()) write_record(summary_offsets);

  // The Footer; its CRC runs from summary_start through its own summary_offset_start field.
  std::string footer;
  put_u8(footer, kFooter);
  put_u64(footer, 8 + 8 + 4);
  put_u64(footer, summary_start_);
  put_u64(footer, summary_offset_start);
  summary_crc_.update(footer.data(), footer.size());
  put_u32(footer, summary_crc_.value());
  write_bytes(footer.data(), footer.size());
  write_bytes(kMagic, sizeof kMagic);
  committed_ = offset_;

  const int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0 && errno != EINTR) {
    failed_ = true;
    error_ = "cannot write " + path_ + ": " + std::strerror(errno);
    throw LogWriteError(error_);
  }
}

}  // namespace glidetrack
