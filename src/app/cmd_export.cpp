// SPDX-License-Identifier: BSD-3-Clause
// glidetrack export RUN [--format mcap] [--out FILE] [--plant FILE] [--quiet]
// Writes a run's logs as one MCAP file (io/mcap_writer.h) for Foxglove and PlotJuggler, with
// the channels of loop/log_mcap.h. RUN is what a command wrote:
//   - a log file (any glidetrack log.csv, or sim-robot's plant.csv): that log;
//   - a run directory with log.csv (simulate, a study's run, a mission law's, run-robot): its
//     log, its events.log as "/events", and a plant.csv beside it under "/plant";
//   - sim-robot's --out directory (plant.csv, events.log): the plant's log and its events;
//   - any other directory (a study, an experiment study, a mission, a benchmark): every
//     log.csv below it in one file, each under the topic prefix of its folder
//     ("/linear/proposed/state"), so that Foxglove's plots lay the runs over one time axis.
// --plant adds a sim-robot plant.csv kept elsewhere under "/plant" (the truth beside a robot
// run's estimate). Log time is the start recorded in RUN's run.json (mission_start_unix_s of a
// robot run, else start_unix_s, else start_time_utc) plus the log's t; without either, t since the start. Messages are written in
// log-time order across the logs.
// Exit codes: 0 written; 1 the file could not be written; 2 bad input (no such run, a log or
// events file that cannot be read, a run.json whose start time is not one); 130/143 SIGINT or
// SIGTERM, the file closed on the messages written before.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_support.h"
#include "command_registry.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/io/json.h"
#include "glidetrack/io/mcap_writer.h"
#include "glidetrack/loop/log_mcap.h"
#include "glidetrack/robot/failsafe.h"
#include "glidetrack/robot/robot_runtime.h"
#include "glidetrack/util/format.h"
#include "glidetrack/util/interrupt.h"

