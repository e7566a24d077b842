#include "lampa/load_limits_env.h"

#include <cerrno>
#include <cstdlib>
#include <string>

#include "io/error.h"
#include "lampa/cli_common.h"

namespace lampa::cli {

namespace {

// Decimal digits only (no sign, no spaces, no suffix), so "-1" or "1e6" is not taken for something else.
void readLimit(const char* env, uint64_t ceiling, const char* what, uint64_t& value) {
    const char* text = std::getenv(env);
    if (!text) return;
    const std::string s = text;
    const bool digits = !s.empty() && s.size() <= 20 && s.find_first_not_of("0123456789") == std::string::npos;
    errno = 0;
    const unsigned long long v = digits ? std::strtoull(s.c_str(), nullptr, 10) : 0;
    if (!digits || errno == ERANGE || v < 1 || v > ceiling)
        throw UsageError(std::string(env) + "=" + s + ": expected a whole number from 1 to " + std::to_string(ceiling) +
                         " (the limit of " + what + ")");
    value = v;
}

}  // namespace

LoadLimits loadLimitsFromEnvironment() {
    LoadLimits limits;
    for (const LimitInfo& l : loadLimitTable()) readLimit(l.env, l.ceiling, l.what, limits.*l.field);
    return limits;
}

gl_import::ImportLimits importLimitsFromEnvironment() {
    gl_import::ImportLimits limits;
    for (const gl_import::ImportLimitInfo& l : gl_import::importLimitTable())
        readLimit(l.env, l.ceiling, l.what, limits.*l.field);
    return limits;
}

export_gl::ExportLimits exportLimitsFromEnvironment() {
    export_gl::ExportLimits limits;
    readLimit("LAMPA_MAX_EXPORT_BYTES", export_gl::kMaxProgramBytesCeiling, "bytes of C export-gl writes",
              limits.maxProgramBytes);
    return limits;
}

CliLimits limitsFromEnvironment() {
    CliLimits l;
    readLimit("LAMPA_MAX_IMAGE_MEMORY", 1ull << 40, "image buffer bytes of one render", l.imageMemoryBytes);
    readLimit("LAMPA_MAX_IMAGE_PIXELS", 1ull << 32, "pixels of a PNG read", l.imagePixels);
    return l;
}

}  // namespace lampa::cli
