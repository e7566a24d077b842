// The reference's sequence of GL calls for a lampa::Scene, as a template over the GL entry points (`Gl`):
// drawn through GlApi by gl_draw.cpp (drawScene, drawVertexPoints), written as C text by export_gl's
// CProgramWriter (`lampa export-gl`, docs/export-gl.md). One sequence, so the exported program makes exactly
// the reference's calls in the reference's order. Each block names the GL rule it follows; the values are
// the scene's own (GlState, GlMaterial), never re-derived here, so Mesa computes every derived constant itself.
// The marks (gl_marks.h) call no GL.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "scene/camera.h"
#include "scene/draw_rules.h"
#include "io/error.h"
#include "scene/scene.h"
#include "reference/gl_api.h"
#include "reference/gl_draw.h"
#include "reference/gl_marks.h"
#include "reference/gl_textures.h"

namespace lampa::reference::sequence {

// A lampa enum as the GL value GL's call takes: gl_enums' table (toGl), the one translation.
template <typename E>
GLenum glEnum(E value) {
    return GLenum(toGl(value));
}

template <class Gl>
void setEnabled(Gl& gl, GLenum cap, bool on) {
    on ? gl.Enable(cap) : gl.Disable(cap);
}

// State that holds for the whole frame: comparison settings and the vertex arrays.
template <class Gl>
void setFrameState(Gl& gl) {
    // Comparison runs: no dithering, no multisampling, depth test GL_LESS (GL's default function).
    gl.Disable(GL_DITHER);
    gl.Disable(GL_MULTISAMPLE);
    gl.Disable(GL_BLEND);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.EnableClientState(GL_NORMAL_ARRAY);  // the colour array: per primitive (bindVertexArrays)
}

// The lighting state: projection, lights, light model, switches. Set once for the scene's state, and again
// before a draw whose state differs (a LAMPA_fixed_function 1.1 node block), as a GL program changes its
// state between draws; GL keeps each value until it is set again. `stateIndex`: for the marks only (-1: the
// scene's state, else the Scene::nodeStates block).
template <class Gl>
void setLightingState(Gl& gl, const GlState& state, const ViewSetup& view, const glm::mat4& projection,
                      int stateIndex) {
    beginBlock(gl, Block::LightingState, stateIndex, std::string());
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadMatrixf(&projection[0][0]);

    // glLight(GL_POSITION / GL_SPOT_DIRECTION) transforms by the modelview current at call time. lampa's light
    // values are in world space, so that modelview is the view matrix: Mesa stores eye-space values.
    gl.MatrixMode(GL_MODELVIEW);
    gl.LoadMatrixf(&view.view[0][0]);
    for (int i = 0; i < kMaxLights; ++i) {
        const GlLight& l = state.lights[size_t(i)];
        const GLenum id = GLenum(GL_LIGHT0 + i);
        beginBlock(gl, Block::Light, i, std::string());
        gl.Lightfv(id, GL_AMBIENT, &l.ambient[0]);
        gl.Lightfv(id, GL_DIFFUSE, &l.diffuse[0]);
        gl.Lightfv(id, GL_SPECULAR, &l.specular[0]);
        gl.Lightfv(id, GL_POSITION, &l.position[0]);
        gl.Lightfv(id, GL_SPOT_DIRECTION, &l.spotDirection[0]);
        gl.Lightf(id, GL_SPOT_EXPONENT, l.spotExponent);
        gl.Lightf(id, GL_SPOT_CUTOFF, l.spotCutoff);
        gl.Lightf(id, GL_CONSTANT_ATTENUATION, l.constantAttenuation);
        gl.Lightf(id, GL_LINEAR_ATTENUATION, l.linearAttenuation);
        gl.Lightf(id, GL_QUADRATIC_ATTENUATION, l.quadraticAttenuation);
        setEnabled(gl, id, l.enabled);
        endBlock(gl);
    }

    gl.LightModelfv(GL_LIGHT_MODEL_AMBIENT, &state.lightModel.ambient[0]);
    gl.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, state.lightModel.localViewer ? GL_TRUE : GL_FALSE);
    gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GLint(glEnum(state.lightModel.colorControl)));
    setEnabled(gl, GL_LIGHTING, state.lighting);
    setEnabled(gl, GL_NORMALIZE, state.normalize);
    setEnabled(gl, GL_RESCALE_NORMAL, state.rescaleNormal);
    gl.ShadeModel(glEnum(state.shadeModel));
    // Provoking vertex: GL's default, the last vertex of a triangle (glProvokingVertex is left alone).
    endBlock(gl);
}

// Sets the draw's lighting state when it differs from the one GL holds (`current`, updated).
struct LightingState {
    GlState gl;
    glm::mat4 projection{1.0f};
};
template <class Gl>
void useLightingState(Gl& gl, std::optional<LightingState>& current, const GlState& state, const ViewSetup& view,
                      const glm::mat4& projection, int stateIndex) {
    if (current && current->gl == state && current->projection == projection) return;
    setLightingState(gl, state, view, projection, stateIndex);
    current = LightingState{state, projection};
}

