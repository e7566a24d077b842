#include "gltf/gltf_json_check.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <regex>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

#include "io/error.h"

namespace lampa::gltf {
namespace {

using nlohmann::json;

const std::array<const char*, 13> kCollections = {"accessors", "animations", "buffers",  "bufferViews", "cameras",
                                                  "images",    "materials",  "meshes",   "nodes",       "samplers",
                                                  "scenes",    "skins",      "textures"};

// Parses "major.minor" (glTF's version pattern ^[0-9]+\.[0-9]+$).
bool parseVersion(const std::string& s, int& major, int& minor) {
    static const std::regex re("^([0-9]{1,6})\\.([0-9]{1,6})$");
    std::smatch m;
    if (!std::regex_match(s, m, re)) return false;
    major = std::stoi(m[1].str());
    minor = std::stoi(m[2].str());
    return true;
}

void checkAsset(const std::string& f, const json& doc) {
    auto it = doc.find("asset");
    if (it == doc.end()) throw InputError(f + ": asset: missing (required)");
    if (!it->is_object()) throw InputError(f + ": asset: not an object");
    auto v = it->find("version");
    if (v == it->end() || !v->is_string()) throw InputError(f + ": asset.version: missing or not a string");
    int major = 0, minor = 0;
    if (!parseVersion(v->get<std::string>(), major, minor))
        throw InputError(f + ": asset.version: \"" + v->get<std::string>() + "\" is not of the form major.minor");
    if (major != 2) throw InputError(f + ": asset.version: glTF " + v->get<std::string>() + " is not supported (only 2.x)");
    auto mv = it->find("minVersion");
    if (mv != it->end()) {
        int mmaj = 0, mmin = 0;
        if (!mv->is_string() || !parseVersion(mv->get<std::string>(), mmaj, mmin))
            throw InputError(f + ": asset.minVersion: not of the form major.minor");
        if (mmaj != major || mmin > minor)
            throw InputError(f + ": asset.minVersion: " + mv->get<std::string>() + " is greater than asset.version");
        if (mmaj > 2 || (mmaj == 2 && mmin > 0))
            throw InputError(f + ": asset.minVersion: the file needs glTF " + mv->get<std::string>() +
                             "; lampa implements 2.0");
    }
}

std::set<std::string> stringSet(const std::string& f, const json& doc, const char* key) {
    std::set<std::string> out;
    auto it = doc.find(key);
    if (it == doc.end()) return out;
    if (!it->is_array()) throw InputError(f + ": " + key + ": not an array");
    for (size_t i = 0; i < it->size(); ++i) {
        const json& e = (*it)[i];
        const std::string where = f + ": " + key + "[" + std::to_string(i) + "]";
        if (!e.is_string()) throw InputError(where + ": not a string");
        if (!out.insert(e.get<std::string>()).second) throw InputError(where + ": \"" + e.get<std::string>() + "\" listed twice");
    }
    return out;
}

// The kind of object an "extensions" member belongs to, from its JSON path.
std::string objectKind(const std::string& path) {
    static const std::vector<std::pair<std::regex, const char*>> kinds = {
        {std::regex("^$"), "root"},
        {std::regex("^nodes\\[\\d+\\]$"), "node"},
        {std::regex("^scenes\\[\\d+\\]$"), "scene"},
        {std::regex("^materials\\[\\d+\\]$"), "material"},
        {std::regex("^cameras\\[\\d+\\]$"), "camera"},
        {std::regex("^textures\\[\\d+\\]$"), "texture"},
        {std::regex("^samplers\\[\\d+\\]$"), "sampler"},
        {std::regex("^accessors\\[\\d+\\]$"), "accessor"},
        {std::regex("^buffers\\[\\d+\\]$"), "buffer"},
        {std::regex("^bufferViews\\[\\d+\\]$"), "bufferView"},
        {std::regex("^meshes\\[\\d+\\]\\.primitives\\[\\d+\\]$"), "primitive"},
        {std::regex("^meshes\\[\\d+\\]$"), "mesh"},
        {std::regex("^animations\\[\\d+\\]\\.channels\\[\\d+\\]\\.target$"), "channelTarget"},
        {std::regex("^extensions\\.KHR_lights_punctual\\.lights\\[\\d+\\]$"), "khrLight"},
        {std::regex("^materials\\[\\d+\\]\\..*Texture$"), "textureInfo"},
    };
    for (const auto& [re, kind] : kinds)
        if (std::regex_match(path, re)) return kind;
    return "other";
}

// Where the extensions lampa knows of may appear (their specifications); others may appear anywhere.
bool extensionAllowedOn(const std::string& ext, const std::string& kind) {
    if (ext == "KHR_lights_punctual") return kind == "root" || kind == "node";
    if (ext == "LAMPA_fixed_function")
        return kind == "scene" || kind == "material" || kind == "khrLight" || kind == "camera" || kind == "node" ||
               kind == "texture" || kind == "sampler";  // 1.2: texture levels, sampler lodBias
    if (ext == "KHR_mesh_quantization") return false;  // declares formats only; it has no extension objects
    if (ext == "KHR_texture_transform") return kind == "textureInfo";
    if (ext == "KHR_materials_variants") return kind == "root" || kind == "primitive";
    if (ext == "KHR_node_visibility") return kind == "node";
    if (ext == "KHR_animation_pointer") return kind == "channelTarget";
    if (ext == "EXT_texture_webp" || ext == "KHR_texture_basisu") return kind == "texture";
    if (ext == "KHR_draco_mesh_compression") return kind == "primitive";
    if (ext.rfind("KHR_materials_", 0) == 0) return kind == "material";
    return true;
}

// Ranges of the ignored KHR material extensions' factors (their JSON schemas), so that a file lampa
// accepts is one their specifications accept. {extension, property, min, max}; arrays: per component.
void checkKnownExtensionValues(const std::string& where, const std::string& ext, const json& v) {
    struct Range { const char* ext; const char* prop; double lo, hi; };
    static const Range kRanges[] = {
        {"KHR_materials_specular", "specularFactor", 0, 1},
        {"KHR_materials_specular", "specularColorFactor", 0, HUGE_VAL},
        {"KHR_materials_volume", "thicknessFactor", 0, HUGE_VAL},
        {"KHR_materials_volume", "attenuationColor", 0, 1},
        {"KHR_materials_anisotropy", "anisotropyStrength", 0, 1},
        {"KHR_materials_dispersion", "dispersion", 0, HUGE_VAL},
        {"KHR_materials_emissive_strength", "emissiveStrength", 0, HUGE_VAL},
        {"KHR_materials_clearcoat", "clearcoatFactor", 0, 1},
        {"KHR_materials_clearcoat", "clearcoatRoughnessFactor", 0, 1},
        {"KHR_materials_sheen", "sheenColorFactor", 0, 1},
        {"KHR_materials_sheen", "sheenRoughnessFactor", 0, 1},
        {"KHR_materials_transmission", "transmissionFactor", 0, 1},
        {"KHR_materials_iridescence", "iridescenceFactor", 0, 1},
        {"KHR_materials_iridescence", "iridescenceIor", 1, HUGE_VAL},
    };
    auto inRange = [](const json& x, double lo, double hi) { return x.is_number() && x.get<double>() >= lo && x.get<double>() <= hi; };
    for (const Range& r : kRanges) {
        if (ext != r.ext || !v.contains(r.prop)) continue;
        const json& x = v.at(r.prop);
        bool ok = x.is_array() ? !x.empty() : inRange(x, r.lo, r.hi);
        if (x.is_array())
            for (const json& c : x) ok = ok && inRange(c, r.lo, r.hi);
        if (!ok) throw InputError(where + "." + r.prop + ": out of range");
    }
    if (ext == "KHR_materials_ior" && v.contains("ior")) {
        const json& x = v.at("ior");
        if (!x.is_number() || !(x.get<double>() == 0 || x.get<double>() >= 1)) throw InputError(where + ".ior: must be 0 or >= 1");
    }
    if (ext == "KHR_materials_volume" && v.contains("attenuationDistance")) {
        const json& x = v.at("attenuationDistance");
        if (!x.is_number() || !(x.get<double>() > 0)) throw InputError(where + ".attenuationDistance: must be > 0");
    }
}

// Every array of the glTF schema has minItems 1 (LAMPA_fixed_function's `lights` aside: its schema allows [], no
// light enabled); every "extensions" value is an object of objects whose names are declared in extensionsUsed.
// "extras" is application data and is not looked into. The recursion is bounded by checkJsonDepth, which ran over
// the bytes before they were parsed.
bool mayBeEmpty(const std::string& where) {
    const std::string lights = "LAMPA_fixed_function.lights";
    return where.size() >= lights.size() && where.compare(where.size() - lights.size(), lights.size(), lights) == 0;
}

void walk(const std::string& f, const json& v, const std::string& where, const std::set<std::string>& used) {
    if (v.is_array()) {
        if (v.empty() && !mayBeEmpty(where))
            throw InputError(f + ": " + where + ": empty array (glTF requires at least one element)");
        for (size_t i = 0; i < v.size(); ++i) walk(f, v[i], where + "[" + std::to_string(i) + "]", used);
        return;
    }
    if (v.is_number_float() && !std::isfinite(v.get<double>()))
        throw InputError(f + ": " + where + ": number is not finite");
    // tinygltf narrows integers to int (wrapping); lampa's limits keep every valid integer below 2^31.
    if (v.is_number_integer() && (v.get<int64_t>() > INT32_MAX || v.get<int64_t>() < INT32_MIN ||
                                  (v.is_number_unsigned() && v.get<uint64_t>() > uint64_t(INT32_MAX))))
        throw InputError(f + ": " + where + ": integer out of range");
    if (!v.is_object()) return;
    for (auto it = v.begin(); it != v.end(); ++it) {
        const std::string child = where.empty() ? it.key() : where + "." + it.key();
        if (it.key() == "extras") continue;
        if (it.key() == "extensions") {
            if (!it->is_object()) throw InputError(f + ": " + child + ": not an object");
            for (auto e = it->begin(); e != it->end(); ++e) {
                if (!e->is_object()) throw InputError(f + ": " + child + "." + e.key() + ": not an object");
                if (!used.count(e.key()))
                    throw InputError(f + ": " + child + "." + e.key() + ": extension not declared in extensionsUsed");
                if (!extensionAllowedOn(e.key(), objectKind(where)))
                    throw InputError(f + ": " + child + "." + e.key() + ": this extension does not belong on this object");
                checkKnownExtensionValues(f + ": " + child + "." + e.key(), e.key(), *e);
                walk(f, *e, child + "." + e.key(), used);
            }
            continue;
        }
        walk(f, *it, child, used);
    }
}

// "data:[<mediatype>][;base64],<data>": returns the media type, or throws when it is not a data uri we read.
std::string dataUriMime(const std::string& uri, const std::string& where) {
    const size_t comma = uri.find(',');
    if (comma == std::string::npos) throw InputError(where + ": data uri without ','");
    const std::string head = uri.substr(5, comma - 5);
    const size_t semi = head.find(';');
    if (semi == std::string::npos || head.substr(semi) != ";base64")
        throw InputError(where + ": data uri is not base64");
    return head.substr(0, semi);
}

int64_t requiredPositiveInt(const std::string& where, const json& o, const char* key) {
    auto it = o.find(key);
    if (it == o.end()) throw InputError(where + "." + key + ": missing (required)");
    if (!it->is_number_integer() || it->get<int64_t>() < 1) throw InputError(where + "." + key + ": not an integer >= 1");
    return it->get<int64_t>();
}

void checkBuffers(const SceneFile& s, const json& doc, const LoadLimits& limits) {
    auto it = doc.find("buffers");
    if (it == doc.end()) return;
    uint64_t total = 0;
    for (size_t i = 0; i < it->size(); ++i) {
        const json& b = (*it)[i];
        const std::string where = s.path + ": buffers[" + std::to_string(i) + "]";
        const uint64_t len = uint64_t(requiredPositiveInt(where, b, "byteLength"));
        if (len > limits.maxBufferBytes || total + len > limits.maxBufferBytes)
            throw InputError(where + ": " + overLimit(&LoadLimits::maxBufferBytes, total + len, limits));
        total += len;
        auto u = b.find("uri");
        if (u == b.end()) {
            if (!s.binary || i != 0) throw InputError(where + ".uri: missing (only a GLB's first buffer may omit it)");
            if (!s.hasBinChunk) throw InputError(where + ": refers to the GLB BIN chunk, but the file has none");
            // glTF 2.0 section 4.4.3.3: the BIN chunk may be longer (padding), never shorter.
            if (s.binSize < len)
                throw InputError(where + ".byteLength: " + std::to_string(len) + " does not match the BIN chunk (" +
                                 std::to_string(s.binSize) + " bytes)");
            continue;
        }
        if (!u->is_string()) throw InputError(where + ".uri: not a string");
        const std::string uri = u->get<std::string>();
        if (uri.starts_with("data:")) {
            const std::string mime = dataUriMime(uri, where + ".uri");
            if (mime != "application/octet-stream" && mime != "application/gltf-buffer")
                throw InputError(where + ".uri: data uri media type \"" + mime + "\" is not a buffer type");
            continue;
        }
        uint64_t size = 0;
        resolveContained(s, uri, where, limits.maxFileBytes, &size);
        if (size != len)
            throw InputError(where + ".byteLength: " + std::to_string(len) + " but the file has " + std::to_string(size) + " bytes");
    }
}

std::string readHeader(const std::string& path, size_t n, std::vector<unsigned char>& out) {
    out.assign(n, 0);
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) return "cannot open";
    size_t done = 0;
    while (done < n) {
        const ssize_t r = ::read(fd, out.data() + done, n - done);
        if (r <= 0) break;
        done += size_t(r);
    }
    ::close(fd);
    out.resize(done);
    return {};
}

void checkImages(const SceneFile& s, const json& doc, const LoadLimits& limits) {
    auto it = doc.find("images");
    if (it == doc.end()) return;
    for (size_t i = 0; i < it->size(); ++i) {
        const json& im = (*it)[i];
        const std::string where = s.path + ": images[" + std::to_string(i) + "]";
        const bool hasUri = im.contains("uri"), hasView = im.contains("bufferView");
        if (hasUri == hasView) throw InputError(where + ": needs exactly one of uri and bufferView");
        if (auto m = im.find("mimeType"); m != im.end()) {
            if (!m->is_string() || (*m != "image/png" && *m != "image/jpeg"))
                throw InputError(where + ".mimeType: only image/png and image/jpeg are allowed");
        } else if (hasView) {
            throw InputError(where + ".mimeType: required when the image is in a bufferView");
        }
        if (hasView) {
            const json& v = im["bufferView"];
            const auto views = doc.find("bufferViews");
            const size_t count = views != doc.end() && views->is_array() ? views->size() : 0;
            if (!v.is_number_integer() || v.get<int64_t>() < 0 || uint64_t(v.get<int64_t>()) >= count)
                throw InputError(where + ".bufferView: " + v.dump() + " is not a bufferView of the file (it has " +
                                 std::to_string(count) + ")");
        }
        if (!hasUri) continue;
        if (!im["uri"].is_string()) throw InputError(where + ".uri: not a string");
        const std::string uri = im["uri"].get<std::string>();
        if (uri.starts_with("data:")) {
            const std::string mime = dataUriMime(uri, where + ".uri");
            if (mime != "image/png" && mime != "image/jpeg")
                throw InputError(where + ".uri: data uri media type \"" + mime + "\" is not image/png or image/jpeg");
            continue;  // the bytes are checked when tinygltf hands them to our image callback
        }
        const std::string path = resolveContained(s, uri, where, limits.maxFileBytes);
        std::vector<unsigned char> head;
        readHeader(path, 256 * 1024, head);
        const std::string why = checkImageHeader(head.data(), head.size(), limits.maxImagePixels);
        if (!why.empty()) throw InputError(where + ": " + why);
    }
}

// Index fields (glTF 2.0 section 3.2, schema glTFid: an integer >= 0): checked on the JSON as written, because
// tinygltf turns a wrong-typed or negative index into -1, "absent" (so "mesh": -1, 0.5 or "0" drew nothing),
// and narrows 1e300 to an int. Each must be a JSON integer, >= 0 and an index of its target array.
class IndexCheck {
public:
    IndexCheck(const std::string& f, const json& doc) : f_(f), doc_(doc) {}

