// GL fixed-function state for a lampa::Scene. Each block names the GL rule it follows; the values are the
// scene's own (GlState, GlMaterial), never re-derived here, so Mesa computes every derived constant itself.
#include "reference/gl_draw.h"

#include <cstddef>
#include <optional>

#include "core/draw_rules.h"
#include "core/error.h"
#include "reference/gl_textures.h"

namespace lampa::reference {
namespace {

GLenum glFace(Face face) {
    switch (face) {
        case Face::Front: return GL_FRONT;
        case Face::Back: return GL_BACK;
        case Face::FrontAndBack: return GL_FRONT_AND_BACK;
    }
    return GL_FRONT_AND_BACK;
}

GLenum glColorMaterialMode(ColorMaterialMode mode) {
    switch (mode) {
        case ColorMaterialMode::Emission: return GL_EMISSION;
        case ColorMaterialMode::Ambient: return GL_AMBIENT;
        case ColorMaterialMode::Diffuse: return GL_DIFFUSE;
        case ColorMaterialMode::Specular: return GL_SPECULAR;
        case ColorMaterialMode::AmbientAndDiffuse:
        case ColorMaterialMode::None: break;
    }
    return GL_AMBIENT_AND_DIFFUSE;
}

void setEnabled(const GlApi& gl, GLenum cap, bool on) { on ? gl.Enable(cap) : gl.Disable(cap); }

// State that holds for the whole frame: comparison settings and the vertex arrays.
void setFrameState(const GlApi& gl) {
    // Comparison runs: no dithering, no multisampling, depth test GL_LESS (GL's default function).
    gl.Disable(GL_DITHER);
    gl.Disable(GL_MULTISAMPLE);
    gl.Disable(GL_BLEND);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.EnableClientState(GL_NORMAL_ARRAY);
    gl.EnableClientState(GL_COLOR_ARRAY);
}

// The lighting state: projection, lights, light model, switches. Set once for the scene's state, and again
// before a draw whose state differs (a LAMPA_fixed_function 1.1 node block), as a GL program changes its
// state between draws; GL keeps each value until it is set again.
void setLightingState(const GlApi& gl, const GlState& state, const ViewSetup& view, const glm::mat4& projection) {
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadMatrixf(&projection[0][0]);

    // glLight(GL_POSITION / GL_SPOT_DIRECTION) transforms by the modelview current at call time. lampa's light
    // values are in world space, so that modelview is the view matrix: Mesa stores eye-space values.
    gl.MatrixMode(GL_MODELVIEW);
    gl.LoadMatrixf(&view.view[0][0]);
    for (int i = 0; i < kMaxLights; ++i) {
        const GlLight& l = state.lights[size_t(i)];
        const GLenum id = GLenum(GL_LIGHT0 + i);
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
    }

    gl.LightModelfv(GL_LIGHT_MODEL_AMBIENT, &state.lightModel.ambient[0]);
    gl.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, state.lightModel.localViewer ? GL_TRUE : GL_FALSE);
    gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, state.lightModel.colorControl == ColorControl::SeparateSpecular
                                                     ? GL_SEPARATE_SPECULAR_COLOR
                                                     : GL_SINGLE_COLOR);
    setEnabled(gl, GL_LIGHTING, state.lighting);
    setEnabled(gl, GL_NORMALIZE, state.normalize);
    setEnabled(gl, GL_RESCALE_NORMAL, state.rescaleNormal);
    gl.ShadeModel(state.shadeModel == ShadeModel::Flat ? GL_FLAT : GL_SMOOTH);
    // Provoking vertex: GL's default, the last vertex of a triangle (glProvokingVertex is left alone).
}

// Sets the draw's lighting state when it differs from the one GL holds (`current`, updated).
struct LightingState {
    GlState gl;
    glm::mat4 projection{1.0f};
};
void useLightingState(const GlApi& gl, std::optional<LightingState>& current, const GlState& state,
                      const ViewSetup& view, const glm::mat4& projection) {
    if (current && current->gl == state && current->projection == projection) return;
    setLightingState(gl, state, view, projection);
    current = LightingState{state, projection};
}

void setMaterialFace(const GlApi& gl, GLenum face, const GlMaterialFace& m) {
    gl.Materialfv(face, GL_AMBIENT, &m.ambient[0]);
    gl.Materialfv(face, GL_DIFFUSE, &m.diffuse[0]);
    gl.Materialfv(face, GL_SPECULAR, &m.specular[0]);
    gl.Materialfv(face, GL_EMISSION, &m.emission[0]);
    gl.Materialf(face, GL_SHININESS, m.shininess);
}