template <class Gl>
void setMaterialFace(Gl& gl, GLenum face, const GlMaterialFace& m) {
    gl.Materialfv(face, GL_AMBIENT, &m.ambient[0]);
    gl.Materialfv(face, GL_DIFFUSE, &m.diffuse[0]);
    gl.Materialfv(face, GL_SPECULAR, &m.specular[0]);
    gl.Materialfv(face, GL_EMISSION, &m.emission[0]);
    gl.Materialf(face, GL_SHININESS, m.shininess);
}

// Scene::materials index of `m`, -1 for the default material (for the marks only).
inline int materialIndex(const Scene& scene, const Material* m) {
    for (size_t i = 0; i < scene.materials.size(); ++i)
        if (&scene.materials[i] == m) return int(i);
    return -1;
}

// Per-draw state, resolved by the rules both renderers share (scene/draw_rules.h).
// The per-fragment state the sequence last set (GL keeps it between draws). At the frame's start: what
// setFrameState set, lampa's scene rule.
struct FragmentCalls {
    DepthState depth = sceneDepth(false);
    BlendState blend = sceneBlend(false);
    ColorMask colorMask = kAllChannels;
    LineState line;    // GL's initial line and point state (gl_state.h)
    PointState point;
    ScissorState scissor;  // GL's initial: off
    PolygonOffsetState polygonOffset;
    StencilState stencil;
    DepthRange depthRange;
    LogicOpState logicOp;
    PolygonMode polygonMode = PolygonMode::Fill, backPolygonMode = PolygonMode::Fill;
    FogState fog;
    TexGenState texGen;
    ClipPlanes clipPlanes;
    size_t units = 0;  // texture units past 0 the last draw set up (setTextureUnits)
    // glViewport as last set, and the frame's whole target (the viewport at its start and of a draw without one).
    glm::ivec4 viewport{0}, frame{0};
};

// GL 2.1 section 3.10: GL_FOG and glFog, only where they change (a scene without 1.2 fog makes no call); the
// values are set only while fog is on (resolveDraw gives GL's defaults for a draw without it).
template <class Gl>
void setFog(Gl& gl, const FogState& f, FragmentCalls& last) {
    FogState& l = last.fog;
    if (f.enabled != l.enabled) setEnabled(gl, GL_FOG, f.enabled);
    l.enabled = f.enabled;
    if (!f.enabled) return;
    if (f.mode != l.mode) gl.Fogi(GL_FOG_MODE, GLint(glEnum(f.mode)));
    if (f.density != l.density) gl.Fogf(GL_FOG_DENSITY, f.density);
    if (f.start != l.start) gl.Fogf(GL_FOG_START, f.start);
    if (f.end != l.end) gl.Fogf(GL_FOG_END, f.end);
    if (f.color != l.color) gl.Fogfv(GL_FOG_COLOR, &f.color[0]);
    if (f.fromCoord != l.fromCoord) gl.Fogi(GL_FOG_COORD_SRC, f.fromCoord ? GL_FOG_COORD : GL_FRAGMENT_DEPTH);
    l = f;
}

// GL 2.1 section 4.1.5: GL_STENCIL_TEST, glStencilFunc, glStencilOp, glStencilMask (resolveDraw cut ref and
// masks to the 8-bit buffer), only where they change (a scene without 1.2 stencil state makes no call).
template <class Gl>
void setStencil(Gl& gl, const StencilState& s, FragmentCalls& last) {
    StencilState& l = last.stencil;
    if (s.test != l.test) setEnabled(gl, GL_STENCIL_TEST, s.test);
    if (s.func != l.func || s.ref != l.ref || s.valueMask != l.valueMask)
        gl.StencilFunc(glEnum(s.func), s.ref, s.valueMask);
    if (s.fail != l.fail || s.depthFail != l.depthFail || s.depthPass != l.depthPass)
        gl.StencilOp(glEnum(s.fail), glEnum(s.depthFail), glEnum(s.depthPass));
    if (s.writeMask != l.writeMask) gl.StencilMask(s.writeMask);
    l = s;
}


// GL_SCISSOR_TEST and glScissor (GL 2.1 section 4.1.2), only where they change (a scene without 1.2 scissor
// state makes exactly the calls it always made). GL's window box in both conventions: the vulkan one flips y
// twice, so the picture and the window's rows stay where GL's are.
template <class Gl>
void setScissor(Gl& gl, const ScissorState& s, FragmentCalls& last) {
    if (s.enabled != last.scissor.enabled) setEnabled(gl, GL_SCISSOR_TEST, s.enabled);
    if (s.enabled && s.box != last.scissor.box) gl.Scissor(s.box.x, s.box.y, s.box.z, s.box.w);
    last.scissor = s;
}

