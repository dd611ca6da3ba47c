#!/usr/bin/env bash
# Installs dependencies, builds, and runs the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
out="${1:-out/straight_glide}"
./build/glidetrack simulate config/scenarios/straight_glide.yaml --out "$out"
echo "log written to $out/log.csv"