// Per-draw state, resolved by the rules both renderers share (core/draw_rules.h).
void setDrawState(const GlApi& gl, const ResolvedDraw& r, const DrawItem& draw, const ViewSetup& view,
                  bool reverseFrontFace) {
    if (r.cull == CullMode::None) {
        gl.Disable(GL_CULL_FACE);
    } else {
        gl.Enable(GL_CULL_FACE);
        gl.CullFace(r.cull == CullMode::Front ? GL_FRONT : r.cull == CullMode::Back ? GL_BACK : GL_FRONT_AND_BACK);
    }
    const bool ccw = (r.frontFace == FrontFace::CCW) != reverseFrontFace;
    gl.FrontFace(ccw ? GL_CCW : GL_CW);
    gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, r.twoSide ? GL_TRUE : GL_FALSE);
    gl.ShadeModel(r.shadeModel == ShadeModel::Flat ? GL_FLAT : GL_SMOOTH);  // the draw's (material 1.1, else scene)

    // glMaterial ignores the components colour material tracks while GL_COLOR_MATERIAL is on, so set the
    // material with it off; enabling it afterwards makes the tracked components follow the colour array.
    gl.Disable(GL_COLOR_MATERIAL);
    setMaterialFace(gl, GL_FRONT, r.material->gl.front);
    setMaterialFace(gl, GL_BACK, r.material->gl.back);
    if (r.material->gl.colorMaterialMode != ColorMaterialMode::None) {
        gl.ColorMaterial(glFace(r.material->gl.colorMaterialFace), glColorMaterialMode(r.material->gl.colorMaterialMode));
        gl.Enable(GL_COLOR_MATERIAL);
    }

    // U1: KHR_materials_unlit is glDisable(GL_LIGHTING) for the draw (useLightingState set the block's value;
    // this sets it again every draw, so GL never keeps an unlit draw's state for the next).
    setEnabled(gl, GL_LIGHTING, r.lighting);
    // A2: glTF MASK is the alpha test; GL clamps the reference to [0, 1] itself.
    if (r.alphaMode == AlphaMode::Mask) {
        gl.Enable(GL_ALPHA_TEST);
        gl.AlphaFunc(GL_GEQUAL, r.alphaCutoff);
    } else {
        gl.Disable(GL_ALPHA_TEST);
    }
    // A3: glTF BLEND is source-alpha blending without depth writes (the depth test stays GL_LESS).
    const bool blend = r.alphaMode == AlphaMode::Blend;
    setEnabled(gl, GL_BLEND, blend);
    gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    gl.DepthMask(blend ? GL_FALSE : GL_TRUE);
    // T2: KHR_texture_transform is the GL_TEXTURE matrix of unit 0 (identity when absent or untextured).
    gl.MatrixMode(GL_TEXTURE);
    if (r.textureMatrix) gl.LoadMatrixf(&(*r.textureMatrix)[0][0]);
    else gl.LoadIdentity();

    // Modelview = view * world, multiplied by Mesa itself (its matmul4), as the Vulkan side replicates.
    gl.MatrixMode(GL_MODELVIEW);
    gl.LoadMatrixf(&view.view[0][0]);
    gl.MultMatrixf(&draw.world[0][0]);
}

void bindVertexArrays(const GlApi& gl, const Primitive& p) {
    constexpr GLsizei stride = sizeof(Vertex);
    const Vertex* v = p.vertices.data();
    gl.VertexPointer(3, GL_FLOAT, stride, &v->position);
    gl.NormalPointer(GL_FLOAT, stride, &v->normal);
    gl.ColorPointer(4, GL_FLOAT, stride, &v->color);  // COLOR_0, (1,1,1,1) when absent
    gl.TexCoordPointer(2, GL_FLOAT, stride, &v->uv);  // TEXCOORD_0 (offset 40); read only while texturing
}

const Primitive& primitiveOf(const Scene& scene, const DrawItem& draw) {
    if (draw.primitive < 0 || size_t(draw.primitive) >= scene.primitives.size())
        throw InputError(scene.sourcePath + ": draw of node \"" + draw.nodeName + "\" names primitive " +
                         std::to_string(draw.primitive) + " of " + std::to_string(scene.primitives.size()));
    return scene.primitives[size_t(draw.primitive)];
}

}  // namespace

const char* toString(ClipConvention convention) { return convention == ClipConvention::Gl ? "gl" : "vulkan"; }

glm::mat4 conventionProjection(const glm::mat4& projection, ClipConvention convention) {
    glm::mat4 p = projection;
    if (convention == ClipConvention::Vulkan)
        for (int c = 0; c < 4; ++c) p[c][1] = -p[c][1];  // diag(1,-1,1,1) * P: exact, a sign flip
    return p;
}

