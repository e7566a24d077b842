// loadScene: read (gltf_files) -> check the JSON (gltf_json_check) -> parse (tinygltf, contained file
// access; images decoded by gltf_textures after validation) -> validate the model (gltf_validate) -> convert to lampa::Scene.
// Nothing of the file is used before both validation stages have passed.
#include "gltf/gltf_loader.h"

#include <map>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "io/error.h"
#include "gl/gl_mapping.h"
#include "gltf/gltf_extensions.h"
#include "gltf/gltf_value_agreement.h"
#include "gltf/gltf_files.h"
#include "gltf/gltf_json_check.h"
#include "gltf/gltf_primitive.h"
#include "scene/draw_rules.h"
#include "scene/polygon_split.h"
#include "gltf/gltf_textures.h"
#include "gltf/gltf_validate.h"

namespace lampa {
namespace {

using nlohmann::json;

struct ImageCheck {
    uint64_t maxPixels;
    std::map<int, std::vector<unsigned char>>* dataImages;  // data-uri image bytes, decoded later (gltf_textures)
};

// tinygltf's image callback. Images are not decoded here. Data-uri images get their header checked and
// their bytes kept for gltf_textures; bufferView images are not touched (their view is not validated yet:
// gltf_validate.cpp checks them).
bool checkImageCallback(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                        const unsigned char* bytes, int size, void* user) {
    if (image->bufferView != -1) return true;
    const std::string why = gltf::checkImageHeader(bytes, size > 0 ? uint64_t(size) : 0,
                                                   static_cast<const ImageCheck*>(user)->maxPixels);
    if (!why.empty() && err) *err += "images[" + std::to_string(index) + "]: " + why;
    if (why.empty()) (*static_cast<const ImageCheck*>(user)->dataImages)[index].assign(bytes, bytes + size);
    return why.empty();
}

std::string firstLine(const std::string& s) {
    const size_t nl = s.find('\n');
    return nl == std::string::npos ? s : s.substr(0, nl);
}

tinygltf::Model parseModel(const gltf::SceneFile& file, const LoadLimits& limits,
                           std::map<int, std::vector<unsigned char>>& dataImages) {
    tinygltf::TinyGLTF loader;
    gltf::ContainedFs fs(file, limits.maxFileBytes);
    tinygltf::FsCallbacks callbacks{};
    fs.install(callbacks);
    loader.SetFsCallbacks(callbacks);
    ImageCheck imageCheck{limits.maxImagePixels, &dataImages};
    loader.SetImageLoader(&checkImageCallback, &imageCheck);
    loader.SetStoreOriginalJSONForExtrasAndExtensions(false);
    tinygltf::Model model;
    std::string err, warn;
    bool ok = false;
    try {
        if (file.binary)
            ok = loader.LoadBinaryFromMemory(&model, &err, &warn, file.bytes.data(), unsigned(file.bytes.size()), file.rootDir);
        else
            ok = loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(file.bytes.data()),
                                            unsigned(file.bytes.size()), file.rootDir);
    } catch (const std::exception& e) {
        throw InputError(file.path + ": glTF parser failed: " + e.what());
    }
    if (!ok) {
        const std::string why = !fs.refusal().empty() ? fs.refusal() : firstLine(err.empty() ? warn : err);
        throw InputError(file.path + ": " + (why.empty() ? std::string("not a valid glTF file") : why));
    }
    return model;
}

glm::dmat4 localMatrix(const tinygltf::Node& n) {
    if (n.matrix.size() == 16) return glm::make_mat4(n.matrix.data());  // column-major, as glTF stores it
    glm::dmat4 m(1.0);
    if (n.translation.size() == 3) m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
    if (n.rotation.size() == 4) m *= glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
    if (n.scale.size() == 3) m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
    return m;
}

class Converter {
public:
    Converter(const gltf::SceneFile& file, const json& doc, const tinygltf::Model& model, const LoadOptions& options,
              const std::map<int, std::vector<unsigned char>>& dataImages)
        : path_(file.path), doc_(doc), model_(model), options_(options),
          budget_{options.limits.maxVertices, options.limits.maxIndices}, textures_(file, doc, model, dataImages, options.limits) {}

