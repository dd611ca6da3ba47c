// SPDX-License-Identifier: BSD-3-Clause
// glidetrack command-line interface. Each sub-command lives in its own file and
// registers itself through command_registry.h.
// Exit codes: 0 ok, 1 the run failed (a write error included), 2 bad input (a ConfigError, a
// bad argument or output location), 128 + N when signal N stopped the run (130 SIGINT, 143 SIGTERM).
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <thread>
#include <cstdlib>
#include <filesystem>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli_support.h"
#include "command_registry.h"
#include "data_dir.h"
#include "glidetrack/io/config_reader.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/io/spelling.h"
#include "glidetrack/util/interrupt.h"
#include "glidetrack/version.h"

namespace glidetrack::app {
std::vector<CommandEntry>& command_registry() {
  static std::vector<CommandEntry> registry;
  return registry;
}

// The process arguments, for the run records (run.json) written by sub-commands.
std::vector<std::string>& command_line_storage() {
  static std::vector<std::string> args;
  return args;
}
const std::vector<std::string>& command_line() { return command_line_storage(); }
std::string python_interpreter() {
  if (const char* env = std::getenv("GLIDETRACK_PYTHON")) return env;
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

int run_python_script(const std::string& script, const std::vector<std::string>& args, bool quiet) {
  const std::string interpreter = python_interpreter();
  const std::string path = (scripts_dir() / script).string();
  std::vector<std::string> argv_s = {interpreter, path};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  std::cout.flush();
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, interpreter.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    std::cerr << "error: cannot run " << interpreter << " " << path << ": " << std::strerror(rc) << "\n";
    return kExitFailure;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return kExitFailure;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : kExitFailure;
}

int run_plot_script(const std::string& script, const std::string& dir, bool quiet) {
  const int status = run_python_script(script, {dir}, quiet);
  if (status != 0) std::cerr << "error: plotting failed (" << (scripts_dir() / script).string() << " " << dir << ")\n";
  return status;
}

CLI::Option* add_threads_option(CLI::App* cmd, int& threads) {
  return cmd->add_option("--threads", threads, "worker threads; 0 for every core")->check(CLI::Range(0, 1024));
}

CLI::Option* add_quiet_flag(CLI::App* cmd, bool& quiet) {
  return cmd->add_flag("--quiet", quiet, "no progress line and no summary on stdout (errors still on stderr)");
}

CLI::Option* add_seed_option(CLI::App* cmd, std::uint64_t& seed, const std::string& what) {
  return cmd->add_option("--seed", seed, "seed of " + what);
}

int thread_count(int threads) {
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

namespace {

std::vector<std::string> command_names() {
  std::vector<std::string> names;
  for (const CommandEntry& e : command_registry()) names.push_back(e.name);
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// "glidetrack bogus": name the unknown command and the closest one, instead of CLI11's
// "A subcommand is required". Returns true if argv names no command.
bool reject_unknown_command(int argc, char** argv) {
  const std::vector<std::string> names = command_names();
  if (argc < 2) {
    std::cerr << "error: give a command: " << joined(names) << " (glidetrack --help)\n";
    return true;
  }
  const std::string first = argv[1];
  if (first.empty() || first[0] == '-') return false;  // --help, --version, or an option CLI11 judges
  if (std::find(names.begin(), names.end(), first) != names.end()) return false;
  std::cerr << "error: unknown command '" << first << "'";
  if (const std::string near = closest_match(first, names); !near.empty()) std::cerr << "; did you mean '" << near << "'?";
  std::cerr << "\ncommands: " << joined(names) << " (glidetrack --help)\n";
  return true;
}

// What a command printed must have reached its destination: `glidetrack glide > /dev/full`
// is a failed run (exit 1), not a silent success. A run that failed already keeps its code.
int checked_stdout(int code) {
  errno = 0;
  std::cout.flush();
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (!failed) return code;
  std::cerr << "error: cannot write the standard output: " << std::strerror(errno ? errno : EIO) << "\n";
  return code == kExitOk ? kExitFailure : code;
}

}  // namespace

}  // namespace glidetrack::app

int main(int argc, char** argv) {
  using namespace glidetrack::app;
  command_line_storage().assign(argv, argv + argc);
  CLI::App app{"glidetrack: trajectory tracking for underwater gliding robots"};
  app.require_subcommand(1);
  // Every option's default is shown in --help (options without a meaningful default clear it).
  app.option_defaults()->always_capture_default();
  app.footer("A config argument is a file or the name of a shipped config (e.g. glidetrack study paper_simulation).\n"
             "Exit codes: 0 done, 1 the run failed, 2 bad input; per command in the README.");
  const glidetrack::BuildInfo& build = glidetrack::build_info();
  app.set_version_flag("--version",
                       std::string("glidetrack ") + build.version + "\nlicence: " + glidetrack::kLicence +
                           "\ncommit: " + build.git_commit + "\nbuild: " + build.build_type + ", " + build.compiler,
                       "Print the version, licence, commit and build, then exit");
  auto& registry = command_registry();
  std::sort(registry.begin(), registry.end(),
            [](const CommandEntry& a, const CommandEntry& b) { return a.name < b.name; });
  std::vector<std::function<int()>> actions;
  for (const auto& entry : registry) {
    actions.push_back(entry.setup(app));
  }
  require_decimal_integers(app);
  if (reject_unknown_command(argc, argv)) return kExitBadInput;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  install_interrupt_handlers();
  for (std::size_t i = 0; i < registry.size(); ++i) {
    if (app.got_subcommand(registry[i].name)) {
      try {
        return checked_stdout(actions[i]());
      } catch (const glidetrack::OutputPathError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kExitBadInput;
      } catch (const glidetrack::ConfigError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kExitBadInput;
      } catch (const CLI::ParseError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kExitBadInput;
      } catch (const glidetrack::Interrupted& e) {
        std::cerr << "error: " << e.what() << "\n";
        return exit_code_for_signal(e.signal());
      } catch (const std::filesystem::filesystem_error& e) {
        // Only output paths are created through std::filesystem: a path that collides with a
        // file or lies where nothing can be created is a bad output location.
        std::cerr << "error: cannot create '" << e.path1().string() << "': " << e.code().message() << "\n";
        return kExitBadInput;
      } catch (const glidetrack::LogWriteError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kExitFailure;
      } catch (const std::bad_alloc&) {
        std::cerr << "error: out of memory (docs/reliability.md lists the limits on sizes)\n";
        return kExitFailure;
      } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kExitFailure;
      }
    }
  }
  return kExitBadInput;
}
