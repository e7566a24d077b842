# Sourced by tools/check_sanitize.sh and tools/fuzz.sh, from the repository root, after tools/ccache_env.sh: the one
# sanitized configuration both use, so that the fuzzers and the sanitized suite share one build tree (build-fuzz).
# clang, RelWithDebInfo, AddressSanitizer + UndefinedBehaviorSanitizer in everything and libFuzzer's coverage
# (-fsanitize=fuzzer-no-link; top CMakeLists.txt, LAMPA_FUZZ).
#   sanitized_configure DIR
sanitized_configure() {
  cmake -S . -B "$1" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ -DLAMPA_FUZZ=ON "${lampa_launcher[@]}" >/dev/null
}
