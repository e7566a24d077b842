#!/bin/sh
# Builds lampa and its tests with AddressSanitizer + UndefinedBehaviorSanitizer and runs the input-safety
# tests: the loader and corpus tests in-process, and `lampa render` (itself sanitized) over every file of
# ../shared/corpus/invalid, the probes and the CLI tests (docs/loader.md).
# Usage: tools/check_sanitize.sh [build-dir]   (default: build-asan; -j from $JOBS, default 2)
# Leak checking is on for the in-process loader tests. It is off for runs that start the Vulkan and GL
# drivers: lavapipe's and llvmpipe's JIT-compiled code allocates from unsymbolised memory that LeakSanitizer
# reports at exit and no suppression can name. Any ASan error or UBSan report fails either run.
set -eu
cd "$(dirname "$0")/.."
dir=${1:-build-asan}
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DLAMPA_SANITIZE=ON
ninja -C "$dir" -j "${JOBS:-2}" lampa lampa_tests
export VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.$(uname -m).json GALLIUM_DRIVER=llvmpipe
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 \
  "$dir/tests/lampa_tests" --gtest_filter='Loader*:CorpusLoader*:CorpusValid*:CorpusInvalid*'
ASAN_OPTIONS=detect_leaks=0:abort_on_error=0 \
  "$dir/tests/lampa_tests" --gtest_filter='CorpusCli*:RenderCli*:Probes*:Corpus/CorpusAgreement*'
echo "check_sanitize: all sanitized runs passed"
