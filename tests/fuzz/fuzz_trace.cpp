// libFuzzer target for the trace reader: any byte string is read as a trace file from memory; the only
// acceptable outcomes are a clean read or lampa::InputError. Built by tests/fuzz/CMakeLists.txt when the
// compiler is clang with -fsanitize=fuzzer:
//   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang -DLAMPA_FUZZ=ON
//   ninja -C build-fuzz fuzz_trace && build-fuzz/tests/fuzz/fuzz_trace -max_total_time=60 CORPUS_DIR
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/error.h"
#include "trace/trace_frames.h"
#include "trace/trace_print.h"
#include "trace/trace_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // Limits small enough that a fuzzing run never hits its own memory cap.
    lampa::trace::ReadLimits limits;
    limits.maxChunkBytes = 4 << 20;
    limits.maxBlobBytes = 16 << 20;
    limits.maxCallBytes = 64 << 20;
    limits.maxPendingBytes = 64 << 20;
    limits.maxSignatureBytes = 16 << 20;
    try {
        auto reader = lampa::trace::TraceReader::fromMemory(std::span<const uint8_t>(data, size), "fuzz", limits);
        while (auto call = reader.next()) {
            // Touch what a consumer touches: the name, every value's text, frame ends.
            (void)lampa::trace::endsFrame(call->name());
            (void)lampa::trace::formatCall(*call);
        }
    } catch (const lampa::InputError&) {
    }
    return 0;
}
