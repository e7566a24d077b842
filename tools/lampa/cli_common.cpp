#include "lampa/cli_common.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "io/error.h"
#include "scene/scene.h"
#include "lampa/load_limits_env.h"

namespace lampa::cli {

void endProcess(int code) {
    std::fflush(stdout);
    std::fflush(stderr);
    std::_Exit(code);
}

namespace {

// A whole decimal number and nothing else: no sign, no spaces, no hex (std::from_chars, not sscanf/strtof,
// which skip blanks and accept "+", "0x..", "nan"). Returns false when the text is not one.
bool wholeUnsigned(std::string_view t, uint64_t& v) {
    if (t.empty() || t.size() > 19) return false;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

bool wholeFloat(std::string_view t, double& v) {
    if (t.empty() || t[0] == '+' || t[0] == '-' || std::isspace(static_cast<unsigned char>(t[0]))) return false;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::fixed);
    return r.ec == std::errc() && r.ptr == t.data() + t.size() && std::isfinite(v);
}

int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

}  // namespace

void parseSize(const std::string& text, int& width, int& height) {
    const size_t x = text.find_first_of("xX");
    uint64_t w = 0, h = 0;
    if (x == std::string::npos || !wholeUnsigned(std::string_view(text).substr(0, x), w) ||
        !wholeUnsigned(std::string_view(text).substr(x + 1), h) || w < 1 || h < 1 || w > kMaxImageSide ||
        h > kMaxImageSide)
        throw UsageError("--size " + text + ": expected WxH with 1 <= W,H <= " + std::to_string(kMaxImageSide) +
                         ", e.g. 1280x720");
    width = int(w);
    height = int(h);
}

namespace {

// Levenshtein distance, for suggesting an option name.
size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diag = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}

// " (did you mean --size?)" for the first argument that looks like a misspelt long option of `app`.
std::string suggestion(const CLI::App& app, int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg.rfind("--", 0) != 0 || arg.size() < 4) continue;
        arg = arg.substr(0, arg.find('='));
        std::string best;
        size_t bestDistance = 3;  // at most two edits away
        bool known = false;
        for (const CLI::Option* o : app.get_options()) {
            for (const std::string& name : o->get_lnames()) {
                const std::string full = "--" + name;
                if (full == arg) known = true;
                const size_t d = editDistance(arg, full);
                if (d < bestDistance) bestDistance = d, best = full;
            }
        }
        if (!known && !best.empty()) return " (did you mean " + best + "?)";
    }
    return "";
}

}  // namespace

bool parseArguments(CLI::App& app, const std::string& command, int argc, char** argv) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help (CallForHelp), --help-all (CallForAllHelp): CLI11 reports them as "errors" with exit code 0.
        if (e.get_exit_code() == 0) {
            std::fputs(app.help().c_str(), stdout);
            return false;
        }
        throw UsageError(command + ": " + e.what() + suggestion(app, argc, argv) + " (see lampa " + command + " --help)");
    }
    return true;
}

void warnIfNotPng(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".png")
        std::fprintf(stderr, "lampa: warning: -o %s: lampa writes PNG whatever the name says (expected a .png name)\n",
                     path.c_str());
}

void noteApproximate(const Scene& scene, const std::string& scenePath) {
    if (scene.approximate.empty()) return;
    const std::string why = scene.approximateReason();
    std::fprintf(stderr, "lampa: approximate: %s: %s, not the whole program (the calls are listed in its "
                         "asset.extras.lampa.skipped; lampa trace-info TRACE --coverage groups them)\n",
                 scenePath.c_str(), why.c_str());
}

void setFooter(CLI::App& app, const std::string& exitCodes, const std::string& notes,
               const std::vector<std::string>& examples) {
    std::string text = "Exit codes: " + exitCodes + "." + (notes.empty() ? "" : "\n" + notes);
    text += examples.size() == 1 ? "\nExample:" : "\nExamples:";
    for (const std::string& e : examples) text += "\n  " + e;
    app.footer(text);
}

double parseFraction(const std::string& option, const std::string& text) {
    const bool percent = !text.empty() && text.back() == '%';
    double v = 0;
    if (!wholeFloat(percent ? std::string_view(text).substr(0, text.size() - 1) : std::string_view(text), v) ||
        v > (percent ? 100.0 : 1.0))
        throw UsageError(option + " " + text + ": expected a fraction from 0 to 1 (0.001) or a percentage (0.1%)");
    return percent ? v / 100.0 : v;
}

glm::vec4 parseColor(const std::string& text) {
    auto bad = [&] {
        return UsageError("--background " + text + ": expected R,G,B[,A] in [0,1] or #rrggbb[aa]");
    };
    glm::vec4 c(0, 0, 0, 1);
    if (!text.empty() && text[0] == '#') {
        const std::string hex = text.substr(1);
        if (hex.size() != 6 && hex.size() != 8) throw bad();
        for (size_t i = 0; i < hex.size(); i += 2) {
            const int hi = hexDigit(hex[i]), lo = hexDigit(hex[i + 1]);
            if (hi < 0 || lo < 0) throw bad();
            c[int(i / 2)] = float(hi * 16 + lo) / 255.0f;
        }
        return c;
    }
    std::vector<float> parts;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t comma = std::min(text.find(',', start), text.size());
        double v = 0;
        if (!wholeFloat(std::string_view(text).substr(start, comma - start), v) || v > 1.0) throw bad();
        parts.push_back(float(v));
        start = comma + 1;
    }
    if (parts.size() != 3 && parts.size() != 4) throw bad();
    for (size_t i = 0; i < parts.size(); ++i) c[int(i)] = parts[i];
    return c;
}

void addJobOptions(CLI::App& app, JobOptions& o, const std::string& cameraExtra) {
    app.add_option("--size", o.size, "image size WxH")->capture_default_str();
    app.add_option("--camera", o.request.camera,
                   "camera index or name (camera or node name), 'auto'" + cameraExtra +
                       "; default: the first camera, else auto-fit");
    app.add_option("--scene", o.sceneIndex, "scene index in the file (default: the file's default scene)");
    app.add_option("--background", o.background, "clear colour R,G,B[,A] in [0,1] or #rrggbb[aa]")->capture_default_str();
    app.add_option("--state", o.request.statePath,
                   "apply a state saved by lampa view (camera, GL state, materials; size unless --size)");
    app.add_flag("-q,--quiet", o.quiet, "no summary line, no progress line (warnings and errors are still said)");
}

void fillJobRequest(const CLI::App& app, JobOptions& o) {
    job::JobRequest& request = o.request;
    if (app.count("--scene")) request.sceneIndex = o.sceneIndex;  // absent: the default scene; a negative one is refused
    request.limits = loadLimitsFromEnvironment();
    parseSize(o.size, request.frame.width, request.frame.height);
    if (app.count("--size")) request.size = glm::ivec2(request.frame.width, request.frame.height);
    request.frame.background = parseColor(o.background);
    request.backgroundGiven = app.count("--background") > 0;
    if (app.count("--state") && app.count("--camera"))
        std::fprintf(stderr, "lampa: warning: --state and --camera: the state file's camera is used (--camera is ignored)\n");
}

}  // namespace lampa::cli
