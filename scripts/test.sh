#!/usr/bin/env bash
# Installs dependencies, builds, and runs every test: the native suite (with the bounded-time
# protocol fuzzer), then the aarch64 cross build with its tests under qemu-user
# (scripts/cross_aarch64.sh). Under emulation the study-level integration tests, which the
# native run has just passed and which take minutes under qemu, are left out; every unit
# test and the runtime-against-simulator tests run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure --parallel "$(nproc)"
if [ "${GLIDETRACK_SKIP_AARCH64:-0}" != "1" ]; then
  CROSS_TEST_EXCLUDE="${CROSS_TEST_EXCLUDE:-PaperStudy|ExperimentStudy\.ProposedHasTheLowest|IdentifyCli\.SyntheticStudy|Identifiability\.ReportedStandardErrorsAreCalibrated|MalformedLines\.HundredThousand|^fuzz\.}" \
    bash scripts/cross_aarch64.sh
fi
