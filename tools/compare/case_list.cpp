#include "compare/case_list.h"

#include <cctype>
#include <charconv>
#include <filesystem>
#include <map>

#include "io/error.h"
#include "io/file_names.h"

namespace lampa::compare {

std::string sanitizeName(const std::string& text) { return fileNameComponent(text); }

std::string stableCaseName(const CaseKey& key) {
    std::string name = sanitizeName(std::filesystem::path(key.scene).stem().string());
    name += "-s" + (key.sceneIndex ? std::to_string(*key.sceneIndex) : std::string("x"));
    if (!key.sceneIndex && key.camera.empty())
        name += "-load";
    else if (key.camera.empty())
        name += "-camera" + (key.cameraIndex ? std::to_string(*key.cameraIndex) : std::string("auto"));
    else
        name += "-" + sanitizeName(key.camera);
    if (key.frame) name += "-f" + std::to_string(*key.frame);
    return name;
}

std::vector<std::string> stableCaseNames(const std::vector<CaseKey>& keys, std::vector<std::string>* notes) {
    std::vector<std::string> names;
    for (const CaseKey& k : keys) names.push_back(stableCaseName(k));
    // Same name within one scene file: cameras that share a name, disambiguated by camera index.
    std::map<std::string, std::vector<size_t>> byName;
    for (size_t i = 0; i < keys.size(); ++i) byName[names[i]].push_back(i);
    std::vector<bool> shared(keys.size(), false);
    for (auto& [name, list] : byName) {
        if (list.size() < 2) continue;
        for (size_t i : list) {
            if (keys[i].scene != keys[list[0]].scene)
                throw UsageError("compare: " + keys[i].scene + " and " + keys[list[0]].scene + " give the same case name " +
                                 name + " (rename one: case names come from the file name, docs/ci.md)");
            shared[i] = true;
        }
    }
    // Unique after every suffix, by construction: the names no other case shares are taken first, then each
    // shared one takes "<name>-c<index>", or, when that is some camera's own name ("x", "x", "x-c1"), the
    // next free "-2", "-3", ... after it (reported in `notes`).
    UniqueNames unique;
    for (size_t i = 0; i < keys.size(); ++i)
        if (!shared[i]) unique.reserve(names[i]);
    for (size_t i = 0; i < keys.size(); ++i) {
        if (!shared[i]) continue;
        const std::string suffix = "-c" + (keys[i].cameraIndex ? std::to_string(*keys[i].cameraIndex) : std::string("auto"));
        const UniqueNames::Taken t = unique.take(names[i] + suffix, "");
        if (t.renamed && notes)
            notes->push_back("case " + names[i] + suffix + " is another camera's name; " + keys[i].scene + " camera " +
                             (keys[i].cameraIndex ? std::to_string(*keys[i].cameraIndex) : std::string("auto")) +
                             " is case " + t.name);
        names[i] = t.name;
    }
    return names;
}

Shard parseShard(const std::string& text) {
    const auto bad = [&] { return UsageError("--shard " + text + ": expected K/N with 1 <= K <= N, e.g. 2/3"); };
    const size_t slash = text.find('/');
    if (slash == std::string::npos) throw bad();
    size_t k = 0, n = 0;
    const char* b = text.data();
    auto r1 = std::from_chars(b, b + slash, k);
    auto r2 = std::from_chars(b + slash + 1, b + text.size(), n);
    if (r1.ec != std::errc() || r1.ptr != b + slash || r2.ec != std::errc() || r2.ptr != b + text.size() || k < 1 ||
        n < 1 || k > n || n > 100000)
        throw bad();
    return Shard{.index = k - 1, .count = n};
}

}  // namespace lampa::compare
