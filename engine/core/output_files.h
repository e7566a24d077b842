// Every file a command writes goes through one OutputFiles (docs/reliability.md, "No data loss"):
//  - an output path is checked before any work: it must be missing or a regular file (a symlink to one is
//    written through), in a folder that exists, and not one of the command's inputs (same file, hard link
//    or symlink); anything else is refused with OutputError (exit 4) naming it;
//  - each output is written to a new temporary file beside it, never to the path itself;
//  - commit() renames the temporaries over their paths only once every one was written, after checking the
//    paths again against every input read meanwhile (a scene's buffers and images included);
//  - an OutputFiles destroyed without commit() (an exception, a failed output) removes its temporaries,
//    so a failed run leaves every path as it was: nothing half-written, nothing removed.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/file_access.h"

namespace lampa {

class OutputFiles {
public:
    OutputFiles() = default;
    ~OutputFiles();
    OutputFiles(const OutputFiles&) = delete;
    OutputFiles& operator=(const OutputFiles&) = delete;

    // A file the command reads. No output may be that file. A path that does not exist is ignored (reading
    // it fails on its own).
    void addInput(const std::string& path);
    void addInputs(const std::vector<FileId>& ids);

    // Checks an output path now (see above); throws OutputError naming it. Declaring the same path twice,
    // or two paths that are the same file, is refused too.
    void declare(const std::string& path);

    // Writes the bytes to a temporary beside `path` (declaring it first if it was not). Throws OutputError.
    void write(const std::string& path, std::span<const unsigned char> bytes);
    void write(const std::string& path, std::string_view text);

    // Renames every temporary over its path. Throws OutputError when a path became invalid or a rename failed.
    void commit();

private:
    struct Entry {
        std::string path;     // as given (messages)
        std::string target;   // the file actually replaced: `path`, or the file a symlink at `path` names
        std::string temp;     // "" until written
    };
    Entry& entry(const std::string& path);
    void check(const Entry& e) const;
    void discard();

    std::vector<FileId> inputs_;
    std::vector<Entry> entries_;
    bool committed_ = false;
};

// One output file, written all or nothing (the convenience for commands with one output).
void writeOutputFile(const std::string& path, std::span<const unsigned char> bytes);

}  // namespace lampa
