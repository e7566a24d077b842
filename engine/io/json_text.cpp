#include "io/json_text.h"

#include <cstdio>
#include <vector>

#include "io/utf8_text.h"

namespace lampa {
namespace {

// Strings dump() would have refused: values and object keys, at any depth (an explicit stack: a deep
// document must not exhaust the C++ stack).
size_t illFormedStrings(const nlohmann::json& root) {
    size_t n = 0;
    std::vector<const nlohmann::json*> todo{&root};
    while (!todo.empty()) {
        const nlohmann::json* j = todo.back();
        todo.pop_back();
        if (j->is_string()) {
            n += !isValidUtf8(j->get_ref<const std::string&>());
        } else if (j->is_object()) {
            for (auto it = j->begin(); it != j->end(); ++it) {
                n += !isValidUtf8(it.key());
                todo.push_back(&it.value());
            }
        } else if (j->is_array()) {
            for (const nlohmann::json& e : *j) todo.push_back(&e);
        }
    }
    return n;
}

}  // namespace

JsonText jsonText(const nlohmann::json& j, int indent) {
    JsonText t;
    t.replacedStrings = illFormedStrings(j);
    // replace: U+FFFD for each maximal ill-formed subpart (the same substitution as io/utf8_text.h).
    t.text = j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
    return t;
}

std::string jsonFileText(const nlohmann::json& j, int indent, const std::string& file) {
    JsonText t = jsonText(j, indent);
    // Said where a person sees it; the file itself stays the format its schema gives.
    if (t.replacedStrings)
        std::fprintf(stderr, "lampa: note: %s: %zu string(s) held invalid UTF-8, replaced by U+FFFD\n", file.c_str(),
                     t.replacedStrings);
    return std::move(t.text) + "\n";
}

}  // namespace lampa
