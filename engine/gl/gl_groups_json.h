// The GL state groups (gl_groups.h) as JSON, group by group, each named after its glPushAttrib bit and each
// value after its GL state variable (GL 2.1 tables 6.5-6.43), enums by their GL names: what
// `lampa trace-info TRACE --state-at CALL` prints, as qapitrace shows a call's state.
#pragma once

#include <nlohmann/json.hpp>

#include "gl/gl_groups.h"

namespace lampa {

nlohmann::json groupsJson(const GlGroups& g);

}  // namespace lampa
