#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs dependencies, builds, and runs every test:
#   1. the native suite;
#   2. the stepped-clock end-to-end robot tests 5 times under load: two CPU-bound processes
#      pinned to the same core (scripts/e2e_under_load.sh);
#   3. the unit tests again under AddressSanitizer, LeakSanitizer and UndefinedBehaviorSanitizer
#      with float-cast-overflow, and the two bounded-time fuzzers built on that instrumented
#      library (scripts/sanitize.sh);
#   4. the aarch64 cross build with its tests under qemu-user (scripts/cross_aarch64.sh), and
#      the end-to-end robot tests 5 times under load there too.
# The sanitized run (step 3) covers every test of the native suite except: the study-level
# tests, which fly whole studies (PaperStudy.*, SeawingBenchmark.*, StraightLeg.*, PathBenchmark.*, CliPathBenchmark.* and example.mission_compare
# (whole missions), SeawingIdentification.Recovers...,
# ExperimentStudy.BacksteppingBeatsPid...,
# ErrorBudget.TheOutputFeedbackLoopMeetsItsTargets, IdentifyCli.SyntheticStudy...,
# Identifiability.ReportedStandardErrorsAreCalibrated, Plant.FliesEveryRunOfThePaperStudy...);
# the plot tests (PlotFixture.*), whose work is Python's; and, in any sanitized run, the
# install and package tests. The study-level
# tests run the unit-tested code on whole studies, have passed natively in step 1, and would
# take most of the sanitized run's time (15 to 30 times their native time; README, "Tests").
# So every unit test runs sanitized, with the hostile-input corpus, the robot runtime against
# hostile peers and the two-process robot runs, and the controller property test with 10^4
# states per preset instead of 10^5 (GLIDETRACK_TEST_PROPERTY_STATES).
# Under emulation (step 4) the study-level tests but the plant's are left out too, and so is the
# real-time telemetry run (TelemetryRunRobot: it checks wall-clock cycle times), and so are
# the plot tests (Python draws those figures, whatever the architecture of the CLI); the
# property test draws 10^4 states per preset there too (under qemu 10^5 take 30-50 s per
# preset). `bash scripts/sanitize.sh` alone runs all but the install and package
# tests sanitized, at full counts; `bash scripts/cross_aarch64.sh` alone runs the whole suite
# under qemu. GLIDETRACK_SKIP_LOAD=1, GLIDETRACK_SKIP_SANITIZE=1
# and GLIDETRACK_SKIP_AARCH64=1 leave out steps 2, 3 and 4.
set -euo pipefail
cd "$(dirname "$0")/.."
# Each step's wall time and the load average when it ends, summed up at the end (README,
# "Tests": where the time of a CI run goes).
t0=$(date +%s)
t_step=$t0
steps=()
step_done() {
  local now load
  now=$(date +%s)
  load=$(cut -d' ' -f1 /proc/loadavg)
  steps+=("$(printf '%-28s %5d s  (load %s)' "$1" $(( now - t_step )) "$load")")
  echo "test: $1 took $(( now - t_step )) s, load average $load"
  t_step=$now
}
summary() {
  echo "test: time per step"
  for line in "${steps[@]}"; do echo "  $line"; done
  echo "test: total $(( $(date +%s) - t0 )) s"
}
trap summary EXIT
bash scripts/setup.sh
step_done setup
bash scripts/build.sh
step_done "native build"
# The fuzzers run in the sanitized build (step 3), on its instrumented library; the native
# suite runs them only when that step is left out.
native_exclude=()
if [ "${GLIDETRACK_SKIP_SANITIZE:-0}" != "1" ]; then
  native_exclude=(-E '^fuzz\.')
fi
ctest --test-dir build --output-on-failure --parallel "$(nproc)" "${native_exclude[@]}"
step_done "native tests"
if [ "${GLIDETRACK_SKIP_LOAD:-0}" != "1" ]; then
  E2E_TARGETS=native bash scripts/e2e_under_load.sh
  step_done "native e2e under load"
fi
if [ "${GLIDETRACK_SKIP_SANITIZE:-0}" != "1" ]; then
  GLIDETRACK_TEST_PROPERTY_STATES="${GLIDETRACK_TEST_PROPERTY_STATES:-10000}" \
  SANITIZE_TEST_EXCLUDE="${SANITIZE_TEST_EXCLUDE:-PaperStudy|SeawingBenchmark|StraightLeg|PathBenchmark|CliPathBenchmark|example\.mission_compare|SeawingIdentification\.Recovers|ExperimentStudy\.BacksteppingBeatsPid|ErrorBudget\.TheOutputFeedbackLoopMeetsItsTargets|IdentifyCli\.SyntheticStudy|Identifiability\.ReportedStandardErrorsAreCalibrated|Plant\.FliesEveryRunOfThePaperStudy|PlotFixture\.}" \
    bash scripts/sanitize.sh
  step_done "sanitized build and tests"
fi
if [ "${GLIDETRACK_SKIP_AARCH64:-0}" != "1" ]; then
  GLIDETRACK_TEST_PROPERTY_STATES="${GLIDETRACK_TEST_PROPERTY_STATES:-10000}" \
  CROSS_TEST_EXCLUDE="${CROSS_TEST_EXCLUDE:-TelemetryRunRobot|PaperStudy|SeawingBenchmark|StraightLeg|PathBenchmark|CliPathBenchmark|example\.mission_compare|SeawingIdentification\.Recovers|ExperimentStudy\.BacksteppingBeatsPid|ErrorBudget\.TheOutputFeedbackLoopMeetsItsTargets|IdentifyCli\.SyntheticStudy|Identifiability\.ReportedStandardErrorsAreCalibrated|^fuzz\.|PlotFixture\.}" \
    bash scripts/cross_aarch64.sh
  step_done "aarch64 build and tests"
  if [ "${GLIDETRACK_SKIP_LOAD:-0}" != "1" ]; then
    E2E_TARGETS=qemu bash scripts/e2e_under_load.sh
    step_done "aarch64 e2e under load"
  fi
fi
