#include "scene/lighting_breakdown.h"

#include <algorithm>
#include <cmath>

namespace lampa {
namespace {

bool has(int bits, int bit) { return (bits & bit) != 0; }

// shaders/lighting.glsl `dp3`: Mesa's DP3, last channel first.
float dp3(glm::vec3 a, glm::vec3 b) {
    float r = a.z * b.z + a.y * b.y;
    r = r + a.x * b.x;
    return r;
}
// `normalize3`: DP3, RSQ, MUL (llvmpipe's RSQ is 1/sqrt).
glm::vec3 normalize3(glm::vec3 v) { return v * (1.0f / std::sqrt(dp3(v, v))); }

glm::vec4 transform4(const glm::mat4& m, glm::vec4 v) {
    glm::vec4 r = m[0] * v.x;
    r = m[1] * v.y + r;
    r = m[2] * v.z + r;
    r = m[3] * v.w + r;
    return r;
}

// ARB_vertex_program's LIT clamps its exponent to [-128, 128] (Mesa's ffvertex_prog emits LIT for the
// specular term); the one place that clamp is written.
float litExponent(float e) { return std::max(std::min(e, 128.0f), -128.0f); }

// GL's LIT (`lit` in lighting.glsl): (max(N.L,0), N.L > 0 ? max(N.H,0)^s : 0), s clamped by litExponent.
glm::vec2 lit(float nDotL, float nDotH, float shininess) {
    const float s = litExponent(shininess);
    const float spec = std::pow(std::max(nDotH, 0.0f), s);
    return {std::max(nDotL, 0.0f), (0.0f >= nDotL) ? 0.0f : spec};
}
// Mesa's degenerate LIT for material_shininess_is_zero without attenuation (`degenerateLit`).
glm::vec2 degenerateLit(float nDotL) { return {std::max(0.0f, nDotL), (0.0f < nDotL) ? 1.0f : 0.0f}; }

// pow(b, e) is exact everywhere (IEEE and llvmpipe alike) for b in {0, 1} or e in {0, 1}.
bool inexactPow(float base, float exponent) {
    return !(base == 0.0f || base == 1.0f || exponent == 0.0f || exponent == 1.0f);
}

glm::vec4 clamp01(glm::vec4 v) { return glm::clamp(v, glm::vec4(0.0f), glm::vec4(1.0f)); }

}  // namespace

glm::vec4 clipPosition(const gpu::GpuDraw& d, const Vertex& v) {
    return transform4(d.mvp, glm::vec4(v.position, 1.0f));
}

VertexLighting lightVertex(const gpu::GpuDraw& d, const Vertex& vx, int face) {
    VertexLighting out;
    out.face = face;
    out.vertexColor = vx.color;
    const int f = d.flags.x;
    out.lighting = has(f, LAMPA_LIGHTING);
    if (!out.lighting) {
        // `main`, lighting off (GL 2.1 2.14.6): the vertex colour, clamped; no secondary colour.
        out.primarySum = vx.color;
        out.primary = clamp01(vx.color);
        out.secondarySum = out.secondary = glm::vec4(0, 0, 0, 1);
        return out;
    }
    // `main`: the normal (get_transformed_normal) and the eye position.
    const glm::vec4 pos(vx.position, 1.0f);
    glm::vec3 n;
    glm::vec3 eyePos(0.0f), eyeHat(0.0f);
    out.eyeSpace = has(f, LAMPA_EYE_SPACE);
    if (out.eyeSpace) {
        n = glm::vec3(dp3(vx.normal, glm::vec3(d.normalRows[0])), dp3(vx.normal, glm::vec3(d.normalRows[1])),
                      dp3(vx.normal, glm::vec3(d.normalRows[2])));
        if (has(f, LAMPA_NORMALIZE))
            n = normalize3(n);
        else if (has(f, LAMPA_RESCALE))
            n = n * d.params.z;
        eyePos = glm::vec3(transform4(d.modelview, pos));
        if (has(f, LAMPA_LOCAL_VIEWER)) eyeHat = normalize3(eyePos);
    } else {
        n = has(f, LAMPA_NORMALIZE) ? normalize3(vx.normal) : vx.normal;
    }
    out.normal = n;
    out.eyePosition = eyePos;

    // `lightFace`: materials after glColorMaterial (`materialColour`).
    const float side = face == 0 ? 1.0f : -1.0f;
    const int cm = (d.flags.y >> (4 * face)) & 15;
    out.colorMaterialMask = cm;
    auto material = [&](const glm::vec4& value, int bit) { return has(cm, bit) ? vx.color : value; };
    const glm::vec4 ambientMat = material(d.materialAmbient[face], LAMPA_CM_AMBIENT);
    const glm::vec4 diffuseMat = material(d.materialDiffuse[face], LAMPA_CM_DIFFUSE);
    const glm::vec4 specularMat = material(d.materialSpecular[face], LAMPA_CM_SPECULAR);
    const glm::vec4 emissionMat = material(d.materialEmission[face], LAMPA_CM_EMISSION);
    out.ambientMaterial = ambientMat;
    out.diffuseMaterial = diffuseMat;
    out.specularMaterial = specularMat;
    out.emissionMaterial = emissionMat;
    const float shininess = face == 0 ? d.params.x : d.params.y;
    const bool separate = has(f, LAMPA_SEPARATE_SPECULAR);
    const bool shin0 = has(f, LAMPA_SHININESS_ZERO);

    // Scene colour (STATE_LIGHTMODEL_SCENECOLOR): light-model ambient x material ambient + emission.
    out.sceneAmbient = glm::vec3(d.lightModelAmbient) * glm::vec3(ambientMat);
    out.emission = glm::vec3(emissionMat);
    glm::vec3 c0 = out.sceneAmbient + out.emission;
    glm::vec3 c1(0.0f);

    for (int i = 0; i < d.flags.z && i < LAMPA_MAX_LIGHTS; ++i) {
        const gpu::GpuLight& l = d.lights[i];
        const int lf = l.flags.x;
        if (!has(lf, LAMPA_LIGHT_ENABLED)) continue;
        LightTerm t;
        t.light = i;
        t.positional = has(lf, LAMPA_LIGHT_POSITIONAL);
        t.spot = has(lf, LAMPA_LIGHT_SPOT);
        t.shininess = shininess;
        t.specularSeparate = separate;
        glm::vec3 vp, halfVec(0.0f);
        float att = 1.0f;
        bool attenuated = false;
        if (!t.positional) {
            vp = glm::vec3(l.position);  // STATE_LIGHT_POSITION_NORMALIZED
            if (!shin0) halfVec = has(f, LAMPA_LOCAL_VIEWER) ? normalize3(vp - eyeHat) : glm::vec3(l.halfVector);
        } else {
            const glm::vec3 v = glm::vec3(l.position) - eyePos;
            const float d2 = dp3(v, v);
            const float rsq = 1.0f / std::sqrt(d2);
            vp = v * rsq;
            t.distance = std::sqrt(d2);
            if (has(lf, LAMPA_LIGHT_ATTENUATED)) {
                // calculate_light_attenuation: 1 / (k0 + k1*d + k2*d^2), k0 scaled by rsq*d as the program does.
                const float dist = std::sqrt(d2);
                float da = l.attenuation.z * d2 + l.attenuation.y * dist;
                da = da + l.attenuation.x * (rsq * dist);
                att = 1.0f / da;
                attenuated = true;
                t.distanceAttenuated = true;
                t.distanceFactor = att;
            }
            if (!shin0) {
                const glm::vec3 h = has(f, LAMPA_LOCAL_VIEWER) ? vp - eyeHat : glm::vec3(vp.x, vp.y, vp.z + 1.0f);
                halfVec = normalize3(h);
            }
        }
        t.toLight = vp;
        if (t.spot) {
            // Spot factor: (cosCutoff < -VP.dir) ? |-VP.dir|^exponent : 0 (GL 2.1 2.14.1).
            float sc = -(vp.z * l.spotDirection.z) + -(vp.y * l.spotDirection.y);
            sc = sc + -(vp.x * l.spotDirection.x);
            const float inside = (l.spotDirection.w < sc) ? 1.0f : 0.0f;
            const float spot = inside * std::pow(std::fabs(sc), l.attenuation.w);
            t.inexactPow = inside != 0.0f && inexactPow(std::fabs(sc), l.attenuation.w);
            t.spotCos = sc;
            t.spotCosCutoff = l.spotDirection.w;
            t.spotFactor = spot;
            att = attenuated ? att * spot : spot;
            attenuated = true;
        }
        t.attenuation = att;

        const float nDotL = side * dp3(n, vp);
        glm::vec2 factors;
        if (shin0) {
            // Mesa: every dot is N.L; LIT only for attenuated lights, else the degenerate form.
            factors = attenuated ? lit(nDotL, nDotL, nDotL) : degenerateLit(nDotL);
            if (attenuated && nDotL > 0.0f && inexactPow(nDotL, litExponent(nDotL)))
                t.inexactPow = true;
            t.nDotH = nDotL;
        } else {
            t.nDotH = side * dp3(n, halfVec);
            factors = lit(nDotL, t.nDotH, shininess);
            if (nDotL > 0.0f && inexactPow(std::max(t.nDotH, 0.0f), litExponent(shininess)))
                t.inexactPow = true;
        }
        t.nDotL = nDotL;
        t.diffuseFactor = factors.x;
        t.specularFactor = factors.y;

        const glm::vec3 ambientProduct = glm::vec3(l.ambient) * glm::vec3(ambientMat);
        const glm::vec3 diffuseProduct = glm::vec3(l.diffuse) * glm::vec3(diffuseMat);
        const glm::vec3 specularProduct = glm::vec3(l.specular) * glm::vec3(specularMat);
        if (attenuated) {
            const glm::vec2 fa = factors * att;
            t.ambient = att * ambientProduct;
            c0 = t.ambient + c0;
            factors = fa;
        } else {
            t.ambient = ambientProduct;
            c0 = ambientProduct + c0;
        }
        t.diffuse = factors.x * diffuseProduct;
        c0 = t.diffuse + c0;
        t.specular = factors.y * specularProduct;
        if (separate)
            c1 = t.specular + c1;
        else
            c0 = t.specular + c0;
        out.lights.push_back(t);
    }
    out.primarySum = glm::vec4(c0, diffuseMat.w);
    out.secondarySum = glm::vec4(c1, 1.0f);
    out.primary = clamp01(out.primarySum);
    out.secondary = clamp01(out.secondarySum);
    return out;
}

}  // namespace lampa