    Scene run() {
        scene_.sourcePath = path_;
        approximate();
        for (const std::string& e : model_.extensionsUsed)
            if (!gltf::isImplementedExtension(e)) scene_.warnings.push_back(path_ + ": extension " + e + " is used but ignored");
        materials();
        khrLights_ = gltf::parseKhrLights(path_, doc_);
        for (size_t n = 0; n < model_.nodes.size(); ++n) {  // all, not just drawn ones
            gltf::nodeLight(path_, doc_, n, khrLights_.size());
            if (const json* ext = gltf::lampaExtension(doc_.at("nodes").at(n))) {
                const NodeState b = gltf::parseNodeExtension(path_, "nodes[" + std::to_string(n) + "].extensions.LAMPA_fixed_function", *ext);
                if (b.textureUnits) addUnitSets(*b.textureUnits);
            }
        }
        const int sceneIndex = chooseScene();
        scene_.sceneIndex = sceneIndex;
        scene_.fileSceneCount = model_.scenes.size();
        const json* sceneExt = nullptr;
        if (sceneIndex >= 0) {
            scene_.name = model_.scenes[size_t(sceneIndex)].name;
            sceneExt = gltf::lampaExtension(doc_.at("scenes").at(size_t(sceneIndex)));
        }
        scene_.gl = mapping::sceneStartState(sceneExt != nullptr);
        if (sceneExt)
            sceneLights_ = gltf::applySceneExtension(
                path_, "scenes[" + std::to_string(sceneIndex) + "].extensions.LAMPA_fixed_function", *sceneExt, scene_);
        addUnitSets(scene_.gl.textureUnits);
        mapUnitTextures(scene_.gl.textureUnits, "scenes[" + std::to_string(sceneIndex) + "].extensions.LAMPA_fixed_function");
        if (sceneIndex >= 0) checkDrawBudget(sceneIndex);
        if (sceneIndex >= 0) walk(model_.scenes[size_t(sceneIndex)].nodes);
        else scene_.warnings.push_back(path_ + ": the file has no scenes; nothing to draw");
        placeLights();
        bounds();
        return std::move(scene_);
    }

private:
    // asset.extras.lampa.approximate (written by lampa import-trace --skip-unsupported). extras is application
    // data: anything else there is ignored, never an error.
    void approximate() {
        const json* lampa = nullptr;
        if (auto a = doc_.find("asset"); a != doc_.end() && a->is_object())
            if (auto e = a->find("extras"); e != a->end() && e->is_object())
                if (auto l = e->find("lampa"); l != e->end() && l->is_object()) lampa = &*l;
        if (!lampa || lampa->value("approximate", json(false)) != json(true)) return;
        scene_.approximate = "yes: lampa import-trace --skip-unsupported skipped calls";
        if (auto c = lampa->find("skippedCount"); c != lampa->end() && c->is_number_unsigned())
            scene_.approximate = "yes: lampa import-trace --skip-unsupported skipped " + std::to_string(c->get<uint64_t>()) + " calls";
    }

    // LoadOptions::sceneIndex: unset means the file's default scene, else scene 0; a given index must be
    // one of the file's scenes (negative ones included: they are never read as "the default").
    int chooseScene() const {
        if (options_.sceneIndex) {
            const int i = *options_.sceneIndex;
            if (i < 0 || size_t(i) >= model_.scenes.size())
                throw InputError(path_ + ": scenes[" + std::to_string(i) + "]: no such scene (the file has " +
                                 std::to_string(model_.scenes.size()) + ", numbered from 0)");
            return i;
        }
        if (model_.defaultScene >= 0) return model_.defaultScene;
        return model_.scenes.empty() ? -1 : 0;
    }

