// SPDX-License-Identifier: BSD-3-Clause
// CRC-32 as zlib, PNG and MCAP compute it (the "ISO-HDLC" CRC: reflected polynomial
// 0xEDB88320, initial value and final XOR 0xFFFFFFFF; crc32("123456789") = 0xCBF43926). MCAP
// checks its data section, each chunk's records and its summary with it (io/mcap_writer.h).
#pragma once

#include <cstddef>
#include <cstdint>

namespace glidetrack {

/// Incremental CRC-32: update() any number of times, value() at any point.
class Crc32 {
 public:
  void update(const void* data, std::size_t n);
  std::uint32_t value() const { return ~state_; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

/// The CRC-32 of n bytes.
std::uint32_t crc32(const void* data, std::size_t n);

}  // namespace glidetrack
