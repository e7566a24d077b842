// The one way lampa reads a file a user named: scenes and the buffers and images they name, state files,
// PNGs and float images for compare, traces. Regular files only -- a FIFO, a device or a directory is
// refused without blocking on it (docs/reliability.md) -- and the size is checked against a cap before
// anything is allocated.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lampa {

// Which file a path names (device and inode): two paths are the same file, hard link or symlink
// included, exactly when their FileIds are equal. Outputs are checked against the inputs' ids.
struct FileId {
    uint64_t device = 0, inode = 0;
    bool operator==(const FileId&) const = default;
};

// Reads a whole regular file of at most maxBytes into `out`. Returns "" on success, else the reason
// ("not a regular file (a FIFO)", "file is N bytes, over the limit of M bytes", ...), without the path.
std::string tryReadFile(const std::string& path, uint64_t maxBytes, std::vector<unsigned char>& out,
                        FileId* id = nullptr);

// tryReadFile, throwing InputError("<path>: <reason>").
std::vector<unsigned char> readFile(const std::string& path, uint64_t maxBytes, FileId* id = nullptr);

// A regular file opened for reading in pieces (files too large to hold whole, such as traces).
class InputFile {
public:
    // Throws InputError("<path>: <reason>") as readFile does.
    InputFile(const std::string& path, uint64_t maxBytes);
    ~InputFile();
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;

    uint64_t size() const { return size_; }
    FileId id() const { return id_; }
    const std::string& path() const { return path_; }
    // Reads up to n bytes at the current position; returns the count (0 at the end). Throws InputError.
    size_t read(void* dst, size_t n);

private:
    std::string path_;
    int fd_ = -1;
    uint64_t size_ = 0;
    FileId id_;
};

// The FileId of an existing path (symlinks followed), or false when it cannot be stat()ed.
bool fileIdOf(const std::string& path, FileId& id);

// "a FIFO", "a directory", "a character device", ... for messages.
std::string describeFileType(unsigned mode);

}  // namespace lampa
