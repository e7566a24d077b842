#include "fuzz/fuzz_targets.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/camera.h"
#include "core/error.h"
#include "core/gltf_loader.h"
#include "core/image.h"
#include "core/state_json.h"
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

// The trace reader from memory: a clean read or InputError. Limits small enough that a fuzzing run never
// hits its own memory cap.
void trace(const uint8_t* data, size_t size) {
    trace::ReadLimits limits;
    limits.maxChunkBytes = 4 << 20;
    limits.maxBlobBytes = 16 << 20;
    limits.maxCallBytes = 64 << 20;
    limits.maxPendingBytes = 64 << 20;
    limits.maxSignatureBytes = 16 << 20;
    try {
        auto reader = trace::TraceReader::fromMemory(std::span<const uint8_t>(data, size), "fuzz", limits);
        while (auto call = reader.next()) {
            // Touch what a consumer touches: the name, every value's text, frame ends.
            (void)trace::endsFrame(call->name());
            (void)trace::formatCall(*call);
        }
    } catch (const InputError&) {
    }
}

}  // namespace

const std::vector<Target>& targets() {
    static const std::vector<Target> all = {
        {"gltf", gltf}, {"png", png}, {"state", state}, {"extension", extension}, {"trace", trace}};
    return all;
}

const Target* findTarget(const std::string& name) {
    for (const Target& t : targets())
        if (name == t.name) return &t;
    return nullptr;
}

}  // namespace lampa::fuzz
