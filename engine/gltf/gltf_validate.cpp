#include "gltf/gltf_validate.h"

#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "io/error.h"
#include "gltf/gltf_accessor.h"
#include "gltf/gltf_json_check.h"

namespace lampa::gltf {
namespace {

using tinygltf::Accessor;
using tinygltf::Model;

std::string idx(const char* what, size_t i) { return std::string(what) + "[" + std::to_string(i) + "]"; }

class Validator {
public:
    Validator(const Model& m, const nlohmann::json& doc, const ValidateOptions& o) : m_(m), doc_(doc), o_(o) {}

    void run() {
        bufferViews();
        for (size_t i = 0; i < m_.accessors.size(); ++i) accessor(i);
        meshes();
        nodes();
        scenes();
        materials();
        textures();
        skins();
        animations();
        cameras();
    }

private:
    [[noreturn]] void fail(const std::string& object, const std::string& what) const {
        throw InputError(o_.file + ": " + object + ": " + what);
    }
    void ref(const std::string& object, int value, size_t size, const char* target, bool optional = true) const {
        if (value == -1 && optional) return;
        if (value < 0 || size_t(value) >= size)
            fail(object, "refers to " + std::string(target) + "[" + std::to_string(value) + "], which does not exist");
    }

    void bufferViews() {
        for (size_t i = 0; i < m_.bufferViews.size(); ++i) {
            const auto& v = m_.bufferViews[i];
            const std::string o = idx("bufferViews", i);
            ref(o + ".buffer", v.buffer, m_.buffers.size(), "buffers", false);
            const uint64_t size = m_.buffers[size_t(v.buffer)].data.size();
            if (v.byteLength < 1) fail(o + ".byteLength", "must be at least 1");
            if (uint64_t(v.byteOffset) > size || uint64_t(v.byteLength) > size - uint64_t(v.byteOffset))
                fail(o, "byteOffset " + std::to_string(v.byteOffset) + " + byteLength " + std::to_string(v.byteLength) +
                            " exceeds buffers[" + std::to_string(v.buffer) + "] (" + std::to_string(size) + " bytes)");
            if (v.byteStride != 0 && (v.byteStride < 4 || v.byteStride > 252 || v.byteStride % 4 != 0))
                fail(o + ".byteStride", "must be a multiple of 4 in [4, 252]");
            if (v.target != 0 && v.target != TINYGLTF_TARGET_ARRAY_BUFFER && v.target != TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER)
                fail(o + ".target", "unknown target " + std::to_string(v.target));
            if (v.byteStride > v.byteLength) fail(o + ".byteStride", "larger than byteLength");
            if (v.byteStride != 0 && v.target == TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER)
                fail(o + ".byteStride", "not allowed on an index (ELEMENT_ARRAY_BUFFER) bufferView");
        }
    }

    // byteOffset + stride * (count - 1) + elementSize <= bufferView.byteLength, in 64 bits without overflow.
    void range(const std::string& o, int view, uint64_t offset, uint64_t stride, uint64_t elemSize, uint64_t count,
               int componentType) const {
        const auto& v = m_.bufferViews[size_t(view)];
        const uint64_t cs = uint64_t(componentSize(componentType));
        if (offset % cs != 0) fail(o, "byteOffset " + std::to_string(offset) + " is not a multiple of the component size");
        if ((uint64_t(v.byteOffset) + offset) % cs != 0)
            fail(o, "bufferView.byteOffset + byteOffset is not a multiple of the component size");
        const uint64_t len = v.byteLength;
        if (count == 0 || offset > len) fail(o, "byteOffset lies outside bufferViews[" + std::to_string(view) + "]");
        const uint64_t room = len - offset;
        if (elemSize > room || (count - 1) > (room - elemSize) / stride)
            fail(o, std::to_string(count) + " elements of " + std::to_string(elemSize) + " bytes at stride " +
                        std::to_string(stride) + " from byteOffset " + std::to_string(offset) +
                        " do not fit in bufferViews[" + std::to_string(view) + "] (" + std::to_string(len) + " bytes)");
    }

