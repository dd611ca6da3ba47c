#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds a fuzzer with clang (libFuzzer + ASan + UBSan) and runs it for a bounded time on its
# seed corpus. Exit 0 if no crash, leak or undefined behaviour was found; 77 (CTest: skipped)
# if clang or libFuzzer is not installed.
#   bash fuzz/run_fuzz.sh [BUILD_DIR] [SECONDS] [TARGET] [SEEDS_DIR]
# TARGET is fuzz_text_protocol (default, seeds fuzz/seeds) or fuzz_config_readers (seeds
# fuzz/seeds_config), built here in BUILD_DIR, or the path of a fuzzer already built (the
# sanitized build's), which runs as it is with its corpus in BUILD_DIR. Each target needs its
# own BUILD_DIR when two run at once.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../build-fuzz}"
seconds="${2:-60}"
target="${3:-fuzz_text_protocol}"
seeds="${4:-$here/seeds}"
if [[ "$target" == */* ]]; then
  fuzzer="$target"
  [ -x "$fuzzer" ] || { echo "run_fuzz: $fuzzer is not an executable"; exit 1; }
else
  clangxx="$(command -v clang++ || command -v clang++-14 || true)"
  if [ -z "$clangxx" ]; then
    echo "run_fuzz: clang++ not found (apt-get install clang libclang-rt-14-dev)"; exit 77
  fi
  probe="$(mktemp -d)"
  trap 'rm -rf "$probe"' EXIT
  printf 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long){return 0;}\n' >"$probe/p.cpp"
  if ! "$clangxx" -fsanitize=fuzzer,address,undefined "$probe/p.cpp" -o "$probe/p" 2>"$probe/err"; then
    echo "run_fuzz: clang cannot link libFuzzer (apt-get install libclang-rt-14-dev):"; cat "$probe/err"; exit 77
  fi
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER="$clangxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build "$build" --target "$target" >/dev/null
  fuzzer="$build/$target"
fi
corpus="$build/corpus"
mkdir -p "$corpus"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:symbolize=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
"$fuzzer" -max_total_time="$seconds" -max_len=8192 -print_final_stats=1 \
  -artifact_prefix="$build/" "$corpus" "$seeds"
echo "run_fuzz: $(basename "$target") found no crash in $seconds s"
