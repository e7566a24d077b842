// lampa: GL fixed-function lighting on Vulkan. Dispatches subcommands and maps errors to exit codes.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <exception>
#include <string>
#include <vector>

#include <sys/utsname.h>

#include "io/error.h"
#include "lampa/commands.h"
#include "lampa_commit.h"
#include "reference/reference_renderer.h"
#include "vk/context.h"

namespace {

const char* kUsage =
    "usage: lampa <command> [options]\n"
    "\n"
    "commands:\n"
    "  render SCENE -o OUT.png     render a glTF scene headless with Vulkan (lavapipe)\n"
    "  reference SCENE -o OUT.png  render the same scene through legacy OpenGL (OSMesa / EGL)\n"
    "  compare A.png B.png         compare two images; or: compare SCENE... --out DIR\n"
    "  view SCENE                  open the interactive viewer\n"
    "  explain SCENE --pixel X,Y   why a pixel of `render` has its colour: the lighting sum term by term\n"
    "  capture -o T.trace -- PROG  trace a GL program with apitrace (under Xvfb without a display)\n"
    "  trace-info TRACE            frames and calls of an apitrace trace (--dump: exact values)\n"
    "  import-trace TRACE -o S.gltf  a GL 1.x program's frame (apitrace capture) as a glTF scene\n"
    "  bench SCENE...              time per frame against the reference, in one interleaved run\n"
    "  export-gl SCENE -o S.c      the scene as a standalone GL 1.x C program (OSMesa) drawing the reference\n"
    "\n"
    "  lampa <command> --help      options of a command\n"
    "  lampa --version             version, commit, Vulkan driver and GL reference\n"
    "\n"
    "exit codes: 0 ok, 1 images differ (compare), 2 bad usage or bad input,\n"
    "            3 device/driver/display failure, 4 output not writable,\n"
    "            5 sizes differ (compare), 6 approximate: calls were skipped (compare), 70 internal error\n";

// lavapipe's ICD manifest for this machine's architecture: Mesa installs one per architecture,
// /usr/share/vulkan/icd.d/lvp_icd.<uname -m>.json (x86_64, aarch64, i686, ...). When that name is absent and
// exactly one lvp_icd.*.json is installed, that one. Empty when there is none.
std::string lavapipeManifest() {
    namespace fs = std::filesystem;
    const fs::path dir = "/usr/share/vulkan/icd.d";
    std::error_code ec;
    struct utsname u {};
    if (::uname(&u) == 0) {
        const fs::path own = dir / (std::string("lvp_icd.") + u.machine + ".json");
        if (fs::is_regular_file(own, ec)) return own.string();
    }
    std::vector<std::string> found;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.starts_with("lvp_icd.") && name.ends_with(".json") && it->is_regular_file(ec)) found.push_back(it->path());
    }
    return found.size() == 1 ? found.front() : std::string();
}

// lampa's exactness is measured on lavapipe, so it is the default device when installed. Pinning it also
// spares the Vulkan loader from loading every other installed driver (about 40 ms per run here).
// A user who names drivers (VK_ICD_FILENAMES / VK_DRIVER_FILES) keeps that choice.
void preferLavapipe() {
    for (const char* v : {"VK_ICD_FILENAMES", "VK_DRIVER_FILES", "VK_ADD_DRIVER_FILES", "VK_LOADER_DRIVERS_SELECT"})
        if (std::getenv(v)) return;
    const std::string lvp = lavapipeManifest();
    if (!lvp.empty()) setenv("VK_DRIVER_FILES", lvp.c_str(), 0);
}

// lampa --version: the release and commit, then the Vulkan device and driver lampa would draw with and the GL
// reference's renderer (each "unavailable: why" when it cannot start; still exit 0).
int printVersion() {
    using namespace lampa;
    std::printf("lampa %s (commit %s)\n", LAMPA_VERSION, LAMPA_COMMIT);
    try {
        const vk::Context context(vk::ContextCreateInfo{});
        const vk::DeviceInfo& d = context.info();
        std::printf("Vulkan: %s, driver %s %s, API %s\n", d.deviceName.c_str(), d.driverName.c_str(),
                    d.driverInfo.c_str(), d.apiVersion.c_str());
    } catch (const std::exception& e) {
        std::printf("Vulkan: unavailable: %s\n", e.what());
    }
    try {
        const reference::ReferenceRenderer ref(reference::GlBackend::OSMesa);
        std::printf("GL reference (OSMesa): %s, %s\n", ref.info().glRenderer.c_str(), ref.info().glVersion.c_str());
    } catch (const std::exception& e) {
        std::printf("GL reference (OSMesa): unavailable: %s\n", e.what());
    }
    return exit_code::kOk;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace lampa;
    if (argc < 2) {
        std::fputs(kUsage, stderr);
        return exit_code::kBadInput;
    }
    const std::string cmd = argv[1];
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
        std::fputs(kUsage, stdout);
        return exit_code::kOk;
    }
    preferLavapipe();
    if (cmd == "--version") return printVersion();
    try {
        if (cmd == "render") return cli::render(argc - 1, argv + 1);
        if (cmd == "reference") return cli::reference(argc - 1, argv + 1);
        if (cmd == "compare") return cli::compare(argc - 1, argv + 1);
        if (cmd == "view") return cli::view(argc - 1, argv + 1);
        if (cmd == "explain") return cli::explainPixel(argc - 1, argv + 1);
        if (cmd == "trace-info") return cli::traceInfo(argc - 1, argv + 1);
        if (cmd == "import-trace") return cli::importTrace(argc - 1, argv + 1);
        if (cmd == "bench") return cli::bench(argc - 1, argv + 1);
        if (cmd == "export-gl") return cli::exportGl(argc - 1, argv + 1);
        if (cmd == "capture") return cli::capture(argc - 1, argv + 1);
        std::fprintf(stderr, "lampa: unknown command '%s'\n\n%s", cmd.c_str(), kUsage);
        return exit_code::kBadInput;
    } catch (const UsageError& e) {
        std::fprintf(stderr, "lampa: %s\n", e.what());
        return exit_code::kBadInput;
    } catch (const SizeMismatchError& e) {
        std::fprintf(stderr, "lampa: %s\n", e.what());
        return exit_code::kSizeMismatch;
    } catch (const InputError& e) {
        std::fprintf(stderr, "lampa: %s\n", e.what());
        return exit_code::kBadInput;
    } catch (const DeviceError& e) {
        std::fprintf(stderr, "lampa: %s\n", e.what());
        return exit_code::kDevice;
    } catch (const OutputError& e) {
        std::fprintf(stderr, "lampa: %s\n", e.what());
        return exit_code::kOutput;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "lampa: out of memory\n");
        return exit_code::kInternal;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lampa: internal error: %s\n", e.what());
        return exit_code::kInternal;
    }
}
