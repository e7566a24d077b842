#include "io/created_folders.h"

#include <filesystem>
#include <system_error>

#include "io/error.h"

namespace lampa {

namespace fs = std::filesystem;

CreatedFolders::~CreatedFolders() {
    for (auto it = created_.rbegin(); it != created_.rend(); ++it) {
        std::error_code ec;
        fs::remove(*it, ec);  // rmdir: only an empty folder goes
    }
}

void CreatedFolders::create(const std::string& path) {
    std::vector<fs::path> missing;  // deepest first
    std::error_code ec;
    for (fs::path p = fs::path(path).lexically_normal(); !p.empty(); p = p.parent_path()) {
        if (fs::exists(fs::symlink_status(p, ec))) break;
        missing.push_back(p);
        if (p == p.parent_path()) break;
    }
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
        if (!fs::create_directory(*it, ec) || ec) {
            if (ec) throw OutputError(it->string() + ": cannot create: " + ec.message());
            continue;  // another process made it meanwhile: not ours to remove
        }
        created_.push_back(it->string());
    }
    if (!fs::is_directory(path, ec)) throw OutputError(path + ": cannot create: it is not a folder");
}

}  // namespace lampa