// GL 2.1 sections 3.3, 3.4: glLineWidth, GL_LINE_STIPPLE with glLineStipple, glPointSize, for the draws that
// rasterise them (resolveDraw clamped width and size as GL does), and only where they change, so a scene of
// triangles makes exactly the calls it always made.
template <class Gl>
void setLineAndPointState(Gl& gl, const ResolvedDraw& r, FragmentCalls& last) {
    if (r.drawsLines()) {
        const LineState& l = r.line;
        if (l.width != last.line.width) gl.LineWidth(l.width);
        if (l.stipple != last.line.stipple) setEnabled(gl, GL_LINE_STIPPLE, l.stipple);
        if (l.smooth != last.line.smooth) setEnabled(gl, GL_LINE_SMOOTH, l.smooth);  // section 3.4.2
        if (l.stipple && (l.stippleFactor != last.line.stippleFactor || l.stipplePattern != last.line.stipplePattern))
            gl.LineStipple(GLint(l.stippleFactor), GLushort(l.stipplePattern));
        last.line = {l.width, l.stipple, l.stipple ? l.stippleFactor : last.line.stippleFactor,
                     l.stipple ? l.stipplePattern : last.line.stipplePattern, l.smooth};
    }
    if (r.drawsPoints()) {
        if (r.point.size != last.point.size) gl.PointSize(r.point.size);
        // GL_POINT_SMOOTH (section 3.3.2) for point primitives only: polygons drawn as points stay aliased in
        // both renderers (LAMPA_fixed_function.md "point").
        const bool smooth = r.topology == Topology::Points && r.point.smooth;
        if (smooth != last.point.smooth) setEnabled(gl, GL_POINT_SMOOTH, smooth);
        last.point = {r.point.size, smooth};
    }
}

// A glClear between draws (LAMPA_fixed_function 1.2 node "clear"): glClear honours the masks (GL 2.1 section
// 4.2.3), so the clear's own colour and stencil masks are set first (every channel and bit unless it names
// fewer); the next draw sets its own again.
template <class Gl>
void clearBetweenDraws(Gl& gl, const ClearState& c, FragmentCalls& last) {
    setScissor(gl, c.scissor ? ScissorState{true, *c.scissor} : ScissorState{}, last);  // glClear honours it
    GLbitfield mask = 0;
    if (c.color) {
        const ColorMask& m = c.colorMask;
        if (last.colorMask != m) gl.ColorMask(m[0], m[1], m[2], m[3]);
        last.colorMask = m;
        gl.ClearColor(c.color->r, c.color->g, c.color->b, c.color->a);
        mask |= GL_COLOR_BUFFER_BIT;
    }
    if (c.depth) {
        gl.DepthMask(GL_TRUE);
        gl.ClearDepth(*c.depth);
        mask |= GL_DEPTH_BUFFER_BIT;
    }
    if (c.stencil) {
        if ((last.stencil.writeMask & 0xFFu) != c.stencilMask) gl.StencilMask(c.stencilMask);
        last.stencil.writeMask = c.stencilMask;
        gl.ClearStencil(*c.stencil);
        mask |= GL_STENCIL_BUFFER_BIT;
    }
    gl.Clear(mask);
    // The clear values back to the frame's (the next frame's first glClear uses them).
    if (c.depth && *c.depth != 1) gl.ClearDepth(1);
    if (c.stencil && *c.stencil != 0) gl.ClearStencil(0);
}

// GL's mode for a primitive's index list (scene/scene.h Topology).
inline GLenum glMode(Topology t) {
    switch (t) {
        case Topology::Lines: return GL_LINES;
        case Topology::LineStrip: return GL_LINE_STRIP;
        case Topology::Points: return GL_POINTS;
        default: return GL_TRIANGLES;
    }
}

