#include "compare/merge_results.h"

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include "compare/junit_xml.h"
#include "compare/replaced_folder.h"
#include "io/created_folders.h"
#include "io/error.h"
#include "io/file_access.h"
#include "io/json_text.h"
#include "io/output_files.h"

namespace lampa::compare {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr uint64_t kMaxResultsBytes = uint64_t(512) << 20;
constexpr uint64_t kMaxImageBytes = uint64_t(1) << 31;

// Key access that names the file and the key when the document is not what lampa writes.
class Reader {
public:
    Reader(const json& j, std::string where) : j_(j), where_(std::move(where)) {}
    const json& at(const char* key) const {
        if (!j_.is_object() || !j_.contains(key)) throw InputError(where_ + ": no \"" + key + "\"");
        return j_.at(key);
    }
    bool isNull(const char* key) const { return at(key).is_null(); }
    std::string str(const char* key) const { return at(key).is_null() ? std::string() : typed<std::string>(key); }
    template <class T>
    T typed(const char* key) const {
        const json& v = at(key);
        // An integer field takes a JSON integer that fits T: nlohmann's get<int>() of 1e30 or of 2^40 is a
        // C++ conversion out of range (undefined behaviour), not an exception.
        if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
            const bool fits = v.is_number_unsigned()  ? v.get<uint64_t>() <= uint64_t(std::numeric_limits<T>::max())
                              : v.is_number_integer() ? v.get<int64_t>() >= int64_t(std::numeric_limits<T>::min()) &&
                                                            (v.get<int64_t>() < 0 ||
                                                             uint64_t(v.get<int64_t>()) <= uint64_t(std::numeric_limits<T>::max()))
                                                      : false;
            if (!fits) throw InputError(where_ + ": \"" + key + "\" is not " + what<T>());
        }
        try {
            return v.get<T>();
        } catch (const json::exception&) {
            throw InputError(where_ + ": \"" + key + "\" is not " + what<T>());
        }
    }
    template <class T>
    std::optional<T> optional(const char* key) const {
        if (isNull(key)) return std::nullopt;
        return typed<T>(key);
    }
    Reader sub(const char* key) const { return Reader(at(key), where_ + "." + key); }
    const std::string& where() const { return where_; }

private:
    template <class T>
    static const char* what() {
        if constexpr (std::is_same_v<T, std::string>) return "a string";
        else if constexpr (std::is_same_v<T, bool>) return "a boolean";
        else if constexpr (std::is_integral_v<T>) return "an integer in range";
        else return "a number";
    }
    const json& j_;
    std::string where_;
};

MaxDelta maxDeltaFrom(const Reader& r) {
    MaxDelta m;
    m.delta = r.typed<int>("delta");
    m.x = r.isNull("x") ? -1 : r.typed<int>("x");
    m.y = r.isNull("y") ? -1 : r.typed<int>("y");
    return m;
}

ImageDiff diffFrom(const Reader& r) {
    ImageDiff d;
    d.width = r.typed<int>("width");
    d.height = r.typed<int>("height");
    d.pixels = r.typed<size_t>("pixels");
    d.differing = r.typed<size_t>("differing");
    d.overTolerance = r.typed<size_t>("overTolerance");
    d.tolerance = r.typed<int>("tolerance");
    const Reader m = r.sub("maxDelta");
    const char* names[] = {"r", "g", "b", "a"};
    for (int c = 0; c < 4; ++c) d.channel[size_t(c)] = maxDeltaFrom(m.sub(names[c]));
    d.any = maxDeltaFrom(m.sub("any"));
    d.psnr = r.isNull("psnr") ? std::numeric_limits<double>::infinity() : r.typed<double>("psnr");
    return d;
}

std::optional<ImageDiff> optionalDiff(const Reader& r, const char* key) {
    if (r.isNull(key)) return std::nullopt;
    return diffFrom(r.sub(key));
}

