#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs the Debian 12 packages glidetrack needs (skips those already installed), then the npm
# packages of the live page (web/: its chart library, embedded at build time) and of the
# telemetry tests (tests/telemetry: the Foxglove protocol's client and a Chromium driver), each
# pinned by its package-lock.json. GLIDETRACK_SKIP_NPM=1 leaves npm out: the live page then
# draws no charts and the telemetry tests are skipped.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libyaml-cpp-dev libcli11-dev libboost-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-dev python3-matplotlib python3-numpy python3-pytest pybind11-dev
  clang libclang-rt-14-dev
  chromium
)
if [ -n "${GLIDETRACK_EXTRA_PACKAGES:-}" ]; then
  read -r -a extra <<<"$GLIDETRACK_EXTRA_PACKAGES"
  packages+=("${extra[@]}")
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
if [ "${GLIDETRACK_SKIP_NPM:-0}" != "1" ]; then
  if ! command -v npm >/dev/null; then
    echo "setup: installing nodejs npm"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends nodejs npm
  fi
  root="$(cd "$(dirname "$0")/.." && pwd)"
  for dir in web tests/telemetry; do
    echo "setup: npm ci in $dir"
    (cd "$root/$dir" && npm ci --no-audit --no-fund --loglevel=error)
  done
fi
