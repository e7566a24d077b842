// Results of comparing lampa (Vulkan) with the reference: one CaseResult per scene x camera, written as
// results.json (machines) and report.html (people).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/image_compare.h"

namespace lampa::compare {

struct CaseResult {
    std::string scene;   // the scene file as given
    std::string camera;  // camera name
    int cameraIndex = -1;
    std::string status = "error";  // "pass" | "fail" | "error"
    std::string message;           // error text, or why it failed
    int width = 0, height = 0;

    std::optional<ImageDiff> vsGl;        // reference (gl convention) -> lampa
    std::optional<ImageDiff> vsVulkan;    // reference (vulkan convention) -> lampa
    std::optional<ImageDiff> references;  // reference gl -> reference vulkan: the tie pixels themselves
    std::optional<TieRuleCounts> tieRule; // only when both conventions were drawn
    std::optional<FloatDiff> floatVsReference;  // RGBA32F, against the judged convention

    double lampaMs = 0, referenceGlMs = 0, referenceVulkanMs = 0;
    int validationMessages = 0;

    // Images, relative to the output folder (empty when not written).
    std::string lampaPng, referenceGlPng, referenceVulkanPng, diffGlPng, diffVulkanPng;

    // Sort key: errors, then failures, then by differing pixels against the judged reference.
    size_t badness() const;
};

struct RunInfo {
    std::string vulkanDevice, vulkanDriver;     // HeadlessRenderer::deviceInfo()
    std::string referenceRenderer, glRenderer, glVersion;
    std::string convention;  // judged convention: "vulkan", "gl" or "both" (judged against vulkan)
    int tolerance = 0;
    double maxFraction = 0;
};

nlohmann::json toJson(const ImageDiff& d);
nlohmann::json toJson(const TieRuleCounts& t);
nlohmann::json toJson(const FloatDiff& d);
nlohmann::json toJson(const CaseResult& c);
nlohmann::json resultsJson(const RunInfo& run, const std::vector<CaseResult>& cases);

// Worst first; stable for equal badness.
std::vector<const CaseResult*> worstFirst(const std::vector<CaseResult>& cases);

// A self-contained HTML page (relative image paths, no scripts from anywhere: opens from file://).
std::string reportHtml(const RunInfo& run, const std::vector<CaseResult>& cases);

// Writes text atomically (temporary file renamed over `path`). Throws OutputError.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace lampa::compare
