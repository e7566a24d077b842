// libFuzzer's mutation hooks for the trace target only (tests/fuzz/CMakeLists.txt links this file into
// fuzz_trace alone): the structure-aware mutator of trace_mutator.h, falling back to libFuzzer's own byte
// mutator (LLVMFuzzerMutate) where the input does not read as a trace.
#include <cstddef>
#include <cstdint>

#include "fuzz/trace_mutator.h"

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t maxSize);

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t maxSize, unsigned int seed) {
    return lampa::fuzz::mutateTrace(data, size, maxSize, seed, LLVMFuzzerMutate);
}

extern "C" size_t LLVMFuzzerCustomCrossOver(const uint8_t* a, size_t aSize, const uint8_t* b, size_t bSize,
                                            uint8_t* out, size_t maxOut, unsigned int seed) {
    return lampa::fuzz::crossOverTraces(a, aSize, b, bSize, out, maxOut, seed);
}