// The draw's depth and blend state (scene/draw_rules.h resolveDraw: glTF BLEND's rule A3, or the draw's
// LAMPA_fixed_function 1.2 state). Every draw sets the blend switch, its factors and the depth mask (as A3
// always did); the depth test, its function, the blend equations and colour only where they change, so a scene
// without 1.2 state makes exactly the calls it always made.
template <class Gl>
void setFragmentState(Gl& gl, const ResolvedDraw& r, FragmentCalls& last) {
    const BlendState& b = r.blend;
    setEnabled(gl, GL_BLEND, b.enabled);
    if (b.srcRGB == b.srcAlpha && b.dstRGB == b.dstAlpha)
        gl.BlendFunc(glEnum(b.srcRGB), glEnum(b.dstRGB));
    else
        gl.BlendFuncSeparate(glEnum(b.srcRGB), glEnum(b.dstRGB), glEnum(b.srcAlpha), glEnum(b.dstAlpha));
    if (b.equationRGB != last.blend.equationRGB || b.equationAlpha != last.blend.equationAlpha)
        gl.BlendEquationSeparate(glEnum(b.equationRGB), glEnum(b.equationAlpha));
    if (b.color != last.blend.color) gl.BlendColor(b.color.r, b.color.g, b.color.b, b.color.a);
    gl.DepthMask(r.depth.mask ? GL_TRUE : GL_FALSE);
    if (r.depth.test != last.depth.test) setEnabled(gl, GL_DEPTH_TEST, r.depth.test);
    if (r.depth.func != last.depth.func) gl.DepthFunc(glEnum(r.depth.func));
    const ColorMask& m = r.colorMask;
    if (m != last.colorMask) gl.ColorMask(m[0], m[1], m[2], m[3]);
    setScissor(gl, r.scissor, last);
    // glViewport (1.2 node "viewport", GL 2.1 section 2.11.1): GL's window box in both conventions, as the
    // scissor's; only where it changes.
    const glm::ivec4 viewport = r.viewport.value_or(last.frame);
    if (viewport != last.viewport) gl.Viewport(viewport.x, viewport.y, viewport.z, viewport.w);
    last.viewport = viewport;
    setStencil(gl, r.stencil, last);
    if (r.depthRange != last.depthRange) gl.DepthRange(r.depthRange.near, r.depthRange.far);  // section 2.11.1
    last.depthRange = r.depthRange;
    // GL 2.1 section 4.1.10: GL_COLOR_LOGIC_OP and glLogicOp, only where they change.
    if (r.logicOp.enabled != last.logicOp.enabled) setEnabled(gl, GL_COLOR_LOGIC_OP, r.logicOp.enabled);
    if (r.logicOp.enabled && r.logicOp.op != last.logicOp.op) {
        gl.LogicOp(glEnum(r.logicOp.op));
        last.logicOp.op = r.logicOp.op;
    }
    last.logicOp.enabled = r.logicOp.enabled;
    setFog(gl, r.fog, last);
    // GL 2.1 section 3.5.4: both faces' polygon mode.
    if (r.polygonMode != last.polygonMode) gl.PolygonMode(GL_FRONT, glEnum(r.polygonMode));
    if (r.backPolygonMode != last.backPolygonMode) gl.PolygonMode(GL_BACK, glEnum(r.backPolygonMode));
    last.polygonMode = r.polygonMode;
    last.backPolygonMode = r.backPolygonMode;
    // GL 2.1 section 3.5.5: GL_POLYGON_OFFSET_FILL, _LINE and _POINT with glPolygonOffset, only where they change.
    const PolygonOffsetState& o = r.polygonOffset;
    if (o.fill != last.polygonOffset.fill) setEnabled(gl, GL_POLYGON_OFFSET_FILL, o.fill);
    if (o.line != last.polygonOffset.line) setEnabled(gl, GL_POLYGON_OFFSET_LINE, o.line);
    if (o.point != last.polygonOffset.point) setEnabled(gl, GL_POLYGON_OFFSET_POINT, o.point);
    if (o.any() && (o.factor != last.polygonOffset.factor || o.units != last.polygonOffset.units))
        gl.PolygonOffset(o.factor, o.units);
    if (o.any()) last.polygonOffset = o;
    else last.polygonOffset.fill = last.polygonOffset.line = last.polygonOffset.point = false;
    last.depth = r.depth;
    last.blend = r.blend;
    last.colorMask = r.colorMask;
}

// Leaves the modelview with exactly `flags` (mesa::kReplayableFlags) and no dirty bit, so that the
// glLoadIdentity after it keeps them (Mesa's _math_matrix_set_identity clears only the dirty bits) as the
// program's did (scene.h NodeState::modelview). First an analysis from scratch: a glLoadMatrixf (of another
// matrix first, so that neither load is skipped as equal to the current one) and a glClipPlane of the unused
// plane 5 to (0, 0, 0, 0), which analyses the dirty modelview (_mesa_ClipPlane) and changes nothing else (the
// plane stays (0, 0, 0, 0), disabled): flags 0 for the identity, GENERAL_3D for mesa::kGeneral3dMatrix. Then
// one call per further flag: each ORs in its own.
template <class Gl>
void modelviewFlags(Gl& gl, unsigned flags) {
    static const GLfloat kTwo[16] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1};
    static const GLfloat kIdentity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    static const GLfloat kScales[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 0, 0, 0, 1};
    static const GLdouble kZero[4] = {0, 0, 0, 0};
    gl.LoadMatrixf(kTwo);
    gl.LoadMatrixf((flags & mesa::MAT_FLAG_GENERAL_3D) ? mesa::kGeneral3dMatrix : kIdentity);
    gl.ClipPlane(GL_CLIP_PLANE5, kZero);
    if (flags & mesa::MAT_FLAG_ROTATION) gl.Rotatef(90, 0, 0, 1);
    if (flags & mesa::MAT_FLAG_TRANSLATION) gl.Translatef(1, 0, 0);
    if (flags & mesa::MAT_FLAG_UNIFORM_SCALE) gl.Scalef(2, 2, 2);
    if (flags & mesa::MAT_FLAG_GENERAL_SCALE) gl.Scalef(2, 3, 4);
    if (flags & mesa::MAT_FLAG_PERSPECTIVE) gl.Frustum(-1, 1, -1, 1, 1, 2);
    if (flags & mesa::MAT_FLAG_GENERAL) gl.MultMatrixf(kScales);
}

