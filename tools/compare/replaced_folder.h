// --out DIR holds the latest run only (issue 23 item 3): when DIR already holds a run of lampa compare (its
// results.json), the new run is written into a fresh folder beside it and swapped in whole at the end: DIR is
// renamed aside, the new folder renamed to DIR, and the old one removed. A failed run leaves DIR as it was (the
// new folder goes). A DIR without results.json (new, empty, or a folder of the user's) is written into as it
// is: its files are not a run's to remove.
#pragma once

#include <string>

namespace lampa::compare {

// Whether a run into `dir` would replace an earlier run there and `path` lies inside it (an input the swap would
// remove): what a command refuses before any work.
bool insideReplacedRun(const std::string& dir, const std::string& path);

class ReplacedFolder {
public:
    // Throws OutputError when the folder beside DIR cannot be made.
    explicit ReplacedFolder(const std::string& dir);
    ~ReplacedFolder();  // not committed: the new folder (and what the run wrote there) is removed
    ReplacedFolder(const ReplacedFolder&) = delete;
    ReplacedFolder& operator=(const ReplacedFolder&) = delete;

    bool replacing() const { return !staging_.empty(); }
    // Where the run writes: DIR, or the new folder beside it.
    const std::string& writeTo() const { return replacing() ? staging_ : dir_; }
    // A path of the run's (--junit) as it is to be written: inside DIR -> the same place inside the new folder.
    std::string map(const std::string& path) const;
    // Whether `path` (an input of the run) lies inside DIR, which the swap removes.
    bool contains(const std::string& path) const;
    // The swap (a no-op when not replacing). Throws OutputError when a rename fails (DIR is then put back).
    void commit();

private:
    std::string dir_, staging_;
    bool committed_ = false;
};

}  // namespace lampa::compare
