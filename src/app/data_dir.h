// SPDX-License-Identifier: BSD-3-Clause
// Where the CLI finds its shared data (the shipped config/ files and the figure scripts),
// wherever it is installed: no path of the build machine is compiled in.
#pragma once

#include <filesystem>
#include <string>

namespace glidetrack::app {

/// The folder holding config/ and scripts/, the first that exists of:
///   1. $GLIDETRACK_DATA_DIR;
///   2. <folder of the executable>/../share/glidetrack   (an install under any prefix);
///   3. <folder of the executable>/share/glidetrack      (a build tree; CMake links it to the sources).
/// The executable is found through /proc/self/exe (or argv[0] without /proc), so symlinks to
/// it work. A $GLIDETRACK_DATA_DIR without config/ and scripts/ is bad input
/// (CLI::ValidationError, exit 2); an install without its data throws std::runtime_error
/// naming the places looked in.
std::filesystem::path data_dir();

/// data_dir()/scripts: the figure scripts.
std::filesystem::path scripts_dir();

/// A config argument of a command, resolved by the library's resolve_config
/// (io/shipped_configs.h) in data_dir(): a path to an existing file as given, or a bare name
/// of a shipped config of `kind`. Anything else throws CLI::ValidationError (exit 2) naming the
/// argument, the closest shipped name and the shipped ones.
std::string resolve_config(const std::string& arg, const std::string& kind, const std::string& what);

}  // namespace glidetrack::app
