// SPDX-License-Identifier: BSD-3-Clause
// The MCAP writer (io/mcap_writer.h) against the specification (https://mcap.dev/spec), read
// back by a walker of its records written here from the specification's tables: the magic
// at both ends, records that tile the file, every CRC, the chunks and their message indexes,
// the summary and its offsets, and the Statistics. tests/mcap reads the exporter's files with
// Foxglove's own reader (@mcap/core); this test runs where Node is missing too, and under the
// sanitizers.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>

#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "glidetrack/io/crc32.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/io/mcap_writer.h"
#include "glidetrack/util/random.h"

using namespace glidetrack;

namespace {

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "/glidetrack_mcap_" + name; }

std::string read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

const std::string kMagic("\x89MCAP0\r\n", 8);

// Little-endian reads from a byte string.
struct Cursor {
  const std::string& b;
  std::size_t at;
  std::uint64_t u(int bytes) {
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(b.at(at++))) << (8 * i);
    return v;
  }
  std::string str() {
    const std::size_t n = u(4);
    std::string s = b.substr(at, n);
    at += n;
    return s;
  }
};

struct Record {
  int opcode = 0;
  std::size_t start = 0, content = 0, end = 0;  // offsets of the record, its content, its end
};

// The records from `from` up to `to`, which must tile the range exactly.
std::vector<Record> records(const std::string& b, std::size_t from, std::size_t to) {
  std::vector<Record> out;
  Cursor c{b, from};
  while (c.at < to) {
    Record r;
    r.start = c.at;
    r.opcode = static_cast<int>(c.u(1));
    const std::uint64_t len = c.u(8);
    r.content = c.at;
    r.end = c.at + len;
    c.at = r.end;
    out.push_back(r);
  }
  EXPECT_EQ(c.at, to) << "records overrun their section";
  return out;
}

// What a reader of the whole file finds, checked on the way.
struct Parsed {
  std::vector<Record> data, summary;
  std::map<int, std::uint64_t> per_channel;  // messages found through the message indexes
  std::uint64_t messages = 0, chunks = 0;
  std::uint64_t stat_messages = 0, stat_chunks = 0, stat_start = 0, stat_end = 0;
  std::map<int, std::uint64_t> stat_per_channel;
  std::uint32_t stat_channels = 0;
  std::uint16_t stat_schemas = 0;
};

