// Bounded file input and the snappy chunk container (trace_source.h).
#include "trace/trace_source.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <snappy.h>

#include "core/error.h"

namespace lampa::trace {

namespace {

class FileInput final : public RawInput {
public:
    FileInput(int fd, uint64_t size, std::string path) : fd_(fd), size_(size), path_(std::move(path)) {}
    ~FileInput() override { ::close(fd_); }
    size_t read(uint8_t* out, size_t n) override {
        // Never read past the size fstat() gave at open: a file that grows while being read stays bounded.
        if (n > size_ - done_) n = size_t(size_ - done_);
        size_t got = 0;
        while (got < n) {
            const ssize_t r = ::read(fd_, out + got, n - got);
            if (r < 0 && errno == EINTR) continue;
            if (r < 0) throw InputError(path_ + ": read failed: " + std::strerror(errno));
            if (r == 0) break;  // shrank while open: treated as the end
            got += size_t(r);
        }
        done_ += got;
        return got;
    }
    uint64_t size() const override { return size_; }

private:
    int fd_;
    uint64_t size_, done_ = 0;
    std::string path_;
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
    // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer. It is refused below anyway.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) throw InputError(path + ": cannot open: " + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        const int e = errno;
        ::close(fd);
        throw InputError(path + ": cannot stat: " + std::strerror(e));
    }
    if (!S_ISREG(st.st_mode)) {
        ::close(fd);
        throw InputError(path + ": not a regular file" + (S_ISDIR(st.st_mode) ? " (a directory)" : ""));
    }
    if (uint64_t(st.st_size) > maxBytes) {
        ::close(fd);
        throw InputError(path + ": " + std::to_string(st.st_size) + " bytes exceeds the limit of " +
                         std::to_string(maxBytes) + " bytes for a trace");
    }
    const int fl = ::fcntl(fd, F_GETFL);
    if (fl >= 0) ::fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
    return std::make_unique<FileInput>(fd, uint64_t(st.st_size), path);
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

void SnappyStream::read(uint8_t* out, size_t n, const char* what) {
    while (n > 0) {
        if (pos_ == chunk_.size() && (ended_ || !nextChunk())) {
            ended_ = true;
            fail(std::string("truncated ") + what);
        }
        const size_t take = std::min(n, chunk_.size() - pos_);
        std::memcpy(out, chunk_.data() + pos_, take);
        pos_ += take;
        out += take;
        n -= take;
    }
}

}  // namespace lampa::trace
