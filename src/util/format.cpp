// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/util/format.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace glidetrack {

namespace {

std::string non_finite(double v, PrintedIn where) {
  if (std::isnan(v)) return where == kInTable ? "n/a" : "nan";
  return v > 0.0 ? "inf" : "-inf";
}

void require_precision(int p, int lo, int hi, const char* what) {
  if (p < lo || p > hi)
    throw std::invalid_argument(std::string("number format: expected ") + what + " in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "], got " + std::to_string(p));
}

// printf's text of one finite number, however long: "%.*f" of 1e308 has 309 digits.
std::string printed(const char* format, int precision, double v) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, format, precision, v);
  if (n < 0) throw std::runtime_error("number format: snprintf failed");
  const std::size_t size = static_cast<std::size_t>(n);
  if (size < sizeof buf) return std::string(buf, size);
  std::string text(size + 1, '\0');
  std::snprintf(text.data(), text.size(), format, precision, v);
  text.resize(size);
  return text;
}

}  // namespace

std::string fixed(double v, int decimals, PrintedIn where) {
  require_precision(decimals, 0, 17, "decimals");
  if (!std::isfinite(v)) return non_finite(v, where);
  return printed("%.*f", decimals, v);
}

std::string signed_fixed(double v, int decimals, PrintedIn where) {
  require_precision(decimals, 0, 17, "decimals");
  if (!std::isfinite(v)) return non_finite(v, where);
  return printed("%+.*f", decimals, v);
}

std::string significant(double v, int digits, PrintedIn where) {
  require_precision(digits, 1, 17, "significant digits");
  if (!std::isfinite(v)) return non_finite(v, where);
  return printed("%.*g", digits, v);
}

std::string shortest_decimal(double v) {
  if (!std::isfinite(v)) return non_finite(v, kInMessage);
  // Whole numbers below 1e7 read best as they are: "700", "100000", not "7e+02".
  if (v == std::floor(v) && std::abs(v) < 1e7) return printed("%.*f", 0, v);
  std::string text;
  for (int p = 1; p <= 17; ++p) {
    text = printed("%.*g", p, v);
    if (std::strtod(text.c_str(), nullptr) == v) break;
  }
  return text;
}

std::string byte_size(double bytes) {
  if (!std::isfinite(bytes)) return non_finite(bytes, kInMessage) + " bytes";
  const char* const units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  double v = bytes;
  while (v >= 1024.0 && u < 6) {
    v /= 1024.0;
    ++u;
  }
  if (u == 0) return printed("%.*f", 0, v) + " bytes";
  // Past the largest unit the number grows instead: "1.2e+06 EiB", not its 1000 digits.
  return (v >= 1e6 ? printed("%.*g", 3, v) : printed("%.*f", 1, v)) + " " + units[u];
}

}  // namespace glidetrack