    void run() {
        field("", doc_, "scene", "scenes");
        each("scenes", [&](const std::string& o, const json& s) { list(o, s, "nodes", "nodes"); });
        each("nodes", [&](const std::string& o, const json& n) {
            field(o, n, "mesh", "meshes");
            field(o, n, "camera", "cameras");
            field(o, n, "skin", "skins");
            list(o, n, "children", "nodes");
            if (const json* k = member(member(n, "extensions"), "KHR_lights_punctual"))
                field(o + ".extensions.KHR_lights_punctual", *k, "light", "extensions.KHR_lights_punctual.lights", khrLights());
        });
        each("meshes", [&](const std::string& o, const json& m) {
            const json* prims = member(m, "primitives");
            if (!prims || !prims->is_array()) return;
            for (size_t p = 0; p < prims->size(); ++p) {
                const json& pr = (*prims)[p];
                const std::string po = o + ".primitives[" + std::to_string(p) + "]";
                field(po, pr, "indices", "accessors");
                field(po, pr, "material", "materials");
                if (const json* a = member(pr, "attributes"); a && a->is_object())
                    for (auto it = a->begin(); it != a->end(); ++it) index(po + ".attributes." + it.key(), *it, "accessors");
                if (const json* t = member(pr, "targets"); t && t->is_array())
                    for (size_t k = 0; k < t->size(); ++k)
                        if ((*t)[k].is_object())
                            for (auto it = (*t)[k].begin(); it != (*t)[k].end(); ++it)
                                index(po + ".targets[" + std::to_string(k) + "]." + it.key(), *it, "accessors");
            }
        });
        each("accessors", [&](const std::string& o, const json& a) {
            field(o, a, "bufferView", "bufferViews");
            if (const json* s = member(a, "sparse")) {
                if (const json* i = member(*s, "indices")) field(o + ".sparse.indices", *i, "bufferView", "bufferViews");
                if (const json* v = member(*s, "values")) field(o + ".sparse.values", *v, "bufferView", "bufferViews");
            }
        });
        each("bufferViews", [&](const std::string& o, const json& v) { field(o, v, "buffer", "buffers"); });
        each("images", [&](const std::string& o, const json& im) { field(o, im, "bufferView", "bufferViews"); });
        each("textures", [&](const std::string& o, const json& t) {
            field(o, t, "source", "images");
            field(o, t, "sampler", "samplers");
        });
        // Texture references: every "...Texture" object of a material (core and KHR_materials_* alike).
        each("materials", [&](const std::string& o, const json& m) { textureInfos(o, m, 0); });
        each("skins", [&](const std::string& o, const json& s) {
            field(o, s, "skeleton", "nodes");
            field(o, s, "inverseBindMatrices", "accessors");
            list(o, s, "joints", "nodes");
        });
        each("animations", [&](const std::string& o, const json& an) {
            const json* samplers = member(an, "samplers");
            const size_t samplerCount = samplers && samplers->is_array() ? samplers->size() : 0;
            if (samplers && samplers->is_array())
                for (size_t s = 0; s < samplers->size(); ++s) {
                    const std::string so = o + ".samplers[" + std::to_string(s) + "]";
                    field(so, (*samplers)[s], "input", "accessors");
                    field(so, (*samplers)[s], "output", "accessors");
                }
            if (const json* ch = member(an, "channels"); ch && ch->is_array())
                for (size_t c = 0; c < ch->size(); ++c) {
                    const std::string co = o + ".channels[" + std::to_string(c) + "]";
                    field(co, (*ch)[c], "sampler", o + ".samplers", samplerCount);
                    if (const json* t = member((*ch)[c], "target")) field(co + ".target", *t, "node", "nodes");
                }
        });
    }

private:
    static const json* member(const json* o, const char* key) { return o ? member(*o, key) : nullptr; }
    static const json* member(const json& o, const char* key) {
        if (!o.is_object()) return nullptr;
        auto it = o.find(key);
        return it == o.end() ? nullptr : &*it;
    }
    size_t count(const char* key) const {
        const json* a = member(doc_, key);
        return a && a->is_array() ? a->size() : 0;
    }
    size_t khrLights() const {
        const json* l = member(member(member(doc_, "extensions"), "KHR_lights_punctual"), "lights");
        return l && l->is_array() ? l->size() : 0;
    }
    template <typename F>
    void each(const char* key, F&& f) {
        const json* a = member(doc_, key);
        if (!a || !a->is_array()) return;
        for (size_t i = 0; i < a->size(); ++i) f(std::string(key) + "[" + std::to_string(i) + "]", (*a)[i]);
    }
    void index(const std::string& where, const json& v, const std::string& target, size_t size) const {
        if (!v.is_number_integer() || (v.is_number_integer() && !v.is_number_unsigned() && v.get<int64_t>() < 0))
            throw InputError(f_ + ": " + where + ": must be a non-negative integer index (got " + v.dump() + ")");
        const uint64_t i = v.is_number_unsigned() ? v.get<uint64_t>() : uint64_t(v.get<int64_t>());
        if (i >= size)
            throw InputError(f_ + ": " + where + ": refers to " + target + "[" + std::to_string(i) +
                             "], which does not exist (the file has " + std::to_string(size) + ")");
    }
    void index(const std::string& where, const json& v, const char* target) const { index(where, v, target, count(target)); }
    void field(const std::string& o, const json& obj, const char* key, const std::string& target, size_t size) const {
        if (const json* v = member(obj, key)) index((o.empty() ? "" : o + ".") + key, *v, target, size);
    }
    void field(const std::string& o, const json& obj, const char* key, const char* target) const {
        field(o, obj, key, target, count(target));
    }
    void list(const std::string& o, const json& obj, const char* key, const char* target) const {
        const json* a = member(obj, key);
        if (!a) return;
        if (!a->is_array()) throw InputError(f_ + ": " + o + "." + key + ": not an array");
        for (size_t i = 0; i < a->size(); ++i) index(o + "." + key + "[" + std::to_string(i) + "]", (*a)[i], target);
    }
    // "index" of every texture reference (an object member named "*Texture") under a material, at most a
    // few levels down (pbrMetallicRoughness, extensions.KHR_materials_*); texCoord must be an integer >= 0.
    void textureInfos(const std::string& o, const json& v, int level) {
        if (!v.is_object() || level > 3) return;
        for (auto it = v.begin(); it != v.end(); ++it) {
            const std::string& k = it.key();
            const std::string w = o + "." + k;
            if (k.size() > 7 && k.compare(k.size() - 7, 7, "Texture") == 0 && it->is_object()) {
                field(w, *it, "index", "textures");
                if (const json* tc = member(*it, "texCoord"); tc && (!tc->is_number_integer() || (!tc->is_number_unsigned() && tc->get<int64_t>() < 0)))
                    throw InputError(f_ + ": " + w + ".texCoord: must be a non-negative integer (got " + tc->dump() + ")");
            } else if (k != "extras") {
                textureInfos(w, *it, level + 1);
            }
        }
    }

