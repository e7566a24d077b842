#include "compare/bench_report.h"

#include <cstdio>
#include <filesystem>

namespace lampa::bench {
namespace {

std::string format(const char* fmt, auto... args) {
    char buf[512];
    std::snprintf(buf, sizeof buf, fmt, args...);
    return buf;
}

std::string shortName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

nlohmann::json statJson(const Stat& s) { return {{"median_ms", s.medianMs}, {"min_ms", s.minMs}}; }

}  // namespace

std::string benchTable(const BenchResult& r) {
    const BenchOptions& o = r.options;
    std::string out = format("lampa bench: %dx%d, %d frame(s) of each after %d warm-up, interleaved; medians\n",
                             o.width, o.height, o.frames, o.warmup);
    out += "ratios, medians of back-to-back pairs (< 1: lampa faster; lit/unlit 1.10 = lighting costs 10%)\n";
    out += format("%-22s %-12s %11s %10s %12s\n", "scene", "camera", "lampa/ref", "lit/unlit", "min/min ref");
    for (const CaseResult& c : r.cases)
        out += format("%-22s %-12s %10.2fx %9.2fx %11.2fx\n", shortName(c.scene).c_str(), c.camera.c_str(),
                      c.lampaOverReference, c.litOverUnlit, c.minOverMin);
    out += "\nper frame, ms (median / min): draw + readback into an owned image\n";
    out += format("%-22s %-12s %6s %9s %15s %15s %15s %22s\n", "scene", "camera", "draws", "triangles", "lampa",
                  "reference", "lampa unlit", "lampa plan/record/wait");
    for (const CaseResult& c : r.cases)
        out += format("%-22s %-12s %6zu %9zu %7.2f /%6.2f %7.2f /%6.2f %7.2f /%6.2f %7.2f /%5.2f /%6.2f\n",
                      shortName(c.scene).c_str(), c.camera.c_str(), c.draws, c.triangles, c.lampa.medianMs,
                      c.lampa.minMs, c.reference.medianMs, c.reference.minMs, c.unlit.medianMs, c.unlit.minMs,
                      c.planMs, c.recordMs, c.waitMs);
    bool counted = false;
    for (const CaseResult& c : r.cases) counted = counted || c.lampaVertexInvocations || c.referenceVertexInvocations;
    if (counted) {
        out += "\nvertex-shader invocations per frame (--vertex-count; each vertex once = the vertices column)\n";
        out += format("%-22s %-12s %9s %12s %12s %10s %10s\n", "scene", "camera", "vertices", "lampa", "reference",
                      "lampa/vtx", "ref/vtx");
        for (const CaseResult& c : r.cases) {
            const double v = c.vertices ? double(c.vertices) : 1.0;
            const auto n = [](const std::optional<uint64_t>& x) { return x ? double(*x) : -1.0; };
            out += format("%-22s %-12s %9zu %12.0f %12.0f %9.2fx %9.2fx\n", shortName(c.scene).c_str(),
                          c.camera.c_str(), c.vertices, n(c.lampaVertexInvocations), n(c.referenceVertexInvocations),
                          n(c.lampaVertexInvocations) / v, n(c.referenceVertexInvocations) / v);
        }
    }
    out += "\nstart-up, ms: load, instance, device, upload, pipeline, first frame, readback, encode | reference: context, first frame\n";
    for (const Startup& s : r.startup)
        out += format("%-22s %6.1f %6.1f %6.1f %6.1f %6.1f %6.1f %6.1f %6.1f | %6.1f %6.1f\n",
                      shortName(s.scene).c_str(), s.loadMs, s.instanceMs, s.deviceMs, s.uploadMs, s.pipelineMs,
                      s.firstFrameMs, s.readbackMs, s.encodeMs, s.referenceContextMs, s.referenceFirstFrameMs);
    out += format("\npeak RSS: %.1f MiB lampa alone (first scene, before the reference starts), %.1f MiB at the end (both)\n",
                  r.lampaPeakRssMib, r.peakRssMib);
    out += "lampa: " + r.device + "\nreference: " + r.reference + "\n";
    return out;
}

nlohmann::json benchJson(const BenchResult& r) {
    nlohmann::json j;
    j["schema"] = "lampa-bench/1";
    j["size"] = {r.options.width, r.options.height};
    j["frames"] = r.options.frames;
    j["warmup"] = r.options.warmup;
    j["device"] = r.device;
    j["reference"] = r.reference;
    j["cases"] = nlohmann::json::array();
    for (const CaseResult& c : r.cases)
        j["cases"].push_back({{"scene", c.scene},
                              {"camera", c.camera},
                              {"draws", c.draws},
                              {"triangles", c.triangles},
                              {"vertices", c.vertices},
                              {"vertex_invocations",
                               c.lampaVertexInvocations || c.referenceVertexInvocations
                                   ? nlohmann::json{{"lampa", c.lampaVertexInvocations ? nlohmann::json(*c.lampaVertexInvocations) : nlohmann::json()},
                                                    {"reference", c.referenceVertexInvocations ? nlohmann::json(*c.referenceVertexInvocations) : nlohmann::json()}}
                                   : nlohmann::json()},
                              {"lampa_over_reference", c.lampaOverReference},
                              {"lit_over_unlit", c.litOverUnlit},
                              {"min_over_min_reference", c.minOverMin},
                              {"lampa", statJson(c.lampa)},
                              {"reference", statJson(c.reference)},
                              {"lampa_unlit", statJson(c.unlit)},
                              {"lampa_split_ms", {{"plan", c.planMs}, {"record", c.recordMs}, {"wait", c.waitMs}}}});
    j["startup"] = nlohmann::json::array();
    for (const Startup& s : r.startup)
        j["startup"].push_back({{"scene", s.scene},
                                {"load_ms", s.loadMs},
                                {"instance_ms", s.instanceMs},
                                {"device_ms", s.deviceMs},
                                {"upload_ms", s.uploadMs},
                                {"pipeline_ms", s.pipelineMs},
                                {"first_frame_ms", s.firstFrameMs},
                                {"readback_ms", s.readbackMs},
                                {"encode_ms", s.encodeMs},
                                {"reference_context_ms", s.referenceContextMs},
                                {"reference_first_frame_ms", s.referenceFirstFrameMs}});
    j["peak_rss_mib"] = {{"lampa", r.lampaPeakRssMib}, {"process", r.peakRssMib}};
    return j;
}

}  // namespace lampa::bench
