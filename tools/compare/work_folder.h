// A private folder under the system temporary folder for a run's intermediate files (glretrace's snapshots,
// imported scenes before the suite copies them into --out, a capture before it is moved into place); removed
// however the run ends.
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <string>

#include "io/error.h"

namespace lampa::compare {

class WorkFolder {
public:
    WorkFolder() {
        std::string templ = (std::filesystem::temp_directory_path() / "lampa-trace-XXXXXX").string();
        if (!::mkdtemp(templ.data())) throw OutputError(templ + ": cannot create a temporary folder");
        path_ = templ;
    }
    ~WorkFolder() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    WorkFolder(const WorkFolder&) = delete;
    WorkFolder& operator=(const WorkFolder&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

}  // namespace lampa::compare
