// Bounded file input and the snappy chunk container (trace_source.h).
#include "trace/trace_source.h"


#include <cerrno>
#include <cstring>

#include <snappy.h>

#include "io/error.h"
#include "io/file_access.h"

namespace lampa::trace {

namespace {

// Reads through io/file_access's InputFile (the one way lampa reads a user's file: regular files only,
// no blocking on a FIFO, size checked at open).
class FileInput final : public RawInput {
public:
    FileInput(const std::string& path, uint64_t maxBytes) : file_(path, maxBytes) {}
    size_t read(uint8_t* out, size_t n) override {
        // Never read past the size at open: a file that grows while being read stays bounded.
        if (n > file_.size() - done_) n = size_t(file_.size() - done_);
        const size_t got = file_.read(out, n);  // short when it shrank while open: treated as the end
        done_ += got;
        return got;
    }
    uint64_t size() const override { return file_.size(); }

private:
    InputFile file_;
    uint64_t done_ = 0;
};

class MemoryInput final : public RawInput {
public:
    explicit MemoryInput(std::span<const uint8_t> bytes) : bytes_(bytes) {}
    size_t read(uint8_t* out, size_t n) override {
        if (n > bytes_.size() - pos_) n = bytes_.size() - pos_;
        if (n) std::memcpy(out, bytes_.data() + pos_, n);
        pos_ += n;
        return n;
    }
    uint64_t size() const override { return bytes_.size(); }

private:
    std::span<const uint8_t> bytes_;
    size_t pos_ = 0;
};

}  // namespace

std::unique_ptr<RawInput> openTraceFile(const std::string& path, uint64_t maxBytes) {
    return std::make_unique<FileInput>(path, maxBytes);
}

std::unique_ptr<RawInput> memoryInput(std::span<const uint8_t> bytes) { return std::make_unique<MemoryInput>(bytes); }

SnappyStream::SnappyStream(std::unique_ptr<RawInput> input, std::string name, uint64_t maxChunkBytes)
    : input_(std::move(input)), name_(std::move(name)), maxChunkBytes_(maxChunkBytes) {
    // FORMAT "Snappy": file = header chunk*; header = 'a' 't'. Older apitrace wrote gzip (1f 8b).
    uint8_t magic[2] = {0, 0};
    const size_t n = readRaw(magic, 2);
    if (n == 2 && magic[0] == 0x1f && magic[1] == 0x8b)
        throw InputError(name_ + ": a gzip-compressed trace (older apitrace); convert it with `apitrace repack`");
    if (n != 2 || magic[0] != 'a' || magic[1] != 't')
        throw InputError(name_ + ": not an apitrace trace (no snappy header 'at' at offset 0)");
}

size_t SnappyStream::readRaw(uint8_t* out, size_t n) {
    const size_t got = input_->read(out, n);
    fileOffset_ += got;
    return got;
}

void SnappyStream::fail(const std::string& what) const {
    throw InputError(name_ + ": " + what + " (uncompressed offset " + std::to_string(consumedBefore_ + pos_) +
                     ", chunk at file offset " + std::to_string(chunkOffset_) + ")");
}

bool SnappyStream::nextChunk() {
    consumedBefore_ += chunk_.size();
    chunk_.clear();
    pos_ = 0;
    chunkOffset_ = fileOffset_;
    // chunk = compressed_length compressed_data; compressed_length = uint32, little endian.
    uint8_t len[4];
    const size_t n = readRaw(len, 4);
    if (n == 0) return false;
    if (n < 4) fail("truncated chunk length (" + std::to_string(n) + " of 4 bytes)");
    const uint64_t clen = uint64_t(len[0]) | uint64_t(len[1]) << 8 | uint64_t(len[2]) << 16 | uint64_t(len[3]) << 24;
    // Checked before allocating: a snappy block of at most maxChunkBytes compresses to at most this.
    const uint64_t maxCompressed = snappy::MaxCompressedLength(size_t(maxChunkBytes_));
    if (clen == 0) fail("empty chunk (compressed length 0)");
    if (clen > maxCompressed)
        fail("chunk claims " + std::to_string(clen) + " compressed bytes, over the limit of " +
             std::to_string(maxCompressed));
    if (clen > input_->size() - fileOffset_)
        fail("truncated chunk: claims " + std::to_string(clen) + " bytes, " +
             std::to_string(input_->size() - fileOffset_) + " left in the file");
    compressed_.resize(size_t(clen));
    if (readRaw(reinterpret_cast<uint8_t*>(compressed_.data()), size_t(clen)) != clen)
        fail("truncated chunk data");
    size_t ulen = 0;
    if (!snappy::GetUncompressedLength(compressed_.data(), compressed_.size(), &ulen))
        fail("corrupt snappy chunk (bad uncompressed length)");
    if (ulen > maxChunkBytes_)
        fail("chunk claims " + std::to_string(ulen) + " uncompressed bytes, over the limit of " +
             std::to_string(maxChunkBytes_));
    if (ulen == 0) fail("empty chunk (uncompressed length 0)");
    chunk_.resize(ulen);
    if (!snappy::RawUncompress(compressed_.data(), compressed_.size(), reinterpret_cast<char*>(chunk_.data())))
        fail("corrupt snappy chunk");
    ++chunks_;
    return true;
}

int SnappyStream::refillAndGet() {
    if (ended_) return -1;
    if (!nextChunk()) {
        ended_ = true;
        return -1;
    }
    return chunk_[pos_++];
}

bool SnappyStream::read(uint8_t* out, size_t n) {
    while (n > 0) {
        if (pos_ == chunk_.size() && (ended_ || !nextChunk())) {
            ended_ = true;
            return false;
        }
        const size_t take = std::min(n, chunk_.size() - pos_);
        std::memcpy(out, chunk_.data() + pos_, take);
        pos_ += take;
        out += take;
        n -= take;
    }
    return true;
}

}  // namespace lampa::trace
