// SPDX-License-Identifier: BSD-3-Clause
#include "data_dir.h"

#include "command_registry.h"
#include "glidetrack/io/shipped_configs.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace glidetrack::app {

namespace fs = std::filesystem;

namespace {

// The executable's folder, symlinks resolved: from /proc/self/exe, or, where /proc is not
// mounted (a bare chroot), from argv[0] as an absolute or relative path or through $PATH.
fs::path executable_dir() {
  std::error_code ec;
  fs::path exe = fs::canonical("/proc/self/exe", ec);
  if (!ec) return exe.parent_path();
  const std::string argv0 = command_line().empty() ? std::string() : command_line().front();
  if (argv0.find('/') != std::string::npos) {
    exe = fs::canonical(argv0, ec);
    if (!ec) return exe.parent_path();
  } else if (const char* path = std::getenv("PATH"); path && !argv0.empty()) {
    std::string dirs = path;
    for (std::size_t start = 0; start <= dirs.size();) {
      const std::size_t end = std::min(dirs.find(':', start), dirs.size());
      const fs::path candidate = fs::path(dirs.substr(start, end - start)) / argv0;
      if (fs::is_regular_file(candidate, ec)) {
        exe = fs::canonical(candidate, ec);
        if (!ec) return exe.parent_path();
      }
      start = end + 1;
    }
  }
  throw std::runtime_error("cannot locate the glidetrack executable (no /proc/self/exe, argv[0] '" + argv0 +
                           "'); set GLIDETRACK_DATA_DIR");
}

bool is_data_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p / "config", ec) && fs::is_directory(p / "scripts", ec);
}

}  // namespace

fs::path data_dir() {
  if (const char* env = std::getenv("GLIDETRACK_DATA_DIR"); env && *env) {
    if (!is_data_dir(env))
      throw CLI::ValidationError("GLIDETRACK_DATA_DIR", std::string("GLIDETRACK_DATA_DIR=") + env +
                                                            ": expected a folder holding config/ and scripts/ "
                                                            "(share/glidetrack of an install)");
    return env;
  }
  const fs::path exe_dir = executable_dir();
  const fs::path installed = (exe_dir / ".." / "share" / "glidetrack").lexically_normal();
  if (is_data_dir(installed)) return installed;
  const fs::path build_tree = exe_dir / "share" / "glidetrack";
  if (is_data_dir(build_tree)) return build_tree;
  throw std::runtime_error("cannot find glidetrack's data (config/ and scripts/): looked in " + installed.string() +
                           " and " + build_tree.string() + "; set GLIDETRACK_DATA_DIR to share/glidetrack of an install");
}

fs::path scripts_dir() { return data_dir() / "scripts"; }

std::string resolve_config(const std::string& arg, const std::string& kind, const std::string& what) {
  try {
    return glidetrack::resolve_config(arg, kind, [] { return data_dir(); });
  } catch (const ConfigNotFound& e) {
    throw CLI::ValidationError(what, e.what());
  }
}

}  // namespace glidetrack::app
