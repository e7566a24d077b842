#include "gl_import/gltf_export.h"

#include <cmath>
#include <cstring>
#include <memory>
#include <tuple>

#include <nlohmann/json.hpp>

#include "io/error.h"
#include "image/image.h"
#include "io/json_text.h"
#include "io/uri_text.h"

namespace lampa::gl_import {
namespace {

using nlohmann::json;

constexpr size_t kMaxSkippedInGltf = 100;

json arr(const float* v, int n) {
    json a = json::array();
    for (int i = 0; i < n; ++i) a.push_back(double(v[i]));  // a float's double: printed round-trip, read back exact
    return a;
}
json vec4(const glm::vec4& v) { return arr(&v[0], 4); }

json face(const GlMaterialFace& f) {
    return {{"ambient", vec4(f.ambient)}, {"diffuse", vec4(f.diffuse)}, {"specular", vec4(f.specular)},
            {"emission", vec4(f.emission)}, {"shininess", double(f.shininess)}};
}


struct Writer {
    std::vector<uint8_t> bin;
    json bufferViews = json::array(), accessors = json::array();

    void align() { while (bin.size() % 4) bin.push_back(0); }
    int view(const void* data, size_t bytes, int target) {  // target 0: none (an image's view)
        align();
        const size_t offset = bin.size();
        bin.resize(offset + bytes);
        std::memcpy(bin.data() + offset, data, bytes);
        bufferViews.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
        if (target) bufferViews.back()["target"] = target;
        return int(bufferViews.size()) - 1;
    }
    template <int N>
    int floats(const std::vector<glm::vec<N, float>>& v, const char* type, bool minMax) {
        json a = {{"bufferView", view(v.data(), v.size() * sizeof v[0], 34962)},
                  {"componentType", 5126}, {"count", v.size()}, {"type", type}};
        if (minMax) {
            glm::vec<N, float> lo = v[0], hi = v[0];
            for (const auto& x : v) lo = glm::min(lo, x), hi = glm::max(hi, x);
            a["min"] = arr(&lo[0], N);
            a["max"] = arr(&hi[0], N);
        }
        accessors.push_back(a);
        return int(accessors.size()) - 1;
    }
    int indices(const std::vector<uint32_t>& i) {
        accessors.push_back({{"bufferView", view(i.data(), i.size() * 4, 34963)},
                             {"componentType", 5125}, {"count", i.size()}, {"type", "SCALAR"}});
        return int(accessors.size()) - 1;
    }
};

// A rotation whose +Z column is exactly d (a directional light's GL position: the loader reads the
// light's position as the node's +Z axis, docs/LAMPA_fixed_function.md), columns orthogonal so glTF can
// decompose it (TRS with scale |d| on z).
json directionalLightMatrix(const glm::vec3& d) {
    const glm::vec3 z = glm::normalize(d);
    const glm::vec3 helper = std::abs(z.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 x = glm::normalize(glm::cross(helper, z));
    const glm::vec3 y = glm::cross(z, x);
    const float m[16] = {x.x, x.y, x.z, 0, y.x, y.y, y.z, 0, d.x, d.y, d.z, 0, 0, 0, 0, 1};
    return arr(m, 16);
}

// Every distinct GL light the frame's draws use (as glLight stored it, eye space), in order of first use;
// a light moved or changed between draws is a second entry. Index = the KHR_lights_punctual light index.
struct LightPool {
    std::vector<GlLight> lights;
    std::vector<int> slots;  // the GL_LIGHTi each entry was first used as (its name)
    // The draw's enabled lights in GL index order (GL sums them in that order): indices into `lights`.
    std::vector<int> use(const GlState& gl) {
        std::vector<int> list;
        for (int i = 0; i < kMaxLights; ++i) {
            const GlLight& l = gl.lights[size_t(i)];
            if (!l.enabled) continue;
            int k = -1;
            for (size_t j = 0; j < lights.size() && k < 0; ++j)
                if (lights[j] == l) k = int(j);
            if (k < 0) {
                k = int(lights.size());
                lights.push_back(l);
                slots.push_back(i);
            }
            list.push_back(k);
        }
        return list;
    }
};

json lightModelJson(const GlLightModel& m) {
    return {{"ambient", vec4(m.ambient)}, {"localViewer", m.localViewer}, {"twoSide", m.twoSide.value_or(false)},
            {"colorControl", toString(m.colorControl)}};
}

// LAMPA_fixed_function 1.2 "depth" and "blend", every field written (the reader's defaults never matter).
json depthJson(const DepthState& d) { return {{"test", d.test}, {"func", toString(d.func)}, {"mask", d.mask}}; }
json blendJson(const BlendState& b) {
    return {{"enabled", b.enabled}, {"src", toString(b.srcRGB)}, {"dst", toString(b.dstRGB)},
            {"srcAlpha", toString(b.srcAlpha)}, {"dstAlpha", toString(b.dstAlpha)},
            {"equation", toString(b.equationRGB)}, {"equationAlpha", toString(b.equationAlpha)}, {"color", vec4(b.color)}};
}

// 1.2 "scissor": GL_SCISSOR_TEST and, when on, the glScissor box.
json scissorJson(const ScissorState& s) {
    json j = {{"enabled", s.enabled}};
    if (s.enabled) j["box"] = {s.box.x, s.box.y, s.box.z, s.box.w};
    return j;
}

// 1.2 "polygonMode": one mode for both faces, or {"front", "back"}.
json polygonModeJson(const GlState& g) {
    if (g.polygonMode == g.backPolygonMode) return toString(g.polygonMode);
    return {{"front", toString(g.polygonMode)}, {"back", toString(g.backPolygonMode)}};
}

// 1.2 "polygonOffset": GL_POLYGON_OFFSET_FILL, _LINE and _POINT where on and, when one is, glPolygonOffset's
// factor and units.
json polygonOffsetJson(const PolygonOffsetState& o) {
    json j = {{"enabled", o.fill}};
    if (o.line) j["line"] = true;
    if (o.point) j["point"] = true;
    if (o.any()) {
        j["factor"] = o.factor;
        j["units"] = o.units;
    }
    return j;
}

// 1.2 "stencil": GL_STENCIL_TEST and, when on, every function and operation, ref clamped and the masks cut
// to the 8-bit buffer as GL uses them (the reader's range).
json stencilJson(const StencilState& s) {
    json j = {{"enabled", s.test}};
    if (!s.test) return j;
    j["func"] = toString(s.func);
    j["ref"] = std::clamp(s.ref, 0, 255);
    j["valueMask"] = s.valueMask & 0xFFu;
    j["writeMask"] = s.writeMask & 0xFFu;
    j["fail"] = toString(s.fail);
    j["depthFail"] = toString(s.depthFail);
    j["depthPass"] = toString(s.depthPass);
    return j;
}

json alphaTestJson(const AlphaTestState& a) {
    return {{"enabled", a.enabled}, {"func", toString(a.func)}, {"ref", a.ref}};
}

// The calls that built a draw's modelview, where replaying them is what reproduces the program: Mesa inverts a
// matrix built by glTranslate/glRotate/glScale by the flags they set (invert_matrix_3d's uniform-scale and
// rotation paths), a glLoadMatrixf of the same values -- what a node's matrix is -- from scratch, which can be
// another routine and a last-bit different normal matrix (measured: xscreensaver beats, 1 pixel in a frame).
// Written when the two differ in the inverse or in the flags lighting reads, and the replay is the matrix.
std::optional<json> modelviewCallsJson(const ImportedDraw& d) {
    if (!d.modelviewCalls || (d.modelviewCalls->flags & ~mesa::kReplayableFlags)) return std::nullopt;
    mesa::Matrix program = d.modelview;
    mesa::validate(program);
    const mesa::Matrix loaded = mesa::analyse(program.m);
    const bool same = std::memcmp(program.inv, loaded.inv, sizeof program.inv) == 0 &&
                      mesa::isLengthPreserving(program) == mesa::isLengthPreserving(loaded) &&
                      mesa::hasRotation(program) == mesa::hasRotation(loaded) &&
                      mesa::isGeneralScale(program) == mesa::isGeneralScale(loaded);
    if (same) return std::nullopt;
    const mesa::Matrix replayed = mesa::replay(*d.modelviewCalls);
    if (std::memcmp(replayed.m, program.m, sizeof program.m) != 0 || std::memcmp(replayed.inv, program.inv, sizeof program.inv) != 0 ||
        (replayed.flags & ~mesa::MAT_DIRTY) != (program.flags & ~mesa::MAT_DIRTY))
        return std::nullopt;  // not the program's matrix after all: the node matrix stays the one truth
    json calls = json::array(), flags = json::array();
    for (unsigned b = 1; b <= mesa::MAT_FLAG_PERSPECTIVE; b <<= 1)
        if (d.modelviewCalls->flags & b) flags.push_back(mesa::matrixFlagName(b));
    for (const mesa::MatrixCall& c : d.modelviewCalls->calls) {
        switch (c.kind) {
            case mesa::MatrixCall::Kind::Translate: calls.push_back({{"translate", arr(c.args.data(), 3)}}); break;
            case mesa::MatrixCall::Kind::Rotate: calls.push_back({{"rotate", arr(c.args.data(), 4)}}); break;
            case mesa::MatrixCall::Kind::Scale: calls.push_back({{"scale", arr(c.args.data(), 3)}}); break;
        }
    }
    json out = json::object();  // glTF arrays are never empty: an absent one is no flag, no call
    if (!flags.empty()) out["flags"] = flags;
    if (!calls.empty()) out["calls"] = calls;
    return out;
}

// 1.2 "fog": every field, so that a block replaces the scene's fog whole.
json fogJson(const FogState& f) {
    json j = {{"enabled", f.enabled}, {"mode", toString(f.mode)}, {"density", f.density}, {"start", f.start},
              {"end", f.end}, {"color", vec4(f.color)}};
    if (f.fromCoord) j["coordSource"] = "FOG_COORD";
    return j;
}

// 1.2 "texGen": the coordinates generated, each with its mode and (linear modes) plane.
json texGenJson(const TexGenState& t) {
    json out = json::object();
    static constexpr const char* kNames[4] = {"s", "t", "r", "q"};
    for (size_t k = 0; k < 4; ++k) {
        const TexGenCoord& g = t.coord[k];
        if (!g.enabled) continue;
        json c = {{"mode", toString(g.mode)}};
        if (g.mode == TexGenMode::ObjectLinear || g.mode == TexGenMode::EyeLinear) c["plane"] = vec4(g.plane);
        out[kNames[k]] = c;
    }
    return out;
}

// The node block of a draw whose state differs from the scene's (the first draw's): only the fields that
// differ, so a frame without changes has no blocks. Empty: none needed.
// LAMPA_fixed_function 1.2 "texEnv": the mode and colour; with COMBINE the combiner's state (GL_COMBINE is the only
// mode that reads it; the values GL's initial ones are left out).
json texEnvJson(const TexEnvState& e) {
    json j = {{"mode", toString(e.mode)}, {"color", vec4(e.color)}};
    if (e.mode != TexEnvMode::Combine) return j;
    const CombineState& k = e.combine;
    const CombineState initial;
    json c = json::object();
    if (k.rgb != initial.rgb) c["rgb"] = toString(k.rgb);
    if (k.alpha != initial.alpha) c["alpha"] = toString(k.alpha);
    const auto names = [](const auto& a) {
        json out = json::array();
        for (const auto& x : a) out.push_back(toString(x));
        return out;
    };
    if (k.rgbSource != initial.rgbSource) c["rgbSources"] = names(k.rgbSource);
    if (k.alphaSource != initial.alphaSource) c["alphaSources"] = names(k.alphaSource);
    if (k.rgbOperand != initial.rgbOperand) c["rgbOperands"] = names(k.rgbOperand);
    if (k.alphaOperand != initial.alphaOperand) c["alphaOperands"] = names(k.alphaOperand);
    if (k.rgbScale != 1) c["rgbScale"] = k.rgbScale;
    if (k.alphaScale != 1) c["alphaScale"] = k.alphaScale;
    if (!c.empty()) j["combine"] = c;
    return j;
}

json nodeBlock(const ImportedDraw& d, const ImportedFrame& frame, const std::vector<int>& lights,
               const std::vector<int>& sceneLights) {
    const GlState& a = d.gl;
    const GlState& s = frame.gl;
    json b = json::object();
    if (lights != sceneLights) b["lights"] = lights;
    if (a.lighting != s.lighting) b["lighting"] = a.lighting;
    json lm = json::object();
    const json mine = lightModelJson(a.lightModel), scene = lightModelJson(s.lightModel);
    for (const char* k : {"ambient", "localViewer", "twoSide", "colorControl"})
        if (mine[k] != scene[k]) lm[k] = mine[k];
    if (!lm.empty()) b["lightModel"] = lm;
    if (a.normalize != s.normalize) b["normalize"] = a.normalize;
    if (a.rescaleNormal != s.rescaleNormal) b["rescaleNormal"] = a.rescaleNormal;
    if (a.frontFace != s.frontFace) b["frontFace"] = toString(a.frontFace);
    if (a.cullFace != s.cullFace) b["cullFace"] = toString<CullMode>(a.cullFace.value_or(CullMode::None));
    // Unset is lampa's rule for the imported (opaque) materials: depth GL_LESS with writes, no blending.
    if (a.depth != s.depth) b["depth"] = depthJson(a.depth.value_or(sceneDepth(false)));
    if (a.blend != s.blend) b["blend"] = blendJson(a.blend.value_or(BlendState{}));
    if (a.colorMask != s.colorMask) b["colorMask"] = a.colorMask.value_or(kAllChannels);
    if (a.alphaTest != s.alphaTest) b["alphaTest"] = alphaTestJson(a.alphaTest.value_or(AlphaTestState{}));
    if (a.line != s.line) {  // 1.2: a line draw's glLineWidth, glLineStipple
        json l = {{"width", a.line.width}};
        if (a.line.stipple) l["stipple"] = {{"factor", a.line.stippleFactor}, {"pattern", a.line.stipplePattern}};
        if (a.line.smooth) l["smooth"] = true;
        b["line"] = l;
    }
    if (a.point != s.point) {  // 1.2: a point draw's glPointSize, GL_POINT_SMOOTH
        json p = {{"size", a.point.size}};
        if (a.point.smooth) p["smooth"] = true;
        b["point"] = p;
    }
    if (a.scissor != s.scissor) b["scissor"] = scissorJson(a.scissor);
    if (a.viewport && a.viewport != s.viewport) b["viewport"] = {a.viewport->x, a.viewport->y, a.viewport->z, a.viewport->w};
    if (a.polygonOffset != s.polygonOffset) b["polygonOffset"] = polygonOffsetJson(a.polygonOffset);
    if (a.stencil != s.stencil) b["stencil"] = stencilJson(a.stencil);
    if (a.depthRange != s.depthRange) b["depthRange"] = {a.depthRange.near, a.depthRange.far};
    if (a.logicOp != s.logicOp) b["logicOp"] = {{"enabled", a.logicOp.enabled}, {"op", toString(a.logicOp.op)}};
    if (a.polygonMode != s.polygonMode || a.backPolygonMode != s.backPolygonMode) b["polygonMode"] = polygonModeJson(a);
    if (a.fog != s.fog) b["fog"] = fogJson(a.fog);
    if (a.texGen != s.texGen) b["texGen"] = texGenJson(a.texGen);
    if (a.clipPlanes != s.clipPlanes) {
        json planes = json::array();
        for (const glm::vec4& q : a.clipPlanes.eyePlanes) planes.push_back(vec4(q));
        b["clipPlanes"] = planes;
    }
    if (a.texEnv != s.texEnv) b["texEnv"] = texEnvJson(a.texEnv);
    if (a.textureMatrix != s.textureMatrix) b["textureMatrix"] = arr(&(a.textureMatrix.value_or(glm::mat4(1.0f)))[0][0], 16);
    if (d.clear) {  // 1.2: the glClear calls right before this draw
        json c = json::object();
        if (d.clear->color) c["color"] = vec4(*d.clear->color);
        if (d.clear->depth) c["depth"] = double(*d.clear->depth);
        if (d.clear->stencil) c["stencil"] = *d.clear->stencil;
        if (d.clear->scissor) c["scissor"] = {d.clear->scissor->x, d.clear->scissor->y, d.clear->scissor->z, d.clear->scissor->w};
        if (d.clear->color && d.clear->colorMask != kAllChannels) c["colorMask"] = d.clear->colorMask;
        if (d.clear->stencil && d.clear->stencilMask != 0xFFu) c["stencilMask"] = d.clear->stencilMask;
        b["clear"] = c;
    }
    if (std::memcmp(d.projection.m, frame.projection.m, sizeof d.projection.m) != 0)
        b["projectionMatrix"] = arr(d.projection.m, 16);
    // 1.2 "primitiveMode": the quads or polygon a GL_LINE / GL_POINT draw's triangles split.
    if (d.split != PrimitiveMode::Triangles) b["primitiveMode"] = toString(d.split);
    if (d.projective) b["modelview"] = {{"matrix", arr(d.modelview.m, 16)}};  // glTF's node matrix is affine
    else if (std::optional<json> calls = modelviewCallsJson(d)) b["modelview"] = *calls;
    return b;
}

// The frame's textures as glTF images (PNG in the buffer: lossless, the loader decodes the very bytes),
// samplers and textures; one per distinct texture (same texels and sampler).
struct TextureWriter {
    std::vector<std::shared_ptr<const Texture>> done;
    json images = json::array(), samplers = json::array(), textures = json::array();

    static bool sameLevels(const Texture& a, const Texture& b) {
        if (a.levels.size() != b.levels.size()) return false;
        for (size_t i = 0; i < a.levels.size(); ++i)
            if (a.levels[i].width != b.levels[i].width || a.levels[i].pixels != b.levels[i].pixels) return false;
        return true;
    }
    int image(const TexLevel& l, const std::string& name, Writer& w) {
        const std::vector<uint8_t> png = pngBytes(ImageView{int(l.width), int(l.height), l.pixels.data()});
        images.push_back({{"name", name}, {"bufferView", w.view(png.data(), png.size(), 0)}, {"mimeType", "image/png"}});
        return int(images.size()) - 1;
    }
    int index(const std::shared_ptr<const Texture>& t, Writer& w) {
        for (size_t i = 0; i < done.size(); ++i)
            // A copy target is its own texture (its texels are the copies'), whatever its image holds.
            if (done[i] == t || (!t->copyTarget && !done[i]->copyTarget && done[i]->sampler == t->sampler &&
                                 done[i]->baseFormat == t->baseFormat && sameLevels(*done[i], *t)))
                return int(i);
        const int source = image(t->levels[0], t->name, w);
        // Mip levels other than lampa's box filter of level 0 (the program's own, e.g. gluBuild2DMipmaps of
        // another size chain): LAMPA_fixed_function 1.2 texture "levels", an image per level from 1.
        // A chain that stops above 1x1 (GL_TEXTURE_MAX_LEVEL): 1.2 texture "maxLevel", the last level's number.
        json levels = json::array();
        std::optional<size_t> maxLevel;
        if (t->levels.size() > 1) {
            const std::vector<TexLevel> built = buildMipLevels(t->levels[0]);
            if (t->levels.size() < built.size()) maxLevel = t->levels.size() - 1;
            bool same = built.size() >= t->levels.size();
            for (size_t i = 1; same && i < t->levels.size(); ++i) same = built[i].pixels == t->levels[i].pixels;
            if (!same)
                for (size_t i = 1; i < t->levels.size(); ++i)
                    levels.push_back(image(t->levels[i], t->name + " level " + std::to_string(i), w));
        } else if (t->sampler.mipmapped && (t->levels[0].width > 1 || t->levels[0].height > 1)) {
            maxLevel = 0;
        }
        const TexSampler& s = t->sampler;
        // glTF's sampler values are GL's enums (glTF 2.0 section 5.26).
        // GL_CLAMP, which glTF lacks: CLAMP_TO_EDGE for other viewers, the extension's "CLAMP" for lampa.
        const auto gltfWrap = [](TexWrap w) { return toGl(w == TexWrap::Clamp ? TexWrap::ClampToEdge : w); };
        json sampler = {{"magFilter", toGl(s.mag)}, {"minFilter", toGl(minFilterOf(s))},
                        {"wrapS", gltfWrap(s.wrapS)}, {"wrapT", gltfWrap(s.wrapT)}};
        if (s.wrapS == TexWrap::Clamp) sampler["extensions"]["LAMPA_fixed_function"]["wrapS"] = "CLAMP";
        if (s.wrapT == TexWrap::Clamp) sampler["extensions"]["LAMPA_fixed_function"]["wrapT"] = "CLAMP";
        // LAMPA_fixed_function 1.2 sampler: GL_TEXTURE_LOD_BIAS, which glTF's sampler lacks.
        if (s.lodBias != 0) sampler["extensions"]["LAMPA_fixed_function"]["lodBias"] = s.lodBias;
        if (s.maxAnisotropy > 1) sampler["extensions"]["LAMPA_fixed_function"]["maxAnisotropy"] = s.maxAnisotropy;
        if (s.minLod != -1000) sampler["extensions"]["LAMPA_fixed_function"]["minLod"] = s.minLod;
        if (s.maxLod != 1000) sampler["extensions"]["LAMPA_fixed_function"]["maxLod"] = s.maxLod;
        samplers.push_back(sampler);
        json texture = {{"name", t->name}, {"source", source}, {"sampler", samplers.size() - 1}};
        if (!levels.empty()) texture["extensions"]["LAMPA_fixed_function"]["levels"] = levels;
        if (maxLevel) texture["extensions"]["LAMPA_fixed_function"]["maxLevel"] = *maxLevel;
        // 1.2 texture "baseFormat": the components a texture environment other than GL_MODULATE reads.
        if (t->baseFormat != InternalFormat::Rgba) texture["extensions"]["LAMPA_fixed_function"]["baseFormat"] = toString(t->baseFormat);
        textures.push_back(texture);
        done.push_back(t);
        return int(done.size()) - 1;
    }
};

}  // namespace

namespace {
json extensionsUsed(bool lights, bool unlit) {
    json used{"LAMPA_fixed_function"};
    if (lights) used.push_back("KHR_lights_punctual");
    if (unlit) used.push_back("KHR_materials_unlit");
    return used;
}
}  // namespace

GltfFiles exportGltf(const ImportedFrame& frame, const ExportInfo& info, const std::string& gltfPath,
                     const std::string& binName) {
    Writer w;
    json nodes = json::array(), meshes = json::array(), materials = json::array(), lights = json::array();
    json sceneNodes = json::array();
    std::vector<std::tuple<GlMaterial, ShadeModel, int, std::optional<glm::vec4>>> materialKeys;
    TextureWriter tw;
    LightPool pool;
    const std::vector<int> sceneLights = pool.use(frame.gl);  // the first draw's: pool entries 0..n-1
    bool anyLit = false;
    bool unlitUsed = false;  // a material carries KHR_materials_unlit

    for (const ImportedDraw& d : frame.draws) {
        // GlMachine::end refused the modelviews and lights this file cannot carry (mirrored, projective; a light
        // w other than 0 or 1, a spotlight at infinity), naming the draw.
        // Material: one per distinct (glMaterial state, colour material, shade model, texture).
        const int tex = d.texture ? tw.index(d.texture, w) : -1;
        // One colour (GlMachine: Mesa keeps it out of the vertices) of an unlit draw, in [0, 1]: the material's
        // baseColorFactor and no COLOR_0, which both renderers draw as GL's current colour, uninterpolated
        // (docs/LAMPA_fixed_function.md); lit, the colour is computed per vertex either way.
        std::optional<glm::vec4> oneColour;
        if (d.colorsMatter && !d.colorVaries && !d.gl.lighting && !d.vertices.empty()) {
            oneColour = d.vertices.front().color;
            for (const ImportVertex& v : d.vertices)
                if (v.color != *oneColour || glm::clamp(v.color, 0.0f, 1.0f) != v.color) oneColour.reset();
        }
        int mat = -1;
        for (size_t i = 0; i < materialKeys.size(); ++i)
            if (std::get<0>(materialKeys[i]) == d.material && std::get<1>(materialKeys[i]) == d.shadeModel &&
                std::get<2>(materialKeys[i]) == tex && std::get<3>(materialKeys[i]) == oneColour)
                mat = int(i);
        if (mat < 0) {
            json ext = {{"front", face(d.material.front)}, {"back", face(d.material.back)},
                        {"shadeModel", d.shadeModel == ShadeModel::Flat ? "FLAT" : "SMOOTH"}};
            if (d.material.colorMaterialMode != ColorMaterialMode::None)
                ext["colorMaterial"] = {{"face", toString(d.material.colorMaterialFace)},
                                        {"mode", toString(d.material.colorMaterialMode)}};
            materials.push_back({{"name", "material" + std::to_string(materials.size())},
                                 {"extensions", {{"LAMPA_fixed_function", ext}}}});
            // GL_MODULATE with the bound texture: baseColorTexture (rule T1), TEXCOORD_0.
            if (tex >= 0) materials.back()["pbrMetallicRoughness"] = {{"baseColorTexture", {{"index", tex}}}};
            if (oneColour) {
                // Drawn unlit only (the key holds the colour of unlit draws alone): KHR_materials_unlit says so to
                // any glTF reader, and the base colour is then the colour shown, not GL_DIFFUSE (one truth per
                // value, gltf/gltf_value_agreement.h). Lighting is off for these draws either way (node blocks).
                materials.back()["pbrMetallicRoughness"]["baseColorFactor"] = vec4(*oneColour);
                materials.back()["extensions"]["KHR_materials_unlit"] = json::object();
                unlitUsed = true;
            }
            materialKeys.push_back({d.material, d.shadeModel, tex, oneColour});
            mat = int(materials.size()) - 1;
        }
        std::vector<glm::vec3> pos, nrm, unit;
        std::vector<glm::vec4> col, colClamped;
        std::vector<glm::vec2> uv;
        std::vector<glm::vec1> fogCoords;
        bool exactDiffers = false, colourOutside = false;
        for (const ImportVertex& v : d.vertices) {
            pos.push_back(v.position);
            nrm.push_back(v.normal);
            const float len = glm::length(v.normal);
            unit.push_back(len > 0 && std::isfinite(len) ? v.normal / len : glm::vec3(0, 0, 1));
            exactDiffers = exactDiffers || unit.back() != v.normal;
            col.push_back(v.color);
            colClamped.push_back(glm::clamp(v.color, 0.0f, 1.0f));
            colourOutside = colourOutside || colClamped.back() != v.color;
            uv.push_back(v.texCoord);
            fogCoords.push_back(glm::vec1(v.fogCoord));
        }
        // NORMAL must be unit (glTF 2.0 3.7.2.1); GL's own normals, any length, go in _LAMPA_NORMAL (1.1).
        json attributes = {{"POSITION", w.floats<3>(pos, "VEC3", true)}, {"NORMAL", w.floats<3>(unit, "VEC3", false)}};
        if (exactDiffers) attributes["_LAMPA_NORMAL"] = w.floats<3>(nrm, "VEC3", false);
        // COLOR_0 must be in [0, 1]; glColor outside it (the material under GL_COLOR_MATERIAL, unclamped) goes in
        // _LAMPA_COLOR (1.2) beside the clamped colours.
        if (d.colorsMatter && !oneColour) attributes["COLOR_0"] = w.floats<4>(colClamped, "VEC4", false);
        if (d.colorsMatter && !oneColour && colourOutside) attributes["_LAMPA_COLOR"] = w.floats<4>(col, "VEC4", false);
        if (tex >= 0) attributes["TEXCOORD_0"] = w.floats<2>(uv, "VEC2", false);
        // 1.2: glFogCoord, where fog reads it (GL_FOG_COORD_SRC GL_FOG_COORD).
        if (d.gl.fog.enabled && d.gl.fog.fromCoord) attributes["_LAMPA_FOG_COORD"] = w.floats<1>(fogCoords, "SCALAR", false);
        // 1.2 "textureUnits" (GL 1.3 multitexture): unit u's coordinates as TEXCOORD_u, its texture, environment,
        // texgen and matrix; a unit that is off (between units that are on) as an empty entry.
        json units = json::array();
        for (size_t i = 0; i < d.gl.textureUnits.size(); ++i) {
            const TextureUnit& u = d.gl.textureUnits[i];
            json e = json::object();
            if (i < d.unitTextures.size() && d.unitTextures[i]) {
                std::vector<glm::vec2> set;
                for (const ImportVertex& v : d.vertices) set.push_back(v.unitTexCoord[i]);
                attributes["TEXCOORD_" + std::to_string(u.texCoord)] = w.floats<2>(set, "VEC2", false);
                e["texture"] = {{"index", tw.index(d.unitTextures[i], w)}, {"texCoord", u.texCoord}};
                if (u.env != TexEnvState{}) e["texEnv"] = texEnvJson(u.env);
                if (u.texGen.any()) e["texGen"] = texGenJson(u.texGen);
                if (u.matrix) e["textureMatrix"] = arr(&(*u.matrix)[0][0], 16);
            }
            units.push_back(e);
        }
        // glTF numbers the TEXCOORD sets without gaps (a unit past an off one, or unit 0 off): the sets below the
        // highest written are written too, each unit's coordinates as the program gave them (read by no unit).
        int highest = -1;
        for (int k = 0; k < kMaxTextureUnits; ++k)
            if (attributes.contains("TEXCOORD_" + std::to_string(k))) highest = k;
        for (int k = 0; k < highest; ++k) {
            if (attributes.contains("TEXCOORD_" + std::to_string(k))) continue;
            std::vector<glm::vec2> set;
            for (const ImportVertex& v : d.vertices) set.push_back(k == 0 ? v.texCoord : v.unitTexCoord[size_t(k - 1)]);
            attributes["TEXCOORD_" + std::to_string(k)] = w.floats<2>(set, "VEC2", false);
        }
        json prim = {{"attributes", attributes}, {"indices", w.indices(d.indices)},
                     {"mode", isLineOrPoint(d.mode) ? int(toGl(d.mode)) : 4}, {"material", mat}};
        meshes.push_back({{"name", "call " + std::to_string(d.call)}, {"primitives", json::array({prim})}});
        json node = {{"name", "call " + std::to_string(d.call) + " " + modeName(d.mode)}, {"mesh", meshes.size() - 1}};
        if (!d.projective) node["matrix"] = arr(d.modelview.m, 16);  // else the block's modelview.matrix
        const std::vector<int> drawLights = pool.use(d.gl);
        anyLit = anyLit || d.gl.lighting;
        json block = nodeBlock(d, frame, drawLights, sceneLights);
        // 1.2 "copies": each copy into every texture sampled while its texels are part of the object.
        json copies = json::array();
        for (const auto& c : d.copies)
            for (const auto& target : c->targets)
                copies.push_back({{"texture", tw.index(target, w)}, {"offset", {c->offset.x, c->offset.y}},
                                  {"box", {c->box.x, c->box.y, c->box.z, c->box.w}}});
        if (!copies.empty()) block["copies"] = copies;
        if (!units.empty()) block["textureUnits"] = units;  // the scene's list is empty: the node's replaces it
        if (!block.empty()) node["extensions"] = {{"LAMPA_fixed_function", block}};
        sceneNodes.push_back(nodes.size());
        nodes.push_back(node);
    }

    // Lights: the pool in order (lampa numbers the file's lights in node order; the first draw's come first,
    // in GL index order), eye space.
    for (size_t k = 0; k < pool.lights.size(); ++k) {
        const GlLight& l = pool.lights[k];
        const int i = pool.slots[k];
        const bool directional = l.position.w == 0;
        json ext = {{"ambient", vec4(l.ambient)}, {"diffuse", vec4(l.diffuse)}, {"specular", vec4(l.specular)},
                    {"spotCutoff", double(l.spotCutoff)}, {"spotExponent", double(l.spotExponent)},
                    {"attenuation", {double(l.constantAttenuation), double(l.linearAttenuation), double(l.quadraticAttenuation)}}};
        // A light moved or changed between draws is another entry: named after its GL light and its entry.
        const std::string name = "GL_LIGHT" + std::to_string(i) + (k < sceneLights.size() ? "" : " #" + std::to_string(k));
        json node = {{"name", name},
                     {"extensions", {{"KHR_lights_punctual", {{"light", lights.size()}}}}}};
        if (directional) {
            node["matrix"] = directionalLightMatrix(glm::vec3(l.position));
        } else {
            if (l.spotDirection == glm::vec3(0))
                throw InputError(info.tracePath + ": GL_LIGHT" + std::to_string(i) + ": a zero spot direction: not supported");
            ext["spotDirection"] = arr(&l.spotDirection[0], 3);  // node without rotation: taken as is
            node["translation"] = arr(&l.position[0], 3);
        }
        // KHR's colour and intensity are left at their defaults, not stated: the GL values are the extension's, and
        // a stated KHR value would contradict them (one truth per value, gltf/gltf_value_agreement.h).
        lights.push_back({{"name", name}, {"type", directional ? "directional" : "point"},
                          {"extensions", {{"LAMPA_fixed_function", ext}}}});
        sceneNodes.push_back(nodes.size());
        nodes.push_back(node);
    }

    // Lighting on with no light enabled: GL sums the emission and the ambient terms alone. A file that places no
    // light gets lampa's default light (rule D1), so this one places one, with GL_LIGHT1..7's initial values, and enables
    // it nowhere: the scene's `lights` is [] (and so is every draw's, no node block needed).
    const bool noLight = lights.empty() && anyLit;
    if (noLight) {
        const GlLight l;
        json ext = {{"ambient", vec4(l.ambient)}, {"diffuse", vec4(l.diffuse)}, {"specular", vec4(l.specular)}};
        lights.push_back({{"name", "unused light"}, {"type", "directional"},
                          {"extensions", {{"LAMPA_fixed_function", ext}}}});
        sceneNodes.push_back(nodes.size());
        nodes.push_back({{"name", "unused light (no light is enabled)"},
                         {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    }

    // The camera: at the identity (eye space), the program's projection exactly; the glTF projection
    // beside it is only an approximation for viewers that do not read the extension.
    const float* p = frame.projection.m;
    json camera = {{"name", "program projection"}};
    if (p[15] == 1 && p[11] == 0) {
        const float n = (p[14] + 1) / p[10], f = (p[14] - 1) / p[10];
        camera["type"] = "orthographic";
        camera["orthographic"] = {{"xmag", std::abs(1.0 / p[0])}, {"ymag", std::abs(1.0 / p[5])},
                                  {"znear", std::max(0.0, double(std::min(n, f)))}, {"zfar", std::max(double(std::max(n, f)), 1e-3)}};
    } else {
        const double yfov = 2 * std::atan(1.0 / std::abs(double(p[5])));
        double zn = double(p[14]) / (double(p[10]) - 1), zf = double(p[14]) / (double(p[10]) + 1);
        if (!(zn > 0) || !std::isfinite(zn)) zn = 0.1;
        if (!(zf > zn) || !std::isfinite(zf)) zf = zn * 1000;
        camera["type"] = "perspective";
        camera["perspective"] = {{"yfov", yfov > 0 && yfov < 3.14 ? yfov : 1.0},
                                 {"aspectRatio", std::abs(double(p[5]) / double(p[0]))}, {"znear", zn}, {"zfar", zf}};
    }
    camera["extensions"] = {{"LAMPA_fixed_function", {{"projectionMatrix", arr(p, 16)}}}};
    sceneNodes.push_back(nodes.size());
    nodes.push_back({{"name", "camera"}, {"camera", 0}});

    const GlState& gl = frame.gl;
    json sceneExt = {
        {"lighting", gl.lighting},
        {"lightModel", lightModelJson(gl.lightModel)},
        {"normalize", gl.normalize}, {"rescaleNormal", gl.rescaleNormal},
        {"frontFace", toString(gl.frontFace)}, {"cullFace", toString<CullMode>(gl.cullFace.value_or(CullMode::None))},
        {"viewport", {frame.viewport.x, frame.viewport.y}}, {"clearColor", vec4(frame.clearColor)}};
    // The scene's own light set, when later draws added lights to the file (else: every light, node order).
    if (pool.lights.size() != sceneLights.size()) sceneExt["lights"] = sceneLights;
    if (noLight) sceneExt["lights"] = json::array();
    if (gl.depth) sceneExt["depth"] = depthJson(*gl.depth);  // 1.2: only where the program's differs from lampa's rule
    if (gl.blend) sceneExt["blend"] = blendJson(*gl.blend);
    if (gl.colorMask) sceneExt["colorMask"] = *gl.colorMask;
    if (gl.alphaTest) sceneExt["alphaTest"] = alphaTestJson(*gl.alphaTest);
    if (gl.scissor.enabled) sceneExt["scissor"] = scissorJson(gl.scissor);
    if (gl.polygonOffset.any()) sceneExt["polygonOffset"] = polygonOffsetJson(gl.polygonOffset);
    if (gl.stencil.test) sceneExt["stencil"] = stencilJson(gl.stencil);
    if (gl.depthRange != DepthRange{}) sceneExt["depthRange"] = {gl.depthRange.near, gl.depthRange.far};
    if (gl.logicOp.enabled) sceneExt["logicOp"] = {{"enabled", true}, {"op", toString(gl.logicOp.op)}};
    if (gl.fog.enabled) sceneExt["fog"] = fogJson(gl.fog);
    if (gl.texGen.any()) sceneExt["texGen"] = texGenJson(gl.texGen);
    if (!gl.clipPlanes.eyePlanes.empty()) {
        json planes = json::array();
        for (const glm::vec4& q : gl.clipPlanes.eyePlanes) planes.push_back(vec4(q));
        sceneExt["clipPlanes"] = planes;
    }
    if (gl.texEnv != TexEnvState{}) sceneExt["texEnv"] = texEnvJson(gl.texEnv);
    if (gl.textureMatrix) sceneExt["textureMatrix"] = arr(&(*gl.textureMatrix)[0][0], 16);

    json doc = {
        {"asset", {{"version", "2.0"}, {"generator", "lampa import-trace"},
                   {"extras", {{"trace", info.tracePath}, {"frame", info.frame}, {"lastCall", info.lastCall}}}}},
        {"extensionsUsed", extensionsUsed(!lights.empty(), unlitUsed)},
        {"extensionsRequired", {"LAMPA_fixed_function"}},
        {"scene", 0},
        {"scenes", {{{"name", "frame " + std::to_string(info.frame)}, {"nodes", sceneNodes},
                     {"extensions", {{"LAMPA_fixed_function", sceneExt}}}}}},
        {"nodes", nodes},
        {"cameras", {camera}},
    };
    if (info.skippedCount > 0) {
        // import-trace --skip-unsupported skipped calls: the scene is approximate; the first 100 are listed.
        json list = json::array();
        for (size_t i = 0; i < info.skipped.size() && i < kMaxSkippedInGltf; ++i) list.push_back(info.skipped[i].message);
        doc["asset"]["extras"]["lampa"] = {{"approximate", true}, {"skippedCount", info.skippedCount}, {"skipped", list}};
    }
    if (!meshes.empty()) doc["meshes"] = meshes;
    if (!materials.empty()) doc["materials"] = materials;
    if (!lights.empty()) doc["extensions"] = {{"KHR_lights_punctual", {{"lights", lights}}}};
    if (!tw.textures.empty()) {
        doc["images"] = tw.images;
        doc["samplers"] = tw.samplers;
        doc["textures"] = tw.textures;
    }
    if (!w.bin.empty()) {
        w.align();
        doc["buffers"] = {{{"uri", uriPathSegment(binName)}, {"byteLength", w.bin.size()}}};
        doc["bufferViews"] = w.bufferViews;
        doc["accessors"] = w.accessors;
    }
    return GltfFiles{jsonFileText(doc, 1, gltfPath), std::move(w.bin)};
}

}  // namespace lampa::gl_import
