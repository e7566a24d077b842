#version 450
// GL fixed-function fragment stage without textures: the interpolated colour of the face GL picks by
// window-space winding (gl_FrontFacing), plus the secondary colour (GL_SEPARATE_SPECULAR_COLOR) added
// after interpolation and then clamped to [0,1] (GL 2.1 section 3.9, colour sum; for RGBA8 targets the
// store clamps the same way, for float targets this clamp is what OSMesa's GL_FLOAT buffer shows).
#ifdef LAMPA_FLAT
#define SHADE flat
#else
#define SHADE
#endif
layout(location = 0) SHADE in vec4 frontPrimary;
layout(location = 1) SHADE in vec4 frontSecondary;
layout(location = 2) SHADE in vec4 backPrimary;
layout(location = 3) SHADE in vec4 backSecondary;

layout(push_constant) uniform FragmentPush { int separateSpecular; } pc;

layout(location = 0) out vec4 outColor;

void main() {
    vec4 p = gl_FrontFacing ? frontPrimary : backPrimary;
    if (pc.separateSpecular != 0) {
        vec4 s = gl_FrontFacing ? frontSecondary : backSecondary;
        p = vec4(clamp(p.rgb + s.rgb, 0.0, 1.0), p.a);
    }
    outColor = p;
}