Parsed parse(const std::string& b) {
  Parsed p;
  EXPECT_EQ(b.substr(0, 8), kMagic);
  EXPECT_EQ(b.substr(b.size() - 8), kMagic);
  // The Footer: the 29 bytes before the closing magic.
  Cursor f{b, b.size() - 8 - 29};
  EXPECT_EQ(f.u(1), 0x02u);
  EXPECT_EQ(f.u(8), 20u);
  const std::uint64_t summary_start = f.u(8), summary_offset_start = f.u(8);
  const std::uint32_t summary_crc = static_cast<std::uint32_t>(f.u(4));
  EXPECT_EQ(summary_crc, crc32(b.data() + summary_start, b.size() - 8 - 29 + 1 + 8 + 16 - summary_start))
      << "summary CRC: from summary_start through the Footer's summary_offset_start";

  p.data = records(b, 8, summary_start);
  EXPECT_EQ(p.data.front().opcode, 0x01) << "the Header first";
  EXPECT_EQ(p.data.back().opcode, 0x0F) << "DataEnd last in the data section";
  Cursor de{b, p.data.back().content};
  EXPECT_EQ(de.u(4), crc32(b.data(), p.data.back().start)) << "data section CRC";

  // Chunks: CRC, the messages within, then one message index per channel pointing at them.
  std::map<std::uint64_t, std::uint64_t> chunk_at;  // chunk start -> its length
  for (std::size_t i = 0; i < p.data.size(); ++i) {
    const Record& r = p.data[i];
    if (r.opcode != 0x06) continue;
    ++p.chunks;
    chunk_at[r.start] = r.end - r.start;
    Cursor c{b, r.content};
    const std::uint64_t t0 = c.u(8), t1 = c.u(8), size = c.u(8);
    const std::uint32_t crc = static_cast<std::uint32_t>(c.u(4));
    EXPECT_EQ(c.str(), "") << "uncompressed";
    EXPECT_EQ(c.u(8), size);
    const std::size_t records_at = c.at;
    EXPECT_EQ(records_at + size, r.end);
    EXPECT_EQ(crc, crc32(b.data() + records_at, size)) << "chunk CRC";
    std::map<std::uint64_t, std::uint64_t> time_at;  // offset in chunk -> log time
    for (const Record& m : records(b, records_at, records_at + size)) {
      EXPECT_EQ(m.opcode, 0x05) << "a chunk holds messages";
      Cursor mc{b, m.content};
      mc.u(2);
      mc.u(4);
      const std::uint64_t log_time = mc.u(8);
      EXPECT_EQ(mc.u(8), log_time) << "publish time";
      EXPECT_GE(log_time, t0);
      EXPECT_LE(log_time, t1);
      time_at[m.start - records_at] = log_time;
      ++p.messages;
    }
    std::uint64_t indexed = 0;
    for (std::size_t j = i + 1; j < p.data.size() && p.data[j].opcode == 0x07; ++j) {
      Cursor mi{b, p.data[j].content};
      const int channel = static_cast<int>(mi.u(2));
      const std::uint64_t n = mi.u(4) / 16;
      for (std::uint64_t k = 0; k < n; ++k) {
        const std::uint64_t t = mi.u(8), at = mi.u(8);
        EXPECT_TRUE(time_at.count(at) && time_at[at] == t) << "a message index entry points at its message";
      }
      p.per_channel[channel] += n;
      indexed += n;
    }
    EXPECT_EQ(indexed, time_at.size()) << "every message of the chunk is indexed";
  }

  const std::size_t summary_end = summary_offset_start ? summary_offset_start : b.size() - 8 - 29;
  p.summary = records(b, summary_start, summary_end);
  std::map<int, std::pair<std::uint64_t, std::uint64_t>> groups;  // opcode -> (start, length)
  for (const Record& r : p.summary) {
    auto& g = groups[r.opcode];
    if (g.second == 0) g.first = r.start;
    g.second += r.end - r.start;
    if (r.opcode == 0x0B) {
      Cursor s{b, r.content};
      p.stat_messages = s.u(8);
      p.stat_schemas = static_cast<std::uint16_t>(s.u(2));
      p.stat_channels = static_cast<std::uint32_t>(s.u(4));
      EXPECT_EQ(s.u(4), 0u) << "attachments";
      s.u(4);
      p.stat_chunks = s.u(4);
      p.stat_start = s.u(8);
      p.stat_end = s.u(8);
      const std::uint64_t n = s.u(4) / 10;
      for (std::uint64_t k = 0; k < n; ++k) {
        const int id = static_cast<int>(s.u(2));
        p.stat_per_channel[id] = s.u(8);
      }
    }
    if (r.opcode == 0x08) {
      Cursor ci{b, r.content};
      ci.u(8);
      ci.u(8);
      const std::uint64_t start = ci.u(8), length = ci.u(8);
      EXPECT_TRUE(chunk_at.count(start) && chunk_at[start] == length) << "a chunk index points at its chunk";
    }
  }
  // The summary offsets: one per group, each pointing at its group.
  if (summary_offset_start) {
    std::size_t offsets = 0;
    for (const Record& r : records(b, summary_offset_start, b.size() - 8 - 29)) {
      EXPECT_EQ(r.opcode, 0x0E);
      Cursor so{b, r.content};
      const int op = static_cast<int>(so.u(1));
      const std::uint64_t start = so.u(8), length = so.u(8);
      EXPECT_EQ(groups[op], std::make_pair(start, length)) << "summary offset of opcode " << op;
      ++offsets;
    }
    EXPECT_EQ(offsets, groups.size());
  }
  // Grouped by opcode: each opcode's records are contiguous.
  for (std::size_t i = 1; i < p.summary.size(); ++i) {
    if (p.summary[i].opcode == p.summary[i - 1].opcode) continue;
    for (std::size_t j = 0; j + 1 < i; ++j) EXPECT_NE(p.summary[j].opcode, p.summary[i].opcode) << "grouped by opcode";
  }
  return p;
}

