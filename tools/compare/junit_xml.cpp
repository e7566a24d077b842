#include "compare/junit_xml.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "io/utf8_text.h"

namespace lampa::compare {

namespace {

// XML 1.0 §2.2, production [2] Char: #x9 | #xA | #xD | [#x20-#xD7FF] | [#xE000-#xFFFD] | [#x10000-#x10FFFF].
// Anything else (the other C0 controls, U+FFFE, U+FFFF; surrogates are not UTF-8 at all) makes the document
// not well-formed, in text and in attributes alike, even as a character reference.
bool xmlChar(char32_t c) {
    return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) || (c >= 0xE000 && c <= 0xFFFD) ||
           c >= 0x10000;
}

}  // namespace

std::string xmlEscape(const std::string& text) {
    std::string out;
    for (char ch : toValidUtf8(text, xmlChar)) {
        switch (ch) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            // Character references: an attribute value keeps its line breaks and tabs (§3.3.3 would make them blanks).
            case '\t': out += "&#9;"; break;
            case '\n': out += "&#10;"; break;
            case '\r': out += "&#13;"; break;
            default: out += ch;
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
