// The folders a command creates for its outputs, removed again when it fails (docs/reliability.md, "No data
// loss"): a failed run leaves no empty folder behind, and never removes a folder that existed before it.
// Declare it before the command's OutputFiles, so that the temporaries are gone before the folders go.
#pragma once

#include <string>
#include <vector>

namespace lampa {

class CreatedFolders {
public:
    CreatedFolders() = default;
    // Without keep(): removes every folder this object created, deepest first, when it is empty (what
    // another process put there meanwhile stays, and so does its folder).
    ~CreatedFolders();
    CreatedFolders(const CreatedFolders&) = delete;
    CreatedFolders& operator=(const CreatedFolders&) = delete;

    // Creates `path` and its missing parents, remembering which did not exist. Throws OutputError naming
    // the path when one cannot be created or is not a folder.
    void create(const std::string& path);
    // The command succeeded: its folders stay.
    void keep() { created_.clear(); }

private:
    std::vector<std::string> created_;  // in creation order: parents first
};

}  // namespace lampa
