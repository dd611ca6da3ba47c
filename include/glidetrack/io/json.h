// SPDX-License-Identifier: BSD-3-Clause
// JSON output: the one writer behind every JSON file glidetrack writes (run.json, rms.json,
// and any new report). Build the document as a glidetrack::Json (nlohmann-json, keys kept
// in insertion order) and write it with write_json_file():
//
//   Json doc = Json::object();
//   doc["e_rho"] = 1.5550510123;                 // written exactly, shortest form
//   doc["runs"] = 6;                             // integers stay integers
//   doc["failed"] = std::nan("");                // written as null (JSON has no NaN)
//   doc["by_case"]["eq21"]["proposed"] = {{"e_z", 0.1}, {"completed", true}};
//   write_json_file(out / "report.json", doc);   // throws naming the file on any error
//
// Numbers: a double is written as the shortest decimal that reads back to the same double
// (std::to_chars), so files are exact and identical run to run; NaN and infinities become
// null. Strings are escaped as JSON requires; invalid UTF-8 is replaced by U+FFFD.
// Layout: two-space indentation; an array or object of scalars that fits in one line of
// about 100 characters is written on that line, so tables of metrics stay readable.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace glidetrack {

/// A JSON value. Objects keep their keys in the order they were inserted.
using Json = nlohmann::ordered_json;

/// The JSON text of value, as described above, ending in a newline.
std::string json_text(const Json& value);

/// The JSON text of value on one line (no newline): numbers and strings as in json_text.
std::string json_text_compact(const Json& value);

/// Writes json_text(value) to path (replacing the file). Throws std::runtime_error naming
/// the path if the file cannot be opened or written completely.
void write_json_file(const std::filesystem::path& path, const Json& value);

/// A JSON string literal of text, quotes included (invalid UTF-8 replaced by U+FFFD).
std::string json_string(const std::string& text);

/// The shortest decimal text that reads back to v; "null" if v is not finite.
std::string json_number(double v);

/// Appends json_number(v) to out; allocates nothing beyond what out's growth needs, for
/// writers of many small documents (the messages of an MCAP export, loop/log_mcap.h).
void append_json_number(std::string& out, double v);

}  // namespace glidetrack
