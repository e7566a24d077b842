#include "core/fixed_function_constants.h"

#include <cstring>

namespace lampa {
namespace {

glm::vec4 v4(const float* p) { return glm::vec4(p[0], p[1], p[2], p[3]); }

// glColorMaterial(face, mode) -> the bits of GpuDraw.flags.y (Mesa's _ColorMaterialBitmask).
int colorMaterialMask(const GlMaterial& m) {
    int bits = 0;
    switch (m.colorMaterialMode) {
        case ColorMaterialMode::None: return 0;
        case ColorMaterialMode::Emission: bits = LAMPA_CM_EMISSION; break;
        case ColorMaterialMode::Ambient: bits = LAMPA_CM_AMBIENT; break;
        case ColorMaterialMode::Diffuse: bits = LAMPA_CM_DIFFUSE; break;
        case ColorMaterialMode::Specular: bits = LAMPA_CM_SPECULAR; break;
        case ColorMaterialMode::AmbientAndDiffuse: bits = LAMPA_CM_AMBIENT | LAMPA_CM_DIFFUSE; break;
    }
    int mask = 0;
    if (m.colorMaterialFace != Face::Back) mask |= bits;
    if (m.colorMaterialFace != Face::Front) mask |= bits << 4;
    return mask;
}

bool attenuated(const GlLight& l) {
    // Mesa's light_attenuated key bit: any attenuation other than GL's default (1, 0, 0).
    return l.constantAttenuation != 1.0f || l.linearAttenuation != 0.0f || l.quadraticAttenuation != 0.0f;
}

}  // namespace

FrameConstants prepareFrame(const GlState& gl, const ViewSetup& view) {
    FrameConstants f;
    // glMatrixMode(GL_PROJECTION); glLoadMatrixf(P); glMatrixMode(GL_MODELVIEW); glLoadMatrixf(V);
    f.projection = mesa::analyse(&view.projection[0][0]);
    f.view = mesa::analyse(&view.view[0][0]);
    f.key.lightingEnabled = gl.lighting;
    f.key.separateSpecular = gl.lightModel.colorControl == ColorControl::SeparateSpecular;
    f.key.localViewer = gl.lightModel.localViewer;
    for (int i = 0; i < kMaxLights; ++i) {
        const GlLight& l = gl.lights[size_t(i)];
        mesa::LightSource s = mesa::defaultLight();
        if (l.enabled) {
            // glLightfv(GL_LIGHTi, GL_POSITION / GL_SPOT_DIRECTION / GL_SPOT_CUTOFF) under the view matrix.
            mesa::setPosition(s, f.view, &l.position[0]);
            mesa::setSpotDirection(s, f.view, &l.spotDirection[0]);
            mesa::setSpotCutoff(s, l.spotCutoff);
            s.spotExponent = l.spotExponent;
            f.key.anyPositional |= s.positional();
            f.key.anySpot |= s.spot();
            f.lightLoopCount = i + 1;
        }
        f.lights[size_t(i)] = s;
    }
    return f;
}

void fillDraw(gpu::GpuDraw& out, const Scene& scene, const DrawItem& draw, const FrameConstants& frame) {
    const GlState& gl = scene.gl;
    const ResolvedDraw rd = resolveDraw(scene, draw);
    const GlMaterial& mat = rd.material->gl;
    std::memset(&out, 0, sizeof out);

    // glPushMatrix(); glMultMatrixf(world): Mesa's matmul4, then analysis and inverse at draw time.
    mesa::Matrix mv = frame.view;
    mesa::glMultMatrixf(mv, &draw.world[0][0]);
    mesa::validate(mv);
    mesa::Matrix projection = frame.projection;
    const mesa::Matrix mvp = mesa::modelProject(projection, mv);
    std::memcpy(&out.mvp[0][0], mvp.m, sizeof mvp.m);        // columns: the program's MUL/MAD chain
    std::memcpy(&out.modelview[0][0], mv.m, sizeof mv.m);
    float invTransRows[16];
    mesa::matrixRowsTransposed(invTransRows, mv.inv);       // STATE_MODELVIEW_MATRIX_INVTRANS
    for (int r = 0; r < 3; ++r)
        out.normalRows[r] = glm::vec4(invTransRows[4 * r], invTransRows[4 * r + 1], invTransRows[4 * r + 2], 0);

    const mesa::Space space = mesa::computeSpace(frame.key, mv);
    const GlMaterialFace* faces[2] = {&mat.front, &mat.back};
    for (int s = 0; s < 2; ++s) {
        out.materialAmbient[s] = faces[s]->ambient;
        out.materialDiffuse[s] = faces[s]->diffuse;
        out.materialSpecular[s] = faces[s]->specular;
        out.materialEmission[s] = faces[s]->emission;
    }
    out.lightModelAmbient = gl.lightModel.ambient;
    out.params = glm::vec4(mat.front.shininess, mat.back.shininess, space.normalScaleEyespace, 0);

    int flags = 0;
    if (gl.lighting) flags |= LAMPA_LIGHTING;
    if (space.needEyeCoords) flags |= LAMPA_EYE_SPACE;
    if (gl.normalize) flags |= LAMPA_NORMALIZE;
    // GL_RESCALE_NORMAL acts in eye space only (ffvertex: need_eye_coords == rescale_normals).
    if (gl.rescaleNormal) flags |= LAMPA_RESCALE;
    if (rd.twoSide) flags |= LAMPA_TWO_SIDE;
    if (frame.key.separateSpecular) flags |= LAMPA_SEPARATE_SPECULAR;
    if (frame.key.localViewer) flags |= LAMPA_LOCAL_VIEWER;
    // Mesa's material_shininess_is_zero: front shininess 0 and, when two-sided, back shininess 0 too.
    if (mat.front.shininess == 0.0f && (!rd.twoSide || mat.back.shininess == 0.0f)) flags |= LAMPA_SHININESS_ZERO;
    out.flags = glm::ivec4(flags, colorMaterialMask(mat), gl.lighting ? frame.lightLoopCount : 0, 0);

    for (int i = 0; i < frame.lightLoopCount; ++i) {
        const GlLight& l = gl.lights[size_t(i)];
        gpu::GpuLight& g = out.lights[i];
        if (!l.enabled) continue;
        const mesa::LightSource& src = frame.lights[size_t(i)];
        const mesa::LightDerived dl = mesa::deriveLight(src, mv, space, frame.key.localViewer);
        int lf = LAMPA_LIGHT_ENABLED;
        if (src.positional()) {
            lf |= LAMPA_LIGHT_POSITIONAL;
            if (attenuated(l)) lf |= LAMPA_LIGHT_ATTENUATED;
            g.position = v4(dl.position);
        } else {
            g.position = v4(dl.positionNormalized);
            g.halfVector = v4(dl.halfVector);
        }
        if (src.spot()) lf |= LAMPA_LIGHT_SPOT;
        g.spotDirection = v4(dl.spotDirNormalized);
        g.attenuation = glm::vec4(l.constantAttenuation, l.linearAttenuation, l.quadraticAttenuation, l.spotExponent);
        g.ambient = l.ambient;
        g.diffuse = l.diffuse;
        g.specular = l.specular;
        g.flags = glm::ivec4(lf, 0, 0, 0);
    }
}

}  // namespace lampa
