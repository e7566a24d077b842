// lampa trace-info TRACE --state-at CALL: the GL state after a call, every group the GL machine keeps
// (gl/gl_groups_json.h), the matrix stacks' tops and depths and the texture binding, as JSON (qapitrace's
// state view). The calls up to it run with --skip-unsupported's rule, so the state past an unsupported call
// is still shown; the skipped calls are counted in the result.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "gl_import/import_limits.h"

namespace lampa::gl_import {

// Throws InputError: an unreadable trace, a call past the end, or a refusal that is not skippable before it.
nlohmann::json stateAt(const std::string& tracePath, uint64_t call, const ImportLimits& limits = {});

}  // namespace lampa::gl_import
