#include "compare/junit_xml.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace lampa::compare {

std::string xmlEscape(const std::string& text) {
    std::string out;
    for (char ch : text) {
        const unsigned char c = static_cast<unsigned char>(ch);
        switch (ch) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default: out += (c < 0x20 && c != '\t' && c != '\n' && c != '\r') ? '?' : ch;
        }
    }
    return out;
}

std::string junitXml(const RunInfo& run, const std::vector<CaseResult>& cases) {
    size_t failures = 0, errors = 0;
    double totalMs = 0;
    for (const CaseResult& c : cases) {
        failures += c.status == "fail";
        errors += c.status == "error";
        totalMs += c.lampaMs.value_or(0) + c.referenceGlMs.value_or(0) + c.referenceVulkanMs.value_or(0);
    }
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.3f", totalMs / 1000.0);
    std::string suiteName = "lampa compare (" + run.mode + ")";
    if (run.shard.count > 1)
        suiteName += " shard " + std::to_string(run.shard.index + 1) + "/" + std::to_string(run.shard.count);
    std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n";
    x += "  <testsuite name=\"" + xmlEscape(suiteName) + "\" tests=\"" + std::to_string(cases.size()) +
         "\" failures=\"" + std::to_string(failures) + "\" errors=\"" + std::to_string(errors) +
         "\" skipped=\"0\" time=\"" + seconds + "\">\n";
    // Sorted by case name, as the case list is: the same file for the same results in any order.
    std::vector<const CaseResult*> sorted;
    for (const CaseResult& c : cases) sorted.push_back(&c);
    std::stable_sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->name < b->name; });
    for (const CaseResult* c : sorted) {
        const double ms = c->lampaMs.value_or(0) + c->referenceGlMs.value_or(0) + c->referenceVulkanMs.value_or(0);
        std::snprintf(seconds, sizeof seconds, "%.3f", ms / 1000.0);
        x += "    <testcase classname=\"" + xmlEscape(std::filesystem::path(c->key.scene).stem().string()) +
             "\" name=\"" + xmlEscape(c->name) + "\" time=\"" + seconds + "\"";
        if (c->status == "pass") {
            x += "/>\n";
            continue;
        }
        x += ">\n";
        const std::string msg = xmlEscape(c->message);
        if (c->status == "fail")
            x += "      <failure message=\"" + msg + "\" type=\"" + (c->sizeMismatch ? "size" : "pixels") + "\">" +
                 msg + "</failure>\n";
        else if (c->status == "error")
            x += "      <error message=\"" + msg + "\" type=\"error\">" + msg + "</error>\n";
        else
            x += "      <system-out>warning: " + msg + "</system-out>\n";
        x += "    </testcase>\n";
    }
    x += "  </testsuite>\n</testsuites>\n";
    return x;
}

}  // namespace lampa::compare