    void accessor(size_t i) {
        const Accessor& a = m_.accessors[i];
        const std::string o = idx("accessors", i);
        const int cs = componentSize(a.componentType);
        if (cs == 0) fail(o + ".componentType", "unknown component type " + std::to_string(a.componentType));
        const int nc = componentCount(a.type);
        if (nc == 0) fail(o + ".type", "unknown type");
        if (a.count < 1) fail(o + ".count", "must be at least 1");
        if (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
            fail(o + ".normalized", "not allowed for FLOAT or UNSIGNED_INT components");
        if (!a.minValues.empty() && a.minValues.size() != size_t(nc)) fail(o + ".min", "wrong number of components");
        if (!a.maxValues.empty() && a.maxValues.size() != size_t(nc)) fail(o + ".max", "wrong number of components");
        const uint64_t es = elementSize(a.componentType, a.type);
        if (a.bufferView == -1) {
            if (a.byteOffset != 0) fail(o + ".byteOffset", "given without a bufferView");
        } else {
            ref(o + ".bufferView", a.bufferView, m_.bufferViews.size(), "bufferViews");
            const auto& v = m_.bufferViews[size_t(a.bufferView)];
            if (v.byteStride != 0 && v.byteStride < es)
                fail(o, "bufferViews[" + std::to_string(a.bufferView) + "].byteStride " + std::to_string(v.byteStride) +
                            " is smaller than the element size " + std::to_string(es));
            if ((a.type == TINYGLTF_TYPE_MAT2 || a.type == TINYGLTF_TYPE_MAT3 || a.type == TINYGLTF_TYPE_MAT4) &&
                (a.byteOffset % 4 != 0 || (v.byteOffset % 4) != 0))
                fail(o, "matrix columns must start on 4-byte boundaries");
            range(o, a.bufferView, a.byteOffset, elementStride(m_, a), es, a.count, a.componentType);
        }
        if (a.sparse.isSparse) sparse(o, a);
        if (hasData(a)) data(o, i);
    }

    void sparse(const std::string& o, const Accessor& a) const {
        const auto& s = a.sparse;
        if (s.count < 1 || uint64_t(s.count) > a.count) fail(o + ".sparse.count", "must be in [1, accessor.count]");
        const int ict = s.indices.componentType;
        if (ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            fail(o + ".sparse.indices.componentType", "must be an unsigned integer type");
        ref(o + ".sparse.indices.bufferView", s.indices.bufferView, m_.bufferViews.size(), "bufferViews", false);
        ref(o + ".sparse.values.bufferView", s.values.bufferView, m_.bufferViews.size(), "bufferViews", false);
        if (s.indices.byteOffset < 0 || s.values.byteOffset < 0) fail(o + ".sparse", "negative byteOffset");
        if (m_.bufferViews[size_t(s.indices.bufferView)].byteStride != 0 || m_.bufferViews[size_t(s.values.bufferView)].byteStride != 0)
            fail(o + ".sparse", "sparse bufferViews must not have a byteStride");
        const uint64_t ics = uint64_t(componentSize(ict));
        range(o + ".sparse.indices", s.indices.bufferView, uint64_t(s.indices.byteOffset), ics, ics, uint64_t(s.count), ict);
        const uint64_t es = elementSize(a.componentType, a.type);
        range(o + ".sparse.values", s.values.bufferView, uint64_t(s.values.byteOffset), es, es, uint64_t(s.count), a.componentType);
        const std::vector<uint64_t> ind = readSparseIndices(m_, a);
        for (size_t k = 0; k < ind.size(); ++k) {
            if (ind[k] >= a.count)
                fail(o + ".sparse.indices[" + std::to_string(k) + "]", "index " + std::to_string(ind[k]) + " >= count");
            if (k > 0 && ind[k] <= ind[k - 1])
                fail(o + ".sparse.indices[" + std::to_string(k) + "]", "indices must be strictly increasing");
        }
    }

    // Every value of every accessor: floats finite, values within the declared min/max.
    void data(const std::string& o, size_t i) const {
        const Accessor& a = m_.accessors[i];
        const size_t nc = size_t(componentCount(a.type));
        const bool isFloat = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
        if (!isFloat && a.minValues.empty() && a.maxValues.empty()) return;  // integers are finite: nothing to check
        forEachElement(m_, int(i), [&](uint64_t e, const double* v) {
            for (size_t c = 0; c < nc; ++c) {
                if (isFloat && !std::isfinite(v[c])) fail(o, "element " + std::to_string(e) + " is not a finite number");
                // Exporters round min/max when writing JSON: allow a float a relative slack of 1e-5.
                const double slack = isFloat ? 1e-5 * std::max(1.0, std::fabs(v[c])) : 0.0;
                if (!a.minValues.empty() && v[c] < a.minValues[c] - slack)
                    fail(o, "element " + std::to_string(e) + " is below accessor.min");
                if (!a.maxValues.empty() && v[c] > a.maxValues[c] + slack)
                    fail(o, "element " + std::to_string(e) + " is above accessor.max");
            }
        });
    }

    // An accessor without bufferView or sparse reads as zeros: glTF's placeholder, no data to check.
    static bool hasData(const Accessor& a) { return a.bufferView >= 0 || a.sparse.isSparse; }

    void attributeFormat(const std::string& o, const std::string& name, const Accessor& a) const {
        const int ct = a.componentType;
        const bool f = ct == TINYGLTF_COMPONENT_TYPE_FLOAT;
        const bool un8 = ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && a.normalized;
        const bool un16 = ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT && a.normalized;
        const bool q = o_.quantization;  // KHR_mesh_quantization widens the allowed formats
        const bool anyInt = ct != TINYGLTF_COMPONENT_TYPE_FLOAT && ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        const bool sn = (ct == TINYGLTF_COMPONENT_TYPE_BYTE || ct == TINYGLTF_COMPONENT_TYPE_SHORT) && a.normalized;
        bool ok = true;
        if (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) fail(o, "vertex attributes must not use UNSIGNED_INT");
        if (name == "POSITION") ok = a.type == TINYGLTF_TYPE_VEC3 && (f || (q && anyInt));
        else if (name == "NORMAL") ok = a.type == TINYGLTF_TYPE_VEC3 && (f || (q && sn));
        else if (name == "TANGENT") ok = a.type == TINYGLTF_TYPE_VEC4 && (f || (q && sn));
        else if (name.starts_with("TEXCOORD_")) ok = a.type == TINYGLTF_TYPE_VEC2 && (f || un8 || un16 || (q && anyInt));
        else if (name.starts_with("COLOR_")) ok = (a.type == TINYGLTF_TYPE_VEC3 || a.type == TINYGLTF_TYPE_VEC4) && (f || un8 || un16);
        else if (name.starts_with("JOINTS_")) ok = a.type == TINYGLTF_TYPE_VEC4 && !a.normalized &&
                 (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
        else if (name.starts_with("WEIGHTS_")) ok = a.type == TINYGLTF_TYPE_VEC4 && (f || un8 || un16);
        if (!ok) fail(o, "accessor format not allowed for " + name + (q ? "" : " (without KHR_mesh_quantization)"));
        if (name == "POSITION" && (a.minValues.empty() || a.maxValues.empty())) fail(o, "POSITION accessors must define min and max");
        if (a.bufferView >= 0) {
            const auto& v = m_.bufferViews[size_t(a.bufferView)];
            if (v.target == TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER) fail(o, "vertex data in an ELEMENT_ARRAY_BUFFER bufferView");
            if ((a.byteOffset + v.byteOffset) % 4 != 0 || elementStride(m_, a) % 4 != 0)
                fail(o, "vertex attribute data must be aligned to 4 bytes");
        }
    }

    static bool knownSemantic(const std::string& n) {
        if (n == "POSITION" || n == "NORMAL" || n == "TANGENT" || (!n.empty() && n[0] == '_')) return true;
        for (const char* p : {"TEXCOORD_", "COLOR_", "JOINTS_", "WEIGHTS_"}) {
            const std::string s(p);
            if (n.size() > s.size() && n.starts_with(s)) {
                const std::string d = n.substr(s.size());
                if (d.find_first_not_of("0123456789") == std::string::npos && (d == "0" || d[0] != '0')) return true;
            }
        }
        return false;
    }

    void meshes() {
        std::map<int, std::set<int>> attributeViews;  // bufferView -> vertex accessors using it
        for (size_t mi = 0; mi < m_.meshes.size(); ++mi) {
            const auto& mesh = m_.meshes[mi];
            const std::string mo = idx("meshes", mi);
            if (mesh.primitives.empty()) fail(mo + ".primitives", "missing or empty");
            for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
                const auto& p = mesh.primitives[pi];
                const std::string po = mo + "." + idx("primitives", pi);
                if (p.attributes.empty()) fail(po + ".attributes", "missing or empty");
                if (p.mode < 0 || p.mode > 6) fail(po + ".mode", "unknown mode " + std::to_string(p.mode));
                ref(po + ".material", p.material, m_.materials.size(), "materials");
                uint64_t count = 0;
                for (const auto& [name, ai] : p.attributes) {
                    const std::string ao = po + ".attributes." + name;
                    if (!knownSemantic(name)) fail(ao, "unknown attribute semantic (application ones start with '_')");
                    ref(ao, ai, m_.accessors.size(), "accessors", false);
                    const Accessor& a = m_.accessors[size_t(ai)];
                    if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) fail(ao, "vertex attributes must not use UNSIGNED_INT");
                    if (name[0] != '_') attributeFormat(ao, name, a);
                    // lampa's own attribute (LAMPA_fixed_function 1.1 "Exact normals"), read as three floats a
                    // vertex: any other format would be read past its end. Other application attributes are
                    // not read.
                    if (name == "_LAMPA_NORMAL" &&
                        (a.type != TINYGLTF_TYPE_VEC3 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || a.normalized))
                        fail(ao, "_LAMPA_NORMAL must be a float VEC3 accessor");
                    if (name == "_LAMPA_COLOR" &&
                        (a.type != TINYGLTF_TYPE_VEC4 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || a.normalized))
                        fail(ao, "_LAMPA_COLOR must be a float VEC4 accessor");
                    if (name == "_LAMPA_FOG_COORD" &&
                        (a.type != TINYGLTF_TYPE_SCALAR || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || a.normalized))
                        fail(ao, "_LAMPA_FOG_COORD must be a float SCALAR accessor");
                    // An accessor shared by many primitives is read once per semantic: linear in the data.
                    if (name[0] != '_' && hasData(a) && valuesChecked_.insert({ai, name}).second) attributeValues(ao, name, ai);
                    if (count == 0) count = a.count;
                    if (a.count != count) fail(ao, "count differs from the primitive's other attributes");
                    if (a.bufferView >= 0) attributeViews[a.bufferView].insert(ai);
                }
                for (const char* set : {"TEXCOORD_", "COLOR_", "JOINTS_", "WEIGHTS_"})
                    for (int k = 1; k < 8; ++k)
                        if (p.attributes.count(set + std::to_string(k)) && !p.attributes.count(set + std::to_string(k - 1)))
                            fail(po + ".attributes." + set + std::to_string(k), "sets must be numbered without gaps");
                for (int k = 0; k < 8; ++k)
                    if (p.attributes.count("JOINTS_" + std::to_string(k)) != p.attributes.count("WEIGHTS_" + std::to_string(k)))
                        fail(po + ".attributes", "JOINTS_" + std::to_string(k) + " and WEIGHTS_" + std::to_string(k) + " must come together");
                if (p.indices != -1 && indicesChecked_.insert({p.indices, count}).second) indices(po + ".indices", p.indices, count);
                for (size_t ti = 0; ti < p.targets.size(); ++ti)
                    for (const auto& [name, ai] : p.targets[ti]) {
                        const std::string to = po + "." + idx("targets", ti) + "." + name;
                        ref(to, ai, m_.accessors.size(), "accessors", false);
                        if (!p.attributes.count(name)) fail(to, "morph target attribute without a base attribute");
                        if (m_.accessors[size_t(ai)].count != count) fail(to, "count differs from the base attribute");
                        if (name == "POSITION" && (m_.accessors[size_t(ai)].minValues.empty() || m_.accessors[size_t(ai)].maxValues.empty()))
                            fail(to, "POSITION accessors must define min and max");
                    }
                if (p.targets.size() != mesh.primitives[0].targets.size())
                    fail(po + ".targets", "all primitives of a mesh must have the same number of morph targets");
            }
            if (!mesh.weights.empty() && mesh.weights.size() != mesh.primitives[0].targets.size())
                fail(mo + ".weights", "count differs from the number of morph targets");
        }
        for (const auto& [view, users] : attributeViews)
            if (users.size() > 1 && m_.bufferViews[size_t(view)].byteStride == 0)
                fail(idx("bufferViews", size_t(view)), "shared by several vertex attributes, so byteStride is required");
    }

    // Value rules of the core vertex semantics (glTF 2.0 section 3.7.2.1): unit normals, tangent w = +-1,
    // colours in [0, 1], weights >= 0 summing to 1. Tolerances allow for exporters' float rounding.
    void attributeValues(const std::string& o, const std::string& name, int ai) const {
        const Accessor& a = m_.accessors[size_t(ai)];
        const bool isFloat = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
        const size_t nc = size_t(componentCount(a.type));
        const bool unit = (name == "NORMAL" || name == "TANGENT") && (isFloat || a.normalized);
        const bool colour = name.starts_with("COLOR_") && isFloat, weights = name.starts_with("WEIGHTS_");
        if (!unit && !colour && !weights) return;
        forEachElement(m_, ai, [&](uint64_t e, const double* v) {
            auto value = [&](size_t c) { return a.normalized ? normalizedValue(v[c], a.componentType) : v[c]; };
            if (unit) {
                const double len = std::sqrt(value(0) * value(0) + value(1) * value(1) + value(2) * value(2));
                const double tol = isFloat ? 1e-2 : 2e-2;
                if (std::fabs(len - 1.0) > tol) fail(o, "element " + std::to_string(e) + " is not a unit vector");
                if (name == "TANGENT" && std::fabs(std::fabs(value(3)) - 1.0) > 1e-3)
                    fail(o, "element " + std::to_string(e) + ": tangent w must be 1 or -1");
            }
            if (colour)
                for (size_t c = 0; c < nc; ++c)
                    if (v[c] < 0 || v[c] > 1) fail(o, "element " + std::to_string(e) + ": colour outside [0, 1]");
            if (weights)
                for (size_t c = 0; c < nc; ++c)
                    if (value(c) < 0) fail(o, "element " + std::to_string(e) + ": negative weight");
        });
    }

    // Index accessors: unsigned SCALAR, not normalized, tightly packed, and every value < vertex count
    // (this also refuses primitive-restart values).
    void indices(const std::string& o, int ai, uint64_t vertexCount) const {
        ref(o, ai, m_.accessors.size(), "accessors", false);
        const Accessor& a = m_.accessors[size_t(ai)];
        const int ct = a.componentType;
        if (a.type != TINYGLTF_TYPE_SCALAR || a.normalized ||
            (ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
             ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
            fail(o, "indices must be SCALAR unsigned byte/short/int, not normalized");
        if (a.bufferView >= 0) {
            const auto& v = m_.bufferViews[size_t(a.bufferView)];
            if (v.byteStride != 0) fail(o, "index data must be tightly packed (bufferView has byteStride)");
            if (v.target == TINYGLTF_TARGET_ARRAY_BUFFER) fail(o, "index data in an ARRAY_BUFFER bufferView");
        }
        const double restart = ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ? 255.0 : ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 65535.0 : 4294967295.0;
        // One pass; a restart value anywhere is reported before an index out of range.
        std::optional<uint64_t> restartAt, rangeAt;
        double outOfRange = 0;
        forEachElement(m_, ai, [&](uint64_t k, const double* v) {
            if (*v == restart && !restartAt) restartAt = k;
            if (*v >= double(vertexCount) && !rangeAt) {
                rangeAt = k;
                outOfRange = *v;
            }
        });
        if (restartAt)
            fail(o, "index at position " + std::to_string(*restartAt) + " is the primitive-restart value " + std::to_string(uint64_t(restart)));
        if (rangeAt)
            fail(o, "index " + std::to_string(uint64_t(outOfRange)) + " at position " + std::to_string(*rangeAt) +
                        " is not less than the vertex count " + std::to_string(vertexCount));
    }

    void nodes() {
        std::vector<int> parent(m_.nodes.size(), -1);
        for (size_t i = 0; i < m_.nodes.size(); ++i) {
            const auto& n = m_.nodes[i];
            const std::string o = idx("nodes", i);
            ref(o + ".mesh", n.mesh, m_.meshes.size(), "meshes");
            ref(o + ".camera", n.camera, m_.cameras.size(), "cameras");
            ref(o + ".skin", n.skin, m_.skins.size(), "skins");
            if (n.skin != -1 && n.mesh == -1) fail(o + ".skin", "a skin needs a mesh");
            if (n.skin != -1 && !m_.meshes[size_t(n.mesh)].primitives[0].attributes.count("JOINTS_0"))
                fail(o + ".skin", "the mesh has no JOINTS_0/WEIGHTS_0");
            if (!n.weights.empty()) {
                if (n.mesh == -1) fail(o + ".weights", "weights need a mesh");
                if (n.weights.size() != m_.meshes[size_t(n.mesh)].primitives[0].targets.size())
                    fail(o + ".weights", "count differs from the mesh's morph targets");
            }
            if (!n.matrix.empty()) {
                if (n.matrix.size() != 16) fail(o + ".matrix", "must have 16 numbers");
                if (!n.translation.empty() || !n.rotation.empty() || !n.scale.empty())
                    fail(o, "has both matrix and translation/rotation/scale");
                // A node matrix must be decomposable to TRS: its last row is (0, 0, 0, 1) (column-major).
                if (n.matrix[3] != 0 || n.matrix[7] != 0 || n.matrix[11] != 0 || n.matrix[15] != 1)
                    fail(o + ".matrix", "not a TRS matrix (last row must be 0, 0, 0, 1)");
            }
            if (!n.translation.empty() && n.translation.size() != 3) fail(o + ".translation", "must have 3 numbers");
            if (!n.scale.empty() && n.scale.size() != 3) fail(o + ".scale", "must have 3 numbers");
            if (!n.rotation.empty()) {
                if (n.rotation.size() != 4) fail(o + ".rotation", "must have 4 numbers");
                const double len = std::sqrt(n.rotation[0] * n.rotation[0] + n.rotation[1] * n.rotation[1] +
                                             n.rotation[2] * n.rotation[2] + n.rotation[3] * n.rotation[3]);
                if (std::fabs(len - 1.0) > 1e-3) fail(o + ".rotation", "quaternion is not of unit length");
            }
            for (int c : n.children) {
                ref(o + ".children", c, m_.nodes.size(), "nodes", false);
                if (size_t(c) == i) fail(o + ".children", "a node cannot be its own child");
                if (parent[size_t(c)] != -1)
                    fail(idx("nodes", size_t(c)), "has two parents (nodes[" + std::to_string(parent[size_t(c)]) + "] and nodes[" +
                                                     std::to_string(i) + "])");
                parent[size_t(c)] = int(i);
            }
        }
        // With single parents the hierarchy is a forest plus, possibly, cycles (a cycle has no root). One
        // iterative depth-first pass from the roots, O(nodes + children): it numbers each node (entry and exit
        // times, for ancestor tests), gives its root and depth; a node it never reaches lies on or under a cycle.
        const size_t n = m_.nodes.size();
        enter_.assign(n, 0);
        exit_.assign(n, 0);
        root_.assign(n, -1);
        std::vector<uint64_t> depth(n, 0);
        uint64_t clock = 0, deepest = 0;
        size_t deepestNode = 0;
        std::vector<std::pair<int, size_t>> stack;  // node, next child to visit
        for (size_t r = 0; r < n; ++r) {
            if (parent[r] != -1) continue;
            stack.push_back({int(r), 0});
            root_[r] = int(r);
            depth[r] = 1;
            enter_[r] = ++clock;
            while (!stack.empty()) {
                auto& [node, next] = stack.back();
                const auto& children = m_.nodes[size_t(node)].children;
                if (next == children.size()) {
                    exit_[size_t(node)] = ++clock;
                    stack.pop_back();
                    continue;
                }
                const size_t c = size_t(children[next++]);
                root_[c] = int(r);
                depth[c] = depth[size_t(node)] + 1;
                if (depth[c] > deepest) deepest = depth[c], deepestNode = c;
                enter_[c] = ++clock;
                stack.push_back({int(c), 0});
            }
            if (depth[r] > deepest) deepest = depth[r], deepestNode = r;
        }
        for (size_t i = 0; i < n; ++i) {
            if (root_[i] != -1) continue;
            // Unreached: follow the parents (at most n steps) to a node seen twice, which is on the cycle.
            std::vector<bool> seen(n, false);
            size_t p = i;
            while (!seen[p]) seen[p] = true, p = size_t(parent[p]);
            fail(idx("nodes", p), "is part of a cycle in the node hierarchy");
        }
        if (deepest > o_.limits.maxNodeDepth)
            fail(idx("nodes", deepestNode), overLimit(&LoadLimits::maxNodeDepth, deepest, o_.limits) + " (its depth below its root)");
        parent_ = parent;
    }

    // a is an ancestor of (or is) b in the forest numbered by nodes().
    bool isAncestor(int a, int b) const {
        return enter_[size_t(a)] <= enter_[size_t(b)] && exit_[size_t(b)] <= exit_[size_t(a)];
    }

    void scenes() {
        for (size_t i = 0; i < m_.scenes.size(); ++i) {
            std::set<int> seen;
            for (int n : m_.scenes[i].nodes) {
                const std::string o = idx("scenes", i) + ".nodes";
                ref(o, n, m_.nodes.size(), "nodes", false);
                if (parent_[size_t(n)] != -1) fail(o, "nodes[" + std::to_string(n) + "] is not a root node");
                if (!seen.insert(n).second) fail(o, "nodes[" + std::to_string(n) + "] listed twice");
            }
        }
        if (m_.defaultScene != -1) ref("scene", m_.defaultScene, m_.scenes.size(), "scenes");
    }

    void textureRef(const std::string& o, int index, int texCoord, size_t material,
                    const tinygltf::ExtensionMap& extensions = {}) {
        if (index == -1) return;
        // KHR_texture_transform may override the set (its texCoord property).
        if (auto t = extensions.find("KHR_texture_transform"); t != extensions.end() && t->second.Has("texCoord"))
            texCoord = t->second.Get("texCoord").GetNumberAsInt();
        ref(o + ".index", index, m_.textures.size(), "textures", false);
        if (texCoord < 0) fail(o + ".texCoord", "negative");
        texCoordUse_[material] = std::max(texCoordUse_[material], texCoord);
    }

    void materials() {
        for (size_t i = 0; i < m_.materials.size(); ++i) {
            const auto& mt = m_.materials[i];
            const std::string o = idx("materials", i);
            const auto& pbr = mt.pbrMetallicRoughness;
            textureRef(o + ".pbrMetallicRoughness.baseColorTexture", pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord, i,
                       pbr.baseColorTexture.extensions);
            textureRef(o + ".pbrMetallicRoughness.metallicRoughnessTexture", pbr.metallicRoughnessTexture.index,
                       pbr.metallicRoughnessTexture.texCoord, i, pbr.metallicRoughnessTexture.extensions);
            textureRef(o + ".normalTexture", mt.normalTexture.index, mt.normalTexture.texCoord, i, mt.normalTexture.extensions);
            textureRef(o + ".occlusionTexture", mt.occlusionTexture.index, mt.occlusionTexture.texCoord, i, mt.occlusionTexture.extensions);
            textureRef(o + ".emissiveTexture", mt.emissiveTexture.index, mt.emissiveTexture.texCoord, i, mt.emissiveTexture.extensions);
            if (pbr.baseColorFactor.size() != 4) fail(o + ".pbrMetallicRoughness.baseColorFactor", "must have 4 numbers");
            for (double c : pbr.baseColorFactor)
                if (c < 0 || c > 1) fail(o + ".pbrMetallicRoughness.baseColorFactor", "components must be in [0, 1]");
            if (pbr.metallicFactor < 0 || pbr.metallicFactor > 1) fail(o + ".pbrMetallicRoughness.metallicFactor", "must be in [0, 1]");
            if (pbr.roughnessFactor < 0 || pbr.roughnessFactor > 1) fail(o + ".pbrMetallicRoughness.roughnessFactor", "must be in [0, 1]");
            if (mt.emissiveFactor.size() != 3) fail(o + ".emissiveFactor", "must have 3 numbers");
            for (double c : mt.emissiveFactor)
                if (c < 0 || c > 1) fail(o + ".emissiveFactor", "components must be in [0, 1]");
            if (mt.alphaMode != "OPAQUE" && mt.alphaMode != "MASK" && mt.alphaMode != "BLEND") fail(o + ".alphaMode", "unknown mode");
            if (mt.alphaCutoff < 0) fail(o + ".alphaCutoff", "must be >= 0");
        }
        // A texture's texCoord set must exist on every primitive that uses the material.
        for (size_t mi = 0; mi < m_.meshes.size(); ++mi)
            for (size_t pi = 0; pi < m_.meshes[mi].primitives.size(); ++pi) {
                const auto& p = m_.meshes[mi].primitives[pi];
                auto it = p.material >= 0 ? texCoordUse_.find(size_t(p.material)) : texCoordUse_.end();
                if (it != texCoordUse_.end() && !p.attributes.count("TEXCOORD_" + std::to_string(it->second)))
                    fail(idx("meshes", mi) + "." + idx("primitives", pi),
                         "materials[" + std::to_string(p.material) + "] uses TEXCOORD_" + std::to_string(it->second) +
                             ", which the primitive lacks");
            }
    }

    void textures() {
        for (size_t i = 0; i < m_.textures.size(); ++i) {
            ref(idx("textures", i) + ".sampler", m_.textures[i].sampler, m_.samplers.size(), "samplers");
            ref(idx("textures", i) + ".source", m_.textures[i].source, m_.images.size(), "images");
        }
        for (size_t i = 0; i < m_.images.size(); ++i) {
            const auto& im = m_.images[i];
            if (im.bufferView == -1) continue;
            const std::string o = idx("images", i);
            ref(o + ".bufferView", im.bufferView, m_.bufferViews.size(), "bufferViews");
            const auto& v = m_.bufferViews[size_t(im.bufferView)];
            if (v.byteStride != 0) fail(o, "image bufferViews must not have a byteStride");
            // bufferViews() has checked the view lies inside its buffer.
            const unsigned char* d = m_.buffers[size_t(v.buffer)].data.data() + v.byteOffset;
            const std::string why = checkImageHeader(d, v.byteLength, o_.limits.maxImagePixels);
            if (!why.empty()) fail(o, why);
        }
    }

    void skins() {
        for (size_t i = 0; i < m_.skins.size(); ++i) {
            const auto& s = m_.skins[i];
            const std::string o = idx("skins", i);
            if (s.joints.empty()) fail(o + ".joints", "missing or empty");
            ref(o + ".skeleton", s.skeleton, m_.nodes.size(), "nodes");
            for (int j : s.joints) ref(o + ".joints", j, m_.nodes.size(), "nodes", false);
            if (s.inverseBindMatrices != -1) {
                ref(o + ".inverseBindMatrices", s.inverseBindMatrices, m_.accessors.size(), "accessors");
                const Accessor& a = m_.accessors[size_t(s.inverseBindMatrices)];
                if (a.type != TINYGLTF_TYPE_MAT4 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
                    fail(o + ".inverseBindMatrices", "must be MAT4 FLOAT");
                if (a.count < s.joints.size()) fail(o + ".inverseBindMatrices", "fewer matrices than joints");
                if (a.bufferView >= 0 && m_.bufferViews[size_t(a.bufferView)].byteStride != 0)
                    fail(o + ".inverseBindMatrices", "bufferView must not have a byteStride");
                const std::vector<double> mats = hasData(a) ? readAccessorRaw(m_, s.inverseBindMatrices) : std::vector<double>();
                for (size_t k = 0; k + 15 < mats.size(); k += 16)
                    if (mats[k + 3] != 0 || mats[k + 7] != 0 || mats[k + 11] != 0 || mats[k + 15] != 1)
                        fail(o + ".inverseBindMatrices", "matrix " + std::to_string(k / 16) + " is not affine");
            }
            // All joints in one tree, and the skeleton (when given) an ancestor of every joint: O(1) per joint
            // from the numbering of nodes().
            for (int j : s.joints) {
                if (root_[size_t(j)] != root_[size_t(s.joints[0])]) fail(o + ".joints", "joints do not have a common root");
                if (s.skeleton != -1 && !isAncestor(s.skeleton, j)) fail(o + ".skeleton", "not an ancestor of every joint");
            }
        }
    }

    void animations() {
        for (size_t i = 0; i < m_.animations.size(); ++i) {
            const auto& an = m_.animations[i];
            const std::string o = idx("animations", i);
            std::set<std::pair<int, std::string>> targets;
            for (size_t c = 0; c < an.channels.size(); ++c) {
                const auto& ch = an.channels[c];
                const std::string co = o + "." + idx("channels", c);
                ref(co + ".sampler", ch.sampler, an.samplers.size(), "samplers", false);
                ref(co + ".target.node", ch.target_node, m_.nodes.size(), "nodes");
                const std::string& p = ch.target_path;
                if (p != "translation" && p != "rotation" && p != "scale" && p != "weights" && p != "pointer")
                    fail(co + ".target.path", "unknown path \"" + p + "\"");
                if (ch.target_node >= 0 && !targets.insert({ch.target_node, p}).second)
                    fail(co + ".target", "another channel already targets this node and path");
                if (ch.target_node >= 0 && p == "weights") {
                    const int mesh = m_.nodes[size_t(ch.target_node)].mesh;
                    if (mesh < 0 || m_.meshes[size_t(mesh)].primitives[0].targets.empty())
                        fail(co + ".target", "animates weights of a node without morph targets");
                }
                if (ch.target_node >= 0 && !m_.nodes[size_t(ch.target_node)].matrix.empty())
                    fail(co + ".target.node", "an animated node must not have a matrix");
            }
            for (size_t s = 0; s < an.samplers.size(); ++s) {
                const auto& sm = an.samplers[s];
                const std::string so = o + "." + idx("samplers", s);
                ref(so + ".input", sm.input, m_.accessors.size(), "accessors", false);
                ref(so + ".output", sm.output, m_.accessors.size(), "accessors", false);
                const Accessor& in = m_.accessors[size_t(sm.input)];
                if (in.type != TINYGLTF_TYPE_SCALAR || in.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
                    fail(so + ".input", "must be SCALAR FLOAT");
                if (in.minValues.empty() || in.maxValues.empty()) fail(so + ".input", "must define min and max");
                if (in.bufferView >= 0 && m_.bufferViews[size_t(in.bufferView)].byteStride != 0)
                    fail(so + ".input", "bufferView must not have a byteStride");
                const std::vector<double> t = hasData(in) ? readAccessorRaw(m_, sm.input) : std::vector<double>();
                for (size_t k = 0; k < t.size(); ++k)
                    if (t[k] < 0 || (k > 0 && t[k] <= t[k - 1])) fail(so + ".input", "times must be >= 0 and increasing");
                if (sm.interpolation != "LINEAR" && sm.interpolation != "STEP" && sm.interpolation != "CUBICSPLINE")
                    fail(so + ".interpolation", "unknown interpolation");
                const uint64_t frames = in.count * (sm.interpolation == "CUBICSPLINE" ? 3 : 1);
                if (sm.interpolation == "CUBICSPLINE" && in.count < 2) fail(so + ".input", "CUBICSPLINE needs two keyframes");
                const Accessor& out = m_.accessors[size_t(sm.output)];
                if (out.bufferView >= 0 && m_.bufferViews[size_t(out.bufferView)].byteStride != 0)
                    fail(so + ".output", "bufferView must not have a byteStride");
                (void)frames;
            }
            for (size_t c = 0; c < an.channels.size(); ++c) {
                const auto& ch = an.channels[c];
                const Accessor& out = m_.accessors[size_t(an.samplers[size_t(ch.sampler)].output)];
                const bool f = out.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
                if (ch.target_path == "pointer") continue;  // KHR_animation_pointer: any property type
                const auto& sm = an.samplers[size_t(ch.sampler)];
                const Accessor& in = m_.accessors[size_t(sm.input)];
                const bool cubic = sm.interpolation == "CUBICSPLINE";
                uint64_t perKey = 1;
                if (ch.target_path == "weights") {
                    const int mesh = m_.nodes[size_t(ch.target_node)].mesh;
                    perKey = m_.meshes[size_t(mesh)].primitives[0].targets.size();
                }
                if (m_.accessors[size_t(sm.output)].count != in.count * (cubic ? 3 : 1) * perKey)
                    fail(o + "." + idx("samplers", size_t(ch.sampler)) + ".output", "count does not match the input keyframes");
                const bool ok = ch.target_path == "weights" ? out.type == TINYGLTF_TYPE_SCALAR
                                : ch.target_path == "rotation" ? out.type == TINYGLTF_TYPE_VEC4 && (f || out.normalized)
                                                               : out.type == TINYGLTF_TYPE_VEC3 && f;
                if (!ok) fail(o + "." + idx("channels", c), "sampler output format does not fit the target path");
                if (ch.target_path == "rotation" && hasData(out)) {
                    const std::vector<double> q = readAccessorRaw(m_, an.samplers[size_t(ch.sampler)].output);
                    for (size_t k = 0; k + 3 < q.size(); k += 4) {
                        if (cubic && (k / 4) % 3 != 1) continue;  // cubic spline: only values, not tangents
                        double len2 = 0;
                        for (size_t j = 0; j < 4; ++j) {
                            const double x = out.normalized ? normalizedValue(q[k + j], out.componentType) : q[k + j];
                            len2 += x * x;
                        }
                        if (std::fabs(std::sqrt(len2) - 1.0) > 5e-3)
                            fail(o + "." + idx("samplers", size_t(ch.sampler)) + ".output", "rotation " + std::to_string(k / 4) + " is not a unit quaternion");
                    }
                }
            }
        }
    }

    // Cameras, from the JSON (tinygltf fills absent numbers with defaults).
    void cameras() const {
        auto it = doc_.find("cameras");
        if (it == doc_.end()) return;
        for (size_t i = 0; i < it->size(); ++i) {
            const nlohmann::json& c = (*it)[i];
            const std::string o = idx("cameras", i);
            const std::string type = c.value("type", std::string());
            const bool persp = c.contains("perspective"), ortho = c.contains("orthographic");
            if (type != "perspective" && type != "orthographic") fail(o + ".type", "must be perspective or orthographic");
            if (persp && ortho) fail(o, "has both perspective and orthographic");
            if ((type == "perspective") != persp || (type == "orthographic") != ortho)
                fail(o, "the " + type + " object is missing");
            const nlohmann::json& p = c[type];
            auto num = [&](const char* key, bool required) -> std::optional<double> {
                if (!p.contains(key)) {
                    if (required) fail(o + "." + type + "." + key, "missing (required)");
                    return std::nullopt;
                }
                if (!p[key].is_number()) fail(o + "." + type + "." + key, "not a number");
                return p[key].get<double>();
            };
            if (persp) {
                const double yfov = *num("yfov", true), znear = *num("znear", true);
                if (!(yfov > 0) || yfov >= M_PI) fail(o + ".perspective.yfov", "must be in (0, pi)");
                if (!(znear > 0)) fail(o + ".perspective.znear", "must be > 0");
                if (auto a = num("aspectRatio", false); a && !(*a > 0)) fail(o + ".perspective.aspectRatio", "must be > 0");
                if (auto zf = num("zfar", false); zf && !(*zf > znear)) fail(o + ".perspective.zfar", "must be > znear");
            } else {
                const double xmag = *num("xmag", true), ymag = *num("ymag", true);
                const double znear = *num("znear", true), zfar = *num("zfar", true);
                if (xmag == 0 || ymag == 0) fail(o + ".orthographic", "xmag and ymag must not be zero");
                if (!(znear >= 0)) fail(o + ".orthographic.znear", "must be >= 0");
                if (!(zfar > znear)) fail(o + ".orthographic.zfar", "must be > znear");
            }
        }
    }

    const Model& m_;
    const nlohmann::json& doc_;
    const ValidateOptions& o_;
    std::vector<int> parent_;
    std::vector<uint64_t> enter_, exit_;  // depth-first entry / exit times (nodes())
    std::vector<int> root_;               // each node's root
    std::set<std::pair<int, std::string>> valuesChecked_;  // (accessor, semantic) already value-checked
    std::set<std::pair<int, uint64_t>> indicesChecked_;     // (accessor, vertex count) already checked
    std::map<size_t, int> texCoordUse_;
};

}  // namespace

void validateModel(const Model& model, const nlohmann::json& doc, const ValidateOptions& options) {
    Validator(model, doc, options).run();
}

}  // namespace lampa::gltf
