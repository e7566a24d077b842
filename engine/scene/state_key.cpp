#include "scene/state_key.h"

#include <algorithm>

#include "gpu_state.h"  // shaders/shared: the LAMPA_* bits

namespace lampa {
namespace {

// glColorMaterial(face, mode) -> Mesa's _ColorMaterialBitmask, one nibble per face.
int colorMaterialMask(const GlMaterial& m) {
    constexpr struct {
        ColorMaterialMode channel;
        int bit;
    } kBits[] = {{ColorMaterialMode::Emission, LAMPA_CM_EMISSION},
                 {ColorMaterialMode::Ambient, LAMPA_CM_AMBIENT},
                 {ColorMaterialMode::Diffuse, LAMPA_CM_DIFFUSE},
                 {ColorMaterialMode::Specular, LAMPA_CM_SPECULAR}};
    int mask = 0;
    for (const auto& [channel, bit] : kBits) {
        if (colorMaterialTracks(m.colorMaterialMode, m.colorMaterialFace, Face::Front, channel)) mask |= bit;
        if (colorMaterialTracks(m.colorMaterialMode, m.colorMaterialFace, Face::Back, channel)) mask |= bit << 4;
    }
    return mask;
}

// Mesa's light_attenuated key bit: any attenuation other than GL's default (1, 0, 0).
bool attenuated(const GlLight& l) {
    return l.constantAttenuation != 1.0f || l.linearAttenuation != 0.0f || l.quadraticAttenuation != 0.0f;
}

}  // namespace

StateKey makeStateKey(const GlState& gl, const std::array<mesa::LightSource, kMaxLights>& lights,
                      const ResolvedDraw& draw, const mesa::Matrix& modelview) {
    StateKey k;
    k.lighting.lightingEnabled = draw.lighting;  // the draw's (scene/draw_rules.h: off for unlit materials)
    k.lighting.separateSpecular = gl.lightModel.colorControl == ColorControl::SeparateSpecular;
    k.lighting.localViewer = gl.lightModel.localViewer;
    for (int i = 0; i < kMaxLights; ++i) {
        const GlLight& l = gl.lights[size_t(i)];
        if (!l.enabled) continue;
        const mesa::LightSource& s = lights[size_t(i)];
        k.lighting.anyPositional |= s.positional();
        k.lighting.anySpot |= s.spot();
        k.lightCount = i + 1;
        int bits = LAMPA_LIGHT_ENABLED;
        if (s.positional()) {
            bits |= LAMPA_LIGHT_POSITIONAL;
            if (attenuated(l)) bits |= LAMPA_LIGHT_ATTENUATED;  // only positional lights attenuate
        }
        if (s.spot()) bits |= LAMPA_LIGHT_SPOT;
        k.light[size_t(i)] = bits;
    }
    k.normalize = gl.normalize;
    k.rescaleNormal = gl.rescaleNormal;
    // The draw's: its material's 1.1 shadeModel, else the scene's. A draw of one unlit colour is flat too: every
    // vertex holds that colour, and flat gives it uninterpolated, as GL's current colour is (ResolvedDraw::oneColour).
    k.flat = draw.shadeModel == ShadeModel::Flat || draw.oneColour;
    k.twoSide = draw.twoSide;
    const GlMaterial& mat = draw.material->gl;
    // material_shininess_is_zero: front shininess 0 and, when two-sided, back shininess 0 too.
    k.shininessZero = mat.front.shininess == 0.0f && (!draw.twoSide || mat.back.shininess == 0.0f);
    k.textured = draw.texture >= 0;
    k.textureMatrix = k.textured && draw.textureMatrix.has_value();
    // key->unit[i].texgen_mode0..3 (TXG_*): the coordinates glTexGen generates. Every mode but OBJECT_LINEAR
    // needs eye coordinates (Mesa's TEXGEN_NEED_EYE_COORD, _mesa_update_tnl_spaces, for any unit): eye-space
    // lighting then.
    auto texGenMode = [&](const TexGenCoord& g) {
        if (g.mode != TexGenMode::ObjectLinear) k.lighting.otherEyeCoordNeeds = true;
        return g.mode == TexGenMode::ObjectLinear    ? LAMPA_TEXGEN_OBJECT
               : g.mode == TexGenMode::EyeLinear     ? LAMPA_TEXGEN_EYE
               : g.mode == TexGenMode::SphereMap     ? LAMPA_TEXGEN_SPHERE
               : g.mode == TexGenMode::ReflectionMap ? LAMPA_TEXGEN_REFLECTION
                                                     : LAMPA_TEXGEN_NORMAL;
    };
    for (size_t c = 0; c < 4; ++c) {
        const TexGenCoord& g = draw.texGen.coord[c];
        if (k.textured && g.enabled) k.texGen[c] = texGenMode(g);
    }
    // Units past 0 (texunit_really_enabled): their texgen, texture matrix and TEXCOORD set.
    for (size_t i = 0; i < draw.units.size() && i < k.units.size(); ++i) {
        const TextureUnit& u = draw.units[i];
        if (u.texture < 0) continue;
        int bits = LAMPA_UNIT_ON | (u.texCoord & 7) << LAMPA_UNIT_SET_SHIFT;
        if (u.matrix) bits |= LAMPA_UNIT_MATRIX;
        for (size_t c = 0; c < 4; ++c)
            if (u.texGen.coord[c].enabled) bits |= texGenMode(u.texGen.coord[c]) << (3 * c);
        k.units[i] = bits;
    }
    k.needEyeCoords = mesa::needEyeCoords(k.lighting, modelview);
    k.alphaTest = draw.alphaTest.enabled;  // glTF MASK (rule A2) or the draw's 1.2 alphaTest
    k.fog = draw.fog.enabled;
    k.fogFromCoord = k.fog && draw.fog.fromCoord;
    k.clipPlanes = int(draw.clipPlanes.eyePlanes.size());
    if (k.fog && !k.fogFromCoord && draw.lighting) {
        // build_lighting's get_eye_position: per enabled light, positional (VPpli = Ppli - V), or directional
        // with a local viewer's normalised eye vector for the half vector (skipped when the shininess is 0).
        for (int i = 0; i < kMaxLights; ++i) {
            const int bits = k.light[size_t(i)];
            if (bits == 0) continue;
            if ((bits & LAMPA_LIGHT_POSITIONAL) || (k.lighting.localViewer && !k.shininessZero)) k.fogEyePosition = true;
        }
    }
    k.colorMaterial = colorMaterialMask(mat);
    return k;
}

glm::ivec4 StateKey::drawFlags() const {
    int flags = 0;
    if (lighting.lightingEnabled) flags |= LAMPA_LIGHTING;
    if (needEyeCoords) flags |= LAMPA_EYE_SPACE;
    if (normalize) flags |= LAMPA_NORMALIZE;
    if (rescaleNormal) flags |= LAMPA_RESCALE;  // the shader acts on it in eye space only, as ffvertex does
    if (twoSide) flags |= LAMPA_TWO_SIDE;
    if (lighting.separateSpecular) flags |= LAMPA_SEPARATE_SPECULAR;
    if (lighting.localViewer) flags |= LAMPA_LOCAL_VIEWER;
    if (shininessZero) flags |= LAMPA_SHININESS_ZERO;
    if (textureMatrix) flags |= LAMPA_TEXTURE_MATRIX;
    if (fogEyePosition) flags |= LAMPA_FOG_EYE_POSITION;
    if (fogFromCoord) flags |= LAMPA_FOG_COORD;
    for (int c = 0; c < 4; ++c) flags |= texGen[size_t(c)] << (LAMPA_TEXGEN_SHIFT + 3 * c);
    flags |= std::min(clipPlanes, 6) << LAMPA_CLIP_SHIFT;
    return glm::ivec4(flags, colorMaterial, lighting.lightingEnabled ? lightCount : 0, 0);
}

VertexKey StateKey::vertexKey() const {
    const glm::ivec4 f = drawFlags();
    if (!lighting.lightingEnabled) {
        // Unlit, the texture coordinates alone are computed: the texture matrix, texgen and, for every mode but
        // OBJECT_LINEAR, the eye position; the eye-space normal of SPHERE_MAP, REFLECTION_MAP and NORMAL_MAP is
        // normalised or rescaled as for lighting.
        int keep = LAMPA_TEXTURE_MATRIX | LAMPA_TEXGEN_BITS;
        if (otherEyeCoords()) keep |= LAMPA_EYE_SPACE | LAMPA_NORMALIZE | LAMPA_RESCALE;
        return VertexKey{.flags = f.x & (keep | LAMPA_CLIP_BITS | LAMPA_FOG_COORD), .units = units};
    }
    VertexKey k{.flags = f.x, .colorMaterial = f.y, .lightCount = f.z, .units = units};
    for (int i = 0; i < f.z; ++i) k.light[size_t(i)] = light[size_t(i)];
    return k;
}

ShaderVariant emptyVariant(const GlState& gl) {
    return ShaderVariant{.flat = gl.shadeModel == ShadeModel::Flat,
                         .twoSided = false,
                         .textured = false,
                         .separateSpecular = gl.lighting && gl.lightModel.colorControl == ColorControl::SeparateSpecular,
                         .alphaTest = false,
                         .fog = false,
                         .clip = false,
                         .units = false};
}

void StateKey::addTo(ShaderVariant& v) const {
    v.twoSided = v.twoSided || twoSide;
    v.textured = v.textured || textured;
    v.alphaTest = v.alphaTest || alphaTest;
    v.fog = v.fog || fog;
    v.clip = v.clip || clipPlanes > 0;
    const bool anyUnit = units != decltype(units){};
    v.units = v.units || anyUnit;
    v.textured = v.textured || anyUnit;  // the units' stage follows unit 0's (white where unit 0 is off)
    // A node block may turn separate specular on for its draws only (the scene's is in emptyVariant).
    v.separateSpecular = v.separateSpecular || (lighting.lightingEnabled && lighting.separateSpecular);
}

}  // namespace lampa