namespace glidetrack::app {
namespace {

namespace fs = std::filesystem;

struct ExportOptions {
  std::string run;
  std::string format = "mcap";
  std::string out;
  std::string plant;
  bool quiet = false;
};

/// Latest time a log may hold [s]: 31.7 years, so that a Unix start time plus t stays far
/// inside the 584 years of a uint64 count of nanoseconds.
constexpr double kMaxLogTime = 1e9;
/// Largest Unix start time read from run.json [s] (the year 2286).
constexpr double kMaxStartTime = 1e10;
/// Most logs in one file: each takes up to 11 of MCAP's 65535 channels.
constexpr std::size_t kMaxLogs = 4096;
/// Most bytes of logs in one export: they are held in memory as numbers to be written in
/// log-time order (the paper study's 16 logs of 600 s, 0.51 GB of text, took 0.33 GB at peak;
/// docs/performance.md). Each log is also within read_csv's kMaxCsvFileBytes.
constexpr std::uintmax_t kMaxExportBytes = std::uintmax_t{2} << 30;

// One log to export, and where its topics go.
struct Source {
  std::string log;
  std::string prefix;  // "" or "/linear/proposed", "/plant"
  std::string events;  // its events.log, or ""
  std::string events_name;  // the process that wrote the events
};

// The run's start as Unix time [ns], from run.json's mission_start_unix_s or start_unix_s [s], or start_time_utc
// (ISO 8601, UTC); 0 (time since the start) without either. `base` says which.
std::uint64_t start_time_ns(const std::string& run_json, std::string& base) {
  base = "time since the start of the run (no start time in run.json)";
  std::error_code ec;
  if (run_json.empty() || !fs::is_regular_file(run_json, ec)) {
    base = "time since the start of the run (no run.json)";
    return 0;
  }
  const std::string bytes = read_input_file(run_json, kMaxConfigFileBytes * 16, "a run.json");
  Json doc;
  try {
    doc = Json::parse(bytes);
  } catch (const std::exception& e) {
    throw ConfigError(run_json, 0, "", std::string("expected the JSON of a run.json, got text that is not JSON (") + e.what() + ")");
  }
  if (!doc.is_object()) throw ConfigError(run_json, 0, "", "expected a JSON object, got " + doc.dump());
  // A robot run's t counts from its mission start; any other run's from the command's start.
  for (const char* key : {"mission_start_unix_s", "start_unix_s"}) {
    if (!doc.contains(key) || doc[key].is_null()) continue;
    const Json& v = doc[key];
    const double s = v.is_number() ? v.get<double>() : -1.0;
    if (!(s >= 0.0 && s <= kMaxStartTime))
      throw ConfigError(run_json, 0, key, "expected seconds since 1970-01-01T00:00:00Z, a number in [0, 1e10], got " + v.dump());
    base = std::string("Unix time (run.json ") + key + " plus t)";
    // Whole seconds and the fraction apart: s * 1e9 would round to 256 ns near 2^60.
    const double whole = std::floor(s);
    return static_cast<std::uint64_t>(whole) * 1000000000u + static_cast<std::uint64_t>(std::llround((s - whole) * 1e9));
  }
  if (doc.contains("start_time_utc")) {
    const Json& v = doc["start_time_utc"];
    const std::string text = v.is_string() ? v.get<std::string>() : v.dump();
    // YYYY-MM-DDTHH:MM:SS[.fraction] then Z or +00:00.
    int Y = 0, M = 0, D = 0, h = 0, m = 0, sec = 0, used = 0;
    std::uint64_t frac_ns = 0;
    bool ok = v.is_string() && std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%n", &Y, &M, &D, &h, &m, &sec, &used) == 6 &&
              Y >= 1970 && M >= 1 && M <= 12 && D >= 1 && D <= 31 && h <= 23 && m <= 59 && sec <= 60;
    std::size_t i = static_cast<std::size_t>(used);
    if (ok && i < text.size() && text[i] == '.') {
      std::uint64_t scale = 100000000;
      for (++i; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); ++i, scale /= 10)
        frac_ns += scale * static_cast<std::uint64_t>(text[i] - '0');
    }
    const std::string zone = ok ? text.substr(i) : "";
    ok = ok && (zone == "Z" || zone == "+00:00");
    if (!ok)
      throw ConfigError(run_json, 0, "start_time_utc", "expected an ISO 8601 UTC time such as 2026-12-22T10:15:30.25Z, got " +
                                                           v.dump());
    std::tm tm{};
    tm.tm_year = Y - 1900;
    tm.tm_mon = M - 1;
    tm.tm_mday = D;
    tm.tm_hour = h;
    tm.tm_min = m;
    tm.tm_sec = sec;
    const std::time_t unix_s = timegm(&tm);
    base = "Unix time (run.json start_time_utc plus t)";
    return static_cast<std::uint64_t>(unix_s) * 1000000000u + frac_ns;
  }
  return 0;
}

// Where a run's files are, from RUN (see the header comment). Sets the default output file.
std::vector<Source> find_sources(const ExportOptions& opt, std::string& run_json, std::string& default_out) {
  std::error_code ec;
  const fs::path run(opt.run);
  std::vector<Source> sources;
  auto optional_file = [&](const fs::path& p) { return fs::is_regular_file(p, ec) ? p.string() : std::string(); };
  if (fs::is_regular_file(run, ec)) {
    sources.push_back({run.string(), "", "", ""});
    run_json = optional_file(run.parent_path().empty() ? fs::path("run.json") : run.parent_path() / "run.json");
    default_out = fs::path(run).replace_extension(".mcap").string();
  } else if (fs::is_directory(run, ec)) {
    fs::path name = fs::absolute(run).lexically_normal();
    if (name.filename().empty()) name = name.parent_path();
    default_out = (run / (name.filename().string() + ".mcap")).string();
    run_json = optional_file(run / "run.json");
    if (fs::is_regular_file(run / "log.csv", ec)) {
      sources.push_back({(run / "log.csv").string(), "", optional_file(run / "events.log"), "run-robot"});
      if (fs::is_regular_file(run / "plant.csv", ec)) sources.push_back({(run / "plant.csv").string(), "/plant", "", ""});
    } else if (fs::is_regular_file(run / "plant.csv", ec)) {
      sources.push_back({(run / "plant.csv").string(), "", optional_file(run / "events.log"), "sim-robot"});
    } else {
      std::vector<fs::path> logs;
      for (auto it = fs::recursive_directory_iterator(run, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
        if (it->path().filename() == "log.csv" && it->is_regular_file(ec)) logs.push_back(it->path());
      std::sort(logs.begin(), logs.end());
      for (const fs::path& log : logs) {
        const std::string folder = log.parent_path().lexically_relative(run).generic_string();
        sources.push_back({log.string(), "/" + folder, optional_file(log.parent_path() / "events.log"), "run-robot"});
      }
      if (sources.empty())
        throw CLI::ValidationError("run", "expected a run directory (log.csv, or sim-robot's plant.csv) or a directory "
                                          "with log.csv files below it, got '" + opt.run + "', which holds none");
      if (sources.size() > kMaxLogs)
        throw CLI::ValidationError("run", "expected at most " + std::to_string(kMaxLogs) + " logs in one file, got " +
                                              std::to_string(sources.size()) + " below '" + opt.run + "'");
    }
  } else {
    throw CLI::ValidationError("run", "expected a run directory or a log file, got '" + opt.run + "', which does not exist");
  }
  if (!opt.plant.empty()) {
    if (sources.size() != 1 || !sources[0].prefix.empty() ||
        (sources.size() == 1 && fs::path(sources[0].log).filename() == "plant.csv"))
      throw CLI::ValidationError("--plant", "expected a single run's log beside it (a run-robot directory or its log.csv), got '" +
                                                opt.run + "'");
    if (!fs::is_regular_file(opt.plant, ec))
      throw CLI::ValidationError("--plant", "expected sim-robot's plant.csv, got '" + opt.plant + "', which is not a file");
    sources.push_back({opt.plant, "/plant", "", ""});
  }
  return sources;
}

// events.log: lines "t=<s> wall=<s> <text>" (robot/robot_runtime.cpp, robot/sim_server.cpp).
// A line that is not one is named as CSV lines are: "events.log:7: expected ...".
class EventsError : public ConfigError {
 public:
  EventsError(const std::string& file, long line, const std::string& what)
      : ConfigError(file + ":" + std::to_string(line) + ": " + what, file, static_cast<int>(line), "", what) {}
};

struct Event {
  double t = 0.0;
  std::string text;
  long line = 0;
};

std::vector<Event> read_events(const std::string& path) {
  const std::string bytes = read_input_file(path, kMaxCsvFileBytes, "an events file");
  std::vector<Event> events;
  std::size_t pos = 0;
  long line_no = 0;
  while (pos < bytes.size()) {
    const std::size_t nl = std::min(bytes.find('\n', pos), bytes.size());
    std::string line = bytes.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    Event e;
    e.line = line_no;
    double wall = 0.0;
    const char* p = line.c_str();
    const char* end = p + line.size();
    bool ok = line.compare(0, 2, "t=") == 0;
    if (ok) {
      const auto r = std::from_chars(p + 2, end, e.t);
      ok = r.ec == std::errc() && end - r.ptr > 6 && std::string_view(r.ptr, 6) == " wall=";
      if (ok) {
        const auto w = std::from_chars(r.ptr + 6, end, wall);
        ok = w.ec == std::errc() && w.ptr < end && *w.ptr == ' ';
        if (ok) e.text.assign(w.ptr + 1, end);
      }
    }
    if (!ok)
      throw EventsError(path, line_no,
                        "expected an event line 't=<seconds> wall=<seconds> <text>', got '" + line.substr(0, 60) +
                            (line.size() > 60 ? "...'" : "'"));
    if (!(e.t >= 0.0 && e.t <= kMaxLogTime))
      throw EventsError(path, line_no, "expected t= a time in [0, 1e9] s, got " + shortest_decimal(e.t));
    events.push_back(std::move(e));
  }
  return events;
}

McapLogLevel event_level(const std::string& text) {
  if (text.compare(0, 8, "failsafe") == 0) return McapLogLevel::kError;
  for (const char* warning : {"connection lost", "cannot connect", "run ended without", "the server closed", "rejected",
                              "refused", "ignored", "closed a client"})
    if (text.find(warning) != std::string::npos) return McapLogLevel::kWarning;
  return McapLogLevel::kInfo;
}

// A log read whole, and the rows' log times.
struct LoadedLog {
  CsvTable table;
  std::vector<std::uint64_t> times;
};

LoadedLog load_log(const std::string& path, std::uint64_t start_ns) {
  LoadedLog l;
  l.table = read_csv(path);
  const int t = l.table.column("t");
  if (t < 0) {
    std::string list;
    for (const std::string& h : l.table.header) list += (list.empty() ? "" : ",") + h;
    throw CsvError(path, 1, "", "expected a glidetrack log with a column 't' (time [s]), got columns '" + list.substr(0, 80) +
                                    (list.size() > 80 ? "...'" : "'"));
  }
  l.times.reserve(l.table.rows.size());
  for (std::size_t r = 0; r < l.table.rows.size(); ++r) {
    const double v = l.table.rows[r][static_cast<std::size_t>(t)];
    if (!(v >= 0.0 && v <= kMaxLogTime))
      throw CsvError(path, l.table.line_of(r), "t", "expected a time in [0, 1e9] s, got " + shortest_decimal(v));
    l.times.push_back(start_ns + static_cast<std::uint64_t>(std::llround(v * 1e9)));
  }
  return l;
}

int run_export(const ExportOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string run_json, out;
  const std::vector<Source> sources = find_sources(opt, run_json, out);
  if (!opt.out.empty()) out = opt.out;
  check_output_file(out, "--out");
  std::uintmax_t total = 0;
  std::error_code ec;
  for (const Source& s : sources) total += fs::file_size(s.log, ec);
  if (total > kMaxExportBytes)
    throw CLI::ValidationError("run", "expected at most " + byte_size(static_cast<double>(kMaxExportBytes)) +
                                          " of logs in one file (docs/reliability.md, \"Limits\"), got " +
                                          byte_size(static_cast<double>(total)) + " below '" + opt.run + "'");

  // Read and check every input before the file is created: bad input leaves nothing behind.
  std::string base;
  const std::uint64_t start_ns = start_time_ns(run_json, base);
  std::vector<LoadedLog> logs;
  std::vector<std::vector<Event>> events(sources.size());
  for (std::size_t i = 0; i < sources.size(); ++i) {
    logs.push_back(load_log(sources[i].log, start_ns));
    if (!sources[i].events.empty()) events[i] = read_events(sources[i].events);
  }
  const std::vector<std::string> runtime_columns = runtime_log_columns();
  const std::vector<std::string> failsafe_names = failsafe_reason_names();

  // One stream per log and per events file, merged in log-time order (ties: stream order).
  struct Item {
    std::uint64_t time;
    std::uint32_t stream, index;
  };
  std::vector<Item> items;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    for (std::size_t r = 0; r < logs[i].times.size(); ++r)
      items.push_back({logs[i].times[r], static_cast<std::uint32_t>(2 * i), static_cast<std::uint32_t>(r)});
    for (std::size_t e = 0; e < events[i].size(); ++e)
      items.push_back({start_ns + static_cast<std::uint64_t>(std::llround(events[i][e].t * 1e9)),
                       static_cast<std::uint32_t>(2 * i + 1), static_cast<std::uint32_t>(e)});
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.time < b.time; });

  McapWriter writer(out);
  std::string log_list;
  for (const Source& s : sources) log_list += (log_list.empty() ? "" : ",") + s.log;
  writer.add_metadata("glidetrack", {{"command", "export"},
                                     {"run", opt.run},
                                     {"logs", log_list},
                                     {"log_time", base},
                                     {"start_time_unix_ns", std::to_string(start_ns)}});
  std::vector<std::unique_ptr<LogMcap>> channels;
  std::vector<std::unique_ptr<McapEvents>> event_channels(sources.size());
  bool poses = false;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    LogMcapSettings s;
    s.prefix = sources[i].prefix;
    const std::vector<std::string>& header = logs[i].table.header;
    s.state_is_estimate = std::all_of(runtime_columns.begin(), runtime_columns.end(), [&](const std::string& c) {
      return std::find(header.begin(), header.end(), c) != header.end();
    });
    s.failsafe_names = failsafe_names;
    channels.push_back(std::make_unique<LogMcap>(writer, header, s));
    for (const std::string& topic : channels.back()->topics())
      poses = poses || (topic.size() >= 5 && topic.compare(topic.size() - 5, 5, "/pose") == 0);
    if (!sources[i].events.empty()) event_channels[i] = std::make_unique<McapEvents>(writer, sources[i].prefix);
  }
  if (poses) write_ned_frame(writer, items.empty() ? start_ns : items.front().time);
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (k % 4096 == 0) check_interrupt();  // SIGINT, SIGTERM: the file is closed on what it holds
    const Item& it = items[k];
    const std::size_t i = it.stream / 2;
    if (it.stream % 2 == 0) {
      const std::vector<double>& row = logs[i].table.rows[it.index];
      channels[i]->write_row(row.data(), row.size(), it.time);
    } else {
      const Event& e = events[i][it.index];
      event_channels[i]->write(it.time, event_level(e.text), e.text, sources[i].events_name,
                               fs::path(sources[i].events).filename().string(), e.line);
    }
  }
  writer.close();

  if (!opt.quiet) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::size_t n_channels = poses ? 1 : 0;
    for (std::size_t i = 0; i < sources.size(); ++i)
      n_channels += channels[i]->topics().size() + (event_channels[i] ? 1 : 0);
    std::cout << "export: " << writer.messages() << " messages on " << n_channels << " channels from " << sources.size()
              << (sources.size() == 1 ? " log" : " logs") << " in " << fixed(wall, 2) << " s; log time is " << base
              << "\n  wrote " << out << " (" << byte_size(static_cast<double>(writer.bytes_written())) << ")\n";
  }
  return kExitOk;
}

