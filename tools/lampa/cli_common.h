// Argument helpers shared by the subcommands.
#pragma once

#include <string>

#include <glm/glm.hpp>

namespace lampa::cli {

// "1280x720" -> (1280, 720). Throws UsageError.
// Flushes stdout and stderr and ends the process without running destructors or atexit handlers, for a
// command whose work is complete (its output files closed). Reports nothing and does not return.
[[noreturn]] void endProcess(int code);

void parseSize(const std::string& text, int& width, int& height);
// "0.1,0.2,0.3" or "0.1,0.2,0.3,1" or "#rrggbb[aa]" -> RGBA. Throws UsageError.
glm::vec4 parseColor(const std::string& text);

}  // namespace lampa::cli
