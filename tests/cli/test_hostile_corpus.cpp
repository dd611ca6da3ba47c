// SPDX-License-Identifier: BSD-3-Clause
// The corpus of hostile inputs (tests/data/hostile/*.case): each case is a command of the
// real CLI with the files it reads, the exit code it must give and the fragments its message
// must hold. Every case must end (a generous hang guard, never the thing measured), stay
// within 200 MB of memory, and never exit 0 or crash. The summary line is the count that
// docs/reliability.md reports.
//
// A case file:
//   # what it reproduces (comment lines start with '#')
//   command: simulate scenario.yaml --out out     (run in the case's own directory; '' is an empty argument)
//   exit: 2
//   stderr: scenario.yaml:9: integration.step: expected    (one or more; each must appear)
//   setup: mkdir out && touch out/linear                   (optional shell lines, run first)
//   stdout: /dev/full                                      (optional: where stdout goes instead of a file)
//   === scenario.yaml                                      (files of the case, to the next ===)
//   ...
// ${SOURCE} stands for the source tree in commands, setup lines and files.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fcntl.h>
#include <regex>
#include <thread>

#include "cli_run.h"

using namespace glidetrack::testing_cli;

namespace {

const std::string kSource = GLIDETRACK_SOURCE_DIR;
constexpr long kMaxRssKb = 200 * 1024;

double time_scale() {
  const char* s = std::getenv("GLIDETRACK_TEST_TIME_SCALE");
  const double v = s ? std::atof(s) : 1.0;
  return v >= 1.0 ? v : 1.0;
}

struct Case {
  std::string name;
  std::string command;
  int exit_code = -1;
  std::vector<std::string> stderr_fragments;
  std::vector<std::string> setup;
  std::string stdout_path;  // empty: a file in the case's directory
  std::vector<std::pair<std::string, std::string>> files;
};

std::string substitute(std::string s) {
  for (std::size_t at = s.find("${SOURCE}"); at != std::string::npos; at = s.find("${SOURCE}", at + kSource.size()))
    s.replace(at, 9, kSource);
  return s;
}

Case parse_case(const std::string& path) {
  Case c;
  c.name = std::filesystem::path(path).stem().string();
  std::istringstream in(read_text(path));
  std::string line;
  std::pair<std::string, std::string>* file = nullptr;
  while (std::getline(in, line)) {
    if (line.rfind("=== ", 0) == 0) {
      c.files.emplace_back(line.substr(4), "");
      file = &c.files.back();
      continue;
    }
    if (file) {
      file->second += substitute(line) + "\n";
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    const std::size_t colon = line.find(": ");
    if (colon == std::string::npos) {
      ADD_FAILURE() << path << ": cannot read the line '" << line << "'";
      continue;
    }
    const std::string key = line.substr(0, colon), value = substitute(line.substr(colon + 2));
    if (key == "command") c.command = value;
    else if (key == "exit") c.exit_code = std::stoi(value);
    else if (key == "stderr") c.stderr_fragments.push_back(value);
    else if (key == "setup") c.setup.push_back(value);
    else if (key == "stdout") c.stdout_path = value;
    else ADD_FAILURE() << path << ": unknown key '" << key << "'";
  }
  return c;
}

// Words of a command; '...' quotes (so '' is an empty argument).
std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> out;
  std::string word;
  bool in_word = false, quoted = false;
  for (char ch : s) {
    if (quoted) {
      if (ch == '\'') quoted = false;
      else word += ch;
    } else if (ch == '\'') {
      quoted = in_word = true;
    } else if (ch == ' ') {
      if (in_word) out.push_back(word);
      word.clear();
      in_word = false;
    } else {
      word += ch;
      in_word = true;
    }
  }
  if (in_word) out.push_back(word);
  return out;
}

struct Outcome {
  int exit_code = -1;  // 128 + N for signal N; -1 for a hang
  std::string err;
  double seconds = 0.0;
  long max_rss_kb = 0;
};

// Runs the CLI directly (no shell, so the memory measured is the CLI's own) in `dir`.
Outcome run_case(const Case& c, const std::string& dir, double hang_guard_s) {
  std::vector<std::string> args = split_words(c.command);
  args.insert(args.begin(), GLIDETRACK_CLI);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string err_path = dir + "/stderr.txt", out_path = c.stdout_path.empty() ? dir + "/stdout.txt" : c.stdout_path;
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(126);
    const int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0) _exit(126);
    dup2(out, 1);
    dup2(err, 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  Outcome o;
  const auto end = start + std::chrono::duration<double>(hang_guard_s);
  for (;;) {
    int status = 0;
    rusage ru{};
    const pid_t r = wait4(pid, &status, WNOHANG, &ru);
    if (r == pid) {
      o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      o.max_rss_kb = ru.ru_maxrss;
      break;
    }
    if (std::chrono::steady_clock::now() > end) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      o.exit_code = -1;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  o.err = read_text(err_path);
  return o;
}

// How the message locates the problem: a place in a file, a file as a whole, an option or a
// command-line argument, an output path.
enum class Located { kFileLineKey, kFileKey, kWholeFile, kOption, kOutputPath, kOther };

Located located(const std::string& err) {
  // FILE:LINE: KEY: expected ...
  // (or FILE:LINE: (top level): expected ..., a place in a file outside any key: a second
  // document; a CSV file's key is its column: FILE:LINE: column NAME: expected ...)
  if (std::regex_search(err, std::regex("error: [^\\s:]+:[0-9]+: ([^\\s:]+|\\(top level\\)|column [^\\s:]+): expected ")))
    return Located::kFileLineKey;
  // FILE.json: KEY: expected ...  (a JSON file, read whole: the key path says where)
  if (std::regex_search(err, std::regex("error: [^\\s:]+\\.json: [^\\s:]+: expected "))) return Located::kFileKey;
  // FILE: (top level): expected ...  (the file as a whole: a directory, too large, too many nodes;
  // a CSV file names no key: FILE: expected ...)
  if (std::regex_search(err, std::regex("error: [^\\s:]+: (\\(top level\\): )?expected "))) return Located::kWholeFile;
  // error: cannot create 'PATH': REASON
  if (std::regex_search(err, std::regex("error: cannot (create|write) '?[^\\s']+'?: "))) return Located::kOutputPath;
  // --option: ... or argument: ... (CLI11 prints its own option errors without "error: ")
  if (std::regex_search(err, std::regex("(^|\\n|error: )(?!error: )(--)?[a-z0-9-]+: [A-Za-z]"))) return Located::kOption;
  return Located::kOther;
}

}  // namespace

TEST(HostileCorpus, EveryCaseEndsWithItsExitCodeAndMessage) {
  std::vector<std::string> paths;
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/tests/data/hostile"))
    if (e.path().extension() == ".case") paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  ASSERT_GE(paths.size(), 40u);
  const bool emulated = time_scale() > 1.0;
  int total = 0, exit2 = 0, exit1 = 0, file_line_key = 0, file_key = 0, whole_file = 0, option = 0, output_path = 0;
  int exit0 = 0, crashed = 0, hung = 0, over_memory = 0;
  double slowest = 0.0;
  long largest_kb = 0;
  std::string slowest_name, largest_name;
  for (const std::string& path : paths) {
    const Case c = parse_case(path);
    SCOPED_TRACE(c.name);
    ASSERT_FALSE(c.command.empty()) << path;
    ASSERT_TRUE(c.exit_code == 1 || c.exit_code == 2) << path << ": a hostile case exits 1 or 2";
    TempDir dir;
    for (const auto& [name, text] : c.files) {
      std::filesystem::create_directories(std::filesystem::path(dir.file(name)).parent_path());
      write_text(dir.file(name), text);
    }
    for (const std::string& s : c.setup)
      ASSERT_EQ(std::system(("cd " + shell_quote(dir.path()) + " && " + s).c_str()), 0) << s;
    const Outcome o = run_case(c, dir.path(), 120.0 * time_scale());
    ++total;
    EXPECT_NE(o.exit_code, -1) << c.name << ": still running after the hang guard";
    EXPECT_EQ(o.exit_code, c.exit_code) << c.name << "\n" << o.err;
    for (const std::string& f : c.stderr_fragments)
      EXPECT_NE(o.err.find(f), std::string::npos) << c.name << ": stderr lacks '" << f << "':\n" << o.err;
    // Memory does not depend on the machine's speed; under emulation it is the emulator's.
    if (!emulated) {
      EXPECT_LE(o.max_rss_kb, kMaxRssKb) << c.name;
    }
    if (o.exit_code == 2) {
      ++exit2;
      switch (located(o.err)) {
        case Located::kFileLineKey: ++file_line_key; break;
        case Located::kFileKey: ++file_key; break;
        case Located::kWholeFile: ++whole_file; break;
        case Located::kOption: ++option; break;
        case Located::kOutputPath: ++output_path; break;
        case Located::kOther: ADD_FAILURE() << c.name << ": the message locates nothing:\n" << o.err; break;
      }
    }
    if (o.exit_code == 1) ++exit1;
    if (o.exit_code == 0) ++exit0;
    if (o.exit_code >= 128) ++crashed;
    if (o.exit_code == -1) ++hung;
    if (o.max_rss_kb > kMaxRssKb) ++over_memory;
    if (o.seconds > slowest) slowest = o.seconds, slowest_name = c.name;
    if (o.max_rss_kb > largest_kb) largest_kb = o.max_rss_kb, largest_name = c.name;
  }
  std::printf(
      "hostile corpus: %d cases; %d exit 2 with the expectation and its place (%d file:line: key, %d json file: key, "
      "%d whole file, %d "
      "option, %d output path); %d exit 1 (documented failed runs); %d exit 0, %d crash, %d hang, %d above "
      "200 MB%s. Slowest %.2f s (%s), largest %.1f MB (%s)\n",
      total, exit2, file_line_key, file_key, whole_file, option, output_path, exit1, exit0, crashed, hung, over_memory,
      emulated ? " (memory not measured under emulation)" : "", slowest, slowest_name.c_str(),
      static_cast<double>(largest_kb) / 1024.0, largest_name.c_str());
}
