// SPDX-License-Identifier: BSD-3-Clause
// Config arguments by path or by name: an existing file is taken as given, and a bare name
// is one of the configs shipped in the data folder (<data>/config/<kind>/<name>.yaml). The
// command line and the Python module resolve them here, so both accept the same arguments
// and refuse the others with the same message.
#pragma once

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace glidetrack {

/// A config argument that names no file; what() says why, names the closest shipped config if
/// the argument looks like a misspelling of one, and lists the shipped ones.
class ConfigNotFound : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Names of the shipped configs of one kind (the files <data_dir>/config/<kind>/*.yaml
/// without .yaml), sorted; empty if there are none.
std::vector<std::string> shipped_configs(const std::filesystem::path& data_dir, const std::string& kind);

/// A config argument: a path to an existing file is returned as given; otherwise a bare name
/// (no '/'; ".yaml" optional) of a shipped config of `kind` (e.g. "studies", "scenarios",
/// "vehicles", "robot", "identification") is resolved to <data_dir>/config/<kind>/<name>.yaml.
/// `data_dir` is called only for a bare name; an empty path means no data folder was found.
/// Anything else throws ConfigNotFound.
std::string resolve_config(const std::string& arg, const std::string& kind,
                           const std::function<std::filesystem::path()>& data_dir);

}  // namespace glidetrack
