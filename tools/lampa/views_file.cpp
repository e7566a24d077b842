#include "lampa/views_file.h"

#include <filesystem>
#include <map>

#include "io/error.h"
#include "io/json_read.h"
#include "scene/state_json.h"
#include "lampa/cli_common.h"

namespace lampa::cli {
namespace {

namespace fs = std::filesystem;

// A views file names at most this many views (docs/reliability.md, "Limits"): far beyond a turntable or
// a test matrix, small enough that the list itself is never the problem.
constexpr size_t kMaxViews = 100000;

// A path from the file, relative to the file's folder unless absolute.
std::string resolve(const fs::path& folder, const std::string& p) {
    const fs::path given(p);
    return given.is_absolute() ? given.string() : (folder / given).lexically_normal().string();
}

// parseSize / parseColor throw UsageError naming the option; in a file it is the entry's fault.
template <typename F>
void asInput(const JsonReader& r, const std::string& path, F&& f) {
    try {
        f();
    } catch (const UsageError& e) {
        r.fail(path, e.what());
    }
}

}  // namespace

std::vector<ViewRequest> readViewsFile(const std::string& file, const job::JobRequest& base) {
    const nlohmann::json doc = readStateFile(file);  // a bounded, depth-limited JSON read (scene/state_json.h)
    const std::string& source = file;
    const JsonReader r(source);
    if (!doc.is_array()) r.fail("", "must be a JSON array of views ({\"scene\": ..., \"output\": ...})");
    if (doc.empty()) r.fail("", "names no views");
    if (doc.size() > kMaxViews) r.fail("", "names " + std::to_string(doc.size()) + " views, over the limit of " + std::to_string(kMaxViews));
    const fs::path folder = fs::path(file).parent_path();
    std::vector<ViewRequest> views;
    std::map<std::string, size_t> outputs;  // normalised output path -> entry
    for (size_t i = 0; i < doc.size(); ++i) {
        const std::string at = JsonReader::index("", i);
        const nlohmann::json& v = doc[i];
        r.object(v, at, {"scene", "output"}, {"camera", "state", "size", "background"});
        ViewRequest view;
        view.entry = source + ": " + at;
        job::JobRequest& q = view.request;
        q = base;
        q.scenePath = resolve(folder, r.filePath(v["scene"], JsonReader::join(at, "scene")));
        view.output = resolve(folder, r.filePath(v["output"], JsonReader::join(at, "output")));
        if (view.output.empty() || fs::path(view.output).filename().empty())
            r.fail(JsonReader::join(at, "output"), "must name a file");
        if (v.contains("camera") && v.contains("state"))
            r.fail(at, "gives both \"camera\" and \"state\" (the state holds its own camera): give one");
        if (v.contains("camera")) {
            const nlohmann::json& c = v["camera"];
            const std::string cp = JsonReader::join(at, "camera");
            q.camera = c.is_number_integer() ? std::to_string(r.integer(c, cp, 0, 1 << 30)) : r.string(c, cp);
        }
        if (v.contains("state")) q.statePath = resolve(folder, r.filePath(v["state"], JsonReader::join(at, "state")));
        if (v.contains("size")) {
            const nlohmann::json& s = v["size"];
            const std::string sp = JsonReader::join(at, "size");
            int w = 0, h = 0;
            if (s.is_array()) {
                if (s.size() != 2) r.fail(sp, "must be [width, height] or \"WxH\"");
                w = r.integer(s[0], JsonReader::index(sp, 0), 1, kMaxImageSide);
                h = r.integer(s[1], JsonReader::index(sp, 1), 1, kMaxImageSide);
            } else {
                const std::string text = r.string(s, sp);
                asInput(r, sp, [&] { parseSize(text, w, h); });
            }
            q.size = glm::ivec2(w, h);
            q.frame.width = w;
            q.frame.height = h;
        }
        if (v.contains("background")) {
            const std::string bp = JsonReader::join(at, "background");
            const std::string text = r.string(v["background"], bp);
            asInput(r, bp, [&] { q.frame.background = parseColor(text); });
            q.backgroundGiven = true;
        }
        const std::string key = fs::absolute(fs::path(view.output)).lexically_normal().string();
        if (auto [it, fresh] = outputs.emplace(key, i); !fresh)
            r.fail(JsonReader::join(at, "output"), "\"" + view.output + "\" is also the output of [" + std::to_string(it->second) + "]");
        views.push_back(std::move(view));
    }
    return views;
}

}  // namespace lampa::cli
