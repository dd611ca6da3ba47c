#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The telemetry tests against clients nobody here wrote (ctest telemetry.*):
#   bash run_node_test.sh client GLIDETRACK NODE_MODULES WORK_DIR   Foxglove's ws-protocol client: three
#        clients and two that vanish on run-robot's telemetry, one on sim-robot's (the truth),
#        during a stepped mission; every message checked against its schema and the logs.
#   bash run_node_test.sh page GLIDETRACK NODE_MODULES WORK_DIR     the live page in headless Chromium during
#        a paced stepped mission; its values against the log; WORK_DIR/live_page.png.
# NODE_MODULES holds the packages of tests/telemetry/package-lock.json (the build installs them,
# cmake/npm_packages.cmake). Exit 77 (CTest: skipped) when Node.js, those packages or, for the
# page, Chromium are missing.
set -euo pipefail
mode="$1"
glidetrack="$2"
export GLIDETRACK_NODE_MODULES="$3"
work="$4"
here="$(cd "$(dirname "$0")" && pwd)"
command -v node >/dev/null || { echo "telemetry: node not found (apt-get install nodejs npm)"; exit 77; }
[ -d "$GLIDETRACK_NODE_MODULES/@foxglove/ws-protocol" ] || { echo "telemetry: $GLIDETRACK_NODE_MODULES holds no @foxglove/ws-protocol (the build runs npm ci when npm is found)"; exit 77; }
if [ "$mode" = page ] && [ ! -x "${CHROMIUM:-/usr/bin/chromium}" ]; then
  echo "telemetry: chromium not found (apt-get install chromium)"; exit 77
fi
rm -rf "$work"
mkdir -p "$work"
cd "$work"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT

sim_args=(sim-robot sim_tank --port 0 --port-file sim.port --out sim --lifetime 300 --quiet)
[ "$mode" = client ] && sim_args+=(--telemetry-port 0 --telemetry-port-file sim_telemetry.port)
"$glidetrack" "${sim_args[@]}" >sim.out 2>&1 &
sim_pid=$!
pids+=("$sim_pid")
for _ in $(seq 300); do [ -s sim.port ] && break; sleep 0.05; done
port="$(cat sim.port)"

checks=()
if [ "$mode" = client ]; then
  node "$here/foxglove_client.mjs" telemetry.port run/log.csv run/events.log run-robot --clients 3 --drop 2 >client.out 2>&1 &
  checks+=($!)
  node "$here/foxglove_client.mjs" sim_telemetry.port sim/plant.csv sim/events.log sim-robot >sim_client.out 2>&1 &
  checks+=($!)
  duration=40 pace=20
else
  node "$here/live_page.mjs" telemetry.port run live_page.png >page.out 2>&1 &
  checks+=($!)
  duration=120 pace=10
fi
sleep 0.5  # the clients are waiting for the port files
"$glidetrack" run-robot run_eq21 --port "$port" --out run --duration "$duration" --pace "$pace" \
  --telemetry-port 0 --telemetry-port-file telemetry.port --quiet >run.out 2>&1
touch run/DONE
kill -TERM "$sim_pid"
wait "$sim_pid" || true
touch sim/DONE
status=0
for c in "${checks[@]}"; do wait "$c" || status=1; done
cat ./*.out
exit "$status"
