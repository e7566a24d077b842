// Reads an apitrace binary trace (apitrace docs/FORMAT.markdown, versions 0..6) call by call.
//
//   auto reader = lampa::trace::TraceReader::openFile("gears.trace");
//   while (auto call = reader.next()) { ... call->name(), call->args[1].asEnum() ... }
//
// Calls come out when their leave event is read, as apitrace's parser returns them (one thread: call order);
// at the end of the file, calls entered but never left come out in call-number order with
// call_flag::kIncomplete; a file cut at a chunk boundary inside an event (a program killed before apitrace's
// last flush) ends there, with truncatedTail() saying so. Anything malformed — bad tags, truncation inside a
// chunk, lengths or counts over ReadLimits, an unknown signature id — throws InputError naming the file, the call (number and function,
// when inside one) and the uncompressed offset; memory stays bounded by ReadLimits.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "trace/trace_source.h"
#include "trace/trace_value.h"

namespace lampa::trace {

// The newest trace version apitrace writes (trace_format.hpp TRACE_VERSION) and lampa reads.
inline constexpr uint64_t kMaxTraceVersion = 6;

struct ReadLimits {
    uint64_t maxFileBytes = uint64_t(64) << 30;     // the compressed file
    uint64_t maxChunkBytes = uint64_t(64) << 20;    // one uncompressed chunk (apitrace writes 1 MiB)
    uint64_t maxStringBytes = uint64_t(16) << 20;   // one string, wstring (characters), name
    uint64_t maxBlobBytes = uint64_t(512) << 20;    // one blob (a 8192^2 RGBA texture is 256 MiB)
    uint64_t maxArrayLength = uint64_t(16) << 20;   // elements of one array
    uint64_t maxCallBytes = uint64_t(1) << 30;      // everything one call holds (values cost >= sizeof(Value))
    uint64_t maxPendingBytes = uint64_t(1) << 30;   // all calls entered and not yet left, together
    uint64_t maxPendingCalls = 4096;                // calls entered and not yet left (one per thread, normally)
    uint32_t maxDepth = 32;                         // nesting of arrays, structs, reprs
    uint64_t maxSignatures = 1u << 20;              // of each kind (functions, enums, bitmasks, structs, frames)
    uint64_t maxSignatureBytes = uint64_t(64) << 20;  // all signatures' names together
    uint64_t maxMembers = 4096;                     // args of a function, members of a struct, backtrace frames
    uint64_t maxEnumValues = 1u << 16;              // name/value pairs of one enum or bitmask signature
    uint64_t maxProperties = 4096;                  // header properties (version 6)
};

class TraceReader {
public:
    // A trace file, streamed chunk by chunk (regular files only; see openTraceFile).
    static TraceReader openFile(const std::string& path, const ReadLimits& limits = {});
    // A trace in memory (for fuzzing and tests); `bytes` must outlive the reader. `name` starts messages.
    static TraceReader fromMemory(std::span<const uint8_t> bytes, std::string name = "<memory>",
                                  const ReadLimits& limits = {});

    TraceReader(TraceReader&&) noexcept;
    TraceReader& operator=(TraceReader&&) noexcept;
    ~TraceReader();

    uint64_t version() const { return version_; }                  // FORMAT "version_no"
    uint64_t semanticVersion() const { return semanticVersion_; }  // version 6 header; = version before
    // Header properties (version 6): e.g. process.name. In file order.
    const std::vector<std::pair<std::string, std::string>>& properties() const { return properties_; }
    const std::string& name() const { return stream_->name(); }

    // The next complete (or, at the end, incomplete) call; nullopt when the trace is exhausted.
    std::optional<Call> next();

    // Set when the file ended at a chunk boundary inside an event (a program stopped before apitrace's last
    // flush): the message names the event's offset. Calls before it were read whole; the rest are dropped.
    const std::optional<std::string>& truncatedTail() const { return truncatedTail_; }

    uint64_t callsEntered() const { return nextCallNo_; }
    StreamPosition position() const { return stream_->position(); }
    uint64_t chunkCount() const { return stream_->chunkCount(); }
    uint64_t compressedSize() const { return stream_->compressedSize(); }

private:
    TraceReader(std::unique_ptr<RawInput> input, std::string name, const ReadLimits& limits);
    struct Parse;  // the grammar, trace_reader.cpp

    std::unique_ptr<SnappyStream> stream_;
    ReadLimits limits_;
    uint64_t version_ = 0, semanticVersion_ = 0;
    std::vector<std::pair<std::string, std::string>> properties_;
    uint64_t nextCallNo_ = 0;
    std::map<uint64_t, Call> pending_;  // entered, not yet left, by call number
    uint64_t pendingBytes_ = 0;
    bool atEnd_ = false;
    std::optional<std::string> truncatedTail_;
    // Signature caches by id (FORMAT: first occurrence in full, follow-on occurrences by id).
    std::unordered_map<uint64_t, std::shared_ptr<const FunctionSig>> functions_;
    std::unordered_map<uint64_t, std::shared_ptr<const EnumSig>> enums_;
    std::unordered_map<uint64_t, std::shared_ptr<const BitmaskSig>> bitmasks_;
    std::unordered_map<uint64_t, std::shared_ptr<const StructSig>> structs_;
    std::unordered_map<uint64_t, std::shared_ptr<const StackFrame>> frames_;
    uint64_t signatureBytes_ = 0;
};

}  // namespace lampa::trace