// The calls of a node's "modelview", in order, on the current matrix.
template <class Gl>
void matrixCalls(Gl& gl, const std::vector<mesa::MatrixCall>& calls) {
    for (const mesa::MatrixCall& c : calls) {
        const auto& a = c.args;
        switch (c.kind) {
            case mesa::MatrixCall::Kind::Translate: gl.Translatef(a[0], a[1], a[2]); break;
            case mesa::MatrixCall::Kind::Rotate: gl.Rotatef(a[0], a[1], a[2], a[3]); break;
            case mesa::MatrixCall::Kind::Scale: gl.Scalef(a[0], a[1], a[2]); break;
        }
    }
}

template <class Gl>
void setDrawState(Gl& gl, const Scene& scene, const ResolvedDraw& r, const DrawItem& draw, const ViewSetup& view,
                  bool reverseFrontFace, FragmentCalls& fragment) {
    if (r.cull == CullMode::None) {
        gl.Disable(GL_CULL_FACE);
    } else {
        gl.Enable(GL_CULL_FACE);
        gl.CullFace(glEnum(r.cull));
    }
    const bool ccw = (r.frontFace == FrontFace::CCW) != reverseFrontFace;
    gl.FrontFace(glEnum(ccw ? FrontFace::CCW : FrontFace::CW));
    gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, r.twoSide ? GL_TRUE : GL_FALSE);
    gl.ShadeModel(glEnum(r.shadeModel));  // the draw's (material 1.1, else scene)

    // glMaterial ignores the components colour material tracks while GL_COLOR_MATERIAL is on, so set the
    // material with it off; enabling it afterwards makes the tracked components follow the colour array.
    beginBlock(gl, Block::Material, materialIndex(scene, r.material), r.material->name);
    gl.Disable(GL_COLOR_MATERIAL);
    setMaterialFace(gl, GL_FRONT, r.material->gl.front);
    setMaterialFace(gl, GL_BACK, r.material->gl.back);
    if (r.material->gl.colorMaterialMode != ColorMaterialMode::None) {
        gl.ColorMaterial(glEnum(r.material->gl.colorMaterialFace), glEnum(r.material->gl.colorMaterialMode));
        gl.Enable(GL_COLOR_MATERIAL);
    }
    endBlock(gl);

    // U1: KHR_materials_unlit is glDisable(GL_LIGHTING) for the draw (useLightingState set the block's value;
    // this sets it again every draw, so GL never keeps an unlit draw's state for the next).
    setEnabled(gl, GL_LIGHTING, r.lighting);
    // The alpha test: glTF MASK's (A2, GL_GEQUAL alphaCutoff) or the draw's 1.2 alphaTest; GL clamps the
    // reference to [0, 1] itself.
    if (r.alphaTest.enabled) {
        gl.Enable(GL_ALPHA_TEST);
        gl.AlphaFunc(glEnum(r.alphaTest.func), r.alphaTest.ref);
    } else {
        gl.Disable(GL_ALPHA_TEST);
    }
    setFragmentState(gl, r, fragment);
    setLineAndPointState(gl, r, fragment);
    // T2: KHR_texture_transform is the GL_TEXTURE matrix of unit 0 (identity when absent or untextured).
    gl.MatrixMode(GL_TEXTURE);
    if (r.textureMatrix)
        gl.LoadMatrixf(&(*r.textureMatrix)[0][0]);
    else
        gl.LoadIdentity();

    // Modelview = view * world, multiplied by Mesa itself (its matmul4), as the Vulkan side replicates; or
    // the node block's "modelview" calls from the identity (their flags pick Mesa's inverse).
    gl.MatrixMode(GL_MODELVIEW);
    // GL 2.1 section 2.12.4: glTexGen of s, t, r and q (resolveDraw: textured draws only), every draw (a scene without
    // texgen makes no call but the switches' disable once). The eye plane is given as stored: glTexGenfv
    // multiplies it by the inverse of the current modelview, the identity here (exact: x 1 + 0s).
    if (r.texGen != fragment.texGen) {
        gl.LoadIdentity();
        for (size_t c = 0; c < 4; ++c) {
            const TexGenCoord& g = r.texGen.coord[c];
            const GLenum coord = GLenum(GL_S + c);  // GL_S, GL_T, GL_R, GL_Q
            setEnabled(gl, GLenum(GL_TEXTURE_GEN_S + c), g.enabled);
            if (!g.enabled) continue;
            gl.TexGeni(coord, GL_TEXTURE_GEN_MODE, GLint(glEnum(g.mode)));
            if (g.mode == TexGenMode::ObjectLinear) gl.TexGenfv(coord, GL_OBJECT_PLANE, &g.plane[0]);
            if (g.mode == TexGenMode::EyeLinear) gl.TexGenfv(coord, GL_EYE_PLANE, &g.plane[0]);
        }
        fragment.texGen = r.texGen;
    }
    // GL 2.1 section 2.12: the user clip planes as GL stored them (eye space), given under the identity modelview
    // (glClipPlane multiplies by its inverse: exact), as planes 0, 1, ... in order; at most 5 (modelviewFlags
    // below uses plane 5). Only where they change.
    if (r.clipPlanes != fragment.clipPlanes) {
        gl.LoadIdentity();
        const size_t was = fragment.clipPlanes.eyePlanes.size(), now = r.clipPlanes.eyePlanes.size();
        for (size_t i = 0; i < std::max(was, now); ++i) {
            const GLenum plane = GLenum(GL_CLIP_PLANE0 + i);
            if (i >= now) {
                gl.Disable(plane);
                continue;
            }
            const glm::vec4& q = r.clipPlanes.eyePlanes[i];
            const GLdouble eq[4] = {q.x, q.y, q.z, q.w};
            gl.ClipPlane(plane, eq);
            if (i >= was) gl.Enable(plane);
        }
        fragment.clipPlanes = r.clipPlanes;
    }
    const NodeState* block = draw.state >= 0 ? &scene.nodeStates.at(size_t(draw.state)) : nullptr;
    if (block && block->modelview && block->modelview->matrix) {
        gl.LoadMatrixf(block->modelview->matrix->data());  // a projective modelview: loaded, analysed at the draw
        return;
    }
    if (block && block->modelview) {
        modelviewFlags(gl, block->modelview->flags);
        gl.LoadIdentity();
        matrixCalls(gl, block->modelview->calls);
        return;
    }
    gl.LoadMatrixf(&view.view[0][0]);
    gl.MultMatrixf(&draw.world[0][0]);
}