    void materials() {
        for (size_t i = 0; i < model_.materials.size(); ++i) {
            const tinygltf::Material& src = model_.materials[i];
            Material mat;
            mat.name = src.name;
            mat.doubleSided = src.doubleSided;
            const json& j = doc_.at("materials").at(i);
            const gltf::TextureDecoder::BaseColor base = textures_.baseColorTexture(i, j, scene_.textures);
            mat.texture = base.texture;
            mat.textureMatrix = base.matrix;
            texCoordSet_.push_back(base.texCoord);
            // U1: KHR_materials_unlit turns GL_LIGHTING off for the material's draws (scene/draw_rules.cpp).
            mat.unlit = gltf::materialUnlit(j);
            // A1-A3: glTF's alphaMode (validated: OPAQUE, MASK or BLEND; alphaCutoff >= 0).
            mat.alphaMode = src.alphaMode == "MASK" ? AlphaMode::Mask : src.alphaMode == "BLEND" ? AlphaMode::Blend : AlphaMode::Opaque;
            mat.alphaCutoff = float(src.alphaCutoff);
            if (const json* ext = gltf::lampaExtension(j)) {
                const std::string where = "materials[" + std::to_string(i) + "].extensions.LAMPA_fixed_function";
                mat.gl = gltf::parseMaterialExtension(path_, where, *ext);
                for (std::string& w : gltf::materialDisagreements(path_, "materials[" + std::to_string(i) + "]", j, *ext, mat.gl))
                    scene_.warnings.push_back(std::move(w));
                mat.shadeModel = gltf::parseMaterialShadeModel(path_, where, *ext);
                // Exact GL values: COLOR_0 is glColor as stored; without COLOR_0, glColor is the base colour
                // (what lighting-off and colour material show), as the extension spec says.
                const auto& p = src.pbrMetallicRoughness;
                baseColor_.push_back(glm::vec4(p.baseColorFactor[0], p.baseColorFactor[1], p.baseColorFactor[2], p.baseColorFactor[3]));
                colorFactor_.push_back(glm::vec4(1));
                fromExtension_.push_back(true);
            } else {
                PbrMaterialInput pbr;
                const auto& p = src.pbrMetallicRoughness;
                pbr.baseColorFactor = glm::vec4(p.baseColorFactor[0], p.baseColorFactor[1], p.baseColorFactor[2], p.baseColorFactor[3]);
                pbr.metallicFactor = float(p.metallicFactor);
                pbr.roughnessFactor = float(p.roughnessFactor);
                pbr.emissiveFactor = glm::vec3(src.emissiveFactor[0], src.emissiveFactor[1], src.emissiveFactor[2]);
                pbr.emissiveStrength = emissiveStrength(i, j);
                mat.gl = mapping::materialFromPbr(pbr);
                colorFactor_.push_back(pbr.baseColorFactor);
                baseColor_.push_back(pbr.baseColorFactor);
                fromExtension_.push_back(false);
            }
            scene_.materials.push_back(mat);
        }
    }

    float emissiveStrength(size_t i, const json& j) const {
        auto e = j.find("extensions");
        if (e == j.end() || !e->contains("KHR_materials_emissive_strength")) return 1;
        const json& k = e->at("KHR_materials_emissive_strength");
        if (!k.contains("emissiveStrength")) return 1;
        const json& v = k.at("emissiveStrength");
        if (!v.is_number() || !(v.get<double>() >= 0))
            throw InputError(path_ + ": materials[" + std::to_string(i) + "].extensions.KHR_materials_emissive_strength.emissiveStrength: must be >= 0");
        return v.get<float>();
    }

    // A mapped material drawn with COLOR_0 gets its own copy with glColorMaterial(AMBIENT_AND_DIFFUSE):
    // glTF multiplies COLOR_0 into the base colour, which the vertex colour then carries.
    int colorMaterialFor(int material) {
        auto it = colorVariant_.find(material);
        if (it != colorVariant_.end()) return it->second;
        Material mat = material >= 0 ? scene_.materials[size_t(material)] : defaultMaterial();
        mat.name += " (COLOR_0)";
        mat.gl.colorMaterialFace = Face::FrontAndBack;
        mat.gl.colorMaterialMode = ColorMaterialMode::AmbientAndDiffuse;
        scene_.materials.push_back(mat);
        return colorVariant_[material] = int(scene_.materials.size() - 1);
    }

    const std::vector<int>& meshPrimitives(int mesh) {
        auto it = meshMap_.find(mesh);
        if (it != meshMap_.end()) return scene_.meshes[size_t(it->second)].primitives;
        const tinygltf::Mesh& src = model_.meshes[size_t(mesh)];
        Mesh out;
        out.name = src.name;
        for (size_t pi = 0; pi < src.primitives.size(); ++pi) {
            const tinygltf::Primitive& p = src.primitives[pi];
            const bool ext = p.material >= 0 && fromExtension_[size_t(p.material)];
            const glm::vec4 factor = p.material >= 0 ? colorFactor_[size_t(p.material)] : glm::vec4(1);
            const std::string where = path_ + ": meshes[" + std::to_string(mesh) + "].primitives[" + std::to_string(pi) + "]";
            const int uvSet = p.material >= 0 ? texCoordSet_[size_t(p.material)] : 0;
            std::optional<Primitive> prim = gltf::convertPrimitive(model_, p, where, factor, uvSet, budget_, scene_.warnings, unitSets_);
            if (!prim) continue;
            prim->material = p.material;
            if (prim->hasColors && !ext) prim->material = colorMaterialFor(p.material);
            if (!prim->hasColors && ext)
                for (Vertex& v : prim->vertices) v.color = baseColor_[size_t(p.material)];
            scene_.primitives.push_back(std::move(*prim));
            out.primitives.push_back(int(scene_.primitives.size() - 1));
        }
        scene_.meshes.push_back(out);
        meshMap_[mesh] = int(scene_.meshes.size() - 1);
        return scene_.meshes.back().primitives;
    }