std::optional<TieRuleCounts> optionalTies(const Reader& r, const char* key) {
    if (r.isNull(key)) return std::nullopt;
    const Reader t = r.sub(key);
    return TieRuleCounts{t.typed<size_t>("tieRulePixels"), t.typed<size_t>("lightingPixels"),
                         t.typed<size_t>("glOnlyMatchPixels")};
}

PixelDelta pixelFrom(const json& p, const std::string& where) {
    const Reader r(p, where);
    PixelDelta d{r.typed<int>("x"), r.typed<int>("y"), {}};
    const auto v = r.typed<std::vector<int>>("delta");
    if (v.size() != 4) throw InputError(where + ": \"delta\" is not 4 numbers");
    std::copy(v.begin(), v.end(), d.delta.begin());
    return d;
}

// The files a case names, relative to its output folder, with the key that names each.
std::vector<std::pair<const char*, std::string>> imagesOf(const CaseResult& c) {
    std::vector<std::pair<const char*, std::string>> out;
    const std::pair<const char*, const std::string*> all[] = {
        {"images.lampa", &c.lampaPng},           {"images.referenceGl", &c.referenceGlPng},
        {"images.referenceVulkan", &c.referenceVulkanPng}, {"images.diffGl", &c.diffGlPng},
        {"images.diffVulkan", &c.diffVulkanPng}, {"images.diffGolden", &c.diffGoldenPng},
        {"images.snapshot", &c.snapshotPng},     {"images.diffSnapshot", &c.diffSnapshotPng},
        {"importedScene", &c.importedScene}};
    for (const auto& [key, p] : all)
        if (!p->empty()) out.emplace_back(key, *p);
    return out;
}

// A case's relative path must stay inside its folder (a results.json is input, not trusted).
void checkRelative(const std::string& rel, const std::string& where) {
    const fs::path p(rel);
    if (p.is_absolute() || rel.empty()) throw InputError(where + ": image path " + rel + " is not relative");
    for (const auto& part : p)
        if (part == "..") throw InputError(where + ": image path " + rel + " leaves the shard's folder");
}

// The image `rel` of a shard folder, as the merge copies it: a plain file -- not a symbolic link (lstat), not
// a folder, FIFO or device -- whose real path is inside the folder (no folder on the way is a link out of
// it). Returns its id, to check that the file read is the one checked. Throws InputError naming `where`.
FileId checkImageFile(const fs::path& shardDir, const std::string& rel, const std::string& where) {
    const fs::path full = shardDir / rel;
    struct stat st {};
    if (::lstat(full.c_str(), &st) != 0)
        throw InputError(where + ": " + rel + ": not in " + shardDir.string() + ": " + std::strerror(errno));
    if (S_ISLNK(st.st_mode)) throw InputError(where + ": " + rel + " is a symbolic link, not a plain file");
    if (!S_ISREG(st.st_mode))
        throw InputError(where + ": " + rel + " is " + describeFileType(st.st_mode) + ", not a plain file");
    std::error_code ecReal, ecRoot;
    const fs::path real = fs::canonical(full, ecReal), root = fs::canonical(shardDir, ecRoot);
    if (ecReal || ecRoot) throw InputError(where + ": " + rel + ": " + (ecReal ? ecReal : ecRoot).message());
    const fs::path inside = real.lexically_relative(root);
    if (inside.empty() || *inside.begin() == "..")
        throw InputError(where + ": " + rel + " is " + real.string() + ", outside the shard's folder " +
                         root.string() + " (a folder on the way is a symbolic link)");
    return FileId{uint64_t(st.st_dev), uint64_t(st.st_ino)};
}

// The settings of a run, as results.json records them (docs/ci.md, "Shards"): every shard of one run has
// the same. Not the Vulkan device and driver (they name each runner's CPU, "llvmpipe (..., 256 bits)", and
// are null in a shard that drew nothing), GL_RENDERER (the CPU too) nor the snapshotter (it names each
// shard's temporary folder); the reference renderer and its GL_VERSION are settings.
constexpr const char* kRunSettings[] = {"/lampaVersion", "/mode", "/convention", "/goldenDir", "/trace",
                                        "/tolerance", "/maxFraction", "/warnTolerance", "/warnFraction",
                                        "/size", "/background", "/float", "/device/reference",
                                        "/device/GL_VERSION", "/shard/count", "/shard/totalCases",
                                        "/skipUnsupported"};

