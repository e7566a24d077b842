// lampa bench: lampa's Vulkan renderer against the reference (legacy GL on OSMesa) in ONE process, frames
// interleaved, so that the ratios hold while these shared machines drift. For each scene and camera: the
// steady-state time of a frame (draw and readback into an owned image, after warm-up) of lampa, of the
// reference, and of lampa with GL_LIGHTING off on the same geometry; per scene the start-up breakdown;
// the process's peak resident size. The report (text, JSON) is bench_report.h. Benchmarks are never timed
// tests: the tests check the format and that the measurement runs, not a speed.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gltf/gltf_loader.h"
#include "vk/headless_renderer.h"

namespace lampa::bench {

struct BenchOptions {
    int width = 1280, height = 720;
    int frames = 20;     // measured frames of each renderer per case (the medians' samples)
    int warmup = 3;      // frames of each drawn first and not counted (JIT, pipeline variants, caches)
    std::string camera;  // "": every camera of each scene (the auto-fit one when it has none)
    bool vertexCount = false;  // also count each case's vertex-shader invocations (pipeline-statistics queries)
    vk::ContextOptions vulkan;  // validation and timing (the CLI: LAMPA_VALIDATION, LAMPA_TIMING)
    LoadLimits limits;
};

// Milliseconds: the median and the minimum of a case's samples.
struct Stat {
    double medianMs = 0, minMs = 0;
};

struct CaseResult {
    std::string scene, camera;
    size_t draws = 0, triangles = 0;
    size_t vertices = 0;  // the drawn primitives' vertices (each shaded once by a perfect vertex cache)
    // --vertex-count: vertex-shader invocations of one frame (Vulkan pipeline-statistics query; the
    // reference's GL_VERTEX_SHADER_INVOCATIONS_ARB); unset otherwise or when the device cannot count.
    std::optional<uint64_t> lampaVertexInvocations, referenceVertexInvocations;
    Stat lampa, reference, unlit;
    // lampa's frame split (medians, ms): planning, recording, the submit-to-fence wait (device work).
    double planMs = 0, recordMs = 0, waitMs = 0;
    // Medians of each iteration's ratio (lampa's frame over the reference's / over lampa unlit, drawn
    // back to back): < 1 lampa is faster; lit/unlit 1.10 = lighting costs 10%.
    double lampaOverReference = 0;
    double litOverUnlit = 0;
    double minOverMin = 0;  // lampa's fastest frame over the reference's fastest (the least loaded moments)
};

// One scene's start-up, in milliseconds, in the order a `lampa render` goes through it.
struct Startup {
    std::string scene;
    double loadMs = 0;        // the glTF loaded and checked (gltf/gltf_loader.h)
    double instanceMs = 0;    // vkCreateInstance
    double deviceMs = 0;      // physical device and vkCreateDevice
    double uploadMs = 0;      // geometry and textures
    double pipelineMs = 0;    // the first frame's pipeline creation (lavapipe compiles the shaders)
    double firstFrameMs = 0;  // the first frame's plan, record, draw and copy, pipeline creation left out
    double readbackMs = 0;    // the image-to-buffer copy alone (one submit)
    double encodeMs = 0;      // PNG encoding of the frame
    double referenceContextMs = 0;     // the OSMesa context (only for the first scene; 0 after)
    double referenceFirstFrameMs = 0;  // the reference's first frame (Mesa builds its programs)
};

struct BenchResult {
    BenchOptions options;
    std::string device, reference;  // "llvmpipe (...) Mesa 22.3.6", the reference's GL_RENDERER
    std::vector<CaseResult> cases;
    std::vector<Startup> startup;
    double lampaPeakRssMib = 0;  // VmHWM after the first scene's lampa start-up, before the reference starts
    double peakRssMib = 0;       // VmHWM at the end: both renderers, every scene
};

// Runs the benchmark. Throws what loading and rendering throw (InputError for a bad scene, DeviceError).
BenchResult runBench(const std::vector<std::string>& scenes, const BenchOptions& options);

}  // namespace lampa::bench
