// Results of a scene suite: one CaseResult per scene x camera, written as results.json (machines, the
// contract of docs/ci.md and docs/schema/compare-results.schema.json), report.html (people) and, when asked,
// JUnit XML (compare/junit_xml.h).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compare/case_list.h"
#include "gl_import/trace_coverage.h"
#include "image/image_compare.h"

namespace lampa::compare {

// results.json and the two-PNG JSON: bumped when a key changes meaning or goes away (adding keys does not).
// 3: "status" of a case whose scene is approximate is never "pass" (see CaseResult::approximate).
inline constexpr int kResultsSchemaVersion = 3;
// Pixels named one by one in a case's JSON (tie-rule pixels of trace mode).
inline constexpr size_t kNamedPixels = 1000;

struct CaseResult {
    std::string name;  // stable case name (compare/case_list.h)
    CaseKey key;
    std::string status = "error";  // "pass" | "warn" | "fail" | "error"; warn passes (exit 0)
    std::string message;           // why it failed, warned or is an error ("" when it passed)
    bool sizeMismatch = false;     // failed because the judged image (a golden) is another size
    int width = 0, height = 0;     // 0: nothing rendered

    std::optional<ImageDiff> vsGl;        // reference (gl convention) -> lampa
    std::optional<ImageDiff> vsVulkan;    // reference (vulkan convention) -> lampa
    std::optional<ImageDiff> references;  // reference gl -> reference vulkan: the tie pixels themselves
    std::optional<TieRuleCounts> tieRule; // only when both conventions were drawn
    std::optional<FloatDiff> floatVsReference;  // RGBA32F, against the judged convention
    std::optional<ImageDiff> vsGolden;    // golden -> lampa (golden mode)
    std::string goldenPath;               // golden mode: DIR/<name>.png, as it would be read
    std::string goldenUpdate;             // --update-golden: "new" | "changed" | "unchanged"
    // Trace mode (`lampa compare TRACE --frames`): the program's own pixels, glretrace's snapshot of the frame.
    // RGB only (a snapshot has no alpha): alpha is not compared in these three.
    std::optional<ImageDiff> vsSnapshot;       // snapshot -> lampa (judged, tie-rule pixels aside)
    std::optional<ImageDiff> glVsSnapshot;     // snapshot -> reference (gl convention): the import itself
    std::optional<TieRuleCounts> snapshotTies; // lampa's differences from the snapshot, classified
    std::vector<PixelDelta> tiePixels;         // the tie-rule pixels, each named (at most kNamedPixels)
    std::optional<uint64_t> traceCall;         // the frame's last call (its swap)
    // Trace mode: what lampa refuses or skips in this frame (trace-info --coverage's rows for it).
    std::optional<gl_import::FrameCoverage> coverage;
    // The scene is approximate (import-trace / compare TRACE --skip-unsupported skipped calls): Scene::approximate.
    // Such a case is never a plain pass: its pixels are judged, a "pass" is reported as "warn" (docs/ci.md).
    std::string approximate;

    std::optional<double> lampaMs, referenceGlMs, referenceVulkanMs;
    int validationMessages = 0;

    // Images, relative to the output folder (empty when not written).
    std::string lampaPng, referenceGlPng, referenceVulkanPng, diffGlPng, diffVulkanPng, diffGoldenPng;
    std::string snapshotPng, diffSnapshotPng, importedScene;  // trace mode; importedScene: the imported .gltf

    // The diff the status was judged on: snapshot, else golden, else vulkan-convention, else gl-convention;
    // null for errors.
    const ImageDiff* judged() const;
    // Sort key: errors, then failures, then warnings, then by differing pixels against the judged image.
    size_t badness() const;
};

struct RunInfo {
    std::string mode = "reference";              // "reference" (lampa vs GL) | "golden" | "trace"
    std::string vulkanDevice, vulkanDriver;      // HeadlessRenderer::deviceInfo()
    std::string referenceRenderer, glRenderer, glVersion;  // empty in golden mode
    std::string convention;  // judged convention: "vulkan", "gl" or "both" (judged against vulkan); "" golden
    std::string goldenDir;   // golden mode
    std::string trace;       // trace mode: the apitrace file
    std::string snapshotter; // trace mode: how the snapshots were taken (the glretrace command)
    std::string coverage;    // trace mode: trace-info --coverage's summary line over the frames read
    bool skipUnsupported = false;  // trace mode: --skip-unsupported (refused calls skipped, scenes approximate)
    int tolerance = 0, warnTolerance = 0;
    double maxFraction = 0, warnFraction = 0;
    // The frame every case was drawn with, when the command line fixed it: --size, --background (unset:
    // each scene's own, else the defaults); --float: RGBA32F compared too. Shards of one run agree on these.
    std::optional<std::array<int, 2>> size;
    std::optional<std::array<float, 4>> background;
    bool floatCompared = false;
    Shard shard;
    size_t totalCases = 0;   // cases of the whole run (every shard)
};

// A run's counts and its exit code, from its cases (a run, or the shards merged).
struct SuiteOutcome {
    size_t cases = 0, pass = 0, warn = 0, fail = 0, error = 0, sizeMismatch = 0;
    size_t approximate = 0;   // cases of approximate scenes (whatever their status)
    size_t failedExact = 0;   // failed cases whose scene is not approximate
    // The documented exit code (docs/ci.md): 2 when any case is an error, else 5 when a golden's size differs,
    // else 1 when a case of a whole (not approximate) scene failed, else 6 when any scene is approximate (its
    // pixels are no verdict on the program), else 0.
    int exitCode() const;
};
SuiteOutcome outcomeOf(const std::vector<CaseResult>& cases);

nlohmann::json toJson(const ImageDiff& d);
nlohmann::json toJson(const TieRuleCounts& t);
nlohmann::json toJson(const FloatDiff& d);
nlohmann::json toJson(const CaseResult& c);
nlohmann::json toJson(const gl_import::FrameCoverage& f);
nlohmann::json resultsJson(const RunInfo& run, const std::vector<CaseResult>& cases);
const char* lampaVersion();

// Worst first; stable for equal badness.
std::vector<const CaseResult*> worstFirst(const std::vector<CaseResult>& cases);

// A self-contained HTML page (relative image paths, one small inline script, nothing from anywhere else:
// opens from file://). `reportDir` is where it is written: golden images are linked relative to it.
std::string reportHtml(const RunInfo& run, const std::vector<CaseResult>& cases, const std::string& reportDir);

}  // namespace lampa::compare
