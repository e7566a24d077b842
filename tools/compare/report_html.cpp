// report.html: reference, lampa and diff side by side, worst case first. Plain HTML + CSS, relative paths.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "compare/compare_results.h"
#include "io/uri_text.h"
#include "io/utf8_text.h"

namespace lampa::compare {
namespace {

// Text and attribute values (HTML 13.1.2.3, 13.2.5.36-38): &, <, > and both quote kinds as references, so a
// value can close neither a double- nor a single-quoted attribute; bytes that are not UTF-8 (a file name on
// Linux) as U+FFFD, as the page declares UTF-8 (io/utf8_text.h).
std::string escape(const std::string& s) {
    std::string out;
    for (char c : toValidUtf8(s)) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out += c;
        }
    }
    return out;
}

// A file of the report (relative to its folder) as the value of href, src, data-a/-b or CSS url('...'): a
// relative URI that names exactly that file and can never be a scheme ("javascript:"), a query or a
// fragment (io/uri_text.h), then escaped for the attribute. Percent-encoding leaves no quote, parenthesis,
// backslash or blank to end a CSS url('...') either.
std::string fileUrl(const std::string& path) { return escape(relativePathUri(path)); }

// "#<id>" for a case's card: the fragment percent-encoded (the browser decodes it to find the id).
std::string fragmentUrl(const std::string& id) { return "#" + escape(uriPathSegment(toValidUtf8(id))); }

std::string diffSummary(const char* label, const ImageDiff& d) {
    char psnr[32] = "&infin;";
    if (!std::isinf(d.psnr)) std::snprintf(psnr, sizeof psnr, "%.1f dB", d.psnr);
    char buf[256];
    if (d.any.delta == 0)  // no worst pixel to name: no sentinel position
        std::snprintf(buf, sizeof buf, "%s: identical, %zu pixels", label, d.pixels);
    else
        std::snprintf(buf, sizeof buf, "%s: %zu of %zu pixels differ, max %d at (%d,%d), PSNR %s", label, d.differing,
                      d.pixels, d.any.delta, d.any.x, d.any.y, psnr);
    return buf;
}

std::string figure(const std::string& path, const std::string& caption) {
    if (path.empty()) return "";
    const std::string p = fileUrl(path);
    return "<figure><a href=\"" + p + "\"><img src=\"" + p + "\" alt=\"" + escape(caption) + "\"></a><figcaption>" +
           escape(caption) + "</figcaption></figure>";
}

}  // namespace

