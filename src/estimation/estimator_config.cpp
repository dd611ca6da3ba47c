// SPDX-License-Identifier: BSD-3-Clause
// Reading config/sensors/estimator.yaml into EstimatorParams, as ParamSchema<EstimatorParams>
// declares it.
#include "glidetrack/estimation/estimator.h"
#include "glidetrack/io/param_reader.h"

namespace glidetrack {

EstimatorParams parse_estimator_params(const ConfigNode& root) {
  EstimatorParams p;
  read_params(root, p);
  root.finish();
  return p;
}

EstimatorParams load_estimator_params(const std::string& path) {
  return parse_estimator_params(ConfigNode::load_file(path));
}

}  // namespace glidetrack
