// report.html: reference, lampa and diff side by side, worst case first. Plain HTML + CSS, relative paths.
#include <cmath>
#include <cstdio>
#include <string>

#include "compare/compare_results.h"

namespace lampa::compare {
namespace {

std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string diffSummary(const char* label, const ImageDiff& d) {
    char psnr[32] = "&infin;";
    if (!std::isinf(d.psnr)) std::snprintf(psnr, sizeof psnr, "%.1f dB", d.psnr);
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s: %zu of %zu pixels differ, max %d at (%d,%d), PSNR %s", label, d.differing,
                  d.pixels, d.any.delta, d.any.x, d.any.y, psnr);
    return buf;
}

std::string figure(const std::string& path, const std::string& caption) {
    if (path.empty()) return "";
    const std::string p = escape(path);
    return "<figure><a href=\"" + p + "\"><img src=\"" + p + "\" alt=\"" + escape(caption) + "\"></a><figcaption>" +
           escape(caption) + "</figcaption></figure>";
}

}  // namespace

std::string reportHtml(const RunInfo& run, const std::vector<CaseResult>& cases) {
    size_t pass = 0;
    for (const CaseResult& c : cases) pass += c.status == "pass";
    std::string h =
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>lampa compare</title><style>\n"
        "body{font:14px sans-serif;margin:1em;background:#fafafa}"
        ".case{border:1px solid #ccc;background:#fff;margin:0 0 1em;padding:.5em}"
        ".pass h2{color:#176117}.fail h2{color:#a11}.error h2{color:#a11;font-style:italic}"
        "h2{font-size:15px;margin:.2em 0}figure{display:inline-block;margin:0 .5em 0 0;text-align:center}"
        "img{width:256px;image-rendering:pixelated;border:1px solid #999;background:#888}"
        "figcaption{font-size:12px}.nums{font:12px monospace;white-space:pre-wrap}"
        ".legend span{display:inline-block;padding:0 .5em;margin-right:.2em;font:12px monospace}"
        "</style></head><body>\n<h1>lampa compare</h1>\n<p>";
    h += std::to_string(pass) + " of " + std::to_string(cases.size()) + " cases pass. Judged against the " +
         escape(run.convention == "gl" ? "gl" : "vulkan") + "-convention reference, tolerance " +
         std::to_string(run.tolerance) + ", max fraction " + std::to_string(run.maxFraction) + ".<br>Vulkan: " +
         escape(run.vulkanDevice) + " (" + escape(run.vulkanDriver) + ")<br>Reference: " + escape(run.referenceRenderer) +
         ", " + escape(run.glRenderer) + ", " + escape(run.glVersion) + "</p>\n";
    h += "<p class=\"legend\">diff colours (largest channel delta, 1/255): ";
    const std::pair<int, const char*> stops[] = {{1, "1"}, {2, "2-3"}, {4, "4-7"}, {8, "8-15"}, {16, "16-63"}, {64, "64+"}};
    for (const auto& [d, label] : stops) {
        const auto c = heatColor(d);
        char css[64];
        std::snprintf(css, sizeof css, "background:rgb(%d,%d,%d)", c[0], c[1], c[2]);
        h += std::string("<span style=\"") + css + "\">" + label + "</span>";
    }
    h += " identical pixels: dimmed grey of the reference. Click an image for full size.</p>\n";

    for (const CaseResult* c : worstFirst(cases)) {
        h += "<div class=\"case " + escape(c->status) + "\"><h2>" + escape(c->status) + ": " + escape(c->scene) +
             " &mdash; camera " + std::to_string(c->cameraIndex) + " \"" + escape(c->camera) + "\"</h2>\n";
        std::string nums;
        if (!c->message.empty()) nums += escape(c->message) + "\n";
        if (c->vsVulkan) nums += diffSummary("vs vulkan-convention reference", *c->vsVulkan) + "\n";
        if (c->vsGl) nums += diffSummary("vs gl-convention reference    ", *c->vsGl) + "\n";
        if (c->tieRule)
            nums += "tie-rule pixels " + std::to_string(c->tieRule->tieRule) + ", lighting pixels " +
                    std::to_string(c->tieRule->lighting) + ", gl-only matches " + std::to_string(c->tieRule->glOnlyMatch) +
                    "\n";
        if (c->floatVsReference) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "RGBA32F: %.4f%% bit-identical, max %llu ULP\n",
                          c->floatVsReference->percentIdentical(), (unsigned long long)c->floatVsReference->maxUlp);
            nums += buf;
        }
        char t[128];
        std::snprintf(t, sizeof t, "timings: lampa %.1f ms, reference gl %.1f ms, vulkan %.1f ms", c->lampaMs,
                      c->referenceGlMs, c->referenceVulkanMs);
        nums += t;
        h += "<div class=\"nums\">" + nums + "</div>\n";
        h += figure(c->referenceVulkanPng, "reference (vulkan convention)") + figure(c->lampaPng, "lampa") +
             figure(c->diffVulkanPng, "diff vs vulkan convention") + figure(c->referenceGlPng, "reference (gl convention)") +
             figure(c->diffGlPng, "diff vs gl convention");
        h += "</div>\n";
    }
    h += "</body></html>\n";
    return h;
}

}  // namespace lampa::compare