namespace {

// The worst pixel magnified: 8x crops (CSS background of the full image, nothing extra written) of each image
// around the judged diff's worst pixel.
std::string worstCrop(const CaseResult& c, const std::string& goldenPng) {
    const ImageDiff* d = c.judged();
    if (!d || d->any.delta == 0) return "";
    char pos[160];
    const int zoom = 8, box = 128;
    std::snprintf(pos, sizeof pos, "background-size:%dpx %dpx;background-position:%dpx %dpx", d->width * zoom,
                  d->height * zoom, box / 2 - d->any.x * zoom - zoom / 2, box / 2 - d->any.y * zoom - zoom / 2);
    std::string h = "<div class=\"crops\">worst pixel (" + std::to_string(d->any.x) + "," + std::to_string(d->any.y) +
                    "), delta " + std::to_string(d->any.delta) + ", 8&times;:<br>";
    const std::string ref = !c.snapshotPng.empty()          ? c.snapshotPng
                            : !c.referenceVulkanPng.empty() ? c.referenceVulkanPng
                            : !c.referenceGlPng.empty()     ? c.referenceGlPng
                                                            : goldenPng;
    const char* refLabel = !c.snapshotPng.empty() ? "snapshot" : ref == goldenPng ? "golden" : "reference";
    const std::string diff = !c.diffSnapshotPng.empty() ? c.diffSnapshotPng
                             : !c.diffGoldenPng.empty() ? c.diffGoldenPng
                             : !c.diffVulkanPng.empty() ? c.diffVulkanPng : c.diffGlPng;
    const std::pair<std::string, const char*> imgs[] = {
        {ref, refLabel}, {c.lampaPng, "lampa"}, {diff, "diff"}};
    for (const auto& [path, label] : imgs) {
        if (path.empty()) continue;
        h += std::string("<figure><div class=\"crop\" style=\"background-image:url('") + fileUrl(path) + "');" + pos +
             "\"></div><figcaption>" + label + "</figcaption></figure>";
    }
    return h + "</div>\n";
}

std::string num(double v, const char* fmt) {
    char buf[48];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

// An approximate scene's case (calls skipped): a badge beside its status wherever the status is shown.
std::string approximateBadge(const std::string& why) {
    if (why.empty()) return "";
    return " <span class=\"badge\" title=\"" + escape(why) + "\">approximate</span>";
}

// Trace mode: what lampa refuses or skips in the frame, one line per kind (trace-info --coverage's rows).
std::string coverageText(const gl_import::FrameCoverage& f) {
    std::string t = "coverage of frame " + std::to_string(f.frame) + " (calls " + std::to_string(f.firstCall) + "-" +
                    std::to_string(f.lastCall) + "): " + std::to_string(f.calls) + " calls, " + std::to_string(f.draws) +
                    " draws lampa imports, ";
    if (f.refusals.empty() && !f.unlisted) return t + "nothing refused or skipped\n";
    t += std::to_string(f.refusals.size()) + (f.refusals.size() == 1 ? " kind" : " kinds") + " of call refused or skipped:\n";
    for (const gl_import::RefusalKind& k : f.refusals)
        t += "  " + escape(k.function) + ": " + escape(k.reason) + " \u00d7" + std::to_string(k.count) + ", first at call " +
             std::to_string(k.firstCall) + "\n";
    if (f.unlisted) t += "  and " + std::to_string(f.unlisted) + " more, not listed\n";
    return t;
}

std::string summaryTable(const std::vector<const CaseResult*>& cases) {
    std::string h = "<table id=\"summary\"><thead><tr><th data-k=\"0\">case</th><th data-k=\"1\">status</th>"
                    "<th data-k=\"2\">differing pixels</th><th data-k=\"3\">max delta</th><th data-k=\"4\">PSNR dB</th>"
                    "</tr></thead><tbody>\n";
    for (const CaseResult* c : cases) {
        const ImageDiff* d = c->judged();
        h += "<tr class=\"" + escape(c->status) + "\"><td><a href=\"" + fragmentUrl(c->name) + "\">" + escape(c->name) +
             "</a></td><td>" + escape(c->status) + approximateBadge(c->approximate) + "</td>";
        if (d)
            h += "<td>" + std::to_string(d->differing) + "</td><td>" + std::to_string(d->any.delta) + "</td><td>" +
                 (std::isinf(d->psnr) ? std::string("&infin;") : num(d->psnr, "%.1f")) + "</td>";
        else
            h += "<td></td><td></td><td></td>";
        h += "</tr>\n";
    }
    return h + "</tbody></table>\n";
}

// Filter by status and sort by column; one file, no external script.
const char* const kScript = R"(<script>
function show(s){document.querySelectorAll('.case,#summary tbody tr').forEach(function(e){
 e.style.display=(s=='all'||e.classList.contains(s)||(s=='bad'&&!e.classList.contains('pass')))?'':'none';});}
document.querySelectorAll('#summary th').forEach(function(th){th.onclick=function(){
 var k=+th.dataset.k,b=th.parentNode.parentNode.nextSibling,rows=[].slice.call(document.querySelectorAll('#summary tbody tr'));
 var dir=th.dataset.d=th.dataset.d=='1'?'-1':'1';
 rows.sort(function(x,y){var a=x.cells[k].textContent,c=y.cells[k].textContent,na=parseFloat(a),nc=parseFloat(c);
  var r=(isNaN(na)||isNaN(nc))?a.localeCompare(c):na-nc;return r*dir;});
 var tb=document.querySelector('#summary tbody');rows.forEach(function(r){tb.appendChild(r);});};});
function onion(r){r.parentNode.querySelector('img.top').style.opacity=r.value/100;}
function flip(id){var e=document.getElementById(id);var a=e.dataset.a,b=e.dataset.b;e.src=(e.getAttribute('src')==a)?b:a;}
</script>
)";

// The golden a case was judged against (or written), as a link from the report's folder; "" when none was.
std::string goldenLink(const CaseResult& c, const std::string& reportDir) {
    if (c.goldenPath.empty() || (!c.vsGolden && c.goldenUpdate.empty())) return "";
    std::error_code ec;
    const std::filesystem::path golden = std::filesystem::absolute(c.goldenPath, ec);
    const std::filesystem::path dir = std::filesystem::absolute(reportDir.empty() ? "." : reportDir, ec);
    if (ec) return "";
    return golden.lexically_normal().lexically_relative(dir.lexically_normal()).generic_string();
}

}  // namespace

