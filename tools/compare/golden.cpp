#include "compare/golden.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <set>

#include "io/error.h"
#include "image/image_compare.h"

namespace lampa::compare {
namespace {

namespace fs = std::filesystem;

bool samePixels(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.rgba == b.rgba;
}

std::string sizeText(const Image& i) { return std::to_string(i.width) + "x" + std::to_string(i.height); }

// A word as a shell reads it: as it is when it is plain, else in single quotes.
std::string shellWord(const std::string& w) {
    const bool plain = !w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                                         "_-./,:=+@%") == std::string::npos;
    if (plain) return w;
    std::string q = "'";
    for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// The one command that writes this case's golden from this render (a missing or changed one accepted): the case's
// scene (or trace frame), scene index, camera and size, and the run's goldens.
std::string acceptCommand(const CaseResult& r, const SuiteOptions& o) {
    std::string c = "lampa compare " + shellWord(r.key.scene);
    if (r.key.frame) c += " --frames " + std::to_string(*r.key.frame);
    else {
        if (r.key.sceneIndex) c += " --scene " + std::to_string(*r.key.sceneIndex);
        c += " --camera " + shellWord(r.key.cameraIndex ? std::to_string(*r.key.cameraIndex) : std::string("auto"));
    }
    if (o.sizeGiven) c += " --size " + std::to_string(o.frame.width) + "x" + std::to_string(o.frame.height);
    return c + " --golden " + shellWord(o.goldenDir) + " --update-golden --out " + shellWord(o.outDir + "-accept");
}

}  // namespace

std::string goldenPathOf(const std::string& goldenDir, const std::string& caseName) {
    return (fs::path(goldenDir) / (caseName + ".png")).string();
}

void judgeGolden(CaseResult& r, const Image& lampaImage, const TextChunks& provenance, const SuiteOptions& o,
                 const std::string& caseDir, const std::string& outDir, OutputFiles& outputs) {
    const bool exists = fs::exists(fs::symlink_status(r.goldenPath));
    if (o.updateGolden) {
        r.status = "pass";
        if (!exists) {
            r.goldenUpdate = "new";
        } else {
            const Image old = readPng(r.goldenPath);
            if (samePixels(old, lampaImage)) {
                r.goldenUpdate = "unchanged";  // not rewritten: its file (and text chunks) stay as they are
                return;
            }
            r.goldenUpdate = "changed";
            if (old.width != lampaImage.width || old.height != lampaImage.height) {
                r.message = "size " + sizeText(old) + " -> " + sizeText(lampaImage);
            } else {
                r.vsGolden = compareImages(old, lampaImage, o.levels.tolerance, r.goldenPath);
                r.message = std::to_string(r.vsGolden->differing) + " pixels changed, max delta " +
                            std::to_string(r.vsGolden->any.delta);
            }
        }
        outputs.write(r.goldenPath, pngBytes(lampaImage, provenance));
        return;
    }
    if (!exists) {
        r.status = "fail";
        r.message = "golden " + r.goldenPath + " is missing; to write it: " + acceptCommand(r, o);
        return;
    }
    outputs.addInput(r.goldenPath, "the golden of case " + r.name);
    const Image golden = readPng(r.goldenPath);
    if (golden.width != lampaImage.width || golden.height != lampaImage.height) {
        r.status = "fail";
        r.sizeMismatch = true;
        r.message = "golden " + r.goldenPath + " is " + sizeText(golden) + ", the render " + sizeText(lampaImage) +
                    "; to accept the render: " + acceptCommand(r, o);
        return;
    }
    r.vsGolden = compareImages(golden, lampaImage, o.levels.tolerance, r.goldenPath);
    const fs::path diff = fs::path(caseDir) / "diff-golden.png";
    TextChunks diffText = provenance;  // the case's set; the image is compare's heat map, not lampa's render
    for (auto& [key, value] : diffText)
        if (key == "Renderer") value = "lampa compare (diff: lampa vs the golden)";
    outputs.write(diff.string(), pngBytes(diffHeatmap(golden, lampaImage), diffText));
    r.diffGoldenPng = diff.lexically_relative(outDir).generic_string();
    r.status = judgeLevels(*r.vsGolden, golden, lampaImage, o.levels, "the golden " + r.goldenPath, r.message);
    if (r.status == "fail") r.message += "; to accept the render as the golden: " + acceptCommand(r, o);
}

std::vector<std::string> orphanedGoldens(const std::string& goldenDir, const std::vector<std::string>& caseNames) {
    std::vector<std::string> out;
    std::error_code ec;
    if (!fs::is_directory(goldenDir, ec)) return out;
    const std::set<std::string> names(caseNames.begin(), caseNames.end());
    for (const fs::directory_entry& e : fs::directory_iterator(goldenDir, ec)) {
        if (e.path().extension() != ".png") continue;
        if (!names.count(e.path().stem().string())) out.push_back(e.path().string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace lampa::compare
