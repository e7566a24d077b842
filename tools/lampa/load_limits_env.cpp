#include "lampa/load_limits_env.h"

#include <cerrno>
#include <cstdlib>
#include <string>

#include "core/error.h"

namespace lampa::cli {

LoadLimits loadLimitsFromEnvironment() {
    LoadLimits limits;
    for (const LimitInfo& l : loadLimitTable()) {
        const char* text = std::getenv(l.env);
        if (!text) continue;
        // Decimal digits only (no sign, no spaces, no suffix), so "-1" or "1e6" is not taken for something else.
        const std::string s = text;
        const bool digits = !s.empty() && s.size() <= 20 && s.find_first_not_of("0123456789") == std::string::npos;
        errno = 0;
        const unsigned long long v = digits ? std::strtoull(s.c_str(), nullptr, 10) : 0;
        if (!digits || errno == ERANGE || v < 1 || v > l.ceiling)
            throw UsageError(std::string(l.env) + "=" + s + ": expected a whole number from 1 to " +
                             std::to_string(l.ceiling) + " (the limit of " + l.what + ")");
        limits.*l.field = v;
    }
    return limits;
}

}  // namespace lampa::cli