    // What drawing the scene costs, from the validated accessor counts, before any geometry is converted:
    // instancing (many nodes naming one mesh) multiplies a few bytes of file into unbounded work, so the
    // sums over the drawn nodes of their mesh's primitives (draw calls), triangles and vertices are
    // limited (maxDraws, maxTriangles, maxInstancedVertices: bounds() and the vertex stage touch every vertex
    // of every draw). O(nodes + primitives).
    void checkDrawBudget(int sceneIndex) const {
        const std::vector<int>& roots = model_.scenes[size_t(sceneIndex)].nodes;
        const std::string where = path_ + ": scenes[" + std::to_string(sceneIndex) + "]: ";
        std::vector<uint64_t> instances(model_.meshes.size(), 0);
        std::vector<int> stack(roots.rbegin(), roots.rend());
        while (!stack.empty()) {
            const tinygltf::Node& n = model_.nodes[size_t(stack.back())];
            stack.pop_back();
            if (n.mesh >= 0) ++instances[size_t(n.mesh)];
            stack.insert(stack.end(), n.children.begin(), n.children.end());
        }
        uint64_t draws = 0, triangles = 0, vertices = 0;
        for (size_t mi = 0; mi < model_.meshes.size(); ++mi) {
            if (instances[mi] == 0) continue;
            uint64_t meshTriangles = 0, meshVertices = 0;
            for (const tinygltf::Primitive& p : model_.meshes[mi].primitives) {
                auto pos = p.attributes.find("POSITION");
                if (pos == p.attributes.end()) continue;  // skipped when converted
                const uint64_t count = model_.accessors[size_t(p.indices >= 0 ? p.indices : pos->second)].count;
                uint64_t t = 0;
                if (p.mode == TINYGLTF_MODE_TRIANGLES) t = count / 3;
                else if (p.mode == TINYGLTF_MODE_TRIANGLE_STRIP || p.mode == TINYGLTF_MODE_TRIANGLE_FAN) t = count >= 3 ? count - 2 : 0;
                else continue;  // points and lines are skipped when converted
                meshTriangles += t;
                // Output vertices: the shared ones, or three per triangle when flat normals un-share them.
                meshVertices += p.attributes.count("NORMAL") ? model_.accessors[size_t(pos->second)].count : 3 * t;
            }
            // No overflow: instances <= nodes < 2^31, primitives and counts < 2^32 (JSON check).
            draws += instances[mi] * model_.meshes[mi].primitives.size();
            triangles += instances[mi] * meshTriangles;
            vertices += instances[mi] * meshVertices;
        }
        if (draws > options_.limits.maxDraws)
            throw InputError(where + overLimit(&LoadLimits::maxDraws, draws, options_.limits));
        if (triangles > options_.limits.maxTriangles)
            throw InputError(where + overLimit(&LoadLimits::maxTriangles, triangles, options_.limits));
        if (vertices > options_.limits.maxInstancedVertices)
            throw InputError(where + overLimit(&LoadLimits::maxInstancedVertices, vertices, options_.limits));
    }

    // Depth-first over the scene's node trees with an explicit stack (validation proved it a forest).
    void walk(const std::vector<int>& roots) {
        std::vector<std::pair<int, glm::dmat4>> stack;
        for (auto r = roots.rbegin(); r != roots.rend(); ++r) stack.push_back({*r, glm::dmat4(1.0)});
        while (!stack.empty()) {
            const auto [index, parent] = stack.back();
            stack.pop_back();
            const tinygltf::Node& n = model_.nodes[size_t(index)];
            const glm::dmat4 world = parent * localMatrix(n);
            visit(index, n, world);
            for (auto c = n.children.rbegin(); c != n.children.rend(); ++c) stack.push_back({*c, world});
        }
    }

