// A GL enum read from JSON by its name (gl_enums.h), for the files that spell GL state by name: the
// LAMPA_fixed_function extension and the state file. Kept beside gl_enums, not in io/json_read.h, so that
// the io layer knows nothing of GL.
#pragma once

#include <string>

#include "gl/gl_enums.h"
#include "io/json_read.h"

namespace lampa {

// The enum `v` names ("FRONT_AND_BACK"); withOff false refuses "NONE". Anything else fails naming `path`
// and the accepted names.
template <typename E>
E readGlEnum(const JsonReader& r, const JsonReader::json& v, const std::string& path, bool withOff = true) {
    const std::string s = r.string(v, path);
    if (auto e = enumFromName<E>(s, withOff)) return *e;
    r.fail(path, "\"" + s + "\" is not one of " + enumNames<E>(withOff));
}

}  // namespace lampa