int count(const std::vector<Record>& rs, int opcode) {
  int n = 0;
  for (const Record& r : rs) n += r.opcode == opcode;
  return n;
}

}  // namespace

TEST(Crc32, MatchesTheCheckValueAndIsTheSameInPieces) {
  // Given the check value of the ISO-HDLC CRC and random bytes, when computed whole or in
  // pieces of any length, then the values agree.
  EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(crc32("", 0), 0u);
  Rng rng(7);
  std::string bytes(10000, '\0');
  for (char& c : bytes) c = static_cast<char>(rng.next_u64() & 0xFFu);
  const std::uint32_t whole = crc32(bytes.data(), bytes.size());
  Crc32 pieces;
  for (std::size_t at = 0; at < bytes.size();) {
    const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(rng.next_u64() % 24u), bytes.size() - at);
    pieces.update(bytes.data() + at, n);
    at += n;
  }
  EXPECT_EQ(pieces.value(), whole);
}

TEST(McapWriter, WritesChunksIndexesAndASummaryThatAgree) {
  // Given two channels of one schema and 3000 messages in chunks of about 4 KiB,
  // when the file is closed and walked record by record,
  // then the records tile it, every CRC holds, each chunk's messages are indexed, and the
  // summary repeats the schemas and channels and counts what the data section holds.
  const std::string path = temp_path("chunks.mcap");
  McapWriterSettings s;
  s.chunk_bytes = 4096;
  {
    McapWriter w(path, s);
    const std::uint16_t schema = w.add_schema("glidetrack.State", "jsonschema", R"({"type":"object"})");
    EXPECT_EQ(w.add_schema("glidetrack.State", "jsonschema", R"({"type":"object"})"), schema) << "an identical schema is shared";
    EXPECT_NE(w.add_schema("glidetrack.Other", "jsonschema", R"({"type":"object"})"), schema);
    const std::uint16_t a = w.add_channel(schema, "/state", "json");
    const std::uint16_t b = w.add_channel(schema, "/estimate", "json", {{"source", "log.csv"}});
    w.add_metadata("glidetrack", {{"command", "test"}});
    for (int k = 0; k < 2000; ++k) w.write_message(a, 1000u + 10u * static_cast<std::uint64_t>(k), 1000u + 10u * static_cast<std::uint64_t>(k), R"({"x":1.5})");
    for (int k = 0; k < 1000; ++k) w.write_message(b, 5000u + 20u * static_cast<std::uint64_t>(k), 5000u + 20u * static_cast<std::uint64_t>(k), R"({"x":2})");
    EXPECT_EQ(w.messages(), 3000u);
    EXPECT_EQ(w.messages(a), 2000u);
    EXPECT_THROW(w.write_message(9, 0, 0, "{}"), std::invalid_argument);
    EXPECT_THROW(w.add_channel(7, "/x", "json"), std::invalid_argument);
    w.close();
    EXPECT_THROW(w.write_message(a, 0, 0, "{}"), std::logic_error);
  }
  const std::string bytes = read_bytes(path);
  const Parsed p = parse(bytes);
  EXPECT_EQ(p.messages, 3000u);
  EXPECT_GT(p.chunks, 10u);
  EXPECT_EQ(p.per_channel.at(1), 2000u);
  EXPECT_EQ(p.per_channel.at(2), 1000u);
  EXPECT_EQ(p.stat_messages, 3000u);
  EXPECT_EQ(p.stat_chunks, p.chunks);
  EXPECT_EQ(p.stat_channels, 2u);
  EXPECT_EQ(p.stat_schemas, 2u);
  EXPECT_EQ(p.stat_per_channel.at(1), 2000u);
  EXPECT_EQ(p.stat_per_channel.at(2), 1000u);
  EXPECT_EQ(p.stat_start, 1000u);
  EXPECT_EQ(p.stat_end, 5000u + 20u * 999u);
  EXPECT_EQ(count(p.summary, 0x03), 2);
  EXPECT_EQ(count(p.summary, 0x04), 2);
  EXPECT_EQ(count(p.summary, 0x0B), 1);
  EXPECT_EQ(count(p.summary, 0x08), static_cast<int>(p.chunks));
  EXPECT_EQ(count(p.summary, 0x0D), 1);
  EXPECT_EQ(count(p.data, 0x0C), 1);
}