    void visit(int index, const tinygltf::Node& n, const glm::dmat4& world) {
        const glm::mat4 wf(world);
        // 1.1 node state block: for this node's own mesh draws (not inherited by its children).
        int state = -1;
        if (const json* ext = gltf::lampaExtension(doc_.at("nodes").at(size_t(index)))) {
            const std::string where = "nodes[" + std::to_string(index) + "].extensions.LAMPA_fixed_function";
            scene_.nodeStates.push_back(gltf::parseNodeExtension(path_, where, *ext));
            if (scene_.nodeStates.back().textureUnits) mapUnitTextures(*scene_.nodeStates.back().textureUnits, where);
            nodeStateWhere_.push_back(where);
            state = int(scene_.nodeStates.size()) - 1;
        }
        if (n.mesh >= 0) {
            const bool mirrored = glm::determinant(glm::dmat3(world)) < 0;
            const size_t first = scene_.draws.size();
            for (int prim : meshPrimitives(n.mesh)) scene_.draws.push_back(DrawItem{prim, wf, mirrored, n.name, state});
            // 1.2 "clear": before the node's first draw only (a second would wipe the first's pixels).
            if (state >= 0 && first < scene_.draws.size()) scene_.draws[first].clear = scene_.nodeStates[size_t(state)].clear;
            // 1.2 "copies": likewise, before the clear.
            if (state >= 0 && first < scene_.draws.size()) scene_.draws[first].copies = copies(state);
            // 1.2 "primitiveMode": each of the node's triangle primitives must be that primitive's split.
            const std::optional<PrimitiveMode> split = state >= 0 ? scene_.nodeStates[size_t(state)].primitiveMode : std::nullopt;
            for (size_t k = first; split && k < scene_.draws.size(); ++k) {
                const Primitive& p = scene_.primitives.at(size_t(scene_.draws[k].primitive));
                const std::string where = nodeStateWhere_.at(size_t(state)) + ".primitiveMode";
                if (p.topology != Topology::Triangles && *split != PrimitiveMode::Triangles)
                    throw InputError(path_ + ": " + where + ": the node's mesh has a primitive of lines or points");
                if (const auto problem = splitProblem(p.indices, *split)) throw InputError(path_ + ": " + where + ": " + *problem);
                scene_.draws[k].primitiveMode = *split;
                if (*split != PrimitiveMode::Triangles) scene_.draws[k].glIndices = unsplitIndices(p.indices, *split);
            }
        }
        if (n.camera >= 0) camera(n, wf);
        const int light = gltf::nodeLight(path_, doc_, size_t(index), khrLights_.size());
        if (light >= 0) lightNodes_.push_back({light, index, world});
    }

    // 1.2 "textureUnits": the TEXCOORD_n sets they read (loaded with the primitives), their textures as Scene::textures
    // indices (each must be one of the file's textures).
    void addUnitSets(const std::vector<TextureUnit>& units) {
        for (const TextureUnit& u : units)
            if (u.texture >= 0) unitSets_ |= 1u << u.texCoord;
    }
    void mapUnitTextures(std::vector<TextureUnit>& units, const std::string& where) {
        for (size_t i = 0; i < units.size(); ++i) {
            TextureUnit& u = units[i];
            if (u.texture < 0) continue;
            if (size_t(u.texture) >= model_.textures.size())
                throw InputError(path_ + ": " + where + ".textureUnits[" + std::to_string(i) + "].texture.index: " +
                                 std::to_string(u.texture) + " is not a texture (the file has " +
                                 std::to_string(model_.textures.size()) + ")");
            u.texture = textures_.texture(u.texture, scene_.textures);
        }
    }

