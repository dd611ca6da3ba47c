// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/simulation/benchmark_shards.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <system_error>

#include "glidetrack/io/config_reader.h"
#include "glidetrack/io/value_bounds.h"
#include "glidetrack/util/constants.h"
#include "glidetrack/util/format.h"

namespace glidetrack {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kShardFormat = "glidetrack benchmark shard 2";

Json outcome_json(const ControllerOutcome& o) {
  return {{"e_rho", o.e_rho},
          {"e_z", o.e_z},
          {"final_e_rho", o.final_e_rho},
          {"max_e_rho", o.max_e_rho},
          {"completed", o.completed},
          {"euler_limit_samples", o.euler_limit_samples},
          {"tail_at_limit", o.tail_at_limit},
          {"tail_travel", o.tail_travel},
          {"rp1_travel", o.rp1_travel},
          {"m0_travel", o.m0_travel}};
}

// Reads one field of a shard file, naming the file and the key path on a mismatch.
struct ShardReader {
  const std::string& file;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ConfigError(file, 0, key, "expected " + what);
  }
  const Json& at(const Json& j, const std::string& key, const std::string& path) const {
    if (!j.is_object() || !j.contains(key)) fail(path + (path.empty() ? "" : ".") + key, "a key '" + key + "'");
    return j.at(key);
  }
  double number(const Json& j, const std::string& key, const std::string& path) const {
    const Json& v = at(j, key, path);
    if (v.is_null()) return kNaN;  // NaN and infinities are written as null
    if (!v.is_number()) fail(path + "." + key, "a number");
    return v.get<double>();
  }
  long integer(const Json& j, const std::string& key, const std::string& path) const {
    const Json& v = at(j, key, path);
    if (!v.is_number_integer()) fail(path + "." + key, "an integer");
    return v.get<long>();
  }
  bool boolean(const Json& j, const std::string& key, const std::string& path) const {
    const Json& v = at(j, key, path);
    if (!v.is_boolean()) fail(path + "." + key, "true or false");
    return v.get<bool>();
  }
  // A number >= 0 (at most hi); null (NaN) only where allow_null.
  double non_negative(const Json& j, const std::string& key, const std::string& path, bool allow_null,
                      double hi = std::numeric_limits<double>::max()) const {
    const double v = number(j, key, path);
    if (std::isnan(v) && allow_null) return v;
    if (!(v >= 0.0 && v <= hi))
      fail(path + "." + key, (hi < std::numeric_limits<double>::max() ? "a number from 0 to " + shortest_decimal(hi)
                                                                        : std::string("a number >= 0")) +
                                 (allow_null ? " or null" : "") + ", got " + (std::isnan(v) ? "null" : shortest_decimal(v)));
    return v;
  }
  // A number of magnitude at most hi.
  double bounded(const Json& j, const std::string& key, const std::string& path, double hi) const {
    const double v = number(j, key, path);
    if (!(std::abs(v) <= hi))
      fail(path + "." + key, "a number from -" + shortest_decimal(hi) + " to " + shortest_decimal(hi) + ", got " +
                                 (std::isnan(v) ? "null" : shortest_decimal(v)));
    return v;
  }
  std::string string(const Json& j, const std::string& key, const std::string& path) const {
    const Json& v = at(j, key, path);
    if (!v.is_string()) fail(path + "." + key, "a string");
    return v.get<std::string>();
  }
};

}  // namespace

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  auto whole = [&](const std::string& s) {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
      throw std::invalid_argument("expected a shard I/N with whole numbers 1 <= I <= N, got '" + text + "'");
    return std::stol(s);
  };
  if (slash == std::string::npos)
    throw std::invalid_argument("expected a shard I/N with whole numbers 1 <= I <= N, got '" + text + "'");
  Shard s{whole(text.substr(0, slash)), whole(text.substr(slash + 1))};
  if (!(s.number >= 1 && s.number <= s.count))
    throw std::invalid_argument("expected a shard I/N with whole numbers 1 <= I <= N, got '" + text + "'");
  // More shards than a split can have cases would be refused by the merge: refuse them here.
  if (s.count > kMaxBenchmarkCases)
    throw std::invalid_argument("expected a shard I/N with N <= " + std::to_string(kMaxBenchmarkCases) +
                                " (the most cases a split has), got '" + text + "'");
  return s;
}

std::vector<long> shard_cases(long cases, const Shard& shard) {
  std::vector<long> v;
  for (long k = shard.number - 1; k < cases; k += shard.count) v.push_back(k);
  return v;
}