// The value at `pointer`, null when absent (a results.json of an older lampa has no "size").
json settingOf(const json& doc, const char* pointer) {
    const json::json_pointer p(pointer);
    return doc.contains(p) ? doc.at(p) : json(nullptr);
}

// "/shard/count" -> "shard.count", as docs/ci.md names keys.
std::string keyName(const char* pointer) {
    std::string s(pointer + 1);
    std::replace(s.begin(), s.end(), '/', '.');
    return s;
}

}  // namespace

CaseResult caseFromJson(const json& j, const std::string& where) {
    const Reader r(j, where);
    CaseResult c;
    c.name = r.typed<std::string>("name");
    c.key.scene = r.typed<std::string>("scene");
    c.key.sceneIndex = r.optional<int>("sceneIndex");
    c.key.camera = r.str("camera");
    c.key.cameraIndex = r.optional<int>("cameraIndex");
    c.key.frame = r.optional<int>("frame");
    c.status = r.typed<std::string>("status");
    if (c.status != "pass" && c.status != "warn" && c.status != "fail" && c.status != "error")
        throw InputError(where + ": status \"" + c.status + "\" is not pass, warn, fail or error");
    c.message = r.str("message");
    c.sizeMismatch = r.typed<bool>("sizeMismatch");
    c.width = r.optional<int>("width").value_or(0);
    c.height = r.optional<int>("height").value_or(0);
    c.vsVulkan = optionalDiff(r, "vsVulkan");
    c.vsGl = optionalDiff(r, "vsGl");
    c.references = optionalDiff(r, "glVsVulkanReference");
    c.tieRule = optionalTies(r, "tieRule");
    if (!r.isNull("float")) {
        const Reader f = r.sub("float");
        FloatDiff d;
        d.pixels = f.typed<size_t>("pixels");
        d.identical = f.typed<size_t>("bitIdentical");
        d.maxAbs = f.typed<double>("maxAbs");
        d.maxUlp = f.typed<uint64_t>("maxUlp");
        if (!f.isNull("maxUlpAt")) {
            d.x = f.sub("maxUlpAt").typed<int>("x");
            d.y = f.sub("maxUlpAt").typed<int>("y");
        }
        c.floatVsReference = d;
    }
    c.vsGolden = optionalDiff(r, "vsGolden");
    c.goldenPath = r.str("golden");
    c.goldenUpdate = r.str("goldenUpdate");
    c.traceCall = r.optional<uint64_t>("traceCall");
    c.importedScene = r.str("importedScene");
    c.vsSnapshot = optionalDiff(r, "vsSnapshot");
    c.glVsSnapshot = optionalDiff(r, "glVsSnapshot");
    c.snapshotTies = optionalTies(r, "snapshotTieRule");
    c.approximate = r.str("approximate");
    if (!r.isNull("coverage")) {
        const Reader f = r.sub("coverage");
        gl_import::FrameCoverage fc;
        fc.frame = f.typed<uint64_t>("frame");
        fc.firstCall = f.typed<uint64_t>("firstCall");
        fc.lastCall = f.typed<uint64_t>("lastCall");
        fc.calls = f.typed<uint64_t>("calls");
        fc.draws = f.typed<uint64_t>("draws");
        fc.unlisted = f.typed<uint64_t>("unlistedRefusals");
        for (const json& k : f.at("refusals")) {
            const Reader kr(k, where + ".coverage.refusals");
            fc.refusals.push_back({kr.typed<std::string>("function"), kr.typed<std::string>("reason"),
                                   kr.typed<uint64_t>("count"), kr.typed<uint64_t>("firstCall")});
        }
        c.coverage = fc;
    }
    if (!r.isNull("tieRulePixels"))
        for (const json& p : r.at("tieRulePixels")) c.tiePixels.push_back(pixelFrom(p, where + ".tieRulePixels"));
    const Reader t = r.sub("timingsMs");
    c.lampaMs = t.optional<double>("lampa");
    c.referenceGlMs = t.optional<double>("referenceGl");
    c.referenceVulkanMs = t.optional<double>("referenceVulkan");
    c.validationMessages = r.typed<int>("validationMessages");
    const Reader im = r.sub("images");
    c.lampaPng = im.str("lampa");
    c.referenceGlPng = im.str("referenceGl");
    c.referenceVulkanPng = im.str("referenceVulkan");
    c.diffGlPng = im.str("diffGl");
    c.diffVulkanPng = im.str("diffVulkan");
    c.diffGoldenPng = im.str("diffGolden");
    c.snapshotPng = im.str("snapshot");
    c.diffSnapshotPng = im.str("diffSnapshot");
    for (const auto& [key, rel] : imagesOf(c)) checkRelative(rel, where + ": " + key);
    return c;
}

