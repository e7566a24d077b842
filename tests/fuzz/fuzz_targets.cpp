#include "fuzz/fuzz_targets.h"

#ifndef LAMPA_SOURCE_DIR  // the fuzz executables define it (tests/fuzz/CMakeLists.txt); lampa_tests has test_paths.cpp
#include "test_paths.h"
#endif

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "compare/merge_results.h"
#include "scene/camera.h"
#include "io/error.h"
#include "gltf/gltf_loader.h"
#include "image/image.h"
#include "scene/state_json.h"
#include "fuzz/trace_model.h"
#include "gl_import/gl_machine.h"
#include "gl_import/gltf_export.h"
#include "lampa/views_file.h"
#include "trace/trace_frames.h"
#include "trace/trace_print.h"
#include "trace/trace_reader.h"

namespace lampa::fuzz {
namespace {

namespace fs = std::filesystem;

// One folder per process for the files the loader reads (it reads paths, as the CLI does).
const fs::path& workDir() {
    static const fs::path dir = [] {
        fs::path d = fs::temp_directory_path() / ("lampa-fuzz-" + std::to_string(::getpid()));
        fs::create_directories(d);
        return d;
    }();
    return dir;
}

std::string writeInput(const std::string& name, const uint8_t* data, size_t size) {
    const fs::path p = workDir() / name;
    std::ofstream(p, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
    return p.string();
}

// Small limits keep each execution fast; the checks are the same at any limit.
LoadOptions fuzzOptions() {
    LoadOptions o;
    o.limits.maxFileBytes = 8u << 20;
    o.limits.maxBufferBytes = 16u << 20;
    o.limits.maxVertices = 1u << 20;
    o.limits.maxIndices = 3u << 20;
    o.limits.maxImagePixels = 1024 * 1024;
    o.limits.maxTextureBytes = 32u << 20;
    return o;
}

void loadOrRefuse(const std::string& path) {
    try {
        const Scene s = loadScene(path, fuzzOptions());
        (void)autoFitCamera(s);
    } catch (const InputError&) {
    } catch (const UsageError&) {
    }
}

void gltf(const uint8_t* data, size_t size) {
    const bool glb = size >= 4 && data[0] == 'g' && data[1] == 'l' && data[2] == 'T' && data[3] == 'F';
    loadOrRefuse(writeInput(glb ? "input.glb" : "input.gltf", data, size));
}

void png(const uint8_t* data, size_t size) {
    try {
        TextChunks text;
        const Image img = decodePng(std::vector<unsigned char>(data, data + size), "input.png", &text,
                                    PngReadLimits{.maxFileBytes = 8u << 20, .maxPixels = 4096 * 4096});
        (void)img;
    } catch (const InputError&) {
    }
}

const Scene& room() {
    static const Scene s = loadScene(std::string(LAMPA_SOURCE_DIR) + "/scenes/room.gltf");
    return s;
}

void state(const uint8_t* data, size_t size) {
    try {
        const nlohmann::json j = parseStateText(std::vector<unsigned char>(data, data + size), "state.json");
        Scene scene = room();
        Camera cam = scene.cameras.empty() ? autoFitCamera(scene) : scene.cameras[0];
        applyState(scene, cam, j, "state.json");
        int w = 0, h = 0;
        stateSize(j, w, h, "state.json");
    } catch (const InputError&) {
    } catch (const UsageError&) {
    }
}

// A valid one-triangle scene with a light and a material; the input supplies their extension objects.
void extension(const uint8_t* data, size_t size) {
    nlohmann::json in;
    try {
        in = nlohmann::json::parse(data, data + size, nullptr, true);
    } catch (const nlohmann::json::exception&) {
        return;
    }
    if (!in.is_object()) return;
    nlohmann::json doc = nlohmann::json::parse(R"({
 "asset":{"version":"2.0"},"extensionsUsed":["LAMPA_fixed_function","KHR_lights_punctual"],"scene":0,
 "extensions":{"KHR_lights_punctual":{"lights":[{"type":"point","color":[1,1,1]}]}},
 "scenes":[{"nodes":[0,1,2]}],
 "nodes":[{"mesh":0},{"camera":0,"translation":[0,0,3]},{"translation":[0,0,2],"extensions":{"KHR_lights_punctual":{"light":0}}}],
 "cameras":[{"type":"perspective","perspective":{"yfov":0.8,"znear":0.1}}],
 "materials":[{}],
 "meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1},"material":0}]}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]},
              {"bufferView":0,"byteOffset":36,"componentType":5126,"count":3,"type":"VEC3"}],
 "bufferViews":[{"buffer":0,"byteLength":72}],
 "buffers":[{"byteLength":72,"uri":"data:application/octet-stream;base64,AACAvwAAgL8AAAAAAACAPwAAgL8AAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/"}]})");
    if (in.contains("scene")) doc["scenes"][0]["extensions"]["LAMPA_fixed_function"] = in["scene"];
    if (in.contains("light"))
        doc["extensions"]["KHR_lights_punctual"]["lights"][0]["extensions"]["LAMPA_fixed_function"] = in["light"];
    if (in.contains("material")) doc["materials"][0]["extensions"]["LAMPA_fixed_function"] = in["material"];
    const std::string text = doc.dump();
    loadOrRefuse(writeInput("extension.gltf", reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

// The trace reader from memory, and every call it yields through the GL machine as `lampa import-trace
// --skip-unsupported` runs it (engine/gl_import/trace_import.cpp): each frame, at its swap, exported as glTF.
// Refusals are InputError (a malformed trace, a refused call, an export glTF cannot carry); the first ends
// the import, as it ends the command. Limits small enough that a run never nears its own memory cap.
void trace(const uint8_t* data, size_t size) {
    try {
        auto reader = trace::TraceReader::fromMemory(std::span<const uint8_t>(data, size), "fuzz", fuzzReadLimits());
        gl_import::GlMachine machine("fuzz", /*skipUnsupported=*/true);
        uint64_t frameNo = 0;
        bool importing = true;
        while (auto call = reader.next()) {
            // Touch what a consumer touches: the name, every value's text, frame ends.
            const bool swap = trace::endsFrame(call->name());
            (void)trace::formatCall(*call);
            if (!importing) continue;
            try {
                // The trace ended inside this call: what it did is unknown (trace_import.cpp), the import stops.
                if ((call->flags & trace::call_flag::kIncomplete) && !swap) {
                    importing = false;
                    continue;
                }
                if (!swap) {
                    machine.execute(*call);
                    continue;
                }
                if (machine.hasContext()) {
                    const gl_import::ImportedFrame frame = machine.takeFrame(*call);
                    (void)gl_import::exportGltf(frame, {"fuzz", frameNo, call->no, machine.skipped(), machine.skippedCount()},
                                                "fuzz.gltf", "fuzz.bin");
                }
                machine.endFrame();
                ++frameNo;
            } catch (const InputError&) {
                importing = false;  // refused: the rest of the trace is still read
            }
        }
    } catch (const InputError&) {
    }
}

// A views file (`lampa render --views`): read and checked whole, as before any render. It names scenes,
// states and outputs only; none is opened here.
void views(const uint8_t* data, size_t size) {
    try {
        job::JobRequest base;
        base.frame.width = 64;
        base.frame.height = 48;
        (void)cli::readViewsFile(writeInput("views.json", data, size), base);
    } catch (const InputError&) {
    } catch (const UsageError&) {
    }
}

// A 1x1 PNG, what a shard folder's images are (their pixels do not matter to the merge, which copies them).
const std::vector<uint8_t>& tinyPng() {
    static const std::vector<uint8_t> png = [] {
        const uint8_t px[4] = {255, 0, 0, 255};
        return pngBytes(ImageView{1, 1, px});
    }();
    return png;
}

// The images a real shard folder holds beside its results.json: every image the document names, when the
// name is one lampa itself writes (a plain relative path, no "..", short), so that the merge can reach its
// copying and writing. Other names are left missing: the merge must refuse them itself.
void writeNamedImages(const fs::path& shard, const uint8_t* data, size_t size) {
    const nlohmann::json doc = nlohmann::json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
    if (!doc.is_object() || !doc.contains("cases") || !doc["cases"].is_array()) return;
    size_t written = 0;
    for (const nlohmann::json& c : doc["cases"]) {
        if (!c.is_object()) continue;
        std::vector<const nlohmann::json*> names;
        if (c.contains("images") && c["images"].is_object())
            for (const auto& [key, v] : c["images"].items()) names.push_back(&v);
        if (c.contains("importedScene")) names.push_back(&c["importedScene"]);
        for (const nlohmann::json* n : names) {
            if (!n->is_string() || written >= 32) continue;
            const std::string rel = n->get<std::string>();
            const fs::path p(rel);
            if (rel.empty() || rel.size() > 200 || rel.find('\0') != std::string::npos || p.is_absolute()) continue;
            bool plain = std::distance(p.begin(), p.end()) <= 3;
            for (const auto& part : p) plain = plain && part != ".." && part != "." && !part.empty();
            if (!plain) continue;
            std::error_code ec;
            fs::create_directories((shard / p).parent_path(), ec);
            std::ofstream(shard / p, std::ios::binary).write(reinterpret_cast<const char*>(tinyPng().data()),
                                                            std::streamsize(tinyPng().size()));
            ++written;
        }
    }
}

// A shard folder's results.json (`lampa compare --merge SHARD --out DIR --junit J`): the folder holds the
// document and the images it names (above); the merge goes into a fresh folder. Documented refusals:
// InputError (a results.json that is not what lampa writes: exit 2), OutputError (an output refused by
// io/output_files.h, e.g. two outputs naming one file: exit 4), UsageError. Anything else is a finding.
void shard(const uint8_t* data, size_t size) {
    const fs::path root = workDir() / "shard";
    std::error_code ec;
    fs::remove_all(root, ec);
    fs::create_directories(root / "s1", ec);
    std::ofstream(root / "s1" / "results.json", std::ios::binary)
        .write(reinterpret_cast<const char*>(data), std::streamsize(size));
    writeNamedImages(root / "s1", data, size);
    try {
        (void)compare::mergeShardResults({(root / "s1").string()}, (root / "out").string(),
                                         (root / "out" / "junit.xml").string());
    } catch (const InputError&) {
    } catch (const OutputError&) {
    } catch (const UsageError&) {
    }
    fs::remove_all(root, ec);
}

}  // namespace

const std::vector<Target>& targets() {
    static const std::vector<Target> all = {
        {"gltf", gltf},   {"png", png},     {"state", state}, {"extension", extension},
        {"trace", trace}, {"views", views}, {"shard", shard}};
    return all;
}

const Target* findTarget(const std::string& name) {
    for (const Target& t : targets())
        if (name == t.name) return &t;
    return nullptr;
}

}  // namespace lampa::fuzz
