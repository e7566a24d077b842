#include "compare/replaced_folder.h"

#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "io/error.h"

namespace lampa::compare {
namespace {

namespace fs = std::filesystem;

// A sibling of `dir` named after it: DIR.lampa-new-XXXXXX (made) or DIR.lampa-old-XXXXXX (a name for the rename).
std::string sibling(const std::string& dir, const char* what, bool make) {
    const fs::path d = fs::path(dir).lexically_normal();
    const fs::path base = d.filename().empty() ? d.parent_path() : d;
    std::string templ = base.string() + what + "XXXXXX";
    if (make) {
        if (!::mkdtemp(templ.data())) throw OutputError(templ + ": cannot create the new run's folder: " + std::strerror(errno));
        return templ;
    }
    for (int i = 0; i < 1000; ++i) {
        const std::string name = base.string() + what + std::to_string(::getpid()) + "-" + std::to_string(i);
        std::error_code ec;
        if (!fs::exists(fs::symlink_status(name, ec))) return name;
    }
    throw OutputError(dir + ": no free name beside it for the previous run");
}

bool inside(const fs::path& path, const fs::path& dir) {
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(fs::absolute(path), ec), d = fs::weakly_canonical(fs::absolute(dir), ec);
    const fs::path rel = p.lexically_relative(d);
    return !rel.empty() && *rel.begin() != "..";
}

// A folder of an earlier run: a real folder (not a link) with a results.json.
bool holdsRun(const std::string& dir) {
    std::error_code ec;
    return fs::is_directory(dir, ec) && !fs::is_symlink(fs::symlink_status(dir, ec)) &&
           fs::is_regular_file(fs::path(dir) / "results.json", ec);
}

}  // namespace

bool insideReplacedRun(const std::string& dir, const std::string& path) { return holdsRun(dir) && inside(path, dir); }

ReplacedFolder::ReplacedFolder(const std::string& dir) : dir_(dir) {
    if (holdsRun(dir)) staging_ = sibling(dir, ".lampa-new-", true);
}

ReplacedFolder::~ReplacedFolder() {
    if (replacing() && !committed_) {
        std::error_code ec;
        fs::remove_all(staging_, ec);
    }
}

std::string ReplacedFolder::map(const std::string& path) const {
    if (!replacing() || path.empty() || !inside(path, dir_)) return path;
    std::error_code ec;
    const fs::path rel = fs::weakly_canonical(fs::absolute(path), ec)
                             .lexically_relative(fs::weakly_canonical(fs::absolute(dir_), ec));
    return (fs::path(staging_) / rel).string();
}

bool ReplacedFolder::contains(const std::string& path) const { return replacing() && inside(path, dir_); }

void ReplacedFolder::commit() {
    if (!replacing() || committed_) return;
    const std::string old = sibling(dir_, ".lampa-old-", false);
    if (std::rename(dir_.c_str(), old.c_str()) != 0)
        throw OutputError(dir_ + ": cannot move the previous run aside: " + std::strerror(errno));
    if (std::rename(staging_.c_str(), dir_.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::rename(old.c_str(), dir_.c_str());  // the previous run back in its place
        throw OutputError(dir_ + ": cannot put the new run in place: " + why);
    }
    committed_ = true;
    std::error_code ec;
    fs::remove_all(old, ec);
}

}  // namespace lampa::compare