Json shard_json(const BenchmarkSpec& spec, const std::string& file_sha256, Split split, const Shard& shard,
                const std::vector<CaseResult>& results, const std::vector<InputFile>& inputs) {
  Json doc = Json::object();
  doc["format"] = kShardFormat;
  doc["benchmark"] = std::filesystem::absolute(spec.file).lexically_normal().string();
  doc["benchmark_sha256"] = file_sha256;
  doc["split"] = to_string(split);
  doc["seed"] = split_settings(spec, split).seed;
  doc["shard"] = {shard.number, shard.count};
  doc["cases"] = split_settings(spec, split).cases;
  Json names = Json::array();
  for (const ControllerSpec& c : spec.controllers) names.push_back(c.name);
  doc["controllers"] = names;
  Json files = Json::array();
  for (const InputFile& f : inputs)
    files.push_back({{"path", std::filesystem::absolute(f.path).lexically_normal().string()}, {"sha256", f.sha256}});
  doc["inputs"] = files;
  Json rows = Json::array();
  for (const CaseResult& r : results) {
    Json outcomes = Json::array();
    for (const ControllerOutcome& o : r.outcomes) outcomes.push_back(outcome_json(o));
    rows.push_back({{"index", r.index},
                    {"id", r.id},
                    {"family", to_string(r.family)},
                    {"description", r.description},
                    {"feasible", r.label.feasible},
                    {"flagged_share", r.label.flagged_share},
                    {"issue", r.label.issue},
                    {"offset", r.offset},
                    {"depth_offset", r.depth_offset},
                    {"heading_error", r.heading_error},
                    {"current_speed", r.current_speed},
                    {"outcomes", outcomes}});
  }
  doc["results"] = rows;
  return doc;
}

ShardFile read_shard_json(const std::string& path) {
  const std::string bytes = read_input_file(path, kMaxShardFileBytes, "a shard file");
  ShardFile s;
  s.path = path;
  const ShardReader in{path};
  Json doc;
  try {
    doc = Json::parse(bytes);
  } catch (const std::exception& e) {
    in.fail("", std::string("a shard.json written by glidetrack benchmark --shard (") + e.what() + ")");
  }
  if (!doc.is_object() || !doc.contains("format") || doc["format"] != kShardFormat)
    in.fail("format", std::string("'") + kShardFormat + "'");
  s.benchmark_file = in.string(doc, "benchmark", "");
  s.benchmark_sha256 = in.string(doc, "benchmark_sha256", "");
  try {
    s.split = split_from_string(in.string(doc, "split", ""));
  } catch (const std::invalid_argument& e) {
    in.fail("split", "train or test");
  }
  const Json& seed = in.at(doc, "seed", "");
  if (!seed.is_number_unsigned()) in.fail("seed", "a whole number >= 0");
  s.seed = seed.get<std::uint64_t>();
  const Json& sh = in.at(doc, "shard", "");
  if (!sh.is_array() || sh.size() != 2 || !sh[0].is_number_integer() || !sh[1].is_number_integer())
    in.fail("shard", "[I, N]");
  s.shard = {sh[0].get<long>(), sh[1].get<long>()};
  if (!(s.shard.number >= 1 && s.shard.number <= s.shard.count && s.shard.count <= kMaxBenchmarkCases))
    in.fail("shard", "[I, N] with 1 <= I <= N <= " + std::to_string(kMaxBenchmarkCases));
  s.cases = in.integer(doc, "cases", "");
  if (!(s.cases >= 1 && s.cases <= kMaxBenchmarkCases))
    in.fail("cases", "a case count from 1 to " + std::to_string(kMaxBenchmarkCases));
  const Json& names = in.at(doc, "controllers", "");
  if (!names.is_array()) in.fail("controllers", "a list of controller names");
  for (const Json& n : names) {
    if (!n.is_string()) in.fail("controllers", "a list of controller names");
    s.controllers.push_back(n.get<std::string>());
  }
  if (s.controllers.empty()) in.fail("controllers", "at least one controller name");
  const Json& files = in.at(doc, "inputs", "");
  if (!files.is_array()) in.fail("inputs", "a list of input files {path, sha256}");
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string p = "inputs[" + std::to_string(i) + "]";
    InputFile f;
    f.path = in.string(files[i], "path", p);
    f.sha256 = in.string(files[i], "sha256", p);
    if (f.sha256.size() != 64 || f.sha256.find_first_not_of("0123456789abcdef") != std::string::npos)
      in.fail(p + ".sha256", "64 lower-case hexadecimal digits");
    s.inputs.push_back(f);
  }
  const Json& rows = in.at(doc, "results", "");
  if (!rows.is_array()) in.fail("results", "a list of case results");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string p = "results[" + std::to_string(i) + "]";
    const Json& j = rows[i];
    CaseResult r;
    r.index = in.integer(j, "index", p);
    if (!(r.index >= 0 && r.index < s.cases))
      in.fail(p + ".index", "a case index from 0 to " + std::to_string(s.cases - 1) + ", got " + std::to_string(r.index));
    r.id = in.string(j, "id", p);
    char id[40];
    std::snprintf(id, sizeof id, "%s-%06ld", to_string(s.split), r.index);
    if (r.id != id) in.fail(p + ".id", std::string("the id of case ") + std::to_string(r.index) + ", '" + id + "'");
    const std::string fam = in.string(j, "family", p);
    int f = 0;
    while (f < kReferenceFamilies && fam != to_string(static_cast<ReferenceFamily>(f))) ++f;
    if (f == kReferenceFamilies) in.fail(p + ".family", "a reference family");
    r.family = static_cast<ReferenceFamily>(f);
    r.description = in.string(j, "description", p);
    r.label.feasible = in.boolean(j, "feasible", p);
    r.label.flagged_share = in.non_negative(j, "flagged_share", p, false, 1.0);
    r.label.issue = in.string(j, "issue", p);
    r.offset = in.non_negative(j, "offset", p, false);
    r.depth_offset = in.bounded(j, "depth_offset", p, kMaxDistance);
    r.heading_error = in.bounded(j, "heading_error", p, kPi);
    r.current_speed = in.non_negative(j, "current_speed", p, false);
    const Json& outs = in.at(j, "outcomes", p);
    if (!outs.is_array() || outs.size() != s.controllers.size())
      in.fail(p + ".outcomes", "one outcome per controller (" + std::to_string(s.controllers.size()) + ")");
    for (std::size_t k = 0; k < outs.size(); ++k) {
      const std::string q = p + ".outcomes[" + std::to_string(k) + "]";
      const Json& o = outs[k];
      ControllerOutcome c;
      // A run that did not complete may have no errors (null); a completed one has them all.
      c.completed = in.boolean(o, "completed", q);
      const bool open = !c.completed;
      c.e_rho = in.non_negative(o, "e_rho", q, open);
      c.e_z = in.non_negative(o, "e_z", q, open);
      c.final_e_rho = in.non_negative(o, "final_e_rho", q, open);
      c.max_e_rho = in.non_negative(o, "max_e_rho", q, open);
      c.euler_limit_samples = in.integer(o, "euler_limit_samples", q);
      if (c.euler_limit_samples < 0) in.fail(q + ".euler_limit_samples", "a count >= 0");
      c.tail_at_limit = in.non_negative(o, "tail_at_limit", q, open, 1.0);
      c.tail_travel = in.non_negative(o, "tail_travel", q, open);
      c.rp1_travel = in.non_negative(o, "rp1_travel", q, open);
      c.m0_travel = in.non_negative(o, "m0_travel", q, open);
      r.outcomes.push_back(c);
    }
    s.results.push_back(std::move(r));
  }
  return s;
}

