// Every file a command writes goes through one OutputFiles (docs/reliability.md, "No data loss"):
//  - an output path is checked before any work: it must be missing or a regular file (a symlink to one is
//    written through); the folders on its way that are missing are made then (a path through a file is
//    OutputError, exit 4), and removed again when the command does not commit (io/created_folders.h);
//  - outputs are checked by identity (device and inode; the canonical path for a file not yet there)
//    against every input of the run and every other output: a clash is OutputClash (exit 2) naming both
//    roles ("--junit out.xml is the same file as the golden goldens/x.png"). Each check is a lookup in a
//    sorted index, so declaring n outputs against m inputs costs O((n + m) log(n + m));
//  - each output is written to a new temporary file beside it, never to the path itself;
//  - commit() renames the temporaries over their paths only once every one was written, after checking the
//    paths again against every input read meanwhile (a scene's buffers and images included);
//  - an OutputFiles destroyed without commit() (an exception, a failed output) removes its temporaries,
//    so a failed run leaves every path as it was: nothing half-written, nothing removed.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/created_folders.h"
#include "io/file_access.h"

namespace lampa {

class OutputFiles {
public:
    OutputFiles() = default;
    ~OutputFiles();
    OutputFiles(const OutputFiles&) = delete;
    OutputFiles& operator=(const OutputFiles&) = delete;

    // A file the command reads, and its role in messages ("the scene", "the views file", "a golden"). No
    // output may be that file. A path that does not exist is ignored (reading it fails on its own).
    void addInput(const std::string& path, const std::string& role = "an input");
    void addInputs(const std::vector<FileId>& ids, const std::string& role = "a file the scene reads");

    // Checks an output path now (see above), `role` naming it in messages ("-o", "--junit", "views.json:
    // [3].output"); throws OutputError or OutputClash. Declaring the same path twice, or two paths that are
    // the same file, is a clash too.
    void declare(const std::string& path, const std::string& role = "");

    // Writes the bytes to a temporary beside `path` (declaring it first if it was not). Throws OutputError.
    void write(const std::string& path, std::span<const unsigned char> bytes);
    void write(const std::string& path, std::string_view text);

    // Renames every temporary over its path. Throws OutputError when a path became invalid or a rename failed.
    void commit();

private:
    struct Entry {
        std::string path;     // as given (messages)
        std::string role;     // "-o", "--junit", ... ("" : just the path)
        std::string target;   // the file actually replaced: `path`, or the file a symlink at `path` names
        std::string temp;     // "" until written
    };
    struct Input {
        std::string path, role;  // for messages; path "" when only the id is known
    };
    using IdKey = std::pair<uint64_t, uint64_t>;  // FileId as a sortable key
    Entry& entry(const std::string& path);
    void addInput(const FileId& id, Input in);
    void check(const Entry& e) const;
    void discard();

    std::map<IdKey, Input> inputs_;
    std::vector<Entry> entries_;
    std::map<std::string, size_t> byPath_;       // path as given -> entry
    std::map<std::string, size_t> byCanonical_;  // canonical target path -> entry
    std::map<IdKey, size_t> byId_;               // existing target file -> entry
    bool committed_ = false;
    CreatedFolders folders_;  // made by declare(); destroyed after the temporaries are discarded
};

// One output file, written all or nothing (the convenience for commands with one output).
void writeOutputFile(const std::string& path, std::span<const unsigned char> bytes);

}  // namespace lampa
