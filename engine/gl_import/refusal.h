// The one rule of what `import-trace --skip-unsupported` may skip: a refusal whose reason ends in "not
// supported" or "not supported yet" (something lampa does not reproduce), thrown as UnsupportedCall. Malformed
// input (GL errors, unbalanced glBegin/glEnd, stack overflow, bad lists) and budget hits are InputError and
// never skipped; GL 1.5+/2.0 programs throw InputError directly (gl_machine.cpp refuseUnknown).
#pragma once

#include <string>

#include "io/error.h"

namespace lampa::gl_import {

struct UnsupportedCall : InputError {
    using InputError::InputError;
};

// The imported frame draws before it clears and starts from earlier frames' pixels (GlMachine::carryFrames):
// to be imported again collecting from `frame` on (importTrace catches it).
struct EarlierFramesNeeded {
    uint64_t frame = 0;
    explicit EarlierFramesNeeded(uint64_t f) : frame(f) {}
};

// Throws `message` (the whole text: "TRACE: call N glFoo: reason") as UnsupportedCall or InputError by the
// rule above, applied to `reason`.
[[noreturn]] inline void refuse(const std::string& message, const std::string& reason) {
    const auto endsWith = [&](const std::string& p) {
        return reason.size() >= p.size() && reason.compare(reason.size() - p.size(), p.size(), p) == 0;
    };
    if (endsWith("not supported") || endsWith("not supported yet")) throw UnsupportedCall(message);
    throw InputError(message);
}

}  // namespace lampa::gl_import
