// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/io/param_schema.h"

namespace glidetrack {

std::string Range::interval() const {
  if (label) return label;
  if (!has_lower() && !has_upper()) return "finite";
  if (!has_upper()) return (lo_closed ? ">= " : "> ") + shortest_decimal(lo);
  if (!has_lower()) return (hi_closed ? "<= " : "< ") + shortest_decimal(hi);
  return (lo_closed ? "[" : "(") + shortest_decimal(lo) + ", " + shortest_decimal(hi) + (hi_closed ? "]" : ")");
}

std::string Range::condition() const {
  if (!label && !has_lower() && !has_upper()) return "";
  if (label || (has_lower() && has_upper())) return "in " + interval();
  return interval();
}

std::string expected_value(const FieldInfo& info, bool is_integer, bool is_vector) {
  const std::string c = info.range.condition();
  std::string what;
  if (is_integer)
    what = "an integer " + c;
  else if (is_vector)
    what = c.empty() ? "a sequence of 3 finite numbers" : "a sequence of 3 numbers, each " + c;
  else
    what = c.empty() ? "a finite number" : "a number " + c;
  const std::string unit = info.unit;
  if (!unit.empty() && unit != "1") what += " [" + unit + "]";
  return what;
}

namespace {

// A table cell: '|' would end the cell.
std::string cell(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '|') out += '\\';
    out += ch;
  }
  return out;
}

std::string code(const std::string& text) { return text.empty() ? std::string() : "`" + text + "`"; }

}  // namespace

std::string param_table_markdown(const std::vector<ParamRow>& rows) {
  std::string out = "| key | attribute | unit | range | given | default | meaning |\n|---|---|---|---|---|---|---|\n";
  for (const ParamRow& r : rows) {
    std::string range = r.range;
    if (r.kind == "choice") {
      range.clear();
      std::size_t from = 0;
      while (from <= r.range.size()) {
        const std::size_t comma = r.range.find(", ", from);
        const std::string name = r.range.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
        range += (range.empty() ? "" : ", ") + code(name);
        if (comma == std::string::npos) break;
        from = comma + 2;
      }
    }
    const std::string key = r.kind == "block" ? "**" + code(r.key) + "**" : code(r.key);
    const std::string attribute = r.attribute == r.key ? std::string() : code(r.attribute);
    out += "| " + key + " | " + attribute + " | " + cell(r.unit) + " | " + cell(range) + " | " + cell(r.need) + " | " +
           cell(r.value) + " | " + cell(r.meaning) + " |\n";
  }
  return out;
}

}  // namespace glidetrack
