// lampa export-gl SCENE -o scene.c: the scene as a standalone GL 1.x C program (OSMesa + libpng) that makes
// the reference renderer's calls and writes the same image (docs/export-gl.md).
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "io/error.h"
#include "io/output_files.h"
#include "export_gl/export_program.h"
#include "job/render_job.h"
#include "lampa/cli_common.h"
#include "lampa/commands.h"
#include "lampa/load_limits_env.h"

namespace lampa::cli {

int exportGl(int argc, char** argv) {
    CLI::App app{"Write a glTF scene as a standalone C program of legacy GL 1.x calls (OSMesa, libpng) that draws "
                 "the image of lampa reference --convention gl.",
                 "lampa export-gl"};
    std::string out;
    JobOptions options;
    job::JobRequest& request = options.request;
    app.add_option("scene", request.scenePath, "glTF scene (.gltf / .glb)")->required();
    app.add_option("-o,--output", out, "output C source (build: cc -std=c99 scene.c -lOSMesa -lpng -lm)")->required();
    addJobOptions(app, options);  // --size: the program's PNG
    setFooter(app,
              "0 ok, 2 bad usage or bad input (also a program over the size budget: LAMPA_MAX_EXPORT_BYTES, default "
              "256 MiB), 4 output not writable",
              "The program makes the reference's GL calls in its order (gl clip convention, OSMesa): its PNG equals\n"
              "lampa reference --convention gl bit for bit. The output must be a regular file or a new path and no "
              "input.",
              {"lampa export-gl scenes/room.gltf -o room.c --size 640x360 && cc -std=c99 room.c -o room -lOSMesa -lpng -lm "
               "&& ./room room.png"});
    if (!parseArguments(app, "export-gl", argc, argv)) return exit_code::kOk;
    fillJobRequest(app, options);
    const export_gl::ExportLimits limits = exportLimitsFromEnvironment();  // before any work

    OutputFiles outputs;
    job::declareInputs(request, outputs);
    outputs.declare(out, "-o");
    const job::Job job = job::prepareJob(request);
    outputs.addInputs(job.inputFiles);
    const std::string program = export_gl::exportProgram(
        job.scene, job.view, job.frame,
        export_gl::ExportInfo{.source = request.scenePath, .camera = job.camera.name, .version = LAMPA_VERSION},
        limits);
    outputs.write(out, program);
    outputs.commit();
    if (!options.quiet)
        std::printf("%s: %dx%d, camera \"%s\", %zu bytes of C\n", out.c_str(), job.frame.width, job.frame.height,
                    job.camera.name.c_str(), program.size());
    return exit_code::kOk;
}

}  // namespace lampa::cli