std::vector<CaseResult> merge_shards(const std::vector<ShardFile>& shards) {
  if (shards.empty()) throw std::invalid_argument("expected at least one shard directory");
  const ShardFile& first = shards.front();
  std::vector<const ShardFile*> by_number(static_cast<std::size_t>(first.shard.count), nullptr);
  for (const ShardFile& s : shards) {
    auto mismatch = [&](const std::string& key, const std::string& what) {
      throw ConfigError(s.path, 0, key, "expected " + what + " as in " + first.path);
    };
    if (s.benchmark_sha256 != first.benchmark_sha256) mismatch("benchmark_sha256", "the same benchmark file");
    if (s.split != first.split) mismatch("split", std::string("the split ") + to_string(first.split));
    if (s.seed != first.seed) mismatch("seed", "the seed " + std::to_string(first.seed));
    if (s.controllers != first.controllers) mismatch("controllers", "the same controllers");
    if (s.shard.count != first.shard.count) mismatch("shard", "the shard count " + std::to_string(first.shard.count));
    if (s.cases != first.cases) mismatch("cases", "the case count " + std::to_string(first.cases));
    if (s.inputs.size() != first.inputs.size()) mismatch("inputs", "the same input files");
    for (std::size_t i = 0; i < s.inputs.size(); ++i)
      if (s.inputs[i].path != first.inputs[i].path || s.inputs[i].sha256 != first.inputs[i].sha256)
        mismatch("inputs[" + std::to_string(i) + "]", "the input file " + first.inputs[i].path + " with SHA-256 " +
                                                          first.inputs[i].sha256);
    const ShardFile*& slot = by_number[static_cast<std::size_t>(s.shard.number - 1)];
    if (slot)
      throw ConfigError(s.path, 0, "shard",
                        "expected each shard once, got shard " + std::to_string(s.shard.number) + " again (first in " +
                            slot->path + ")");
    slot = &s;
  }
  for (std::size_t i = 0; i < by_number.size(); ++i)
    if (!by_number[i])
      throw ConfigError(first.path, 0, "shard",
                        "expected all " + std::to_string(first.shard.count) + " shards, shard " + std::to_string(i + 1) +
                            "/" + std::to_string(first.shard.count) + " is missing");
  std::vector<CaseResult> all(static_cast<std::size_t>(first.cases));
  for (const ShardFile* s : by_number) {
    const std::vector<long> expected = shard_cases(first.cases, s->shard);
    if (s->results.size() != expected.size())
      throw ConfigError(s->path, 0, "results",
                        "expected " + std::to_string(expected.size()) + " case results, got " +
                            std::to_string(s->results.size()));
    for (std::size_t i = 0; i < expected.size(); ++i) {
      if (s->results[i].index != expected[i])
        throw ConfigError(s->path, 0, "results[" + std::to_string(i) + "].index",
                          "case " + std::to_string(expected[i]) + ", got " + std::to_string(s->results[i].index));
      all[static_cast<std::size_t>(expected[i])] = s->results[i];
    }
  }
  return all;
}

}  // namespace glidetrack
