// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/io/json.h"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "glidetrack/io/csv_log.h"

namespace glidetrack {

namespace {

constexpr std::size_t kOneLineWidth = 100;  // an array/object of scalars this short stays on one line

bool is_scalar(const Json& v) { return !v.is_object() && !v.is_array(); }

void append_scalar(std::string& out, const Json& v) {
  switch (v.type()) {
    case Json::value_t::null: out += "null"; break;
    case Json::value_t::boolean: out += v.get<bool>() ? "true" : "false"; break;
    case Json::value_t::number_integer: out += std::to_string(v.get<std::int64_t>()); break;
    case Json::value_t::number_unsigned: out += std::to_string(v.get<std::uint64_t>()); break;
    case Json::value_t::number_float: out += json_number(v.get<double>()); break;
    case Json::value_t::string: out += json_string(v.get_ref<const std::string&>()); break;
    case Json::value_t::binary: throw std::invalid_argument("json_text: binary values have no JSON text");
    default: break;  // containers are handled by the callers
  }
}

void append_compact(std::string& out, const Json& v) {
  if (v.is_object()) {
    out += '{';
    bool first = true;
    for (const auto& [key, item] : v.items()) {
      if (!first) out += ", ";
      first = false;
      out += json_string(key);
      out += ": ";
      append_compact(out, item);
    }
    out += '}';
  } else if (v.is_array()) {
    out += '[';
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) out += ", ";
      append_compact(out, v[i]);
    }
    out += ']';
  } else {
    append_scalar(out, v);
  }
}

// A container of scalars only, short enough to read on one line.
bool fits_on_one_line(const Json& v, std::size_t indent) {
  for (const auto& item : v) {
    if (!is_scalar(item)) return false;
  }
  std::string line;
  append_compact(line, v);
  return indent + line.size() <= kOneLineWidth;
}

void append_pretty(std::string& out, const Json& v, std::size_t indent) {
  if (is_scalar(v)) {
    append_scalar(out, v);
    return;
  }
  if (v.empty()) {
    out += v.is_object() ? "{}" : "[]";
    return;
  }
  if (fits_on_one_line(v, indent)) {
    append_compact(out, v);
    return;
  }
  const std::string pad(indent + 2, ' ');
  out += v.is_object() ? "{\n" : "[\n";
  std::size_t i = 0;
  if (v.is_object()) {
    for (const auto& [key, item] : v.items()) {
      out += pad;
      out += json_string(key);
      out += ": ";
      append_pretty(out, item, indent + 2);
      out += ++i < v.size() ? ",\n" : "\n";
    }
  } else {
    for (const auto& item : v) {
      out += pad;
      append_pretty(out, item, indent + 2);
      out += ++i < v.size() ? ",\n" : "\n";
    }
  }
  out.append(indent, ' ');
  out += v.is_object() ? '}' : ']';
}

}  // namespace

void append_json_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";  // JSON has no NaN or infinity
    return;
  }
  if (v == 0.0) {
    out += std::signbit(v) ? "-0.0" : "0";  // "-0" would read back as the integer 0
    return;
  }
  // The shortest digits that read back to v (std::to_chars, scientific: [-]d[.ddd]e(+|-)XX),
  // laid out as ECMAScript does: plain decimals for exponents in [-7, 21), else d.ddde+X.
  char sci[40];
  const char* const end = std::to_chars(sci, sci + sizeof sci, v, std::chars_format::scientific).ptr;
  const char* p = sci;
  const bool negative = *p == '-';
  if (negative) ++p;
  char digits[24];
  int k = 0;
  for (; *p != 'e'; ++p)
    if (*p != '.') digits[k++] = *p;
  ++p;
  if (*p == '+') ++p;
  int exponent = 0;
  std::from_chars(p, end, exponent);
  const int n = exponent + 1;  // position of the decimal point after the first digit
  const auto count = [](int c) { return static_cast<std::size_t>(c); };
  if (negative) out += '-';
  if (k <= n && n <= 21) {
    out.append(digits, count(k));
    out.append(count(n - k), '0');
  } else if (0 < n && n <= 21) {
    out.append(digits, count(n));
    out += '.';
    out.append(digits + n, count(k - n));
  } else if (-6 < n && n <= 0) {
    out += "0.";
    out.append(count(-n), '0');
    out.append(digits, count(k));
  } else {
    out += digits[0];
    if (k > 1) {
      out += '.';
      out.append(digits + 1, count(k - 1));
    }
    out += exponent < 0 ? "e-" : "e+";
    char e[8];
    out.append(e, static_cast<std::size_t>(std::to_chars(e, e + sizeof e, std::abs(exponent)).ptr - e));
  }
}

std::string json_number(double v) {
  std::string out;
  append_json_number(out, v);
  return out;
}

std::string json_string(const std::string& text) {
  // nlohmann-json escapes quotes, backslashes and control characters; invalid UTF-8 (e.g. a
  // path in another encoding) is replaced rather than refused.
  return Json(text).dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string json_text(const Json& value) {
  std::string out;
  append_pretty(out, value, 0);
  out += '\n';
  return out;
}

std::string json_text_compact(const Json& value) {
  std::string out;
  append_compact(out, value);
  return out;
}

void write_json_file(const std::filesystem::path& path, const Json& value) {
  const std::string text = json_text(value);
  const int fd = open_output_file(path.string());  // never blocks on a FIFO at the path
  std::FILE* f = ::fdopen(fd, "wb");
  if (!f) {
    ::close(fd);
    throw std::runtime_error("cannot open " + path.string() + " for writing: " + std::strerror(errno));
  }
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int write_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed)
    throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(written ? errno : write_errno));
}

}  // namespace glidetrack
