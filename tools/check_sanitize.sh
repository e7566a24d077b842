#!/bin/sh
# Runs the loader and corpus tests under AddressSanitizer + UndefinedBehaviorSanitizer (docs/loader.md).
# Usage: tools/check_sanitize.sh [build-dir]   (default: build-asan; -j from $JOBS, default 2)
set -eu
cd "$(dirname "$0")/.."
dir=${1:-build-asan}
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DLAMPA_SANITIZE=ON
ninja -C "$dir" -j "${JOBS:-2}" lampa_tests
# Leaks count as failures; any UBSan report stops the run with a non-zero status.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  "$dir/lampa_tests" --gtest_filter='Loader*:Corpus*'
