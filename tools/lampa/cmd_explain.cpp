// lampa explain SCENE --pixel X,Y: why one pixel of `lampa render` has its colour (tools/explain,
// docs/explain.md). Same scene, camera, state, size and background options as `lampa render`.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>

#include "io/error.h"
#include "io/json_text.h"
#include "io/output_files.h"
#include "explain/explain_report.h"
#include "explain/pixel_explainer.h"
#include "job/render_job.h"
#include "lampa/cli_common.h"
#include "lampa/commands.h"
#include "lampa/load_limits_env.h"
#include "lampa/env_switches.h"
#include "vk/context.h"
#include "vk/renderer.h"

namespace lampa::cli {

namespace {

// "X,Y": decimal digits only. Throws UsageError.
glm::ivec2 parsePixel(const std::string& text) {
    const size_t comma = text.find(',');
    auto number = [&](const std::string& s) {
        if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos)
            throw UsageError("--pixel '" + text + "': expected X,Y (pixel column and row from the top-left, e.g. 320,240)");
        return std::stoi(s);
    };
    if (comma == std::string::npos) number("");
    return {number(text.substr(0, comma)), number(text.substr(comma + 1))};
}

}  // namespace

int explainPixel(int argc, char** argv) {
    CLI::App app{"Explain one pixel of `lampa render`: the draw, triangle and vertices that cover it, each vertex's "
                 "lighting sum term by term, the interpolation, texture and the 8-bit value written.",
                 "lampa explain"};
    std::string pixel, jsonOut;
    JobOptions options;
    job::JobRequest& request = options.request;
    app.add_option("scene", request.scenePath, "glTF scene (.gltf or .glb)")->required();
    app.add_option("--pixel", pixel, "X,Y: column and row from the top-left, as in the PNG")->required();
    addJobOptions(app, options);  // as lampa render's
    app.add_option("--json", jsonOut, "write the breakdown as JSON to this file (- for stdout; the text then goes to stderr)");
    bool verbose = false;
    app.add_flag("-v,--verbose", verbose, "the full derivation: every vertex's sum term by term, N.L, N.H, attenuation and spot (default: the short form)");
    setFooter(app, "0 ok, 2 bad usage or bad input, 3 device failure, 4 output not writable",
              "The value written is the pixel of `lampa render` with the same options, bit for bit (docs/explain.md).",
              {"lampa explain scenes/demo_lecture_example.gltf --pixel 640,360",
               "lampa explain scenes/room.gltf --camera door --pixel 320,240 --json - 2>/dev/null | jq .written"});
    if (!parseArguments(app, "explain", argc, argv)) return exit_code::kOk;
    const glm::ivec2 xy = parsePixel(pixel);
    fillJobRequest(app, options);
    // The scene's render in RGBA8 and RGBA32F, plus the ID and capture renders at the same size.
    request.budget = imageBudget(limitsFromEnvironment(), kRenderBytesPerPixel + 2 * kFloatRenderBytesPerPixel);
    const bool jsonToStdout = jsonOut == "-";
    OutputFiles outputs;
    job::declareInputs(request, outputs);
    if (!jsonOut.empty() && !jsonToStdout) outputs.declare(jsonOut, "--json");

    job::Job job = job::prepareJob(request);
    noteApproximate(job.scene, request.scenePath);
    if (xy.x >= job.frame.width || xy.y >= job.frame.height)
        throw UsageError("--pixel " + pixel + " is outside the " + std::to_string(job.frame.width) + "x" +
                         std::to_string(job.frame.height) + " frame");
    const vk::Context ctx(vk::ContextCreateInfo{.validation = validationFromEnvironment()});
    vk::Renderer renderer(ctx, job.scene);
    std::optional<explain::PixelExplainer> explainer;
    explainer.emplace(ctx, job.scene);
    const explain::PixelExplanation e = explainer->explain(renderer, job.view, job.frame, xy.x, xy.y);
    if (ctx.validationMessages() > 0)
        throw DeviceError(std::to_string(ctx.validationMessages()) + " Vulkan validation message(s)");
    FILE* text = jsonToStdout ? stderr : stdout;
    std::fprintf(text, "lampa explain: %s, camera \"%s\"\n%s\n", request.scenePath.c_str(), job.camera.name.c_str(),
                 (verbose ? explain::explainText(e, job.scene) : explain::explainShortText(e, job.scene)).c_str());
    if (!jsonOut.empty()) {
        nlohmann::json j{{"tool", "lampa explain"}, {"scene", request.scenePath}, {"camera", job.camera.name}};
        j.update(explain::explainJson(e, job.scene));
        const std::string s = jsonFileText(j, 2, jsonToStdout ? "--json -" : jsonOut);
        if (jsonToStdout) {
            std::fputs(s.c_str(), stdout);
        } else {
            outputs.addInputs(job.inputFiles);
            outputs.write(jsonOut, s);
            outputs.commit();
        }
    }
    return exit_code::kOk;
}

}  // namespace lampa::cli