RunInfo runInfoFromJson(const json& j, const std::string& where) {
    const Reader r(j, where);
    if (r.typed<int>("schemaVersion") != kResultsSchemaVersion)
        throw InputError(where + ": schemaVersion " + std::to_string(r.typed<int>("schemaVersion")) +
                         ", this lampa reads " + std::to_string(kResultsSchemaVersion));
    RunInfo run;
    run.mode = r.typed<std::string>("mode");
    const Reader d = r.sub("device");
    run.vulkanDevice = d.str("vulkan");
    run.vulkanDriver = d.str("vulkanDriver");
    run.referenceRenderer = d.str("reference");
    run.glRenderer = d.str("GL_RENDERER");
    run.glVersion = d.str("GL_VERSION");
    run.convention = r.str("convention");
    run.goldenDir = r.str("goldenDir");
    run.trace = r.str("trace");
    run.snapshotter = r.str("snapshotter");
    run.coverage = r.str("coverage");
    run.skipUnsupported = r.typed<bool>("skipUnsupported");
    run.tolerance = r.typed<int>("tolerance");
    run.maxFraction = r.typed<double>("maxFraction");
    run.warnTolerance = r.typed<int>("warnTolerance");
    run.warnFraction = r.typed<double>("warnFraction");
    // Added in schema 2 without a bump: absent in an older results.json, as when not given.
    if (j.contains("size") && !r.isNull("size"))
        run.size = std::array{r.sub("size").typed<int>("width"), r.sub("size").typed<int>("height")};
    if (j.contains("background") && !r.isNull("background")) {
        const auto b = r.typed<std::vector<float>>("background");
        if (b.size() != 4) throw InputError(where + ": \"background\" is not 4 numbers");
        run.background = std::array{b[0], b[1], b[2], b[3]};
    }
    run.floatCompared = j.contains("float") && r.typed<bool>("float");
    const Reader s = r.sub("shard");
    const size_t index = s.typed<size_t>("index"), count = s.typed<size_t>("count");
    if (count < 1 || index < 1 || index > count) throw InputError(where + ": shard " + std::to_string(index) + "/" +
                                                                  std::to_string(count) + " is not K/N with 1 <= K <= N");
    run.shard = {index - 1, count};
    run.totalCases = s.typed<size_t>("totalCases");
    return run;
}

