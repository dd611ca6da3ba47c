#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds glidetrack with GLIDETRACK_SANITIZE=ON (AddressSanitizer with LeakSanitizer,
# UndefinedBehaviorSanitizer and float-cast-overflow) in ./build-sanitize, with clang when it is
# installed (scripts/setup.sh installs it) and the default compiler otherwise, then runs the
# native test suite under it. Any sanitizer report ends the process under test with exit code
# 70, which no glidetrack command uses, so the test fails, also where it expects a command to
# exit 1. With clang and libFuzzer the build also makes the two fuzzers on its instrumented
# library (fuzz/CMakeLists.txt), and the fuzz tests run them for GLIDETRACK_FUZZ_SECONDS
# (default 30) each. Left out here: the install and package tests (install.*, package.*),
# which build a consumer project with the plain compiler or check the Debian packages: what an
# instrumented build installs is not what ships. The examples are not built. The build is -O2 with line
# tables only: enough for the reports' stack traces, and a fifth less compile time than full
# debug information.
#
#   bash scripts/sanitize.sh                  # configure, build, test
#   SANITIZE_TEST_FILTER='robot\.' bash scripts/sanitize.sh   # a ctest -R filter
#   SANITIZE_TEST_EXCLUDE='PaperStudy' bash scripts/sanitize.sh  # more tests to leave out (-E)
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
build="${SANITIZE_BUILD_DIR:-build-sanitize}"
compiler_args=()
if command -v clang++ >/dev/null 2>&1; then
  compiler_args=(-DCMAKE_CXX_COMPILER=clang++)
fi
cmake -S . -B "$build" -G Ninja "${compiler_args[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -DNDEBUG" -DGLIDETRACK_SANITIZE=ON \
  -DGLIDETRACK_BUILD_BENCHMARKS=OFF -DGLIDETRACK_BUILD_EXAMPLES=OFF -DGLIDETRACK_BUILD_PYTHON=OFF \
  -DGLIDETRACK_WERROR=ON -DGLIDETRACK_FUZZ_SECONDS="${GLIDETRACK_FUZZ_SECONDS:-30}" >/dev/null
cmake --build "$build" --parallel "$(nproc)"
built=$(date +%s)
echo "sanitize: built after $(( built - start )) s"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:exitcode=70:strict_string_checks=1:detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:exitcode=70}"
# The instrumented code runs 15 to 30 times slower; the wall-clock hang guards of the robot
# tests are scaled as for emulation.
export GLIDETRACK_TEST_TIME_SCALE="${GLIDETRACK_TEST_TIME_SCALE:-2}"
ctest_args=(--test-dir "$build" --output-on-failure --parallel "$(nproc)"
  -E "^(install|package)\\.${SANITIZE_TEST_EXCLUDE:+|$SANITIZE_TEST_EXCLUDE}")
if [ -n "${SANITIZE_TEST_FILTER:-}" ]; then
  ctest_args+=(-R "$SANITIZE_TEST_FILTER")
fi
ctest "${ctest_args[@]}"
echo "sanitize: tests passed after $(( $(date +%s) - built )) s (total $(( $(date +%s) - start )) s)"