    // A node block's 1.2 "copies" as Scene::textures indices: each texture must exist, and the copy land inside its
    // level 0 (GL_INVALID_VALUE) of a texture sampled without mip levels (the copy writes level 0 only); a copy
    // into a texture no material samples changes no pixel and is left out.
    std::vector<TextureCopy> copies(int state) {
        std::vector<TextureCopy> out;
        const std::vector<TextureCopy>& given = scene_.nodeStates.at(size_t(state)).copies;
        for (size_t i = 0; i < given.size(); ++i) {
            const std::string where = nodeStateWhere_.at(size_t(state)) + ".copies[" + std::to_string(i) + "]";
            TextureCopy c = given[i];
            if (size_t(c.texture) >= model_.textures.size())
                throw InputError(path_ + ": " + where + ".texture: " + std::to_string(c.texture) + " is not a texture (the file has " +
                                 std::to_string(model_.textures.size()) + ")");
            c.texture = textures_.sceneIndex(c.texture);
            if (c.texture < 0) continue;
            Texture& t = scene_.textures.at(size_t(c.texture));
            const TexLevel& l = t.levels.at(0);
            if (int64_t(c.offset.x) + c.box.z > int64_t(l.width) || int64_t(c.offset.y) + c.box.w > int64_t(l.height))
                throw InputError(path_ + ": " + where + ": the copy of " + std::to_string(c.box.z) + "x" + std::to_string(c.box.w) +
                                 " at offset (" + std::to_string(c.offset.x) + ", " + std::to_string(c.offset.y) + ") does not fit in " +
                                 t.name + " (" + std::to_string(l.width) + "x" + std::to_string(l.height) + ")");
            if (t.sampler.mipmapped)
                throw InputError(path_ + ": " + where + ": " + t.name +
                                 " is sampled with mip levels, which a copy into level 0 does not change: not supported");
            t.copyTarget = true;
            out.push_back(c);
        }
        return out;
    }

    void camera(const tinygltf::Node& n, const glm::mat4& world) {
        const tinygltf::Camera& src = model_.cameras[size_t(n.camera)];
        Camera c;
        c.name = !src.name.empty() ? src.name : n.name;
        if (c.name.empty()) c.name = "cameras[" + std::to_string(n.camera) + "]";  // unnamed: say which one
        c.world = world;
        if (src.type == "perspective") {
            c.type = Camera::Type::Perspective;
            c.yfov = float(src.perspective.yfov);
            if (src.perspective.aspectRatio > 0) c.aspect = float(src.perspective.aspectRatio);
            c.znear = float(src.perspective.znear);
            if (src.perspective.zfar > 0) c.zfar = float(src.perspective.zfar);
        } else {
            c.type = Camera::Type::Orthographic;
            c.xmag = float(src.orthographic.xmag);
            c.ymag = float(src.orthographic.ymag);
            c.znear = float(src.orthographic.znear);
            c.zfar = float(src.orthographic.zfar);
        }
        if (const json* ext = gltf::lampaExtension(doc_.at("cameras").at(size_t(n.camera))))
            gltf::applyCameraExtension(path_, "cameras[" + std::to_string(n.camera) + "].extensions.LAMPA_fixed_function", *ext, c);
        scene_.cameras.push_back(c);
    }

