// SPDX-License-Identifier: BSD-3-Clause
// Reading config/sensors/*.yaml into SensorConfig (format documented in config/sensors/default.yaml),
// as ParamSchema<SensorConfig> declares it.

#include "glidetrack/estimation/sensor_models.h"
#include "glidetrack/io/param_reader.h"

namespace glidetrack {

SensorConfig parse_sensor_config(const ConfigNode& root) {
  SensorConfig c;
  read_params(root, c);
  root.finish();
  return c;
}

SensorConfig load_sensor_config(const std::string& path) { return parse_sensor_config(ConfigNode::load_file(path)); }

}  // namespace glidetrack
