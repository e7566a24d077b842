#include "compare/compare_results.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/error.h"
#include "core/output_files.h"

namespace lampa::compare {
namespace {

nlohmann::json maxJson(const MaxDelta& m) { return {{"delta", m.delta}, {"x", m.x}, {"y", m.y}}; }

}  // namespace

size_t CaseResult::badness() const {
    if (status == "error") return SIZE_MAX;
    const ImageDiff* judged = vsVulkan ? &*vsVulkan : vsGl ? &*vsGl : nullptr;
    size_t n = judged ? judged->overTolerance : 0;
    if (tieRule) n += tieRule->lighting;
    return status == "fail" ? SIZE_MAX / 2 + std::min(n, SIZE_MAX / 4) : n;
}

nlohmann::json toJson(const ImageDiff& d) {
    nlohmann::json j{{"width", d.width},
                     {"height", d.height},
                     {"pixels", d.pixels},
                     {"differing", d.differing},
                     {"fractionDiffering", d.fractionDiffering()},
                     {"overTolerance", d.overTolerance},
                     {"tolerance", d.tolerance},
                     {"maxDelta",
                      {{"r", maxJson(d.channel[0])},
                       {"g", maxJson(d.channel[1])},
                       {"b", maxJson(d.channel[2])},
                       {"a", maxJson(d.channel[3])},
                       {"any", maxJson(d.any)}}}};
    // PSNR of identical images is infinite; JSON has no infinity, so it is null.
    j["psnr"] = std::isinf(d.psnr) ? nlohmann::json(nullptr) : nlohmann::json(d.psnr);
    return j;
}

nlohmann::json toJson(const TieRuleCounts& t) {
    return {{"tieRulePixels", t.tieRule}, {"lightingPixels", t.lighting}, {"glOnlyMatchPixels", t.glOnlyMatch}};
}

nlohmann::json toJson(const FloatDiff& d) {
    return {{"pixels", d.pixels},          {"bitIdentical", d.identical}, {"percentBitIdentical", d.percentIdentical()},
            {"maxAbs", d.maxAbs},          {"maxUlp", d.maxUlp},          {"maxUlpAt", {{"x", d.x}, {"y", d.y}}}};
}

nlohmann::json toJson(const CaseResult& c) {
    nlohmann::json j{{"scene", c.scene},   {"camera", c.camera}, {"cameraIndex", c.cameraIndex},
                     {"status", c.status}, {"width", c.width},   {"height", c.height}};
    if (!c.message.empty()) j["message"] = c.message;
    if (c.vsVulkan) j["vsVulkan"] = toJson(*c.vsVulkan);
    if (c.vsGl) j["vsGl"] = toJson(*c.vsGl);
    if (c.references) j["glVsVulkanReference"] = toJson(*c.references);
    if (c.tieRule) j["tieRule"] = toJson(*c.tieRule);
    if (c.floatVsReference) j["float"] = toJson(*c.floatVsReference);
    j["timingsMs"] = {{"lampa", c.lampaMs}, {"referenceGl", c.referenceGlMs}, {"referenceVulkan", c.referenceVulkanMs}};
    j["validationMessages"] = c.validationMessages;
    nlohmann::json images = nlohmann::json::object();
    const std::pair<const char*, const std::string*> files[] = {{"lampa", &c.lampaPng},
                                                                {"referenceGl", &c.referenceGlPng},
                                                                {"referenceVulkan", &c.referenceVulkanPng},
                                                                {"diffGl", &c.diffGlPng},
                                                                {"diffVulkan", &c.diffVulkanPng}};
    for (const auto& [key, path] : files)
        if (!path->empty()) images[key] = *path;
    j["images"] = images;
    return j;
}

nlohmann::json resultsJson(const RunInfo& run, const std::vector<CaseResult>& cases) {
    size_t pass = 0, fail = 0, error = 0;
    nlohmann::json list = nlohmann::json::array();
    for (const CaseResult* c : worstFirst(cases)) {
        list.push_back(toJson(*c));
        (c->status == "pass" ? pass : c->status == "fail" ? fail : error)++;
    }
    return {{"tool", "lampa compare"},
            {"device",
             {{"vulkan", run.vulkanDevice},
              {"vulkanDriver", run.vulkanDriver},
              {"reference", run.referenceRenderer},
              {"GL_RENDERER", run.glRenderer},
              {"GL_VERSION", run.glVersion}}},
            {"convention", run.convention},
            {"tolerance", run.tolerance},
            {"maxFraction", run.maxFraction},
            {"summary", {{"cases", cases.size()}, {"pass", pass}, {"fail", fail}, {"error", error}}},
            {"cases", list}};
}

std::vector<const CaseResult*> worstFirst(const std::vector<CaseResult>& cases) {
    std::vector<const CaseResult*> out;
    for (const CaseResult& c : cases) out.push_back(&c);
    std::stable_sort(out.begin(), out.end(),
                     [](const CaseResult* a, const CaseResult* b) { return a->badness() > b->badness(); });
    return out;
}

void writeTextFile(const std::string& path, const std::string& text) {
    OutputFiles out;
    out.write(path, text);
    out.commit();
}

}  // namespace lampa::compare
