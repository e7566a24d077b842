// The trace fuzz target's structure-aware mutator (docs/reliability.md, "Fuzzing"). libFuzzer's byte
// mutations of a snappy container almost never get past the chunk check, so this one reads the input as a
// trace (tests/fuzz/trace_model.h), mutates it at the level of calls and typed values, and writes it back:
// mostly valid traces whose calls reach the GL machine (engine/gl_import) with edge values, wrong types,
// reordered and renamed calls, wrong blob lengths. Some mutations work on the uncompressed stream (the
// grammar's refusals) and a few on the container's bytes (the framing).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>

namespace lampa::fuzz {

// libFuzzer's own byte mutator (LLVMFuzzerMutate) or, in tests, any function of the same contract: mutates
// data[0, size) in place within maxSize bytes and returns the new size.
using ByteMutator = std::function<size_t(uint8_t* data, size_t size, size_t maxSize)>;

// LLVMFuzzerCustomMutator's contract: mutates data[0, size) in place into at most maxSize bytes and returns the
// new size; the same seed gives the same mutation. Input that does not read as a trace goes to bytes().
size_t mutateTrace(uint8_t* data, size_t size, size_t maxSize, unsigned seed, const ByteMutator& bytes);

// LLVMFuzzerCustomCrossOver's contract: out gets calls of both traces (a prefix of one, then a run of the
// other's calls); returns its size, 0 when either input does not read as a trace.
size_t crossOverTraces(const uint8_t* a, size_t aSize, const uint8_t* b, size_t bSize, uint8_t* out, size_t maxOut,
                       unsigned seed);

}  // namespace lampa::fuzz