    // Lights in world space: point/spot at the node's origin (w = 1); directional w = 0 with position
    // -(world3x3 * (0,0,-1)); spot direction = world3x3 * node-space direction. Not normalized: GL does.
    void placeLights() {
        std::vector<int> instances(khrLights_.size(), 0), poolOf(khrLights_.size(), -1);
        std::vector<int> poolNode;  // the node of each pool light
        for (const LightNode& ln : lightNodes_) {
            const KhrLight& k = khrLights_[size_t(ln.light)];
            GlLight l = mapping::lightFromKhr(k);
            glm::vec3 dir(0, 0, -1);
            const json& lightJson = doc_.at("extensions").at("KHR_lights_punctual").at("lights").at(size_t(ln.light));
            if (const json* ext = gltf::lampaExtension(lightJson)) {
                const std::string where = "extensions.KHR_lights_punctual.lights[" + std::to_string(ln.light) + "]";
                const GlLight mapped = l;
                gltf::applyLightExtension(path_, where + ".extensions.LAMPA_fixed_function", *ext, l, dir);
                // Said once per light, not per node placing it.
                if (instances[size_t(ln.light)] == 0)
                    for (std::string& w : gltf::lightDisagreements(path_, where, lightJson, *ext, mapped, l))
                        scene_.warnings.push_back(std::move(w));
            }
            const glm::dmat3 r(ln.world);
            l.spotDirection = glm::vec3(r * glm::dvec3(dir));
            if (k.type == KhrLight::Type::Directional)
                l.position = glm::vec4(-glm::vec3(r * glm::dvec3(0, 0, -1)), 0.0f);
            else
                l.position = glm::vec4(glm::vec3(ln.world[3]), 1.0f);
            ++instances[size_t(ln.light)];
            poolOf[size_t(ln.light)] = int(scene_.lightPool.size());
            scene_.lightPool.push_back(l);
            poolNode.push_back(ln.node);
        }
        // 1.1 `lights` (scene and node blocks) name KHR lights; each must be placed by exactly one node of the
        // drawn scene, so that it is one GL light at one position.
        const auto toPool = [&](std::vector<int>& list, const std::string& where) {
            for (size_t i = 0; i < list.size(); ++i) {
                const int k = list[i];
                const std::string w = where + ".lights[" + std::to_string(i) + "]";
                if (size_t(k) >= khrLights_.size())
                    throw InputError(path_ + ": " + w + ": light " + std::to_string(k) + " does not exist (the file has " +
                                     std::to_string(khrLights_.size()) + " KHR_lights_punctual lights)");
                if (instances[size_t(k)] != 1)
                    throw InputError(path_ + ": " + w + ": light " + std::to_string(k) + " is placed by " +
                                     std::to_string(instances[size_t(k)]) +
                                     " nodes of the scene; a light listed here must be placed by exactly one");
                list[i] = poolOf[size_t(k)];
            }
        };
        std::vector<bool> referenced(scene_.lightPool.size(), false);
        for (size_t s = 0; s < scene_.nodeStates.size(); ++s)
            if (auto& list = scene_.nodeStates[s].lights) {
                toPool(*list, nodeStateWhere_[s]);
                for (int p : *list) referenced[size_t(p)] = true;
            }
        // The scene's own set: its `lights` in the order listed, else every placed light in node order.
        std::vector<int> set;
        if (sceneLights_) {
            toPool(*sceneLights_, "scenes[" + std::to_string(scene_.sceneIndex) + "].extensions.LAMPA_fixed_function");
            set = *sceneLights_;
        } else {
            for (size_t p = 0; p < scene_.lightPool.size(); ++p) {
                if (set.size() == size_t(kMaxLights)) {
                    if (!referenced[p])
                        scene_.warnings.push_back(path_ + ": nodes[" + std::to_string(poolNode[p]) + "]: more than " +
                                                  std::to_string(kMaxLights) + " lights; this one is dropped (GL has " +
                                                  std::to_string(kMaxLights) + ")");
                    continue;
                }
                set.push_back(int(p));
            }
        }
        std::vector<GlLight> lights;
        for (int p : set) {
            lights.push_back(scene_.lightPool[size_t(p)]);
            const KhrLight& k = khrLights_[size_t(lightNodes_[size_t(p)].light)];
            const std::string& nodeName = model_.nodes[size_t(poolNode[size_t(p)])].name;
            scene_.lightNames.push_back(!k.name.empty() ? k.name : !nodeName.empty() ? nodeName
                                                          : "lights[" + std::to_string(lightNodes_[size_t(p)].light) + "]");
        }
        // D1: no light placed at all (a scene `lights: []` is a choice, not an absence).
        if (lights.empty() && scene_.lightPool.empty()) {
            lights.push_back(mapping::defaultSceneLight());
            scene_.lightNames.push_back("default light");
        }
        for (size_t i = 0; i < lights.size(); ++i) scene_.gl.lights[i] = lights[i];
    }

    void bounds() {
        bool any = false;
        glm::vec3 lo(0), hi(0);
        for (const DrawItem& d : scene_.draws)
            for (const Vertex& v : scene_.primitives[size_t(d.primitive)].vertices) {
                const glm::vec3 p = glm::vec3(d.world * glm::vec4(v.position, 1.0f));
                lo = any ? glm::min(lo, p) : p;
                hi = any ? glm::max(hi, p) : p;
                any = true;
            }
        scene_.boundsMin = lo;
        scene_.boundsMax = hi;
    }

    struct LightNode {
        int light;
        int node;
        glm::dmat4 world;
    };

