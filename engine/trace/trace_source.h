// The byte layer of an apitrace trace: the container ('a' 't' then snappy chunks, FORMAT "Compression") read
// chunk by chunk from a bounded file or from memory, giving the uncompressed stream one byte at a time.
// Only one compressed and one uncompressed chunk are held at once; both lengths are checked before allocation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace lampa::trace {

// Where the uncompressed stream stands, for messages.
struct StreamPosition {
    uint64_t offset = 0;       // bytes of the uncompressed stream consumed so far
    uint64_t chunkOffset = 0;  // file offset of the current chunk's length field
};

// Raw (compressed) bytes: a regular file read with read(2), never past the size it had when opened, or a
// memory buffer the caller keeps alive.
class RawInput {
public:
    virtual ~RawInput() = default;
    // Reads up to n bytes; returns how many (0 at the end).
    virtual size_t read(uint8_t* out, size_t n) = 0;
    virtual uint64_t size() const = 0;
};

// Opens `path` for a bounded read: refuses anything but a regular file (directories, FIFOs, devices; a FIFO is
// opened non-blocking, so it cannot hang) and files larger than maxBytes. Throws InputError naming the path.
std::unique_ptr<RawInput> openTraceFile(const std::string& path, uint64_t maxBytes);
std::unique_ptr<RawInput> memoryInput(std::span<const uint8_t> bytes);

class SnappyStream {
public:
    // Reads and checks the 2-byte magic. `name` starts every message. maxChunkBytes caps one chunk's
    // uncompressed length (apitrace writes 1 MiB chunks).
    SnappyStream(std::unique_ptr<RawInput> input, std::string name, uint64_t maxChunkBytes);

    // Next uncompressed byte, or -1 at the end of the last chunk. A broken chunk throws InputError.
    int get() {
        if (pos_ < chunk_.size()) return chunk_[pos_++];
        return refillAndGet();
    }
    // Exactly n bytes into out and true, or false at the end of the stream (what was there is consumed).
    bool read(uint8_t* out, size_t n);

    StreamPosition position() const { return {consumedBefore_ + pos_, chunkOffset_}; }
    const std::string& name() const { return name_; }
    uint64_t chunkCount() const { return chunks_; }
    uint64_t compressedSize() const { return input_->size(); }
    [[noreturn]] void fail(const std::string& what) const;
    // True once a read ran past the last whole chunk: the file ended at a chunk boundary. apitrace writes whole
    // chunks, so this is how a trace of a program stopped before its final flush ends (inside an event).
    bool endedAtChunkBoundary() const { return ended_ && pos_ == chunk_.size(); }

private:
    int refillAndGet();
    bool nextChunk();  // false at a clean end of file (no bytes left where a chunk length would start)
    size_t readRaw(uint8_t* out, size_t n);

    std::unique_ptr<RawInput> input_;
    std::string name_;
    uint64_t maxChunkBytes_;
    uint64_t fileOffset_ = 0;      // raw bytes consumed
    uint64_t chunkOffset_ = 0;     // file offset of the current chunk
    uint64_t consumedBefore_ = 0;  // uncompressed bytes of the chunks before the current one
    uint64_t chunks_ = 0;
    bool ended_ = false;
    std::vector<char> compressed_;
    std::vector<uint8_t> chunk_;
    size_t pos_ = 0;
};

}  // namespace lampa::trace
