#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs the Debian 12 packages glidetrack needs (skips those already installed). The npm
# packages (the live page's chart library, the Node.js tests' clients) are installed by the
# build into the build tree (cmake/npm_packages.cmake); Chromium is for the live page's test,
# Slurm and munge for the benchmark's job-array test (tests/slurm); help2man writes the manual
# pages and lintian checks the Debian packages (tests/install/check_deb.sh).
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libyaml-cpp-dev libcli11-dev libboost-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-dev python3-matplotlib python3-numpy python3-pytest pybind11-dev
  clang libclang-rt-14-dev
  lintian help2man
  chromium
  slurm-wlm munge
)
# Node and npm for the live page's chart library and the Node.js tests (tests/mcap, tests/telemetry):
# Debian's, unless an npm is on PATH already (a newer Node kept).
if ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi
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
