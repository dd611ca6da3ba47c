// SPDX-License-Identifier: BSD-3-Clause
#include "cli_support.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "glidetrack/io/decimal.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/util/format.h"
#include "glidetrack/util/interrupt.h"

namespace glidetrack::app {

namespace {

void on_stop_signal(int sig) { g_interrupt_signal.store(sig); }

bool logs_fit(double rows, std::size_t columns, std::uint64_t limit) {
  return CsvLog::max_bytes(rows, columns) <= static_cast<double>(limit);
}

std::string log_size_expectation(double rows, std::size_t columns, std::uint64_t limit, const std::string& got,
                                 const std::string& what) {
  return "expected a run whose logs fit in --max-log-size = " + byte_size(static_cast<double>(limit)) + ", got " + got +
         ": " + what + ", up to " + byte_size(CsvLog::max_bytes(rows, columns)) +
         " (raise --max-log-size to allow it; docs/reliability.md, \"Limits\")";
}

// A decimal number as a config file accepts it (io/decimal.h).
bool parse_decimal(const std::string& s, double& out) {
  if (!is_decimal_number(s)) return false;
  out = std::strtod(s.c_str(), nullptr);
  return true;
}

CLI::Validator number_validator(const std::string& expectation, const std::function<bool(double)>& ok) {
  return CLI::Validator(
      [expectation, ok](std::string& text) -> std::string {
        double v = 0.0;
        if (!parse_decimal(text, v) || !std::isfinite(v) || !ok(v))
          return "expected " + expectation + ", got '" + text + "'";
        return {};
      },
      expectation);
}

// access(2) says yes to root everywhere but on read-only file systems: try to create a file.
bool writable_directory(const std::filesystem::path& dir) {
  const std::string probe = (dir / (".glidetrack_write_probe_" + std::to_string(::getpid()))).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return false;
  ::close(fd);
  ::unlink(probe.c_str());
  return true;
}

CLI::Validator decimal_integer(bool is_unsigned) {
  return CLI::Validator(
      [is_unsigned](std::string& text) -> std::string {
        const bool negative = !is_unsigned && !text.empty() && text[0] == '-';
        const std::string digits = text.substr(negative ? 1 : 0);
        bool ok = !digits.empty() && digits.find_first_not_of("0123456789") == std::string::npos &&
                  (digits.size() == 1 || digits[0] != '0');
        if (ok) {
          errno = 0;
          if (is_unsigned) (void)std::strtoull(digits.c_str(), nullptr, 10);
          else (void)std::strtoll(text.c_str(), nullptr, 10);
          ok = errno != ERANGE;
        }
        if (ok) return {};
        return is_unsigned ? "expected a whole number >= 0 in decimal digits (no sign, no leading 0, no 0x) of at "
                             "most 18446744073709551615, got '" + text + "'"
                           : "expected a whole number in decimal digits (no leading 0, no 0x) within 64 bits, got '" +
                                 text + "'";
      },
      "", "decimal integer");
}

}  // namespace

void require_decimal_integers(CLI::App& app) {
  for (CLI::Option* o : app.get_options()) {
    // The type name may carry a validator's description after it ("INT:INT in [0 - 1024]").
    const std::string type = o->get_type_name();
    const bool is_unsigned = type.rfind("UINT", 0) == 0;
    if (is_unsigned || type.rfind("INT", 0) == 0) o->check(decimal_integer(is_unsigned));
  }
  for (CLI::App* sub : app.get_subcommands({})) require_decimal_integers(*sub);
}

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a signal cuts the current wait short
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);
  signal(SIGXFSZ, SIG_IGN);
}

CLI::Validator finite_number() {
  return number_validator("a finite number", [](double) { return true; });
}
CLI::Validator finite_positive() {
  return number_validator("a finite number > 0", [](double v) { return v > 0.0; });
}
CLI::Validator finite_non_negative() {
  return number_validator("a finite number >= 0", [](double v) { return v >= 0.0; });
}
CLI::Validator finite_below(double bound, const std::string& what) {
  return number_validator(what, [bound](double v) { return std::abs(v) < bound; });
}
CLI::Validator number_in(double lo, double hi, const std::string& what) {
  return number_validator(what, [lo, hi](double v) { return v > lo && v <= hi; });
}

