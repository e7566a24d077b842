// The text of every JSON file lampa writes -- results.json (compare scene and trace mode, --merge),
// compare --json, bench --json, explain --json, the viewer's state files, import-trace's .gltf -- from one
// function. nlohmann's dump() throws type_error.316 on a string that is not UTF-8, and a path on Linux may
// hold any bytes: that would lose a whole run at its end. Here each ill-formed sequence becomes U+FFFD
// (error_handler_t::replace) and the file says so on stderr (docs/reliability.md, "Text in outputs").
#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace lampa {

struct JsonText {
    std::string text;
    size_t replacedStrings = 0;  // strings (values and keys) that held ill-formed UTF-8
};

// j.dump(indent) (-1: one line) that never throws: ill-formed UTF-8 replaced, one U+FFFD per maximal subpart.
JsonText jsonText(const nlohmann::json& j, int indent);

// The text of the JSON file `file`: jsonText(j, indent) and a final newline. When strings were replaced,
// prints "lampa: note: <file>: N string(s) held invalid UTF-8, replaced by U+FFFD" on stderr.
std::string jsonFileText(const nlohmann::json& j, int indent, const std::string& file);

}  // namespace lampa