    const std::string& path_;
    const json& doc_;
    const tinygltf::Model& model_;
    const LoadOptions& options_;
    gltf::PrimitiveBudget budget_;
    Scene scene_;
    std::vector<KhrLight> khrLights_;
    std::vector<LightNode> lightNodes_;
    std::optional<std::vector<int>> sceneLights_;  // 1.1 scene `lights` (KHR indices until placeLights)
    std::vector<std::string> nodeStateWhere_;      // per Scene::nodeStates entry: its JSON path, for messages
    std::vector<glm::vec4> colorFactor_;
    std::vector<glm::vec4> baseColor_;    // per material: glColor when a primitive has no COLOR_0
    std::vector<bool> fromExtension_;
    std::vector<int> texCoordSet_;        // per material: the TEXCOORD_n its base colour texture reads
    uint32_t unitSets_ = 0;               // bit n: a texture unit past 0 reads TEXCOORD_n
    std::map<int, int> colorVariant_;
    std::map<int, int> meshMap_;
    gltf::TextureDecoder textures_;
};

}  // namespace

Scene loadScene(const std::string& path, const LoadOptions& options) {
    const gltf::SceneFile file = gltf::readSceneFile(path, options.limits);
    if (file.json.size() >= 3 && uint8_t(file.json[0]) == 0xEF && uint8_t(file.json[1]) == 0xBB && uint8_t(file.json[2]) == 0xBF)
        throw InputError(path + ": JSON starts with a byte order mark (glTF forbids it)");
    gltf::checkJsonDepth(path, file.json, options.limits);  // before any parser recurses (.gltf and GLB JSON chunk)
    json doc;
    try {
        doc = json::parse(file.json.begin(), file.json.end());
    } catch (const std::exception& e) {
        // A file that is no glTF at all (a README, a PNG renamed) says so before the parser's detail.
        throw InputError(path + ": not a glTF file (a .gltf is JSON, a .glb starts with \"glTF\"): invalid JSON: " + e.what());
    }
    gltf::checkDocument(file, doc, options.limits);
    gltf::parseKhrLights(path, doc);  // validated here too: tinygltf's own light parsing names no object
    if (options.documentChecked) options.documentChecked();
    const bool quantization = doc.contains("extensionsRequired") && [&] {
        for (const json& e : doc["extensionsRequired"])
            if (e == "KHR_mesh_quantization") return true;
        return false;
    }();
    std::map<int, std::vector<unsigned char>> dataImages;
    const tinygltf::Model model = parseModel(file, options.limits, dataImages);
    gltf::validateModel(model, doc, gltf::ValidateOptions{path, quantization, options.limits});
    Scene scene = Converter(file, doc, model, options, dataImages).run();
    scene.inputFiles = file.inputs;
    // LAMPA_fixed_function 1.2 texEnv: a textured draw's environment and its texture's base format must be a pair
    // lampa draws (gl/texture.h texEnvProblem).
    for (const DrawItem& d : scene.draws) {
        const Primitive& p = scene.primitives.at(size_t(d.primitive));
        const int m = p.material, t = m >= 0 && size_t(m) < scene.materials.size() ? scene.materials[size_t(m)].texture : -1;
        if (t < 0 || size_t(t) >= scene.textures.size()) continue;
        const NodeState* b = d.state >= 0 ? &scene.nodeStates.at(size_t(d.state)) : nullptr;
        const TexEnvState env = b && b->texEnv ? *b->texEnv : scene.gl.texEnv;
        if (const char* why = texEnvProblem(env.mode, scene.textures[size_t(t)].baseFormat))
            throw InputError(path + ": node \"" + d.nodeName + "\": texEnv " + toString(env.mode) + " with textures[" +
                             std::to_string(t) + "] of baseFormat " + toString(scene.textures[size_t(t)].baseFormat) + ": " + why);
    }
    // ... and each texture unit past 0's environment with its texture (the same rule).
    bool units = !scene.gl.textureUnits.empty();
    for (const NodeState& b : scene.nodeStates) units = units || b.textureUnits;
    for (const DrawItem& d : units ? scene.draws : std::vector<DrawItem>{}) {
        const GlState gl = drawGlState(scene, d);
        for (size_t i = 0; i < gl.textureUnits.size(); ++i) {
            const TextureUnit& u = gl.textureUnits[i];
            if (u.texture < 0 || size_t(u.texture) >= scene.textures.size()) continue;
            if (const char* why = texEnvProblem(u.env.mode, scene.textures[size_t(u.texture)].baseFormat))
                throw InputError(path + ": node \"" + d.nodeName + "\": textureUnits[" + std::to_string(i) + "].texEnv " +
                                 toString(u.env.mode) + " with baseFormat " +
                                 toString(scene.textures[size_t(u.texture)].baseFormat) + ": " + why);
        }
    }
    return scene;
}

}  // namespace lampa