std::string reportHtml(const RunInfo& run, const std::vector<CaseResult>& cases, const std::string& reportDir) {
    const SuiteOutcome counts = outcomeOf(cases);
    const size_t pass = counts.pass, warn = counts.warn, fail = counts.fail, error = counts.error;
    const bool golden = run.mode == "golden";
    std::string h =
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>lampa compare</title><style>\n"
        "body{font:14px sans-serif;margin:1em;background:#fafafa}"
        ".case{border:1px solid #ccc;background:#fff;margin:0 0 1em;padding:.5em}"
        ".pass h2{color:#176117}.warn h2{color:#8a5d00}.fail h2{color:#a11}.error h2{color:#a11;font-style:italic}"
        "h2{font-size:15px;margin:.2em 0}figure{display:inline-block;margin:0 .5em 0 0;text-align:center;vertical-align:top}"
        "img{width:256px;image-rendering:pixelated;border:1px solid #999;background:#888}"
        ".crop{width:128px;height:128px;image-rendering:pixelated;border:1px solid #999;background-repeat:no-repeat;"
        "background-color:#888}.crops{font-size:12px;margin:.3em 0}"
        "figcaption{font-size:12px}.nums{font:12px monospace;white-space:pre-wrap}"
        "#summary{border-collapse:collapse;margin:.5em 0 1em}#summary td,#summary th{border:1px solid #ccc;"
        "padding:2px 6px;font:12px monospace}#summary th{cursor:pointer;background:#eee}"
        "tr.fail td:nth-child(2),tr.error td:nth-child(2){color:#a11;font-weight:bold}tr.warn td:nth-child(2){color:#8a5d00}"
        ".legend span{display:inline-block;padding:0 .5em;margin-right:.2em;font:12px monospace}"
        ".stack{position:relative;display:inline-block}.stack img.top{position:absolute;left:0;top:0}"
        ".onion input{display:block;width:256px}"
        ".badge{display:inline-block;padding:0 .4em;border-radius:3px;background:#8a5d00;color:#fff;font:bold 11px "
        "sans-serif;vertical-align:middle}"
        "</style></head><body>\n<h1>lampa compare</h1>\n<p>";
    h += std::to_string(pass) + " pass, " + std::to_string(warn) + " warn, " + std::to_string(fail) + " fail, " +
         std::to_string(error) + " error of " + std::to_string(cases.size()) + " cases";
    if (counts.approximate)
        h += " (" + std::to_string(counts.approximate) + approximateBadge("calls skipped") +
             ": scenes with skipped calls, --skip-unsupported; their pixels are no verdict on the program)";
    if (run.shard.count > 1)
        h += " (shard " + std::to_string(run.shard.index + 1) + "/" + std::to_string(run.shard.count) + " of " +
             std::to_string(run.totalCases) + ")";
    const bool trace = run.mode == "trace";
    h += ". Judged against " +
         (trace ? "the program's own pixels (" + escape(run.snapshotter) + " of " + escape(run.trace) +
                      "), tie-rule pixels aside"
          : golden ? "the goldens in " + escape(run.goldenDir)
                 : "the " + escape(run.convention == "gl" ? "gl" : "vulkan") + "-convention reference") +
         ", tolerance " + std::to_string(run.tolerance) + ", max fraction " + num(run.maxFraction, "%g") +
         " (warn: " + std::to_string(run.warnTolerance) + ", " + num(run.warnFraction, "%g") + ").<br>Vulkan: " +
         (run.vulkanDevice.empty() ? std::string("not started (no case was drawn)")
                                   : escape(run.vulkanDevice) + " (" + escape(run.vulkanDriver) + ")");
    if (!golden)
        h += "<br>Reference: " + escape(run.referenceRenderer) + ", " + escape(run.glRenderer) + ", " +
             escape(run.glVersion);
    if (!run.coverage.empty())
        h += "<br>Coverage (lampa trace-info --coverage): " + escape(run.coverage) +
             (run.skipUnsupported ? "<br>--skip-unsupported: refused calls were skipped" : "");
    h += "</p>\n<p>show: <button onclick=\"show('all')\">all</button> <button onclick=\"show('bad')\">failures only"
         "</button> <button onclick=\"show('pass')\">pass</button> <button onclick=\"show('warn')\">warn</button> "
         "<button onclick=\"show('fail')\">fail</button> <button onclick=\"show('error')\">error</button> "
         "(click a column to sort)</p>\n";
    const std::vector<const CaseResult*> sorted = worstFirst(cases);
    h += summaryTable(sorted);
    h += "<p class=\"legend\">diff colours (largest channel delta, 1/255): ";
    const std::pair<int, const char*> stops[] = {{1, "1"}, {2, "2-3"}, {4, "4-7"}, {8, "8-15"}, {16, "16-63"}, {64, "64+"}};
    for (const auto& [d, label] : stops) {
        const auto c = heatColor(d);
        char css[64];
        std::snprintf(css, sizeof css, "background:rgb(%d,%d,%d)", c[0], c[1], c[2]);
        h += std::string("<span style=\"") + css + "\">" + label + "</span>";
    }
    const std::string against = run.mode == "golden" ? "golden" : run.mode == "trace" ? "snapshot" : "reference";
    h += " identical pixels: dimmed grey of the " + against + ". Click an image for full size; the A/B image flips "
         "between lampa and the " + against + " when clicked.</p>\n";

    size_t n = 0;
    for (const CaseResult* c : sorted) {
        ++n;
        h += "<div class=\"case " + escape(c->status) + "\" id=\"" + escape(c->name) + "\"><h2>" + escape(c->status) +
             ": " + escape(c->name) + approximateBadge(c->approximate) + "</h2>\n";
        std::string nums = "scene " + escape(c->key.scene);
        if (c->key.sceneIndex) nums += " [" + std::to_string(*c->key.sceneIndex) + "]";
        if (!c->key.camera.empty()) nums += ", camera \"" + escape(c->key.camera) + "\"";
        nums += "\n";
        if (!c->message.empty()) nums += escape(c->message) + "\n";
        if (c->traceCall) nums += "frame " + std::to_string(c->key.frame.value_or(0)) + ", up to call " +
                                  std::to_string(*c->traceCall) + (c->importedScene.empty() ? "" : ", imported as " +
                                  escape(c->importedScene)) + "\n";
        if (c->coverage) nums += coverageText(*c->coverage);
        if (c->vsSnapshot) nums += diffSummary("lampa vs snapshot (RGB)        ", *c->vsSnapshot) + "\n";
        if (c->glVsSnapshot) nums += diffSummary("reference gl vs snapshot (RGB) ", *c->glVsSnapshot) + "\n";
        if (c->snapshotTies) {
            nums += "vs snapshot: tie-rule pixels " + std::to_string(c->snapshotTies->tieRule) + ", other " +
                    std::to_string(c->snapshotTies->lighting);
            for (size_t i = 0; i < c->tiePixels.size() && i < 8; ++i)
                nums += std::string(i ? " " : ": ") + "(" + std::to_string(c->tiePixels[i].x) + "," +
                        std::to_string(c->tiePixels[i].y) + ")";
            if (c->tiePixels.size() > 8) nums += " ... (all in results.json)";
            nums += "\n";
        }
        if (c->vsGolden) nums += diffSummary("vs golden                      ", *c->vsGolden) + "\n";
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
        if (c->lampaMs) {
            nums += "timings: lampa " + num(*c->lampaMs, "%.1f") + " ms";
            if (c->referenceGlMs) nums += ", reference gl " + num(*c->referenceGlMs, "%.1f") + " ms";
            if (c->referenceVulkanMs) nums += ", reference vulkan " + num(*c->referenceVulkanMs, "%.1f") + " ms";
        }
        h += "<div class=\"nums\">" + nums + "</div>\n";
        const std::string goldenPng = goldenLink(*c, reportDir);
        h += worstCrop(*c, goldenPng);
        const std::string ref = !c->snapshotPng.empty()          ? c->snapshotPng
                                : !c->referenceVulkanPng.empty() ? c->referenceVulkanPng
                                : !c->referenceGlPng.empty()     ? c->referenceGlPng
                                                                 : goldenPng;
        const char* other = !c->snapshotPng.empty() ? "snapshot"
                            : c->referenceVulkanPng.empty() && c->referenceGlPng.empty() ? "golden"
                                                                                           : "reference";
        if (!ref.empty() && !c->lampaPng.empty()) {
            const std::string id = "ab" + std::to_string(n);
            h += "<figure><img id=\"" + id + "\" src=\"" + fileUrl(c->lampaPng) + "\" data-a=\"" + fileUrl(c->lampaPng) +
                 "\" data-b=\"" + fileUrl(ref) + "\" onclick=\"flip('" + id + "')\" alt=\"A/B\"><figcaption>A/B: click "
                 "to flip lampa / " + std::string(other) +
                 "</figcaption></figure>";
            // Onion skin: lampa over the other image, its opacity on a slider (0: the other, 100: lampa).
            h += "<figure class=\"onion\"><div class=\"stack\"><img src=\"" + fileUrl(ref) + "\" alt=\"" + other +
                 "\"><img class=\"top\" src=\"" + fileUrl(c->lampaPng) + "\" alt=\"lampa (onion skin)\" style=\"opacity:0.5\">"
                 "</div><input type=\"range\" min=\"0\" max=\"100\" value=\"50\" aria-label=\"onion skin\" "
                 "oninput=\"onion(this)\"><figcaption>onion skin: " + std::string(other) + " &larr; &rarr; lampa</figcaption>"
                 "</figure>";
        }
        if (!c->snapshotPng.empty())  // trace mode: snapshot | lampa | heat map first
            h += figure(c->snapshotPng, "snapshot (the program, glretrace)") + figure(c->lampaPng, "lampa") +
                 figure(c->diffSnapshotPng, "diff vs snapshot");
        h += figure(c->referenceVulkanPng, "reference (vulkan convention)") +
             (c->snapshotPng.empty() ? figure(c->lampaPng, "lampa") : std::string()) +
             figure(c->diffVulkanPng, "diff vs vulkan convention") + figure(c->referenceGlPng, "reference (gl convention)") +
             figure(c->diffGlPng, "diff vs gl convention") + figure(goldenPng, "golden") +
             figure(c->diffGoldenPng, "diff vs golden");
        h += "</div>\n";
    }
    h += kScript;
    h += "</body></html>\n";
    return h;
}

}  // namespace lampa::compare
