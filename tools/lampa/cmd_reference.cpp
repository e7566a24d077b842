// lampa reference SCENE -o OUT.png: the scene drawn through legacy fixed-function GL (OSMesa / EGL).
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "io/error.h"
#include "image/image_compare.h"
#include "io/output_files.h"
#include "job/provenance.h"
#include "job/render_job.h"
#include "lampa/cli_common.h"
#include "lampa/commands.h"
#include "lampa/load_limits_env.h"
#include "reference/reference_options.h"
#include "reference/reference_renderer.h"
#include "reference/vertex_dump.h"

namespace lampa::cli {

int reference(int argc, char** argv) {
    CLI::App app{"Render a glTF scene through legacy OpenGL fixed-function lighting (the reference).",
                 "lampa reference"};
    std::string out, backend = "osmesa", convention = "gl";
    std::string floatOut, vertexOut;
    JobOptions options;
    job::JobRequest& request = options.request;
    app.add_option("scene", request.scenePath, "glTF scene (.gltf / .glb)")->required();
    app.add_option("-o,--output", out, "output PNG (RGBA8, top row first, provenance in tEXt chunks)")->required();
    addJobOptions(app, options);
    app.add_option("--backend", backend, "osmesa | egl (EGL surfaceless + framebuffer object)")
        ->capture_default_str();
    app.add_option("--convention", convention,
                   "gl | vulkan (glClipControl upper-left: edge ties fall as Vulkan's top-left rule)")
        ->capture_default_str();
    app.add_option("--float", floatOut, "also write the RGBA32F render (LAMPAF32 raw float image)");
    app.add_option("--vertex-dump", vertexOut,
                   "also write every vertex's lit front colour (TSV, GL_POINTS into a float target)");
    setFooter(app, "0 ok, 2 bad usage or bad input, 3 no GL context or a GL call failed, 4 output not writable",
              "Every output must be a regular file or a new path and no input; a failed run leaves all as they were.",
              {"lampa reference scenes/room.gltf -o room-gl.png --camera door",
               "lampa reference scenes/room.gltf -o room-gl.png --convention gl --vertex-dump colours.tsv"});
    if (!parseArguments(app, "reference", argc, argv)) return exit_code::kOk;
    fillJobRequest(app, options);
    const reference::ClipConvention clip = reference::parseConvention(convention);
    const reference::GlBackend glBackend = reference::parseBackend(backend);
    request.budget =
        imageBudget(limitsFromEnvironment(), floatOut.empty() ? kRenderBytesPerPixel : kFloatRenderBytesPerPixel);

    // Every output is checked before any work and all are written together at the end, or none
    // (io/output_files.h).
    OutputFiles outputs;
    job::declareInputs(request, outputs);
    outputs.declare(out, "-o");
    warnIfNotPng(out);
    if (!floatOut.empty()) outputs.declare(floatOut, "--float");
    if (!vertexOut.empty()) outputs.declare(vertexOut, "--vertex-dump");

    const job::Job job = job::prepareJob(request);
    const Scene& scene = job.scene;
    reference::ReferenceRenderer renderer(glBackend);
    const Image image = renderer.render(scene, job.view, job.frame, clip);
    outputs.addInputs(job.inputFiles);
    job::Provenance prov = job::provenanceOf(request, job);  // the one provenance set (docs/ci.md)
    prov.renderer = renderer.rendererText(clip);
    prov.glRenderer = renderer.info().glRenderer;
    prov.glVersion = renderer.info().glVersion;
    outputs.write(out, job::provenancePng(image, prov));
    size_t vertexCount = 0;
    if (!floatOut.empty()) outputs.write(floatOut, floatImageBytes(renderer.renderFloat(scene, job.view, job.frame, clip)));
    if (!vertexOut.empty()) {
        const auto colors = renderer.vertexColors(scene, job.view);
        outputs.write(vertexOut, reference::vertexDumpText(scene, colors));
        vertexCount = colors.size();
    }
    outputs.commit();
    if (!options.quiet) {
        std::printf("%s: %dx%d, %s, camera \"%s\"\n", out.c_str(), job.frame.width, job.frame.height,
                    renderer.rendererText(clip).c_str(), job.camera.name.c_str());
        if (!floatOut.empty()) std::printf("%s: RGBA32F\n", floatOut.c_str());
        if (!vertexOut.empty()) std::printf("%s: %zu vertices\n", vertexOut.c_str(), vertexCount);
    }
    noteApproximate(scene, request.scenePath);
    return exit_code::kOk;
}

}  // namespace lampa::cli
