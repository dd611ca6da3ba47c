// SPDX-License-Identifier: BSD-3-Clause
// glidetrack parameters
// Prints the reference of every setting of a controller preset, a guidance law, an estimator file
// and a sensor file, in Markdown, from their declarations (the ParamSchema next to each struct,
// io/param_schema.h): docs/parameters.md is this output, and tests/cli/test_cli_parameters.cpp
// fails when the committed page differs from it.
// Exit code: 0.
#include <iostream>
#include <string>

#include "command_registry.h"
#include "glidetrack/control/backstepping.h"
#include "glidetrack/control/pid.h"
#include "glidetrack/estimation/estimator.h"
#include "glidetrack/estimation/sensor_models.h"
#include "glidetrack/guidance/path_follower.h"
#include "glidetrack/io/param_schema.h"

namespace glidetrack::app {

namespace {

const char* const kIntroduction =
    "# Parameters\n"
    "\n"
    "Every setting of a controller preset, a guidance law, an estimator file and a sensor file, as the code\n"
    "declares it. Each struct that a file configures has its `ParamSchema` next to it\n"
    "(`include/glidetrack/control/*.h`, `include/glidetrack/guidance/*.h`, `include/glidetrack/estimation/*.h`;\n"
    "the machinery is `io/param_schema.h`), which lists every member once: its key, unit, range, whether a file\n"
    "must give it, and its meaning. That one declaration drives the file readers (a missing, unknown or\n"
    "out-of-range key is an error naming the file, the key and the line), `validate()` and `check()`, the\n"
    "parameter names `glidetrack tune` accepts, the Python attributes and their docstrings of the controller,\n"
    "estimator and sensor settings (`gt.BacksteppingConfig.schema()`, `config.by_key()`), and this page.\n"
    "\n"
    "This page is the output of `glidetrack parameters > docs/parameters.md`; `tests/cli/test_cli_parameters.cpp`\n"
    "fails when it is out of date.\n"
    "\n"
    "Columns:\n"
    "\n"
    "- **key**: the key path in the file; `a.b` is the key `b` of the map `a`. A row in bold is a block, a map\n"
    "  read into a struct of its own.\n"
    "- **attribute**: the member of the C++ struct, which is also the Python attribute, where it is not the key.\n"
    "- **unit**: SI; `1` for a pure number.\n"
    "- **range**: the values accepted, as an interval (a round bracket is an open end) or `> 0`, `>= 0`;\n"
    "  `finite` for any finite number; a choice lists its names. A vector's range holds for each element.\n"
    "- **given**: `required` (the file must give the key, wherever its block is read), `optional`, or for a\n"
    "  block the setting it is read with (it is refused with any other).\n"
    "- **default**: the struct's own value, which an optional key keeps when absent, and every key of a block\n"
    "  that is absent.\n";

// The table of a struct's settings, then the rules between them.
template <class S>
std::string table() {
  std::string out = param_table_markdown(param_rows<S>());
  const std::vector<ParamRule> rules = param_rules<S>();
  if (rules.empty()) return out;
  out += "\nRules between keys, each reported at its key:\n\n";
  for (const ParamRule& r : rules)
    out += "- `" + (r.key.empty() ? std::string("(the map)") : r.key) + "`: " + r.statement + "\n";
  return out;
}

std::string reference_page() {
  std::string page = kIntroduction;
  page +=
      "\n## Controller presets\n"
      "\n"
      "`config/controllers/*.yaml`: each preset is the map `controllers.NAME`, with `type: backstepping` or\n"
      "`type: pid` and the keys below. Every number of a preset can be tuned by its key (`parameters:` of\n"
      "`config/tuning/*.yaml`), but those of a block the preset does not read.\n"
      "\n### `type: backstepping`\n\n";
  page += table<BacksteppingConfig>();
  page += "\n### `type: pid`\n\n";
  page += table<PidConfig>();
  page +=
      "\nThe units of a loop's gains are its input's per its error's: `yaw` rad/rad, `pitch` m/rad, `depth` kg/m.\n"
      "\n## Guidance laws\n"
      "\n"
      "`config/guidance/*.yaml` (docs/guidance.md, \"Mission files\"): each law is the map `guidance.NAME`, with\n"
      "the keys below. `law: path_parameter` and `law: tracking` also take `preset`, the name of a backstepping\n"
      "preset of the controllers file that the top-level key `controllers` names.\n\n";
  page += table<PathFollowerConfig>();
  page +=
      "\n## Estimator\n"
      "\n"
      "`config/sensors/estimator.yaml` (`type: paper`) and `config/sensors/estimator_ekf.yaml` "
      "(`type: model_ekf`).\n\n";
  page += table<EstimatorParams>();
  page +=
      "\n## Sensors\n"
      "\n"
      "`config/sensors/default.yaml`.\n\n";
  page += table<SensorConfig>();
  return page;
}

std::function<int()> setup(CLI::App& app) {
  app.add_subcommand("parameters",
                     "Print the reference of every controller, guidance, estimator and sensor setting (docs/parameters.md)");
  return [] {
    std::cout << reference_page();
    return kExitOk;
  };
}

static RegisterCommand reg("parameters", setup);

}  // namespace

}  // namespace glidetrack::app
