#!/usr/bin/env bash
# Builds lampa and its tests with AddressSanitizer + UndefinedBehaviorSanitizer and runs the WHOLE ctest
# suite with them (docs/reliability.md): every in-process test, and every `lampa` the tests start (itself
# sanitized). Any ASan error or UBSan report fails the run.
# Usage: tools/check_sanitize.sh [build-dir]   (default: build-fuzz; -j from $JOBS, default 2)
# The build is tools/fuzz.sh's (tools/sanitized_build.sh: clang RelWithDebInfo with the sanitizers and libFuzzer's
# coverage), built whole here, so that the fuzzers then build nothing more: one sanitized build for both (stop 38:
# its suite 512 s, where a separate gcc -O0 ASan build's took 812 s).
# Leak checking is off: lavapipe's and llvmpipe's JIT-compiled code allocates from unsymbolised memory that
# LeakSanitizer reports at exit and no suppression can name. LAMPA_SANITIZED=1 tells the one test whose
# measure ASan changes (the viewer's RSS soak: ASan's quarantine holds freed memory) to skip.
set -eu
cd "$(dirname "$0")/.."
dir=${1:-build-fuzz}
if ! command -v clang++ >/dev/null; then
  echo "check_sanitize: clang++ not found (tools/setup.sh installs clang and libclang-rt-14-dev)" >&2
  exit 2
fi
echo "check_sanitize: building with clang, ASan + UBSan in $dir/"
source tools/ccache_env.sh
source tools/sanitized_build.sh
sanitized_configure "$dir"
ninja -C "$dir" -j "${JOBS:-2}" >/dev/null
echo "check_sanitize: running every test with the sanitizers"
ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:detect_odr_violation=0 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 LAMPA_SANITIZED=1 \
  ctest --test-dir "$dir" --output-on-failure -j "${JOBS:-2}" --repeat after-timeout:2
echo "check_sanitize: all sanitized runs passed"
