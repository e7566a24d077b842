#version 450
// GL fixed-function fragment stage with one GL_MODULATE texture unit: the interpolated colour of the face GL picks by
// window-space winding (gl_FrontFacing), plus the secondary colour (GL_SEPARATE_SPECULAR_COLOR) added
// after interpolation, then clamped to [0,1]. RGBA8 targets clamp on store the same way; for float
// targets the clamp is what OSMesa's GL_FLOAT buffer shows (measured, docs/exactness.md).
#ifdef LAMPA_FLAT
#define SHADE flat
#else
#define SHADE
#endif
layout(location = 0) SHADE in vec4 frontPrimary;
layout(location = 1) SHADE in vec4 frontSecondary;
layout(location = 2) SHADE in vec4 backPrimary;
layout(location = 3) SHADE in vec4 backSecondary;

layout(location = 4) in vec4 texCoord;
// GL_MODULATE texture (untextured draws bind a 1x1 white texture: x * 1.0 is exact).
layout(set = 1, binding = 0) uniform sampler2D baseColorTexture;

// Per-scene specialisation (engine/vk/pipeline.h, PipelineKey): a one-sided scene reads only the front
// colours, an untextured one samples nothing (p * 1.0 is exact, so skipping it changes no bit), and the
// secondary colour is read only under GL_SEPARATE_SPECULAR_COLOR. Fewer varyings and no texture fetch
// make lavapipe's fragment stage cheaper; the arithmetic that remains is the same.
layout(constant_id = 0) const bool TWO_SIDED = true;
layout(constant_id = 1) const bool TEXTURED = true;
layout(constant_id = 2) const bool SEPARATE_SPECULAR = true;

layout(location = 0) out vec4 outColor;

void main() {
    vec4 p = TWO_SIDED && !gl_FrontFacing ? backPrimary : frontPrimary;
    // GL_MODULATE (GL 2.1 section 3.8.13, table 3.22): Cf = Cprimary * Ct, before the colour sum. The
    // lookup is projective (s/q, t/q) as Mesa's fixed-function fragment program does it (q interpolates 1).
    if (TEXTURED) p = p * textureProj(baseColorTexture, texCoord);
    if (SEPARATE_SPECULAR) {
        vec4 s = TWO_SIDED && !gl_FrontFacing ? backSecondary : frontSecondary;
        p = vec4(p.rgb + s.rgb, p.a);
    }
    // The fragment colour is clamped to [0,1] (GL 2.1 section 3.9; Mesa clamps fixed-function fragment
    // colours for OSMesa's float buffer too): interpolated clamped vertex colours can still come out a few
    // ULP below 0 at triangle edges, and the separate-specular sum can exceed 1.
    outColor = clamp(p, 0.0, 1.0);
}
