#include "compare/compare_results.h"

#include <algorithm>
#include <cmath>

#include "io/error.h"

namespace lampa::compare {
namespace {

nlohmann::json maxJson(const MaxDelta& m) {
    // No pixel differs: there is no "where" (null, not -1).
    if (m.delta == 0) return {{"delta", 0}, {"x", nullptr}, {"y", nullptr}};
    return {{"delta", m.delta}, {"x", m.x}, {"y", m.y}};
}

template <class T>
nlohmann::json orNull(const std::optional<T>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}
template <class T>
nlohmann::json diffOrNull(const std::optional<T>& v) {
    return v ? toJson(*v) : nlohmann::json(nullptr);
}
nlohmann::json textOrNull(const std::string& s) { return s.empty() ? nlohmann::json(nullptr) : nlohmann::json(s); }

}  // namespace

const char* lampaVersion() { return LAMPA_VERSION; }

int SuiteOutcome::exitCode() const {
    if (error) return exit_code::kBadInput;
    if (sizeMismatch) return exit_code::kSizeMismatch;
    if (failedExact) return exit_code::kDifferent;
    if (approximate) return exit_code::kApproximate;
    return exit_code::kOk;
}

SuiteOutcome outcomeOf(const std::vector<CaseResult>& cases) {
    SuiteOutcome s;
    s.cases = cases.size();
    for (const CaseResult& c : cases) {
        (c.status == "pass" ? s.pass : c.status == "warn" ? s.warn : c.status == "fail" ? s.fail : s.error)++;
        s.sizeMismatch += c.sizeMismatch;
        s.approximate += !c.approximate.empty();
        s.failedExact += c.status == "fail" && c.approximate.empty();
    }
    return s;
}

const ImageDiff* CaseResult::judged() const {
    if (vsSnapshot) return &*vsSnapshot;
    if (vsGolden) return &*vsGolden;
    if (vsVulkan) return &*vsVulkan;
    if (vsGl) return &*vsGl;
    return nullptr;
}

size_t CaseResult::badness() const {
    if (status == "error") return SIZE_MAX;
    const ImageDiff* d = judged();
    size_t n = d ? d->overTolerance : 0;
    if (snapshotTies) n = snapshotTies->lighting;
    else if (tieRule) n += tieRule->lighting;
    n = std::min(n, SIZE_MAX / 8);
    if (status == "fail") return SIZE_MAX / 2 + n;
    if (status == "warn") return SIZE_MAX / 4 + n;
    return n;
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
    nlohmann::json at = d.maxUlp ? nlohmann::json{{"x", d.x}, {"y", d.y}} : nlohmann::json(nullptr);
    return {{"pixels", d.pixels}, {"bitIdentical", d.identical}, {"percentBitIdentical", d.percentIdentical()},
            {"maxAbs", d.maxAbs}, {"maxUlp", d.maxUlp},          {"maxUlpAt", at}};
}

nlohmann::json toJson(const CaseResult& c) {
    // Every key is present for every status; what does not apply is null (docs/ci.md).
    const bool rendered = c.width > 0;
    nlohmann::json j{{"name", c.name},
                     {"scene", c.key.scene},
                     {"sceneIndex", orNull(c.key.sceneIndex)},
                     {"camera", textOrNull(c.key.camera)},
                     {"cameraIndex", orNull(c.key.cameraIndex)},
                     {"frame", orNull(c.key.frame)},
                     {"status", c.status},
                     {"message", textOrNull(c.message)},
                     {"sizeMismatch", c.sizeMismatch},
                     {"width", rendered ? nlohmann::json(c.width) : nlohmann::json(nullptr)},
                     {"height", rendered ? nlohmann::json(c.height) : nlohmann::json(nullptr)},
                     {"vsVulkan", diffOrNull(c.vsVulkan)},
                     {"vsGl", diffOrNull(c.vsGl)},
                     {"glVsVulkanReference", diffOrNull(c.references)},
                     {"tieRule", diffOrNull(c.tieRule)},
                     {"float", diffOrNull(c.floatVsReference)},
                     {"vsGolden", diffOrNull(c.vsGolden)},
                     {"golden", textOrNull(c.goldenPath)},
                     {"goldenUpdate", textOrNull(c.goldenUpdate)},
                     {"traceCall", orNull(c.traceCall)},
                     {"importedScene", textOrNull(c.importedScene)},
                     {"vsSnapshot", diffOrNull(c.vsSnapshot)},
                     {"glVsSnapshot", diffOrNull(c.glVsSnapshot)},
                     {"snapshotTieRule", diffOrNull(c.snapshotTies)},
                     {"coverage", diffOrNull(c.coverage)},
                     {"approximate", textOrNull(c.approximate)}};
    if (c.vsSnapshot) {
        nlohmann::json ties = nlohmann::json::array();
        for (const PixelDelta& p : c.tiePixels)
            ties.push_back({{"x", p.x}, {"y", p.y}, {"delta", {p.delta[0], p.delta[1], p.delta[2], p.delta[3]}}});
        j["tieRulePixels"] = ties;
    } else {
        j["tieRulePixels"] = nullptr;
    }
    j["timingsMs"] = {{"lampa", orNull(c.lampaMs)},
                      {"referenceGl", orNull(c.referenceGlMs)},
                      {"referenceVulkan", orNull(c.referenceVulkanMs)}};
    j["validationMessages"] = c.validationMessages;
    j["images"] = {{"lampa", textOrNull(c.lampaPng)},          {"referenceGl", textOrNull(c.referenceGlPng)},
                   {"referenceVulkan", textOrNull(c.referenceVulkanPng)}, {"diffGl", textOrNull(c.diffGlPng)},
                   {"diffVulkan", textOrNull(c.diffVulkanPng)},          {"diffGolden", textOrNull(c.diffGoldenPng)},
                   {"snapshot", textOrNull(c.snapshotPng)},              {"diffSnapshot", textOrNull(c.diffSnapshotPng)}};
    return j;
}

nlohmann::json toJson(const gl_import::FrameCoverage& f) {
    nlohmann::json kinds = nlohmann::json::array();
    for (const gl_import::RefusalKind& k : f.refusals)
        kinds.push_back({{"function", k.function}, {"reason", k.reason}, {"count", k.count}, {"firstCall", k.firstCall}});
    return {{"frame", f.frame}, {"firstCall", f.firstCall}, {"lastCall", f.lastCall}, {"calls", f.calls},
            {"draws", f.draws}, {"refusals", kinds}, {"unlistedRefusals", f.unlisted}};
}

nlohmann::json resultsJson(const RunInfo& run, const std::vector<CaseResult>& cases) {
    nlohmann::json list = nlohmann::json::array();
    for (const CaseResult* c : worstFirst(cases)) list.push_back(toJson(*c));
    const SuiteOutcome s = outcomeOf(cases);
    const bool golden = run.mode == "golden";
    return {{"schemaVersion", kResultsSchemaVersion},
            {"tool", "lampa compare"},
            {"lampaVersion", lampaVersion()},
            {"mode", run.mode},
            {"device",
             {{"vulkan", textOrNull(run.vulkanDevice)},
              {"vulkanDriver", textOrNull(run.vulkanDriver)},
              {"reference", textOrNull(run.referenceRenderer)},
              {"GL_RENDERER", textOrNull(run.glRenderer)},
              {"GL_VERSION", textOrNull(run.glVersion)}}},
            {"convention", golden ? nlohmann::json(nullptr) : nlohmann::json(run.convention)},
            {"goldenDir", textOrNull(run.goldenDir)},
            {"trace", textOrNull(run.trace)},
            {"snapshotter", textOrNull(run.snapshotter)},
            {"coverage", textOrNull(run.coverage)},
            {"skipUnsupported", run.skipUnsupported},
            {"tolerance", run.tolerance},
            {"maxFraction", run.maxFraction},
            {"warnTolerance", run.warnTolerance},
            {"warnFraction", run.warnFraction},
            {"size", run.size ? nlohmann::json{{"width", (*run.size)[0]}, {"height", (*run.size)[1]}}
                              : nlohmann::json(nullptr)},
            {"background", orNull(run.background)},
            {"float", run.floatCompared},
            {"shard", {{"index", run.shard.index + 1}, {"count", run.shard.count}, {"totalCases", run.totalCases}}},
            {"summary", {{"cases", cases.size()}, {"pass", s.pass}, {"warn", s.warn}, {"fail", s.fail}, {"error", s.error},
                         {"approximate", s.approximate}}},
            {"cases", list}};
}

std::vector<const CaseResult*> worstFirst(const std::vector<CaseResult>& cases) {
    std::vector<const CaseResult*> out;
    for (const CaseResult& c : cases) out.push_back(&c);
    std::stable_sort(out.begin(), out.end(),
                     [](const CaseResult* a, const CaseResult* b) { return a->badness() > b->badness(); });
    return out;
}

}  // namespace lampa::compare