    const std::string& f_;
    const json& doc_;
};

}  // namespace

bool isImplementedExtension(const std::string& name) {
    return name == "KHR_lights_punctual" || name == "LAMPA_fixed_function" || name == "KHR_mesh_quantization" ||
           name == "KHR_materials_unlit" || name == "KHR_texture_transform";
}

void checkDocument(const SceneFile& s, const json& doc, const LoadLimits& limits) {
    const std::string& f = s.path;
    if (!doc.is_object()) throw InputError(f + ": the JSON document is not an object");
    checkAsset(f, doc);
    for (const char* key : kCollections) {
        auto it = doc.find(key);
        if (it == doc.end()) continue;
        if (!it->is_array()) throw InputError(f + ": " + key + ": not an array");
        if (it->empty()) throw InputError(f + ": " + key + ": empty array (omit it instead)");
        if (it->size() > limits.maxObjects)
            throw InputError(f + ": " + key + ": " + overLimit(&LoadLimits::maxObjects, it->size(), limits));
        for (size_t i = 0; i < it->size(); ++i)
            if (!(*it)[i].is_object()) throw InputError(f + ": " + key + "[" + std::to_string(i) + "]: not an object");
    }
    // Limits on what the rest of the load works through, before the walks over every object below and before
    // tinygltf parses it (each count is linear).
    if (auto nodes = doc.find("nodes"); nodes != doc.end() && nodes->size() > limits.maxNodes)
        throw InputError(f + ": " + overLimit(&LoadLimits::maxNodes, nodes->size(), limits));
    if (auto meshes = doc.find("meshes"); meshes != doc.end()) {
        uint64_t primitives = 0;
        for (const json& m : *meshes)
            if (auto p = m.find("primitives"); p != m.end() && p->is_array()) primitives += p->size();
        if (primitives > limits.maxPrimitives)
            throw InputError(f + ": meshes: " + overLimit(&LoadLimits::maxPrimitives, primitives, limits));
    }
    const std::set<std::string> used = stringSet(f, doc, "extensionsUsed");
    const std::set<std::string> required = stringSet(f, doc, "extensionsRequired");
    for (const std::string& r : required) {
        if (!used.count(r)) throw InputError(f + ": extensionsRequired: \"" + r + "\" is not in extensionsUsed");
        if (!isImplementedExtension(r))
            throw InputError(f + ": extensionsRequired: \"" + r + "\" is not implemented by lampa, and the file says it cannot be shown without it");
    }
    if (used.count("KHR_mesh_quantization") && !required.count("KHR_mesh_quantization"))
        throw InputError(f + ": extensionsUsed: KHR_mesh_quantization must also be in extensionsRequired (its spec says so)");
    walk(f, doc, "", used);
    IndexCheck(f, doc).run();
    if (auto acc = doc.find("accessors"); acc != doc.end())
        for (size_t i = 0; i < acc->size(); ++i)
            if ((*acc)[i].contains("byteOffset") && !(*acc)[i].contains("bufferView"))
                throw InputError(f + ": accessors[" + std::to_string(i) + "].byteOffset: given without a bufferView");
    // KHR_animation_pointer channels (tinygltf 2.7.0 drops them): the pointer path needs the extension's
    // JSON pointer and no node; the extension needs the pointer path.
    if (auto an = doc.find("animations"); an != doc.end())
        for (size_t i = 0; i < an->size(); ++i) {
            auto ch = (*an)[i].find("channels");
            if (ch == (*an)[i].end() || !ch->is_array()) continue;
            for (size_t c = 0; c < ch->size(); ++c) {
                const std::string w = f + ": animations[" + std::to_string(i) + "].channels[" + std::to_string(c) + "].target";
                const json& t = (*ch)[c].value("target", json::object());
                const bool pointerPath = t.value("path", json()) == "pointer";
                const json* ext = nullptr;
                if (auto e = t.find("extensions"); e != t.end() && e->contains("KHR_animation_pointer")) ext = &e->at("KHR_animation_pointer");
                if (ext && !pointerPath) throw InputError(w + ".path: must be \"pointer\" with KHR_animation_pointer");
                if (!pointerPath) continue;
                if (!ext) throw InputError(w + ": path \"pointer\" needs the KHR_animation_pointer extension");
                if (t.contains("node")) throw InputError(w + ".node: not allowed with path \"pointer\"");
                auto ptr = ext->find("pointer");
                if (ptr == ext->end() || !ptr->is_string() || ptr->get<std::string>().rfind("/", 0) != 0)
                    throw InputError(w + ".extensions.KHR_animation_pointer.pointer: missing or not a JSON pointer");
            }
        }
    if (auto nodes = doc.find("nodes"); nodes != doc.end())
        for (size_t i = 0; i < nodes->size(); ++i) {
            const json& n = (*nodes)[i];
            if (n.contains("matrix") && (n.contains("translation") || n.contains("rotation") || n.contains("scale")))
                throw InputError(f + ": nodes[" + std::to_string(i) + "]: has both matrix and translation/rotation/scale");
        }
    checkBuffers(s, doc, limits);
    checkImages(s, doc, limits);
}

