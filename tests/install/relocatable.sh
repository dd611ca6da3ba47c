#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# An install works from anywhere. Installs the build to a prefix, copies the prefix to another
# place and deletes the first, then, with the source tree and the build hidden (a private
# mount namespace lays empty folders over both), runs from an unrelated directory: study and
# simulate by shipped name, plot, identify, feasibility, and sim-robot with run-robot (and
# plot of its log).
#
#   bash tests/install/relocatable.sh BUILD_DIR SOURCE_DIR
#
# Without the privilege to make a mount namespace, the sources stay readable; the check that
# the executable holds neither path then stands for the hiding.
set -euo pipefail
build="$(cd "$1" && pwd)"
src="$(cd "$2" && pwd)"
work="$(mktemp -d "${TMPDIR:-/tmp}/glidetrack_relocatable.XXXXXX")"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/first" >/dev/null
cp -a "$work/first" "$work/moved"
rm -rf "$work/first"
prefix="$work/moved"
gt="$prefix/bin/glidetrack"
[ -x "$gt" ] || fail "no $gt"
for f in share/glidetrack/config/studies/paper_simulation.yaml share/glidetrack/scripts/plot_study.py \
         share/doc/glidetrack/README.md share/doc/glidetrack/docs/robot.md share/doc/glidetrack/LICENSE \
         share/doc/glidetrack/CITATION.cff include/glidetrack/version.h \
         share/bash-completion/completions/glidetrack; do
  [ -f "$prefix/$f" ] || fail "the install has no $f"
done
# The library's files under lib, or lib/<multiarch triplet> (CMakeLists.txt).
for f in pkgconfig/glidetrack.pc cmake/glidetrack/glidetrackConfig.cmake libglidetrack.a; do
  found=""
  for candidate in "$prefix"/lib/$f "$prefix"/lib/*/$f; do
    if [ -f "$candidate" ]; then found="$candidate"; fi
  done
  [ -n "$found" ] || fail "the install has no lib/$f or lib/*/$f"
done
# No path of the build machine is compiled into the executable.
for p in "$src" "$build"; do
  if grep -qF "$p" "$gt"; then fail "$gt holds the path $p"; fi
done
echo "install: $(du -sh "$prefix" | cut -f1) under a moved prefix; no build path in the executable"

# The runs, as a separate script: bash reads a script as it goes, and this one's folder may be hidden.
cat >"$work/runs.sh" <<'RUNS'
set -euo pipefail
prefix="$1"; work="$2"; src="$3"; build="$4"; hide="$5"
fail() { echo "FAIL: $*" >&2; exit 1; }
trap 'if [ -n "${sim_pid:-}" ]; then kill "$sim_pid" 2>/dev/null || true; fi' EXIT
if [ "$hide" = 1 ]; then
  mount -t tmpfs -o size=1m,mode=0 none "$build"
  mount -t tmpfs -o size=1m,mode=0 none "$src"
  [ ! -e "$src/config" ] && [ ! -e "$build/glidetrack" ] || fail "the sources are still visible"
  echo "sources and build hidden: $src and $build are empty"
fi
unset GLIDETRACK_DATA_DIR
gt="$prefix/bin/glidetrack"
share="$prefix/share/glidetrack"
mkdir -p "$work/elsewhere"
cd "$work/elsewhere"
expect() {  # expect CODE LABEL COMMAND...
  local want="$1" label="$2"; shift 2
  local rc=0
  "$@" >"$label.out" 2>"$label.err" || rc=$?
  [ "$rc" = "$want" ] || { cat "$label.out" "$label.err" >&2; fail "$label: exit $rc, expected $want"; }
  echo "ok: $label (exit $rc)"
}
expect 0 version "$gt" --version
grep -q "BSD-3-Clause" version.out || fail "--version names no licence"

expect 0 study "$gt" study paper_simulation --out study --threads 2
for f in table.md rms.json run.json linear.png sawtooth.png linear/proposed/log.csv; do
  [ -s "study/$f" ] || fail "study wrote no $f"
