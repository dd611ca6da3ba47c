// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/io/shipped_configs.h"

#include <algorithm>
#include <system_error>

#include "glidetrack/io/spelling.h"

namespace glidetrack {

namespace fs = std::filesystem;

std::vector<std::string> shipped_configs(const fs::path& data_dir, const std::string& kind) {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(data_dir / "config" / kind, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == ".yaml") names.push_back(it->path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolve_config(const std::string& arg, const std::string& kind,
                           const std::function<fs::path()>& data_dir) {
  std::error_code ec;
  if (fs::is_regular_file(arg, ec)) return arg;
  const bool bare = arg.find('/') == std::string::npos && !arg.empty();
  if (bare) {
    std::string name = arg;
    if (name.size() > 5 && name.compare(name.size() - 5, 5, ".yaml") == 0) name.resize(name.size() - 5);
    const fs::path root = data_dir();
    std::vector<std::string> shipped;
    if (!root.empty()) {
      const fs::path p = root / "config" / kind / (name + ".yaml");
      if (fs::is_regular_file(p, ec)) return p.string();
      shipped = shipped_configs(root, kind);
    }
    if (fs::is_directory(arg, ec))
      throw ConfigNotFound("expected a file, got '" + arg + "', which is a directory (and no shipped " + kind +
                           " config has that name)");
    std::string message = "'" + arg + "' is neither a file nor the name of a shipped " + kind + " config";
    if (const std::string near = closest_match(name, shipped); !near.empty()) message += "; did you mean '" + near + "'?";
    if (!shipped.empty()) {
      message += " (shipped:";
      for (const std::string& s : shipped) message += " " + s;
      message += ")";
    } else if (root.empty()) {
      message += " (no data folder found: set GLIDETRACK_DATA_DIR to share/glidetrack of an install)";
    }
    throw ConfigNotFound(message);
  }
  if (fs::is_directory(arg, ec)) throw ConfigNotFound("expected a file, got '" + arg + "', which is a directory");
  if (fs::exists(arg, ec))
    throw ConfigNotFound("expected a file, got '" + arg + "', which is not a regular file (a device or a pipe)");
  throw ConfigNotFound("no such file: '" + arg + "'");
}

}  // namespace glidetrack
