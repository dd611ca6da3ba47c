#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs dependencies, builds, and runs every test:
#   1. the native suite (with the bounded-time protocol fuzzer);
#   2. the stepped-clock end-to-end robot tests 5 times under load: two CPU-bound processes
#      pinned to the same core (scripts/e2e_under_load.sh);
#   3. the native suite again under AddressSanitizer and UndefinedBehaviorSanitizer
#      (scripts/sanitize.sh);
#   4. the aarch64 cross build with its tests under qemu-user (scripts/cross_aarch64.sh), and
#      the end-to-end robot tests 5 times under load there too.
# Under the sanitizers and under emulation the study-level integration tests, which the native
# run has just passed and which take minutes there, are left out: they run the code of the unit
# tests on whole studies. Under emulation so is the run of every documented plot example
# (Python draws those figures, whatever the architecture of the CLI). Every unit test and the
# runtime-against-simulator tests run; `bash scripts/sanitize.sh` alone runs the whole suite
# sanitized. GLIDETRACK_SKIP_LOAD=1, GLIDETRACK_SKIP_SANITIZE=1 and GLIDETRACK_SKIP_AARCH64=1
# leave out steps 2, 3 and 4.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure --parallel "$(nproc)"
if [ "${GLIDETRACK_SKIP_LOAD:-0}" != "1" ]; then
  E2E_TARGETS=native bash scripts/e2e_under_load.sh
fi
if [ "${GLIDETRACK_SKIP_SANITIZE:-0}" != "1" ]; then
  SANITIZE_TEST_EXCLUDE="${SANITIZE_TEST_EXCLUDE:-PaperStudy|ExperimentStudy\.ProposedHasTheLowest|IdentifyCli\.SyntheticStudy|Identifiability\.ReportedStandardErrorsAreCalibrated}" \
    bash scripts/sanitize.sh
fi
if [ "${GLIDETRACK_SKIP_AARCH64:-0}" != "1" ]; then
  CROSS_TEST_EXCLUDE="${CROSS_TEST_EXCLUDE:-PaperStudy|ExperimentStudy\.BacksteppingBeatsPid|ErrorBudget\.TheOutputFeedbackLoopMeetsItsTargets|IdentifyCli\.SyntheticStudy|Identifiability\.ReportedStandardErrorsAreCalibrated|^fuzz\.|PlotFixture\.EveryExampleOfTheDocs}" \
    bash scripts/cross_aarch64.sh
  if [ "${GLIDETRACK_SKIP_LOAD:-0}" != "1" ]; then
    E2E_TARGETS=qemu bash scripts/e2e_under_load.sh
  fi
fi
