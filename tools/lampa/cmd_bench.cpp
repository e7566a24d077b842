// lampa bench SCENE...: lampa's time per frame against the reference's, lit against unlit, and the
// start-up breakdown, in one process with interleaved frames (compare/bench_run.h). A report, never a gate.
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "compare/bench_report.h"
#include "compare/bench_run.h"
#include "io/error.h"
#include "io/json_text.h"
#include "io/output_files.h"
#include "lampa/cli_common.h"
#include "lampa/commands.h"
#include "lampa/load_limits_env.h"
#include "lampa/env_switches.h"

namespace lampa::cli {

int bench(int argc, char** argv) {
    CLI::App app{"Time lampa's frames against the reference's (legacy GL on OSMesa), interleaved in one run.",
                 "lampa bench"};
    std::vector<std::string> scenes;
    std::string size = "1280x720", jsonOut;
    bench::BenchOptions o;
    app.add_option("scene", scenes, "glTF scenes (.gltf / .glb)")->required();
    app.add_option("--size", size, "image size WxH")->capture_default_str();
    app.add_option("--frames", o.frames, "measured frames of each renderer per scene and camera")->capture_default_str();
    app.add_option("--warmup", o.warmup, "frames of each drawn first, not counted")->capture_default_str();
    app.add_flag("--vertex-count", o.vertexCount,
                 "also count one frame's vertex-shader invocations on both renderers (pipeline-statistics queries)");
    app.add_option("--camera", o.camera, "one camera (index or name) instead of every camera of each scene");
    app.add_option("--json", jsonOut, "also write the results as JSON (schema lampa-bench/1)");
    setFooter(app, "0 ok, 2 bad usage or bad input, 3 device failure, 4 output not writable",
              "Prints ratios first: absolute times drift on shared machines, ratios of one interleaved run hold.",
              {"lampa bench scenes/room.gltf --size 1280x720 --json bench.json"});
    if (!parseArguments(app, "bench", argc, argv)) return exit_code::kOk;
    parseSize(size, o.width, o.height);
    if (o.frames < 1) throw UsageError("bench: --frames must be at least 1 (got " + std::to_string(o.frames) + ")");
    if (o.warmup < 0) throw UsageError("bench: --warmup must be 0 or more (got " + std::to_string(o.warmup) + ")");
    o.limits = loadLimitsFromEnvironment();
    o.vulkan = contextOptionsFromEnvironment();
    job::checkImageBudget(o.width, o.height, imageBudget(limitsFromEnvironment(), kRenderBytesPerPixel));
    OutputFiles outputs;
    for (const std::string& s : scenes) outputs.addInput(s, "the scene");
    if (!jsonOut.empty()) outputs.declare(jsonOut, "--json");

    const bench::BenchResult result = bench::runBench(scenes, o);
    std::fputs(bench::benchTable(result).c_str(), stdout);
    if (!jsonOut.empty()) {
        outputs.write(jsonOut, jsonFileText(bench::benchJson(result), 2, jsonOut));
        outputs.commit();
    }
    return exit_code::kOk;
}

}  // namespace lampa::cli