// A primitive without COLOR_0 has one colour (the loader's: the material's baseColorFactor, else white), drawn
// as a GL program draws one: glColor with the colour array off. Mesa 22.3's fixed-function fragment program
// then reads the current colour itself rather than an interpolated one (ff_fragment_shader.cpp takes the
// current attribute for a colour no vertex array varies); lampa draws that colour flat (ResolvedDraw::oneColour).
template <class Gl>
void bindVertexArrays(Gl& gl, const Primitive& p) {
    constexpr GLsizei stride = sizeof(Vertex);
    const Vertex* v = p.vertices.data();
    gl.VertexPointer(3, GL_FLOAT, stride, &v->position);
    gl.NormalPointer(GL_FLOAT, stride, &v->normal);
    if (p.hasColors || p.vertices.empty()) {
        gl.EnableClientState(GL_COLOR_ARRAY);
        gl.ColorPointer(4, GL_FLOAT, stride, &v->color);  // COLOR_0
    } else {
        gl.DisableClientState(GL_COLOR_ARRAY);
        gl.Color4fv(&v->color[0]);
    }
    gl.TexCoordPointer(2, GL_FLOAT, stride, &v->uv);  // TEXCOORD_0 (offset 40); read only while texturing
}

// GL 1.4 section 3.10: a primitive's _LAMPA_FOG_COORD as the GL_FOG_COORD_ARRAY, on for its draw only (a scene
// without fog coordinates makes no call); a primitive without them under GL_FOG_COORD_SRC GL_FOG_COORD reads
// GL's current fog coordinate, set to 0 (the Vulkan side's Vertex::fogCoord).
template <class Gl>
void bindFogCoords(Gl& gl, const Primitive& p, const FogState& fog, bool on) {
    if (p.hasFogCoords && !p.vertices.empty()) {
        if (on) gl.FogCoordPointer(GL_FLOAT, GLsizei(sizeof(Vertex)), &p.vertices.data()->fogCoord);
        if (on) gl.EnableClientState(GL_FOG_COORD_ARRAY);
        else gl.DisableClientState(GL_FOG_COORD_ARRAY);
    } else if (on && fog.enabled && fog.fromCoord) {
        gl.FogCoordf(0.0f);
    }
}