SuiteOutcome mergeShardResults(const std::vector<std::string>& shardDirs, const std::string& outDir,
                               const std::string& junitPath) {
    if (shardDirs.empty()) throw UsageError("compare --merge: no shard folders given");
    const fs::path out(outDir);
    // Folders first: removed again, after the temporaries, when anything fails (io/created_folders.h).
    CreatedFolders folders;
    OutputFiles outputs;
    const std::string resultsPath = (out / "results.json").string(), reportPath = (out / "report.html").string();

    // Every path the merged run holds, relative to --out, and who names it: its own files first, so that no
    // image replaces them (docs/ci.md, "Shards").
    std::map<std::string, std::string> owners;
    owners["results.json"] = "the merged results.json";
    owners["report.html"] = "the merged report.html";
    if (!junitPath.empty()) {
        std::error_code ec;
        const fs::path rel = fs::absolute(junitPath, ec).lexically_normal().lexically_relative(
            fs::absolute(out, ec).lexically_normal());
        if (!ec && !rel.empty() && *rel.begin() != "..") owners[rel.generic_string()] = "the --junit file";
    }

    std::optional<RunInfo> run;
    std::vector<json> firstSettings;  // kRunSettings of the first shard
    std::string firstPath;
    std::map<size_t, std::string> shardsSeen;  // shard index -> folder
    std::vector<CaseResult> cases;
    struct Copy {
        std::string from, to;  // to: relative to --out, normalised
        FileId id;             // the file that was checked
    };
    std::vector<Copy> copies;
    for (const std::string& dir : shardDirs) {
        const std::string path = (fs::path(dir) / "results.json").string();
        outputs.addInput(path, "a shard's results");
        const std::vector<unsigned char> bytes = readFile(path, kMaxResultsBytes);
        json j;
        try {
            j = json::parse(bytes.begin(), bytes.end());
        } catch (const json::exception& e) {
            throw InputError(path + ": not JSON: " + e.what());
        }
        const RunInfo info = runInfoFromJson(j, path);
        if (!run) {
            run = info;
            for (const char* key : kRunSettings) firstSettings.push_back(settingOf(j, key));
            firstPath = path;
        }
        // A shard whose cases all failed to load drew nothing and names no Vulkan device: another may.
        if (run->vulkanDevice.empty()) {
            run->vulkanDevice = info.vulkanDevice;
            run->vulkanDriver = info.vulkanDriver;
        }
        for (size_t k = 0; k < std::size(kRunSettings); ++k) {
            const char* key = kRunSettings[k];
            const json here = settingOf(j, key), &there = firstSettings[k];
            if (here != there)
                throw InputError(path + ": another run than " + firstPath + ": its \"" + keyName(key) + "\" is " +
                                 jsonText(here, -1).text + ", there " + jsonText(there, -1).text);
        }
        if (!shardsSeen.emplace(info.shard.index, dir).second)
            throw InputError(path + ": shard " + std::to_string(info.shard.index + 1) + "/" +
                             std::to_string(info.shard.count) + " is also " + shardsSeen[info.shard.index]);
        const Reader r(j, path);
        if (!r.at("cases").is_array()) throw InputError(path + ": \"cases\" is not an array");
        size_t i = 0;
        for (const json& cj : r.at("cases")) {
            const std::string where = path + ": cases[" + std::to_string(i++) + "]";
            CaseResult c = caseFromJson(cj, where);
            const std::string named = where + " (" + c.name + ")";
            // --size fixed every case's frame: a case of another size was drawn by another run.
            if (run->size && c.width > 0 && (c.width != (*run->size)[0] || c.height != (*run->size)[1]))
                throw InputError(named + ": drawn at " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                                 ", the run's --size is " + std::to_string((*run->size)[0]) + "x" +
                                 std::to_string((*run->size)[1]));
            std::vector<std::pair<std::string, std::string>> files;
            for (const auto& [key, rel] : imagesOf(c)) files.emplace_back(key, rel);
            // An imported frame's .gltf names its buffer beside it (trace mode writes <frame>.bin, its URI):
            // copied with the scene, so the merged .gltf loads. Checked as every other file of the case.
            if (!c.importedScene.empty()) {
                const std::string bin = fs::path(c.importedScene).replace_extension(".bin").generic_string();
                struct stat bs {};
                if (::lstat((fs::path(dir) / bin).c_str(), &bs) == 0) files.emplace_back("importedScene's .bin", bin);
            }
            for (const auto& [key, rel] : files) {
                const std::string at = named + ": " + key;
                const FileId id = checkImageFile(fs::path(dir), rel, at);
                const std::string to = fs::path(rel).lexically_normal().generic_string();
                if (const auto [it, fresh] = owners.emplace(to, at); !fresh)
                    throw InputError(at + ": " + rel + " is also " + it->second);
                copies.push_back({(fs::path(dir) / rel).string(), to, id});
                outputs.addInput(copies.back().from, "a shard's image");
            }
            cases.push_back(std::move(c));
        }
    }
    // A file where another needs a folder ("a" and "a/lampa.png"): one of them could not be written.
    for (const auto& [rel, who] : owners)
        for (fs::path p = fs::path(rel).parent_path(); !p.empty(); p = p.parent_path())
            if (const auto it = owners.find(p.generic_string()); it != owners.end())
                throw InputError(who + ": " + rel + " needs a folder " + it->first + ", which is " + it->second);
    for (size_t k = 0; k < run->shard.count; ++k)
        if (!shardsSeen.count(k))
            throw InputError("compare --merge: shard " + std::to_string(k + 1) + "/" + std::to_string(run->shard.count) +
                             " is missing (given: " + std::to_string(shardsSeen.size()) + " shard folders)");
    std::set<std::string> names;
    for (const CaseResult& c : cases)
        if (!names.insert(c.name).second) throw InputError("compare --merge: case " + c.name + " is in two shards");
    if (cases.size() != run->totalCases)
        throw InputError("compare --merge: the shards hold " + std::to_string(cases.size()) + " cases, the run had " +
                         std::to_string(run->totalCases));

    // Every input checked: only now is anything created.
    // As an unsharded run: cases in name order (then worst first where they are listed), shard 1/1.
    std::sort(cases.begin(), cases.end(), [](const CaseResult& a, const CaseResult& b) { return a.name < b.name; });
    run->shard = {};
    // --out holds only the merged run: an earlier run there is replaced whole (compare/replaced_folder.h). Its
    // files as they are now are checked first: one that is an input (a hard link to a shard's file) is refused.
    outputs.declare(resultsPath, "the merged results (--out)");
    outputs.declare(reportPath, "the merged report (--out)");
    ReplacedFolder replaced(outDir);
    for (const std::string& dir : shardDirs)
        if (replaced.contains(dir))
            throw UsageError("compare --merge: the shard folder " + dir + " is inside --out " + outDir +
                             ", which holds an earlier run that this one replaces whole: give another --out");
    const fs::path target(replaced.writeTo());
    const std::string junit = replaced.map(junitPath), results = (target / "results.json").string(),
                      report = (target / "report.html").string();
    folders.create(target.string());
    if (replaced.replacing()) {
        outputs.declare(results, "the merged results (--out)");
        outputs.declare(report, "the merged report (--out)");
    }
    if (!junit.empty()) outputs.declare(junit, "--junit");
    for (const Copy& c : copies) {
        folders.create((target / c.to).parent_path().string());
        FileId read;
        std::vector<unsigned char> bytes = readFile(c.from, kMaxImageBytes, &read);
        if (!(read == c.id)) throw InputError(c.from + ": changed while the merge read it (another file now)");
        outputs.write((target / c.to).string(), bytes);
    }
    const SuiteOutcome s = outcomeOf(cases);
    outputs.write(results, jsonFileText(resultsJson(*run, cases), 2, resultsPath));
    outputs.write(report, reportHtml(*run, cases, std::filesystem::path(report).parent_path().string()));
    if (!junit.empty()) outputs.write(junit, junitXml(*run, cases));
    outputs.commit();
    folders.keep();
    replaced.commit();
    std::printf("merged %zu shards: %zu cases: %zu pass, %zu warn, %zu fail, %zu error; %s, %s\n", shardDirs.size(),
                s.cases, s.pass, s.warn, s.fail, s.error, resultsPath.c_str(), reportPath.c_str());
    return s;
}

}  // namespace lampa::compare