Split split_option(const std::string& text) {
  try {
    return split_from_string(text);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("--split", e.what());
  }
}

Shard shard_option(const std::string& text) {
  if (text.empty()) return Shard{};
  try {
    return parse_shard(text);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("--shard", e.what());
  }
}

void seed_option(SplitSettings& settings, const SplitSettings& other, Split split, std::uint64_t seed) {
  try {
    set_split_seed(settings, other, split, seed);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("--seed", e.what());
  }
}

std::filesystem::path prepare_output_dir(const std::string& dir, const std::string& option) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw CLI::ValidationError(option, "expected a directory, got an empty path");
  const fs::path p(dir);
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw CLI::ValidationError(option, "expected a directory, got '" + dir + "', which is a file");
  if (!fs::exists(st)) {
    fs::create_directories(p, ec);
    if (ec) throw CLI::ValidationError(option, "cannot create the directory '" + dir + "': " + ec.message());
  }
  if (!writable_directory(p))
    throw CLI::ValidationError(option, "expected a writable directory, got '" + dir + "' (" +
                                           std::strerror(errno) + ")");
  // Every command writes DIR/run.json as it ends: a FIFO or a directory there is refused now,
  // not after the run.
  try {
    check_output_path((p / "run.json").string());
  } catch (const OutputPathError& e) {
    throw CLI::ValidationError(option, e.what());
  }
  return p;
}

void check_output_file(const std::string& path, const std::string& option) {
  namespace fs = std::filesystem;
  if (path.empty()) throw CLI::ValidationError(option, "expected a file path, got an empty path");
  const fs::path p(path);
  std::error_code ec;
  if (fs::is_directory(p, ec))
    throw CLI::ValidationError(option, "expected a file path, got '" + path + "', which is a directory");
  const fs::path parent = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (!fs::exists(parent, ec)) {
    fs::create_directories(parent, ec);
    if (ec) throw CLI::ValidationError(option, "cannot create the directory '" + parent.string() + "': " + ec.message());
  }
  if (!fs::is_directory(parent, ec))
    throw CLI::ValidationError(option, "expected a file in a directory, got '" + path + "' ('" + parent.string() +
                                           "' is not a directory)");
  if (!writable_directory(parent))
    throw CLI::ValidationError(option, "cannot write '" + path + "': the directory '" + parent.string() +
                                           "' is not writable");
}

void add_max_log_size_option(CLI::App* cmd, std::uint64_t& bytes) {
  cmd->add_option_function<std::string>(
         "--max-log-size",
         [&bytes](const std::string& text) {
           std::size_t end = 0;
           while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
           const std::string digits = text.substr(0, end), suffix = text.substr(end);
           int shift = -1;
           if (suffix.empty() || suffix == "B") shift = 0;
           if (suffix == "K" || suffix == "KiB") shift = 10;
           if (suffix == "M" || suffix == "MiB") shift = 20;
           if (suffix == "G" || suffix == "GiB") shift = 30;
           if (suffix == "T" || suffix == "TiB") shift = 40;
           errno = 0;
           const unsigned long long v = digits.empty() ? 0ULL : std::strtoull(digits.c_str(), nullptr, 10);
           if (digits.empty() || shift < 0 || errno == ERANGE || v == 0 || (v >> (63 - shift)) != 0)
             throw CLI::ValidationError("--max-log-size",
                                        "expected a size in bytes > 0 with an optional suffix K, M, G or T (1024^n), "
                                        "got '" + text + "'");
           bytes = static_cast<std::uint64_t>(v) << shift;
         },
         "Most bytes of CSV logs the command may write (K, M, G, T: 1024^n; default 4G)")
      ->type_name("BYTES");
}

void require_log_fits(double rows, std::size_t columns, std::uint64_t limit, const std::function<ConfigNode()>& at,
                      const std::string& what) {
  if (logs_fit(rows, columns, limit)) return;
  const ConfigNode key = at();
  key.fail(log_size_expectation(rows, columns, limit, key.describe(), what));
}

void require_log_fits(double rows, std::size_t columns, std::uint64_t limit, const std::string& option,
                      const std::string& got, const std::string& what) {
  if (logs_fit(rows, columns, limit)) return;
  throw CLI::ValidationError(option, log_size_expectation(rows, columns, limit, got, what));
}

}  // namespace glidetrack::app