// GL 1.3 multitexture: texture units 1 .. of the draw (resolveDraw), each with glActiveTexture: its texture and
// environment (GlTextureSet::use), glTexGen (planes given under the identity modelview, as unit 0's), its GL_TEXTURE
// matrix, and its TEXCOORD set as that unit's coordinate array (glClientActiveTexture), or GL's initial current
// coordinate (0, 0, 0, 1) where the primitive has none. Units the previous draw used and this one does not are
// turned off. A scene without such units makes no call.
template <class Gl, class Textures>
void setTextureUnits(Gl& gl, const Textures& textures, const Primitive& p, const ResolvedDraw& r, FragmentCalls& last) {
    const size_t n = std::max(r.units.size(), last.units);
    if (n == 0) return;
    for (size_t i = 0; i < n; ++i) {
        const GLenum unit = GLenum(GL_TEXTURE1 + i);
        gl.ActiveTexture(unit);
        gl.ClientActiveTexture(unit);
        const TextureUnit u = i < r.units.size() ? r.units[i] : TextureUnit{};
        textures.use(u.texture, u.env);
        gl.PushMatrix();
        gl.LoadIdentity();
        for (size_t c = 0; c < 4; ++c) {
            const TexGenCoord& g = u.texGen.coord[c];
            const GLenum coord = GLenum(GL_S + c);
            setEnabled(gl, GLenum(GL_TEXTURE_GEN_S + c), u.texture >= 0 && g.enabled);
            if (u.texture < 0 || !g.enabled) continue;
            gl.TexGeni(coord, GL_TEXTURE_GEN_MODE, GLint(glEnum(g.mode)));
            if (g.mode == TexGenMode::ObjectLinear) gl.TexGenfv(coord, GL_OBJECT_PLANE, &g.plane[0]);
            if (g.mode == TexGenMode::EyeLinear) gl.TexGenfv(coord, GL_EYE_PLANE, &g.plane[0]);
        }
        gl.PopMatrix();
        gl.MatrixMode(GL_TEXTURE);
        if (u.matrix) gl.LoadMatrixf(&(*u.matrix)[0][0]);
        else gl.LoadIdentity();
        gl.MatrixMode(GL_MODELVIEW);
        const size_t set = size_t(u.texCoord);
        if (u.texture >= 0 && set < p.texCoordSets.size() && !p.texCoordSets[set].empty()) {
            gl.TexCoordPointer(2, GL_FLOAT, 0, p.texCoordSets[set].data());
        } else {
            gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
            gl.MultiTexCoord4f(unit, 0, 0, 0, 1);
        }
    }
    gl.ActiveTexture(GL_TEXTURE0);
    gl.ClientActiveTexture(GL_TEXTURE0);
    last.units = r.units.size();
}

inline const Primitive& primitiveOf(const Scene& scene, const DrawItem& draw) {
    if (draw.primitive < 0 || size_t(draw.primitive) >= scene.primitives.size())
        throw InputError(scene.sourcePath + ": draw of node \"" + draw.nodeName + "\" names primitive " +
                         std::to_string(draw.primitive) + " of " + std::to_string(scene.primitives.size()));
    return scene.primitives[size_t(draw.primitive)];
}

