// lampa reference SCENE -o OUT.png: the scene drawn through legacy fixed-function GL (OSMesa / EGL).
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "core/camera.h"
#include "core/error.h"
#include "core/gltf_loader.h"
#include "core/image_compare.h"
#include "core/output_files.h"
#include "core/state_json.h"
#include "lampa/cli_common.h"
#include "lampa/commands.h"
#include "reference/reference_options.h"
#include "reference/reference_renderer.h"
#include "reference/vertex_dump.h"

namespace lampa::cli {

int reference(int argc, char** argv) {
    CLI::App app{"Render a glTF scene through legacy OpenGL fixed-function lighting (the reference).",
                 "lampa reference"};
    std::string scenePath, out, size = "1280x720", camera, backend = "osmesa", convention = "gl",
                background = "0,0,0,1", floatOut, vertexOut, statePath;
    int sceneIndex = -1;
    app.add_option("scene", scenePath, "glTF scene (.gltf / .glb)")->required();
    app.add_option("-o,--output", out, "output PNG (RGBA8, top row first, provenance in tEXt chunks)")->required();
    app.add_option("--size", size, "image size WxH")->capture_default_str();
    app.add_option("--camera", camera, "camera index or name, or \"auto\" (default: the first camera)");
    app.add_option("--scene", sceneIndex, "glTF scene index (default: the file's default scene)");
    app.add_option("--backend", backend, "osmesa | egl (EGL surfaceless + framebuffer object)")
        ->capture_default_str();
    app.add_option("--convention", convention,
                   "gl | vulkan (glClipControl upper-left: edge ties fall as Vulkan's top-left rule)")
        ->capture_default_str();
    app.add_option("--background", background, "clear colour R,G,B[,A] in [0,1] or #rrggbb[aa]")->capture_default_str();
    app.add_option("--float", floatOut, "also write the RGBA32F render (LAMPAF32 raw float image)");
    app.add_option("--vertex-dump", vertexOut,
                   "also write every vertex's lit front colour (TSV, GL_POINTS into a float target)");
    app.add_option("--state", statePath, "apply a state saved by lampa view (camera, GL state, materials; size unless --size)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);
        throw UsageError(std::string("reference: ") + e.what() + " (see lampa reference --help)");
    }

    reference::ReferenceSettings settings;
    parseSize(size, settings.width, settings.height);
    settings.background = parseColor(background);
    settings.convention = reference::parseConvention(convention);
    const reference::GlBackend glBackend = reference::parseBackend(backend);

    // Every output is checked before any work and all are written together at the end, or none
    // (core/output_files.h).
    OutputFiles outputs;
    outputs.addInput(scenePath);
    if (!statePath.empty()) outputs.addInput(statePath);
    outputs.declare(out);
    if (!floatOut.empty()) outputs.declare(floatOut);
    if (!vertexOut.empty()) outputs.declare(vertexOut);

    Scene scene = loadScene(scenePath, LoadOptions{.sceneIndex = sceneIndex});
    for (const std::string& w : scene.warnings) std::fprintf(stderr, "lampa: warning: %s\n", w.c_str());
    Camera cam = selectCamera(scene, camera);
    sceneFrameDefaults(scene, app.count("--size") > 0, app.count("--background") > 0, settings.width, settings.height, settings.background);
    if (!statePath.empty()) {  // docs/viewer.md: the viewer's state, drawn by the reference
        const nlohmann::json state = readStateFile(statePath);
        applyState(scene, cam, state, statePath);
        if (app.count("--size") == 0) stateSize(state, settings.width, settings.height, statePath);
    }
    checkImageBudget(settings.width, settings.height, floatOut.empty() ? kRenderBytesPerPixel : kFloatRenderBytesPerPixel,
                     limitsFromEnvironment().imageMemoryBytes, "--size");
    const ViewSetup view = viewSetup(cam, settings.width, settings.height);

    reference::ReferenceRenderer renderer(glBackend);
    const Image image = renderer.render(scene, view, settings);
    outputs.addInputs(scene.inputFiles);
    outputs.write(out, pngBytes(image, reference::provenanceText(renderer, settings.convention, scenePath, cam.name)));
    size_t vertexCount = 0;
    if (!floatOut.empty()) outputs.write(floatOut, floatImageBytes(renderer.renderFloat(scene, view, settings)));
    if (!vertexOut.empty()) {
        const auto colors = renderer.vertexColors(scene, view);
        outputs.write(vertexOut, reference::vertexDumpText(scene, colors));
        vertexCount = colors.size();
    }
    outputs.commit();
    std::printf("%s: %dx%d, %s, camera \"%s\"\n", out.c_str(), settings.width, settings.height,
                renderer.rendererText(settings.convention).c_str(), cam.name.c_str());
    if (!floatOut.empty()) std::printf("%s: RGBA32F\n", floatOut.c_str());
    if (!vertexOut.empty()) std::printf("%s: %zu vertices\n", vertexOut.c_str(), vertexCount);
    return exit_code::kOk;
}

}  // namespace lampa::cli
