// The one JSON-reading helper of lampa's readers (LAMPA_fixed_function, KHR_lights_punctual, the state
// file): type checks, finite 32-bit numbers, fixed-size vectors, (GL enum names: gl/gl_enums_json.h) and
// known-key objects, each failing with InputError "<source>: <path>: <problem>" (exit code 2).
// Value ranges are not here: GL's are in gl/gl_limits.h.
#pragma once

#include <initializer_list>
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>


namespace lampa {

class JsonReader {
public:
    using json = nlohmann::json;
    // `source` starts every message: the file name ("room.gltf", "shot.json").
    explicit JsonReader(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string& path, const std::string& problem) const;
    // Fails with the problem when there is one (the result of a gl/gl_limits.h check).
    void check(const std::optional<std::string>& problem, const std::string& path) const {
        if (problem) fail(path, *problem);
    }

    // An object holding every `required` key and otherwise only `optional` ones ("unknown property").
    void object(const json& v, const std::string& path, std::initializer_list<const char*> required,
                std::initializer_list<const char*> optional = {}) const;
    bool boolean(const json& v, const std::string& path) const;
    std::string string(const json& v, const std::string& path) const;
    // A string that names a file: not empty and without a NUL (which would silently cut the path short
    // at the system call).
    std::string filePath(const json& v, const std::string& path) const;
    // A JSON number that is a finite 32-bit float.
    float number(const json& v, const std::string& path) const;
    // A JSON integer in [lo, hi].
    int integer(const json& v, const std::string& path, int lo, int hi) const;

    template <int N>
    glm::vec<N, float> vec(const json& v, const std::string& path) const {
        if (!v.is_array() || v.size() != size_t(N)) fail(path, "must be an array of " + std::to_string(N) + " numbers");
        glm::vec<N, float> out;
        for (int i = 0; i < N; ++i) out[i] = number(v[size_t(i)], index(path, size_t(i)));
        return out;
    }

    static std::string join(const std::string& path, const std::string& key) {
        return path.empty() ? key : path + "." + key;
    }
    static std::string index(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

private:
    std::string source_;
};

}  // namespace lampa
