// Argument helpers shared by the subcommands.
#pragma once

#include <cstdint>
#include <string>

#include <glm/glm.hpp>

namespace lampa {
struct Scene;
}

namespace lampa::cli {

// LAMPA_fixed_function 1.1: a scene that names its framebuffer size (viewport) and glClearColor (an
// imported program's) gives them to a command whose --size / --background were not given.
void sceneFrameDefaults(const Scene& scene, bool sizeGiven, bool backgroundGiven, int& width, int& height,
                        glm::vec4& background);

// Flushes stdout and stderr and ends the process without running destructors or atexit handlers, for a
// command whose work is complete (its output files closed). Reports nothing and does not return.
[[noreturn]] void endProcess(int code);

// Vulkan's maxImageDimension2D on lavapipe, and OSMesa's largest buffer side.
inline constexpr int kMaxImageSide = 16384;
// "1280x720" -> (1280, 720): decimal digits only, 1..kMaxImageSide each. Throws UsageError.
void parseSize(const std::string& text, int& width, int& height);
// Refuses (UsageError, naming the budget and how to raise it) a size whose image buffers, estimated as
// width * height * bytesPerPixel, exceed budgetBytes (docs/reliability.md, "Limits").
void checkImageBudget(int width, int height, uint64_t bytesPerPixel, uint64_t budgetBytes, const char* what);
// Limits of a command that the environment may raise (docs/reliability.md, "Limits"): read here, once,
// and handed to the library as values (no global state below the command line).
struct CliLimits {
    uint64_t imageMemoryBytes = 2ull << 30;  // LAMPA_MAX_IMAGE_MEMORY: framebuffers + readback of one render
    uint64_t imagePixels = 16384ull * 16384; // LAMPA_MAX_IMAGE_PIXELS: width * height of a PNG read
};
// Throws UsageError when a variable is set to anything but a positive decimal integer.
CliLimits limitsFromEnvironment();
// Estimated image-buffer bytes per pixel of one render (measured peak RSS growth with the size on the
// room: lampa render 16.4, lampa reference 19.8 bytes per pixel; RGBA32F adds 32).
inline constexpr uint64_t kRenderBytesPerPixel = 20;
inline constexpr uint64_t kFloatRenderBytesPerPixel = 52;

// "0.25" or "25%" -> 0.25, finite, in [0, 1]. Throws UsageError naming the option.
double parseFraction(const std::string& option, const std::string& text);
// "0.1,0.2,0.3" or "0.1,0.2,0.3,1" or "#rrggbb[aa]" -> RGBA. Throws UsageError.
glm::vec4 parseColor(const std::string& text);

}  // namespace lampa::cli