void checkJsonDepth(const std::string& f, std::string_view text, const LoadLimits& limits) {
    // One pass over the bytes, O(size): brackets outside strings open and close a level; inside a string
    // a backslash escapes the next byte, so "\"[" opens nothing. The syntax itself is left to the parser;
    // this only guarantees that no parser recursion (nlohmann, tinygltf's Value, walk()) goes deeper
    // than maxJsonDepth. The path of the first levels is tracked to name the object in the message.
    const uint64_t limit = std::min<uint64_t>(limits.maxJsonDepth, kJsonDepthCeiling);
    struct Level {
        bool array;
        uint64_t index;   // arrays: the element being read
        std::string key;  // objects: the member being read
    };
    constexpr size_t kNamedLevels = 4;  // the message names this many levels of the path
    std::vector<Level> named;
    uint64_t depth = 0;
    bool inString = false, escaped = false, keyPending = false;
    size_t stringStart = 0;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') {
                inString = false;
                // In an object, a string followed by ':' is the member name (kept for the first levels).
                if (keyPending && depth > 0 && depth == named.size() && !named.back().array)
                    named.back().key.assign(text.substr(stringStart, std::min<size_t>(i - stringStart, 64)));
                keyPending = false;
            }
            continue;
        }
        switch (c) {
        case '"':
            inString = true;
            stringStart = i + 1;
            break;
        case '[':
        case '{':
            if (++depth > limit) {
                std::string where;
                for (const Level& l : named)
                    where += l.array ? "[" + std::to_string(l.index) + "]" : (where.empty() ? "" : ".") + l.key;
                if (depth - 1 > named.size()) where += "...";
                throw InputError(f + ": " + (where.empty() ? std::string("JSON") : where) + ": " +
                                 overLimit(&LoadLimits::maxJsonDepth, depth, limits));
            }
            if (named.size() < kNamedLevels && depth == named.size() + 1) named.push_back({c == '[', 0, {}});
            keyPending = c == '{';
            break;
        case ']':
        case '}':
            if (depth == named.size() && depth > 0) named.pop_back();
            if (depth > 0) --depth;
            keyPending = false;
            break;
        case ',':
            if (depth == named.size() && depth > 0) {
                if (named.back().array) ++named.back().index;
                else keyPending = true;
            }
            break;
        default:
            break;
        }
    }
}

