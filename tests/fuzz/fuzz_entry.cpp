// libFuzzer's entry point for one target of fuzz_targets.h, chosen at build time (LAMPA_FUZZ_TARGET).
// Built only with clang and -DLAMPA_FUZZ=ON (tests/fuzz/CMakeLists.txt); run by tools/fuzz.sh.
#include <cstdio>
#include <cstdlib>

#include "fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const lampa::fuzz::Target* target = [] {
        const lampa::fuzz::Target* t = lampa::fuzz::findTarget(LAMPA_FUZZ_TARGET);
        if (!t) {
            std::fprintf(stderr, "no fuzz target %s\n", LAMPA_FUZZ_TARGET);
            std::abort();
        }
        return t;
    }();
    target->run(data, size);
    return 0;
}
