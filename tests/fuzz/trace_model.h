// A trace as the structure-aware mutator sees it (tests/fuzz/trace_mutator.h): the header and the calls, read
// by lampa's own reader (engine/trace) and written back in apitrace's binary format (apitrace
// docs/FORMAT.markdown; docs/trace-format.md). Test code only: lampa itself never writes traces.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "trace/trace_reader.h"

namespace lampa::fuzz {

struct TraceModel {
    uint64_t semanticVersion = 6;  // written as version 6 with this semantic version (at most 6)
    std::vector<std::pair<std::string, std::string>> properties;
    std::vector<trace::Call> calls;  // in the order they are written; numbered again from 0 on writing
};

// The limits the trace fuzz target reads with (tests/fuzz/fuzz_targets.cpp), small enough that one execution
// never nears libFuzzer's memory cap; the mutator parses with the same ones.
trace::ReadLimits fuzzReadLimits();

// Every call that reads cleanly, up to the first malformed byte (a partial trace is still something to
// mutate); nullopt when not even the container and the header read.
std::optional<TraceModel> parseTrace(std::span<const uint8_t> bytes);

// Each enum signature cut to the name/value pairs its calls' values use (the first name of each). apitrace
// writes every GLenum name (~100 KB of the stream) at the first enum argument: a trace written after this
// reads about three times faster and makes the same calls (only the names of values mutated to another
// enum are lost, which only messages print).
void cutEnumSignatures(TraceModel& model);

// The model as a trace file: 'a' 't', then snappy chunks of at most chunkBytes uncompressed bytes. Each call is
// an enter event (thread, signature in full at its first use and by id after, args, the fake flag) followed by
// its leave event (return value), except calls flagged kIncomplete, which get no leave. Signatures get new ids
// (one per distinct signature object), backtraces are not written.
std::string writeTrace(const TraceModel& model, size_t chunkBytes = size_t(1) << 20);

// The uncompressed stream of a container, chunk by chunk, as far as it decompresses; nullopt when the magic
// or the first chunk does not. And the inverse: raw stream -> container.
std::optional<std::string> uncompressedStream(std::span<const uint8_t> bytes);
std::string snappyContainer(const std::string& raw, size_t chunkBytes = size_t(1) << 20);

}  // namespace lampa::fuzz