constexpr const char* kExamples = R"(Examples, after the README's runs:
  glidetrack export out/straight_glide --format mcap            # out/straight_glide/straight_glide.mcap
  glidetrack export out/paper_simulation --out study.mcap       # every run, one topic prefix each
  glidetrack export out/robot --plant out/sim/plant.csv         # a robot run with the simulated truth
Open the file in Foxglove, or in PlotJuggler with its MCAP loader (docs/robot.md).)";

std::function<int()> setup(CLI::App& app) {
  auto opt = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand("export", "Write a run's logs as MCAP, for Foxglove and PlotJuggler");
  cmd->add_option("run", opt->run, "a log file, a run directory, or a directory of runs (a study, a mission)")->required();
  cmd->add_option("--format", opt->format, "output format")->check(CLI::IsMember({"mcap"}));
  cmd->add_option("--out", opt->out, "the file to write (default: RUN/<name of RUN>.mcap, or LOG.mcap beside a log file)");
  cmd->add_option("--plant", opt->plant, "a sim-robot plant.csv to add under /plant (the truth beside a robot run)");
  add_quiet_flag(cmd, opt->quiet);
  cmd->footer(kExamples);
  return [opt] { return run_export(*opt); };
}

static RegisterCommand reg("export", setup);

}  // namespace
}  // namespace glidetrack::app
