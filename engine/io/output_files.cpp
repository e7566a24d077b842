#include "io/output_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>

#include "io/error.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;

std::string realPath(const std::string& path) {
    std::unique_ptr<char, decltype(&std::free)> r(::realpath(path.c_str(), nullptr), &std::free);
    return r ? std::string(r.get()) : std::string();
}

std::string folderOf(const std::string& path) {
    const std::string dir = fs::path(path).parent_path().string();
    return dir.empty() ? "." : dir;
}

// A new file beside `target`, created exclusively (never an existing file, never through a planted
// symlink), with the permissions a new file gets (0666 less the umask).
std::string createTemporary(const std::string& target, int& fd) {
    const fs::path p(target);
    std::random_device rd;
    for (int attempt = 0; attempt < 64; ++attempt) {
        std::string name(1, '.');  // hidden, beside the target, in the same file system (rename is atomic)
        name += p.filename().string();
        name += ".lampa-" + std::to_string(::getpid()) + "-" + std::to_string(rd() & 0xffffff) + ".tmp";
        const std::string tmp = (p.parent_path() / name).string();
        fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
        if (fd >= 0) return tmp;
        if (errno != EEXIST) break;
    }
    return {};
}

// "the views file v.json", "-o out.png", or just the path when there is no role.
std::string named(const std::string& role, const std::string& path) {
    if (role.empty()) return path;
    if (path.empty()) return role;
    return role + " " + path;
}

}  // namespace

OutputFiles::~OutputFiles() {
    if (!committed_) discard();
}

void OutputFiles::discard() {
    for (Entry& e : entries_)
        if (!e.temp.empty()) {
            ::unlink(e.temp.c_str());
            e.temp.clear();
        }
}

void OutputFiles::addInput(const std::string& path, const std::string& role) {
    FileId id;
    if (fileIdOf(path, id)) addInput(id, Input{path, role});
}

void OutputFiles::addInputs(const std::vector<FileId>& ids, const std::string& role) {
    for (const FileId& id : ids) addInput(id, Input{"", role});
}

// An input met after the outputs were declared is checked against them at once (declare() checks the
// other way round), so the order in which a command names its files does not matter.
void OutputFiles::addInput(const FileId& id, Input in) {
    const IdKey key{id.device, id.inode};
    if (const auto out = byId_.find(key); out != byId_.end()) {
        const Entry& e = entries_[out->second];
        throw OutputClash(named(e.role, e.path) + ": is also an input of this command, " + named(in.role, in.path) +
                          " (the same file); refusing to overwrite it");
    }
    inputs_.try_emplace(key, std::move(in));
}

// The output rules (header comment): the path itself or what its symlink names must be a regular file or
// missing, in a folder (declare made it when it was missing), and no input.
void OutputFiles::check(const Entry& e) const {
    struct stat st {};
    if (::stat(e.target.c_str(), &st) != 0) {
        if (errno != ENOENT) throw OutputError(e.path + ": cannot stat: " + std::strerror(errno));
        const std::string dir = folderOf(e.target);
        struct stat ds {};
        if (::stat(dir.c_str(), &ds) != 0 || !S_ISDIR(ds.st_mode))
            throw OutputError(e.path + ": directory " + dir + " does not exist");
        return;
    }
    if (!S_ISREG(st.st_mode))
        throw OutputError(e.path + ": is " + describeFileType(st.st_mode) +
                          "; an output must be a regular file or a new path");
    const auto in = inputs_.find(IdKey{uint64_t(st.st_dev), uint64_t(st.st_ino)});
    if (in != inputs_.end())
        throw OutputClash(named(e.role, e.path) + ": is also an input of this command, " +
                          named(in->second.role, in->second.path) + " (the same file); refusing to overwrite it");
}

OutputFiles::Entry& OutputFiles::entry(const std::string& path) {
    const auto it = byPath_.find(path);
    if (it != byPath_.end()) return entries_[it->second];
    declare(path);
    return entries_.back();
}

void OutputFiles::declare(const std::string& path, const std::string& role) {
    if (path.empty()) throw OutputError((role.empty() ? std::string("an output") : role) + ": the output path is empty");
    Entry e{path, role, path, {}};
    struct stat ls {};
    if (::lstat(path.c_str(), &ls) == 0 && S_ISLNK(ls.st_mode)) {
        e.target = realPath(path);
        if (e.target.empty()) throw OutputError(path + ": is a symbolic link to a missing file");
    }
    // Missing folders on the way are made (the one rule of every command: render -o shots/room.png as
    // compare --out DIR), and removed again unless the command commits.
    if (struct stat ds {}; ::stat(folderOf(e.target).c_str(), &ds) != 0 && errno == ENOENT)
        folders_.create(folderOf(e.target));
    check(e);
    // Two outputs naming one file, the second would silently replace the first: the same canonical path,
    // or (for files that exist) the same device and inode, so hard links count.
    const auto clash = [&](size_t other) {
        const Entry& o = entries_[other];
        return OutputClash(named(role, path) + ": is the same file as " + named(o.role, o.path) +
                           " (two outputs of this command)");
    };
    const std::string canonical = fs::weakly_canonical(fs::absolute(e.target)).string();
    if (const auto it = byCanonical_.find(canonical); it != byCanonical_.end()) throw clash(it->second);
    struct stat st {};
    const bool exists = ::stat(e.target.c_str(), &st) == 0;
    const IdKey id{uint64_t(st.st_dev), uint64_t(st.st_ino)};
    if (exists)
        if (const auto it = byId_.find(id); it != byId_.end()) throw clash(it->second);
    const size_t index = entries_.size();
    byPath_.try_emplace(path, index);
    byCanonical_.emplace(canonical, index);
    if (exists) byId_.emplace(id, index);
    entries_.push_back(std::move(e));
}

void OutputFiles::write(const std::string& path, std::span<const unsigned char> bytes) {
    Entry& e = entry(path);
    if (!e.temp.empty()) {  // written again: the newest bytes win
        ::unlink(e.temp.c_str());
        e.temp.clear();
    }
    int fd = -1;
    const std::string tmp = createTemporary(e.target, fd);
    if (tmp.empty()) throw OutputError(path + ": cannot write: " + std::strerror(errno));
    size_t done = 0;
    int err = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            err = n < 0 ? errno : ENOSPC;
            break;
        }
        done += size_t(n);
    }
    if (::close(fd) != 0 && err == 0) err = errno;
    if (err != 0) {
        ::unlink(tmp.c_str());
        throw OutputError(path + ": cannot write: " + std::strerror(err));
    }
    e.temp = tmp;
}

void OutputFiles::write(const std::string& path, std::string_view text) {
    write(path, std::span<const unsigned char>(reinterpret_cast<const unsigned char*>(text.data()), text.size()));
}

void OutputFiles::commit() {
    // Checked again: inputs found while working (a scene's buffers) and files changed meanwhile count too.
    for (const Entry& e : entries_)
        if (!e.temp.empty()) check(e);
    for (Entry& e : entries_) {
        if (e.temp.empty()) continue;  // declared, then not produced (an optional output)
        if (std::rename(e.temp.c_str(), e.target.c_str()) != 0) {
            const std::string err = std::strerror(errno);
            discard();
            throw OutputError(e.path + ": cannot write: " + err);
        }
        e.temp.clear();
    }
    committed_ = true;
    folders_.keep();
}

void writeOutputFile(const std::string& path, std::span<const unsigned char> bytes) {
    OutputFiles out;
    out.write(path, bytes);
    out.commit();
}

}  // namespace lampa
