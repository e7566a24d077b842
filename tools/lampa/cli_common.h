// Argument helpers shared by the subcommands.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "job/render_job.h"

namespace CLI {
class App;
}

namespace lampa::cli {

// Every subcommand parses its arguments with this, so that `lampa <command> --help` behaves the same
// everywhere: the help (ending with the command's footer of exit codes) goes to stdout and the command
// exits 0 (parseArguments returns false); a parse error is a UsageError "<command>: <what> (see lampa
// <command> --help)", exit 2. `command` is the subcommand's name, e.g. "render".
[[nodiscard]] bool parseArguments(CLI::App& app, const std::string& command, int argc, char** argv);
// The view options render, reference, explain and export-gl share, declared once by addJobOptions: --size,
// --camera, --scene, --background, --state, -q. The raw strings stay here until fillJobRequest parses them.
struct JobOptions {
    job::JobRequest request;
    std::string size = "1280x720";
    std::string background = "0,0,0,1";
    int sceneIndex = -1;
    bool quiet = false;  // -q: no summary line, no progress line (warnings and errors are still said)
};
// Declares the six options (in that order) on `app`. `cameraExtra`: what this command's --camera takes
// besides an index, a name and 'auto' (render: ", or 'all' (one image per camera)").
void addJobOptions(CLI::App& app, JobOptions& o, const std::string& cameraExtra = "");
// After parseArguments: the options and the LAMPA_MAX_* limits into o.request (job/render_job.h). Throws
// UsageError.
void fillJobRequest(const CLI::App& app, JobOptions& o);
// Sets the --help footer: "Exit codes: <exitCodes>." and then `notes`, when given, on the next lines.
// A warning on stderr when an output PNG's name does not end in .png (the file is a PNG all the same).
void warnIfNotPng(const std::string& path);

// `examples`: command lines printed under "Examples:" (every command's help shows at least one).
void setFooter(CLI::App& app, const std::string& exitCodes, const std::string& notes,
               const std::vector<std::string>& examples);

// "lampa: approximate: ..." on stderr when the scene is an import that skipped calls (Scene::approximate):
// render, reference and explain draw it as any scene, and say so whatever -q says (docs/trace-import.md).
void noteApproximate(const Scene& scene, const std::string& scenePath);

// Flushes stdout and stderr and ends the process without running destructors or atexit handlers, for a
// command whose work is complete (its output files closed). Reports nothing and does not return.
[[noreturn]] void endProcess(int code);

// Vulkan's maxImageDimension2D on lavapipe, and OSMesa's largest buffer side.
inline constexpr int kMaxImageSide = 16384;
// "1280x720" -> (1280, 720): decimal digits only, 1..kMaxImageSide each. Throws UsageError.
void parseSize(const std::string& text, int& width, int& height);
// Limits of a command that the environment may raise (docs/reliability.md, "Limits"): read here, once,
// and handed to the library as values (no global state below the command line).
struct CliLimits {
    uint64_t imageMemoryBytes = 2ull << 30;  // LAMPA_MAX_IMAGE_MEMORY: framebuffers + readback of one render
    uint64_t imagePixels = 16384ull * 16384; // LAMPA_MAX_IMAGE_PIXELS: width * height of a PNG read
};
// Read by limitsFromEnvironment() (lampa/load_limits_env.h).
// Estimated image-buffer bytes per pixel of one render (measured peak RSS growth with the size on the
// room: lampa render 16.4, lampa reference 19.8 bytes per pixel; RGBA32F adds 32).
inline constexpr uint64_t kRenderBytesPerPixel = 20;
inline constexpr uint64_t kFloatRenderBytesPerPixel = 52;
// The budget of one render from the environment's limits (job::checkImageBudget refuses sizes over it).
inline job::ImageBudget imageBudget(const CliLimits& limits, uint64_t bytesPerPixel) {
    return job::ImageBudget{.bytesPerPixel = bytesPerPixel, .bytes = limits.imageMemoryBytes};
}

// "0.25" or "25%" -> 0.25, finite, in [0, 1]. Throws UsageError naming the option.
double parseFraction(const std::string& option, const std::string& text);
// "0.1,0.2,0.3" or "0.1,0.2,0.3,1" or "#rrggbb[aa]" -> RGBA. Throws UsageError.
glm::vec4 parseColor(const std::string& text);

}  // namespace lampa::cli
