#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The CTest test mcap.ExportedFilesReadWithMcapCore: tests/mcap/check_export.js, run by Node with
# the packages the build installed from tests/mcap/package-lock.json (npm ci, CMakeLists.txt).
# Exit 77, which CTest reports as skipped, where node or those packages are missing.
# Usage: run_test.sh GLIDETRACK NODE_MODULES WORK_DIR SOURCE_DIR
set -euo pipefail
glidetrack=$1 modules=$2 work=$3 source=$4
if ! command -v node >/dev/null; then
  echo "mcap check: skipped: node is not installed (scripts/setup.sh installs it)"
  exit 77
fi
if [ ! -f "$modules/@mcap/core/package.json" ]; then
  echo "mcap check: skipped: $modules holds no @mcap/core (the build runs npm ci when npm is found)"
  exit 77
fi
NODE_PATH="$modules" exec node "$source/tests/mcap/check_export.js" "$glidetrack" "$work" "$source"