done
grep -q "$share/config/vehicles/miniglider.yaml" study/run.json || fail "run.json does not name the vehicle file read"

# The Python module of the moved install finds the moved configs.
pydir="$(echo "$prefix"/lib/python3.*/dist-packages)"
[ -f "$pydir/glidetrack/__init__.py" ] || fail "the install has no Python module under lib/python3.X/dist-packages"
expect 0 python env PYTHONPATH="$pydir" /usr/bin/python3 -c "
import glidetrack as gt
assert gt.data_dir() == '$share', gt.data_dir()
assert gt.study('paper_simulation', threads=2)['linear']['proposed']['completed']
"

expect 0 simulate "$gt" simulate straight_glide --out sim
[ -s sim/log.csv ] || fail "simulate wrote no log"
expect 0 plot_simulate "$gt" plot sim --format svg
[ -s sim/log.svg ] || fail "plot wrote no sim/log.svg"
expect 0 plot_study "$gt" plot study --trajectories linear --out figures
[ -s figures/linear.png ] || fail "plot wrote no figures/linear.png"

cat >quick.yaml <<YAML
vehicle: $share/config/identification/miniglider_off30.yaml
parameters:
  C_D0:      {min: 0.8,   max: 3.6}
  K_q2:      {min: -27.0, max: -6.0}
logs:
  - name: glide
    synthetic: {scenario: $share/config/identification/glide_pitch_steps.yaml, seed: 7}
replay:
  initial_state: steady_glide
pso:
  particles: 8
  max_iterations: 3
  seed: 3
refinement:
  max_iterations: 2
YAML
expect 0 identify "$gt" identify quick.yaml --out ident --threads 2
for f in vehicle.yaml report.md run.json convergence.png; do
  [ -s "ident/$f" ] || fail "identify wrote no $f"
done

expect 0 feasibility_linear "$gt" feasibility --reference linear_glide --duration 60
expect 1 feasibility_eq21 "$gt" feasibility --reference eq21 --duration 420
grep -q "no steady glide" feasibility_eq21.out || fail "feasibility eq21 did not say where it fails"

"$gt" sim-robot sim_tank --port 0 --port-file port --lifetime 300 --quiet >sim_robot.out 2>&1 &
sim_pid=$!
for _ in $(seq 1 300); do [ -s port ] && break; sleep 0.1; done
[ -s port ] || { cat sim_robot.out >&2; fail "sim-robot wrote no port file"; }
expect 0 run_robot "$gt" run-robot run_eq21 --port "$(cat port)" --duration 3 --out robot --quiet
kill "$sim_pid"
wait "$sim_pid" || true
sim_pid=
rows=$(($(wc -l <robot/log.csv) - 1))
[ "$rows" -ge 30 ] || fail "run-robot logged $rows cycles in 3 s at 10 Hz"
# --quiet: nothing on stdout, from the runtime or the server
[ ! -s run_robot.out ] || { cat run_robot.out >&2; fail "run-robot --quiet wrote to stdout"; }
[ ! -s sim_robot.out ] || { cat sim_robot.out >&2; fail "sim-robot --quiet wrote to stdout or stderr"; }
expect 0 plot_robot "$gt" plot robot
[ -s robot/log.png ] || fail "plot wrote no robot/log.png"
expect 0 export "$gt" export robot --quiet
[ -s robot/robot.mcap ] || fail "export wrote no robot/robot.mcap"
echo "all commands ran from $(pwd) with the install at $prefix"
RUNS

hide=0
if unshare --mount --propagation private true 2>/dev/null; then hide=1; fi
if [ "$hide" = 1 ]; then
  unshare --mount --propagation private bash "$work/runs.sh" "$prefix" "$work" "$src" "$build" 1
else
  echo "note: no mount namespace here; the sources stay readable"
  bash "$work/runs.sh" "$prefix" "$work" "$src" "$build" 0
fi
