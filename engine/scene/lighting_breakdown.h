// The per-vertex lighting sum term by term, computed on the CPU from the very constants the GPU reads
// (gpu::GpuDraw, filled by scene/fixed_function_constants.cpp) with the operations of
// shaders/fixed_function.vert (`lightFace`, `main`) in the same order, which is the order of the vertex
// program Mesa 22.3 generates (ffvertex_prog.c `build_lighting`, `calculate_light_attenuation`,
// `get_transformed_normal`). Used by `lampa explain` and the viewer's explain panel (tools/explain).
//
// What it cannot promise: bit-identity with lavapipe for the transcendental steps (inversesqrt, pow and
// the division of the attenuation are llvmpipe's own code), so tools/explain takes the GPU's per-vertex
// colours as the values interpolated and reports the CPU's beside them (docs/explain.md).
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"
#include "gpu_state.h"  // shaders/shared: the GPU struct

namespace lampa {

// One enabled light's contribution to one vertex (GL 2.1 section 2.14.1, the sum over lights).
struct LightTerm {
    int light = 0;              // GL_LIGHTi
    bool positional = false;    // w != 0 (LAMPA_LIGHT_POSITIONAL)
    bool spot = false;          // cutoff != 180 (LAMPA_LIGHT_SPOT)
    bool distanceAttenuated = false;  // positional with attenuation != (1,0,0) (LAMPA_LIGHT_ATTENUATED)
    glm::vec3 toLight{0};       // VP: unit vector from the vertex to the light (eye or object space)
    float distance = 0;         // |VP| before normalising (positional lights)
    float distanceFactor = 1;   // 1 / (k0 + k1 d + k2 d^2), 1 when not attenuated
    float spotCos = 0;          // -VP . spot direction (spot lights)
    float spotCosCutoff = 0;    // cos(cutoff) (_CosCutoff)
    float spotFactor = 1;       // (spotCos > cosCutoff) ? spotCos^exponent : 0; 1 for no spot
    float attenuation = 1;      // what multiplies all three terms: distanceFactor * spotFactor
    float nDotL = 0;            // N.L, negated for the back face
    float nDotH = 0;            // N.H, negated for the back face (N.L again under Mesa's shininess-0 rule)
    float shininess = 0;
    float diffuseFactor = 0;    // LIT: max(N.L, 0)
    float specularFactor = 0;   // LIT: N.L > 0 ? max(N.H, 0)^shininess : 0 (before attenuation)
    // The light's terms as they are added (attenuation applied): light colour x material colour x factor.
    glm::vec3 ambient{0}, diffuse{0}, specular{0};
    bool specularSeparate = false;  // GL_SEPARATE_SPECULAR_COLOR: specular goes to the secondary colour
    // A pow whose result is not exact on every implementation (base not 0 or 1, exponent not 0 or 1) was
    // taken for the specular or spot factor: llvmpipe's pow is its own exp2/log2 approximation, so the CPU's
    // term may differ from the GPU's in the last bits (measured up to ~3e-6, docs/explain.md).
    bool inexactPow = false;
};

// One vertex lit for one face, as the shader lights it.
struct VertexLighting {
    bool lighting = true;       // GL_LIGHTING; off: primary = the vertex colour, clamped (GL 2.1 2.14.6)
    int face = 0;               // 0 front, 1 back (two-sided lighting: N negated, back material)
    glm::vec4 vertexColor{1};   // COLOR_0 / glColor
    glm::vec3 normal{0};        // the normal lit with (eye or object space, after GL_NORMALIZE/RESCALE), front sign
    glm::vec3 eyePosition{0};   // eye-space position (zero in Mesa's object-space path)
    bool eyeSpace = true;
    // The material colours after glColorMaterial (the vertex colour replaces the tracked ones).
    glm::vec4 ambientMaterial{0}, diffuseMaterial{0}, specularMaterial{0}, emissionMaterial{0};
    int colorMaterialMask = 0;  // LAMPA_CM_* bits of this face
    glm::vec3 emission{0};      // e_m
    glm::vec3 sceneAmbient{0};  // a_s x a_m (GL_LIGHT_MODEL_AMBIENT x material ambient)
    std::vector<LightTerm> lights;  // enabled lights, GL_LIGHT0 first (Mesa's order of adds)
    glm::vec4 primarySum{0};    // before the clamp (alpha: the diffuse alpha)
    glm::vec4 secondarySum{0};  // before the clamp (GL_SEPARATE_SPECULAR_COLOR; else 0)
    glm::vec4 primary{0};       // clamped to [0,1]: what is interpolated
    glm::vec4 secondary{0, 0, 0, 1};
};

// Lights `vertex` for `face` with the draw's constants `d`, as shaders/fixed_function.vert does.
VertexLighting lightVertex(const gpu::GpuDraw& d, const Vertex& vertex, int face);

// The clip-space position the shader computes (transform4 of the MVP: Mesa's MUL/MAD chain).
glm::vec4 clipPosition(const gpu::GpuDraw& d, const Vertex& vertex);

}  // namespace lampa
