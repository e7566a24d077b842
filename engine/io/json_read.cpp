#include "io/json_read.h"

#include <cmath>
#include <limits>

#include "io/error.h"

namespace lampa {

void JsonReader::fail(const std::string& path, const std::string& problem) const {
    throw InputError(source_ + ": " + (path.empty() ? "" : path + ": ") + problem);
}

void JsonReader::object(const json& v, const std::string& path, std::initializer_list<const char*> required,
                        std::initializer_list<const char*> optional) const {
    if (!v.is_object()) fail(path, std::string("not an object (found ") + v.type_name() + ")");
    for (const char* k : required)
        if (!v.contains(k)) fail(join(path, k), "missing");
    for (auto it = v.begin(); it != v.end(); ++it) {
        bool known = false;
        for (const char* k : required) known = known || it.key() == k;
        for (const char* k : optional) known = known || it.key() == k;
        if (!known) fail(join(path, it.key()), "unknown property");
    }
}

bool JsonReader::boolean(const json& v, const std::string& path) const {
    if (!v.is_boolean()) fail(path, std::string("not a boolean (found ") + v.type_name() + ")");
    return v.get<bool>();
}

std::string JsonReader::string(const json& v, const std::string& path) const {
    if (!v.is_string()) fail(path, std::string("not a string (found ") + v.type_name() + ")");
    return v.get<std::string>();
}

std::string JsonReader::filePath(const json& v, const std::string& path) const {
    std::string s = string(v, path);
    if (s.empty()) fail(path, "is empty; it must name a file");
    if (s.find('\0') != std::string::npos)
        fail(path, "holds a NUL byte (\\u0000 at byte " + std::to_string(s.find('\0')) + "); a file path cannot");
    return s;
}

float JsonReader::number(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, std::string("not a number (found ") + v.type_name() + ")");
    const double d = v.get<double>();
    if (!std::isfinite(d) || std::fabs(d) > double(std::numeric_limits<float>::max()))
        fail(path, "not a finite 32-bit float");
    return float(d);
}

int JsonReader::integer(const json& v, const std::string& path, int lo, int hi) const {
    if (!v.is_number_integer()) fail(path, std::string("not an integer (found ") + v.type_name() + ")");
    const long long i = v.get<long long>();
    if (i < lo || i > hi) fail(path, std::to_string(i) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return int(i);
}

}  // namespace lampa
