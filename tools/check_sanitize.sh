#!/usr/bin/env bash
# Builds lampa and its tests with AddressSanitizer + UndefinedBehaviorSanitizer and runs the WHOLE ctest
# suite with them (docs/reliability.md): every in-process test, and every `lampa` the tests start (itself
# sanitized). Any ASan error or UBSan report fails the run.
# Usage: tools/check_sanitize.sh [build-dir]   (default: build-asan; -j from $JOBS, default 2)
# Leak checking is off: lavapipe's and llvmpipe's JIT-compiled code allocates from unsymbolised memory that
# LeakSanitizer reports at exit and no suppression can name. LAMPA_SANITIZED=1 tells the one test whose
# measure ASan changes (the viewer's RSS soak: ASan's quarantine holds freed memory) to skip.
set -eu
cd "$(dirname "$0")/.."
dir=${1:-build-asan}
echo "check_sanitize: building with ASan + UBSan in $dir/"
# Debug at -O0 -g1: the quickest sanitized build to compile (the tests spend their time in lavapipe).
source tools/ccache_env.sh
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O0 -g1" -DCMAKE_C_FLAGS_DEBUG="-O0 -g1" \
  -DLAMPA_SANITIZE=ON "${lampa_launcher[@]}" >/dev/null
ninja -C "$dir" -j "${JOBS:-2}" >/dev/null
echo "check_sanitize: running every test with the sanitizers"
ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:detect_odr_violation=0 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 LAMPA_SANITIZED=1 \
  ctest --test-dir "$dir" --output-on-failure -j "${JOBS:-2}" --repeat after-timeout:2
echo "check_sanitize: all sanitized runs passed"
