#include "io/file_access.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "io/error.h"

namespace lampa {
namespace {

// Opens without blocking (O_NONBLOCK: opening a FIFO with no writer would wait forever) and checks the
// type and size before the caller allocates anything. Returns the fd, or -1 with the reason set.
int openRegular(const std::string& path, uint64_t maxBytes, uint64_t& size, FileId* id, std::string& why) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
    if (fd < 0) {
        why = std::string("cannot open: ") + std::strerror(errno);
        return -1;
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        why = std::string("cannot stat: ") + std::strerror(errno);
        ::close(fd);
        return -1;
    }
    if (!S_ISREG(st.st_mode)) {
        why = "not a regular file (" + describeFileType(st.st_mode) + ")";
        ::close(fd);
        return -1;
    }
    if (st.st_size < 0 || uint64_t(st.st_size) > maxBytes) {
        why = "file is " + std::to_string(st.st_size) + " bytes, over the limit of " + std::to_string(maxBytes) +
              " bytes";
        ::close(fd);
        return -1;
    }
    // Back to blocking reads: a regular file never blocks, and O_NONBLOCK has no meaning for it.
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    size = uint64_t(st.st_size);
    if (id) *id = FileId{uint64_t(st.st_dev), uint64_t(st.st_ino)};
    return fd;
}

}  // namespace

std::string describeFileType(unsigned mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    if (S_ISLNK(mode)) return "a symbolic link";
    if (S_ISREG(mode)) return "a regular file";
    return "not a regular file";
}

bool fileIdOf(const std::string& path, FileId& id) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return false;
    id = FileId{uint64_t(st.st_dev), uint64_t(st.st_ino)};
    return true;
}

std::string tryReadFile(const std::string& path, uint64_t maxBytes, std::vector<unsigned char>& out, FileId* id) {
    std::string why;
    uint64_t size = 0;
    const int fd = openRegular(path, maxBytes, size, id, why);
    if (fd < 0) return why;
    out.assign(size_t(size), 0);
    size_t done = 0;
    while (done < out.size()) {
        const ssize_t n = ::read(fd, out.data() + done, out.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            why = n < 0 ? std::string("read failed: ") + std::strerror(errno) : "file shrank while being read";
            break;
        }
        done += size_t(n);
    }
    ::close(fd);
    if (!why.empty()) out.clear();
    return why;
}

std::vector<unsigned char> readFile(const std::string& path, uint64_t maxBytes, FileId* id) {
    std::vector<unsigned char> out;
    const std::string why = tryReadFile(path, maxBytes, out, id);
    if (!why.empty()) throw InputError(path + ": " + why);
    return out;
}

InputFile::InputFile(const std::string& path, uint64_t maxBytes) : path_(path) {
    std::string why;
    fd_ = openRegular(path, maxBytes, size_, &id_, why);
    if (fd_ < 0) throw InputError(path + ": " + why);
}

InputFile::~InputFile() {
    if (fd_ >= 0) ::close(fd_);
}

size_t InputFile::read(void* dst, size_t n) {
    size_t done = 0;
    while (done < n) {
        const ssize_t r = ::read(fd_, static_cast<char*>(dst) + done, n - done);
        if (r < 0 && errno == EINTR) continue;
        if (r < 0) throw InputError(path_ + ": read failed: " + std::strerror(errno));
        if (r == 0) break;
        done += size_t(r);
    }
    return done;
}

}  // namespace lampa