void drawScene(const GlApi& gl, const Scene& scene, const ViewSetup& view, const GlDrawSettings& settings) {
    const bool vulkan = settings.convention == ClipConvention::Vulkan;
    gl.Viewport(0, 0, settings.width, settings.height);
    // ARB_clip_control: an upper-left origin flips window y, and Mesa's state tracker then flips its edge
    // tie rule (st_atom_rasterizer.c); with the projection's y negated the picture lands where GL's would.
    const bool upperLeft = vulkan != settings.framebufferObject;
    gl.ClipControl(upperLeft ? GL_UPPER_LEFT : GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    gl.ClearColor(settings.background.r, settings.background.g, settings.background.b, settings.background.a);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    setFrameState(gl);
    std::optional<LightingState> current;
    const glm::mat4 sceneProjection = conventionProjection(view.projection, settings.convention);
    useLightingState(gl, current, scene.gl, view, sceneProjection);
    checkGl(gl, "setting the frame's lighting state");
    const GlTextures textures(gl, scene.textures);
    // Draws in the frame's order (core/draw_rules.h drawOrder: the depth-first node order, depth ties
    // depend on it; glTF BLEND draws last, back to front), as the Vulkan plan.
    for (const size_t index : drawOrder(scene, view.view)) {
        const DrawItem& draw = scene.draws[index];
        const Primitive& p = primitiveOf(scene, draw);
        const GlState state = drawGlState(scene, draw);  // the node block's state (core/draw_rules.h)
        const glm::mat4* own = drawProjection(scene, draw);
        useLightingState(gl, current, state, view, own ? conventionProjection(*own, settings.convention) : sceneProjection);
        const ResolvedDraw r = resolveDraw(scene, draw, state);
        setDrawState(gl, r, draw, view, vulkan);
        textures.use(r.texture);  // GL_TEXTURE_2D only for textured draws
        bindVertexArrays(gl, p);
        gl.DrawElements(GL_TRIANGLES, GLsizei(p.indices.size()), GL_UNSIGNED_INT, p.indices.data());
    }
    textures.use(-1);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_ALPHA_TEST);
    gl.DepthMask(GL_TRUE);
    gl.Finish();
    checkGl(gl, "drawing the scene");
}

size_t vertexCount(const Scene& scene) {
    size_t n = 0;
    for (const DrawItem& draw : scene.draws) n += primitiveOf(scene, draw).vertices.size();
    return n;
}

size_t drawVertexPoints(const GlApi& gl, const Scene& scene, const ViewSetup& view, int width, int height) {
    if (vertexCount(scene) > size_t(width) * size_t(height))
        throw DeviceError("reference: vertex dump target too small for " + std::to_string(vertexCount(scene)) +
                          " vertices");
    gl.Viewport(0, 0, width, height);
    gl.ClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    gl.ClearColor(0, 0, 0, 0);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    setFrameState(gl);
    std::optional<LightingState> current;
    useLightingState(gl, current, scene.gl, view, view.projection);
    gl.Disable(GL_DEPTH_TEST);
    gl.PointSize(1.0f);
    checkGl(gl, "setting the frame's lighting state");
    size_t k = 0;
    for (const DrawItem& draw : scene.draws) {
        const Primitive& p = primitiveOf(scene, draw);
        if (p.vertices.empty()) continue;
        const GlState state = drawGlState(scene, draw);  // the points' own projection replaces any other
        useLightingState(gl, current, state, view, view.projection);
        setDrawState(gl, resolveDraw(scene, draw, state), draw, view, false);
        // The dump reads vertex colours: no alpha test or blending may hide or mix them.
        gl.Disable(GL_ALPHA_TEST);
        gl.Disable(GL_BLEND);
        bindVertexArrays(gl, p);
        for (size_t i = 0; i < p.vertices.size(); ++i, ++k) {
            // clip = P * eye with P's linear part zero and column 3 = the pixel centre in NDC: every point
            // lands on pixel k whatever its position (eye.w is 1 for the affine modelviews of a scene).
            glm::mat4 place(0.0f);
            place[3] = glm::vec4((2.0f * float(k % size_t(width)) + 1.0f) / float(width) - 1.0f,
                                 (2.0f * float(k / size_t(width)) + 1.0f) / float(height) - 1.0f, 0.0f, 1.0f);
            gl.MatrixMode(GL_PROJECTION);
            gl.LoadMatrixf(&place[0][0]);
            gl.DrawArrays(GL_POINTS, GLint(i), 1);
        }
        gl.MatrixMode(GL_MODELVIEW);
    }
    gl.Finish();
    checkGl(gl, "drawing the vertex points");
    return k;
}

}  // namespace lampa::reference
