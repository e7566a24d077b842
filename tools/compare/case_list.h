// The case list of a scene suite: one case per scene file x scene index x camera (x trace frame, later),
// each with a stable name that golden files, JUnit test names and shards are keyed on (docs/ci.md,
// "Case names"). The list is sorted by name, so that every shard of a run sees the same list.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace lampa::compare {

struct CaseKey {
    std::string scene;               // the scene file as given on the command line
    std::optional<int> sceneIndex;   // index in the file's "scenes"; unset: not known (the file did not load)
    std::optional<int> cameraIndex;  // index in the scene's cameras; unset: the auto-fit camera, or no camera
    std::string camera;              // camera name ("auto" for the auto-fit camera); "" when the scene did not load
    std::optional<int> frame;        // trace frame (a trace as a case source); unset for glTF scenes
};

// A name from a file as a file-name part (io/file_names.h, fileNameComponent): letters, digits, '.', '-'
// and '_' kept, every other byte '_', no leading '.', at most 64 bytes; "unnamed" when empty.
std::string sanitizeName(const std::string& text);

// "<file stem>-s<scene index>-<camera>[-f<frame>]", each part sanitised; the scene index is "x" when not
// known (a file that did not load) and the camera "load" then; a camera with no name is "camera<index>".
std::string stableCaseName(const CaseKey& key);

// Gives every key its name, unique by construction; cameras of one scene that share a name get "-c<index>"
// appended, and "-2", "-3", ... after that when "<name>-c<index>" is itself a case's name (each such rename
// is a line in `notes`). Throws UsageError when two different scene files give the same name (same stem
// in two folders).
std::vector<std::string> stableCaseNames(const std::vector<CaseKey>& keys, std::vector<std::string>* notes = nullptr);

// --shard K/N: "2/3" -> {1, 3} (zero-based index, count); 1 <= K <= N. Throws UsageError.
struct Shard {
    size_t index = 0, count = 1;
    bool contains(size_t caseIndex) const { return caseIndex % count == index; }
};
Shard parseShard(const std::string& text);

}  // namespace lampa::compare