TEST(McapWriter, AFileWithoutMessagesIsValidAndFlushBoundsTheOpenChunk) {
  // Given no messages, the file still holds Header, DataEnd, a summary and the Footer; given
  // one message and flush(), the chunk is in the file before close().
  const std::string empty = temp_path("empty.mcap");
  McapWriter(empty).close();
  const Parsed p = parse(read_bytes(empty));
  EXPECT_EQ(p.messages, 0u);
  EXPECT_EQ(p.stat_messages, 0u);
  EXPECT_EQ(p.stat_start, 0u);

  const std::string path = temp_path("flush.mcap");
  McapWriter w(path);
  const std::uint16_t c = w.add_channel(0, "/events", "json");
  w.write_message(c, 7, 7, "{}");
  const std::uint64_t before = w.bytes_written();
  w.flush();
  EXPECT_GT(w.bytes_written(), before);
  EXPECT_EQ(std::filesystem::file_size(path), w.bytes_written()) << "flush() writes the chunk to the file";
  w.close();
  EXPECT_EQ(parse(read_bytes(path)).per_channel.at(1), 1u);
}

TEST(McapWriter, AFailedWriteThrowsAndCutsTheFileToItsLastRecord) {
  // Given a file-size limit of 64 KiB (writes past it fail with EFBIG, as on a full disk) and
  // chunks of 16 KiB, when messages are written until a chunk no longer fits, then
  // LogWriteError names the file, every later call throws it again, and the file ends on the
  // last complete record; and /dev/full fails at the Header.
  EXPECT_THROW(McapWriter("/dev/full"), LogWriteError);
  const std::string path = temp_path("limit.mcap");
  McapWriterSettings s;
  s.chunk_bytes = 16 * 1024;
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  auto* previous = std::signal(SIGXFSZ, SIG_IGN);
  std::string error;
  {
    McapWriter w(path, s);
    const std::uint16_t c = w.add_channel(0, "/state", "json");
    rlimit small = old;
    small.rlim_cur = 64 * 1024;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
    const std::string data(100, 'x');
    try {
      for (std::uint64_t k = 0; k < 100000; ++k) w.write_message(c, k, k, data);
    } catch (const LogWriteError& e) {
      error = e.what();
    }
    EXPECT_THROW(w.write_message(c, 0, 0, data), LogWriteError);
    EXPECT_THROW(w.close(), LogWriteError);
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous);
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("File too large"), std::string::npos) << error;
  const std::string bytes = read_bytes(path);
  EXPECT_LE(bytes.size(), 64u * 1024u);
  const std::vector<Record> rs = records(bytes, 8, bytes.size());
  EXPECT_EQ(rs.front().opcode, 0x01);
  EXPECT_EQ(count(rs, 0x06), 3) << "three whole chunks of 16 KiB fit below 64 KiB";
}