// drawScene (gl_draw.h): clears the bound target and draws every DrawItem of `scene` seen through `view`.
template <class Gl>
void drawSceneCalls(Gl& gl, const Scene& scene, const ViewSetup& view, const GlDrawSettings& settings) {
    const bool vulkan = settings.convention == ClipConvention::Vulkan;
    beginBlock(gl, Block::Frame, -1, std::string());
    gl.Viewport(0, 0, settings.width, settings.height);
    // ARB_clip_control: an upper-left origin flips window y, and Mesa's state tracker then flips its edge
    // tie rule (st_atom_rasterizer.c); with the projection's y negated the picture lands where GL's would.
    const bool upperLeft = vulkan != settings.framebufferObject;
    gl.ClipControl(upperLeft ? GL_UPPER_LEFT : GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    gl.ClearColor(settings.background.r, settings.background.g, settings.background.b, settings.background.a);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | (usesStencil(scene) ? GL_STENCIL_BUFFER_BIT : 0));
    setFrameState(gl);
    endBlock(gl);
    std::optional<LightingState> current;
    const glm::mat4 sceneProjection = conventionProjection(view.projection, settings.convention);
    useLightingState(gl, current, scene.gl, view, sceneProjection, -1);
    checkGl(gl, "setting the frame's lighting state");
    const GlTextureSet<Gl> textures(gl, scene.textures);
    FragmentCalls fragment;
    fragment.viewport = fragment.frame = glm::ivec4(0, 0, settings.width, settings.height);
    // Draws in the frame's order (scene/draw_rules.h drawOrder: the depth-first node order, depth ties
    // depend on it; glTF BLEND draws last, back to front), as the Vulkan plan.
    for (const size_t d : drawOrder(scene, view.view)) {
        const DrawItem& draw = scene.draws[d];
        const Primitive& p = primitiveOf(scene, draw);
        const GlState state = drawGlState(scene, draw);  // the node block's state (scene/draw_rules.h)
        const glm::mat4* own = drawProjection(scene, draw);
        useLightingState(gl, current, state, view, own ? conventionProjection(*own, settings.convention) : sceneProjection,
                         draw.state);
        const ResolvedDraw r = resolveDraw(scene, draw, state);
        beginBlock(gl, Block::Draw, int(d), draw.nodeName);
        for (const TextureCopy& c : draw.copies) textures.copy(c, settings.width, settings.height);
        if (draw.clear) clearBetweenDraws(gl, *draw.clear, fragment);
        setDrawState(gl, scene, r, draw, view, vulkan, fragment);
        textures.use(r.texture, r.texEnv);  // GL_TEXTURE_2D only for textured draws
        bindVertexArrays(gl, p);
        setTextureUnits(gl, textures, p, r, fragment);
        bindFogCoords(gl, p, r.fog, true);
        // LAMPA_fixed_function 1.2 node "primitiveMode": the quads or polygon the triangles split, drawn as
        // such, so that GL itself leaves out the split's inner edges in GL_LINE and GL_POINT mode.
        if (draw.primitiveMode == PrimitiveMode::Quads || draw.primitiveMode == PrimitiveMode::Polygon)
            gl.DrawElements(draw.primitiveMode == PrimitiveMode::Quads ? GL_QUADS : GL_POLYGON,
                            GLsizei(draw.glIndices.size()), GL_UNSIGNED_INT, draw.glIndices.data());
        else
            gl.DrawElements(glMode(p.topology), GLsizei(p.indices.size()), GL_UNSIGNED_INT, p.indices.data());
        bindFogCoords(gl, p, r.fog, false);
        endBlock(gl);
    }
    beginBlock(gl, Block::Finish, -1, std::string());
    setTextureUnits(gl, textures, Primitive{}, ResolvedDraw{}, fragment);
    textures.use(-1);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_ALPHA_TEST);
    gl.DepthMask(GL_TRUE);
    if (!fragment.depth.test) gl.Enable(GL_DEPTH_TEST);  // the frame's start again (a further frame begins there)
    if (fragment.depth.func != CompareFunc::Less) gl.DepthFunc(GL_LESS);
    if (fragment.colorMask != kAllChannels) gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    if (fragment.line.width != 1) gl.LineWidth(1);
    if (fragment.line.stipple) gl.Disable(GL_LINE_STIPPLE);
    if (fragment.point.size != 1) gl.PointSize(1);
    // The 1.2 state back to GL's defaults where a draw changed it (the context draws further frames).
    if (fragment.line.smooth) gl.Disable(GL_LINE_SMOOTH);
    if (fragment.point.smooth) gl.Disable(GL_POINT_SMOOTH);
    setScissor(gl, ScissorState{}, fragment);
    if (fragment.viewport != fragment.frame) gl.Viewport(0, 0, fragment.frame.z, fragment.frame.w);
    setStencil(gl, StencilState{}, fragment);
    if (fragment.polygonOffset.fill) gl.Disable(GL_POLYGON_OFFSET_FILL);
    if (fragment.polygonOffset.line) gl.Disable(GL_POLYGON_OFFSET_LINE);
    if (fragment.polygonOffset.point) gl.Disable(GL_POLYGON_OFFSET_POINT);
    if (fragment.polygonOffset.factor != 0 || fragment.polygonOffset.units != 0) gl.PolygonOffset(0, 0);
    if (fragment.depthRange != DepthRange{}) gl.DepthRange(0, 1);
    if (fragment.logicOp.enabled) gl.Disable(GL_COLOR_LOGIC_OP);
    if (fragment.logicOp.op != LogicOp::Copy) gl.LogicOp(GL_COPY);
    if (fragment.polygonMode != PolygonMode::Fill || fragment.backPolygonMode != PolygonMode::Fill)
        gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    if (fragment.fog.enabled) gl.Disable(GL_FOG);
    for (size_t i = 0; i < fragment.clipPlanes.eyePlanes.size(); ++i) gl.Disable(GLenum(GL_CLIP_PLANE0 + i));
    for (size_t c = 0; c < 4; ++c)
        if (fragment.texGen.coord[c].enabled) gl.Disable(GLenum(GL_TEXTURE_GEN_S + c));
    if (fragment.fog.mode != FogMode::Exp) gl.Fogi(GL_FOG_MODE, GL_EXP);
    if (fragment.fog.fromCoord) gl.Fogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    if (fragment.fog.density != 1) gl.Fogf(GL_FOG_DENSITY, 1);
    if (fragment.fog.start != 0) gl.Fogf(GL_FOG_START, 0);
    if (fragment.fog.end != 1) gl.Fogf(GL_FOG_END, 1);
    if (fragment.fog.color != glm::vec4(0)) {
        const GLfloat black[4] = {0, 0, 0, 0};
        gl.Fogfv(GL_FOG_COLOR, black);
    }
    gl.Finish();
    checkGl(gl, "drawing the scene");
    endBlock(gl);
}

}  // namespace lampa::reference::sequence