std::string checkImageHeader(const unsigned char* d, uint64_t n, uint64_t maxPixels) {
    auto be32 = [&](uint64_t at) {
        return uint32_t(d[at]) << 24 | uint32_t(d[at + 1]) << 16 | uint32_t(d[at + 2]) << 8 | uint32_t(d[at + 3]);
    };
    auto sizeOk = [&](uint64_t w, uint64_t h) -> std::string {
        if (w == 0 || h == 0) return "image has zero width or height";
        if (w > maxPixels / h) return "image is " + std::to_string(w) + "x" + std::to_string(h) + ", over the pixel limit of " + std::to_string(maxPixels) + " " +
                                       limitHint(&LoadLimits::maxImagePixels);
        return {};
    };
    static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (n >= 8 && std::equal(kPng, kPng + 8, d)) {
        // signature, then the IHDR chunk: length 13, "IHDR", width, height, 5 bytes, CRC.
        if (n < 33) return "PNG ends inside its IHDR header";
        if (be32(8) != 13 || d[12] != 'I' || d[13] != 'H' || d[14] != 'D' || d[15] != 'R')
            return "PNG does not start with an IHDR chunk";
        return sizeOk(be32(16), be32(20));
    }
    if (n >= 3 && d[0] == 0xFF && d[1] == 0xD8 && d[2] == 0xFF) {
        // Walk the marker segments to the first start-of-frame (SOF0..SOF15 except DHT, JPG, DAC).
        uint64_t p = 2;
        while (p + 4 <= n) {
            if (d[p] != 0xFF) return "JPEG segment does not start with a marker";
            const unsigned m = d[p + 1];
            if (m == 0xFF) { ++p; continue; }
            if (m == 0x01 || (m >= 0xD0 && m <= 0xD7)) { p += 2; continue; }
            if (m < 0xC0 || m == 0xD8 || m == 0xD9 || m == 0xDA) return "JPEG has no frame header before its data";
            const uint64_t len = uint64_t(d[p + 2]) << 8 | d[p + 3];
            if (len < 2) return "JPEG segment length is invalid";
            const bool sof = m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC;
            if (sof) {
                if (p + 9 > n) return "JPEG ends inside its frame header";
                return sizeOk(uint64_t(d[p + 7]) << 8 | d[p + 8], uint64_t(d[p + 5]) << 8 | d[p + 6]);
            }
            p += 2 + len;
        }
        return "JPEG ends before its frame header";
    }
    return "image is neither PNG nor JPEG";
}

}  // namespace lampa::gltf
