#include "scene/fixed_function_constants.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace lampa {
namespace {

glm::vec4 v4(const float* p) { return glm::vec4(p[0], p[1], p[2], p[3]); }

}  // namespace

FrameConstants prepareFrame(const GlState& gl, const ViewSetup& view) {
    return prepareFrame(gl, view, view.projection);
}

FrameConstants prepareFrame(const GlState& gl, const ViewSetup& view, const glm::mat4& projection) {
    FrameConstants f;
    // glMatrixMode(GL_PROJECTION); glLoadMatrixf(P); glMatrixMode(GL_MODELVIEW); glLoadMatrixf(V);
    f.projection = mesa::analyse(&projection[0][0]);
    f.view = mesa::analyse(&view.view[0][0]);
    for (int i = 0; i < kMaxLights; ++i) {
        const GlLight& l = gl.lights[size_t(i)];
        mesa::LightSource s = mesa::defaultLight();
        if (l.enabled) {
            // glLightfv(GL_LIGHTi, GL_POSITION / GL_SPOT_DIRECTION / GL_SPOT_CUTOFF) under the view matrix.
            mesa::setPosition(s, f.view, &l.position[0]);
            mesa::setSpotDirection(s, f.view, &l.spotDirection[0]);
            mesa::setSpotCutoff(s, l.spotCutoff);
            s.spotExponent = l.spotExponent;
        }
        f.lights[size_t(i)] = s;
    }
    return f;
}

mesa::Matrix drawModelview(const FrameConstants& frame, const glm::mat4& world) {
    mesa::Matrix mv = frame.view;
    mesa::glMultMatrixf(mv, &world[0][0]);
    mesa::validate(mv);
    return mv;
}

void fillDraw(gpu::GpuDraw& out, const GlState& gl, const ResolvedDraw& draw, const mesa::Matrix& modelview,
              const FrameConstants& frame, const StateKey& key) {
    std::memset(&out, 0, sizeof out);
    const GlMaterial& mat = draw.material->gl;
    mesa::Matrix mv = modelview;
    mesa::Matrix projection = frame.projection;
    const mesa::Matrix mvp = mesa::modelProject(projection, mv);
    std::memcpy(&out.mvp[0][0], mvp.m, sizeof mvp.m);        // columns: the program's MUL/MAD chain
    std::memcpy(&out.modelview[0][0], mv.m, sizeof mv.m);
    float invTransRows[16];
    mesa::matrixRowsTransposed(invTransRows, mv.inv);       // STATE_MODELVIEW_MATRIX_INVTRANS
    for (int r = 0; r < 3; ++r)
        out.normalRows[r] = glm::vec4(invTransRows[4 * r], invTransRows[4 * r + 1], invTransRows[4 * r + 2], 0);

    // The same pure function makeStateKey asked for key.needEyeCoords, so the two agree.
    const mesa::Space space = mesa::computeSpace(key.lighting, mv);
    const GlMaterialFace* faces[2] = {&mat.front, &mat.back};
    for (int s = 0; s < 2; ++s) {
        out.materialAmbient[s] = faces[s]->ambient;
        out.materialDiffuse[s] = faces[s]->diffuse;
        out.materialSpecular[s] = faces[s]->specular;
        out.materialEmission[s] = faces[s]->emission;
    }
    out.lightModelAmbient = gl.lightModel.ambient;
    // glAlphaFunc's reference (GL_GEQUAL alphaCutoff for MASK, rule A2; the function is the pipeline's,
    // PipelineKey::alphaFunc), unclamped: Mesa's state tracker hands llvmpipe Color.AlphaRefUnclamped
    // (st_atom_depth.c), which clamps it only on the 8-bit path (lp_build_alpha_test), as fixed_function.frag
    // does. -1 (glTF's cutoff and a 1.2 ref are >= 0): no alpha test.
    const float alphaRef = key.alphaTest ? draw.alphaTest.ref : -1.0f;
    out.params = glm::vec4(mat.front.shininess, mat.back.shininess, space.normalScaleEyespace, alphaRef);
    // glMatrixMode(GL_TEXTURE); glLoadMatrixf(M) (rule T2): the columns, as STATE_TEXTURE_MATRIX holds them.
    out.textureMatrix = key.textureMatrix ? *draw.textureMatrix : glm::mat4(1.0f);
    out.texEnvColor = draw.texEnv.color;
    // _mesa_update_clip_plane: the eye-space plane times the inverse of the projection (analysed), as
    // _mesa_transform_vector sums it; the draw module dots it with the clip-space position.
    for (size_t i = 0; i < draw.clipPlanes.eyePlanes.size() && i < 6; ++i) {
        const glm::vec4& e = draw.clipPlanes.eyePlanes[i];
        const float* inv = projection.inv;
        for (int r = 0; r < 4; ++r)
            out.clipPlanes[i][r] = e[0] * inv[4 * r] + e[1] * inv[4 * r + 1] + e[2] * inv[4 * r + 2] + e[3] * inv[4 * r + 3];
    }  // GL_BLEND's Cc (textured draws; else GL's default)
    for (size_t c = 0; c < 4; ++c)  // glTexGen's planes (STATE_TEXGEN_OBJECT_S..Q, STATE_TEXGEN_EYE_S..Q)
        if (key.texGen[c] == LAMPA_TEXGEN_OBJECT || key.texGen[c] == LAMPA_TEXGEN_EYE) out.texGenPlanes[c] = draw.texGen.coord[c].plane;
    // Units past 0: each one's texture matrix, texgen planes and GL_TEXTURE_ENV_COLOR, as unit 0's above.
    for (size_t i = 0; i < key.units.size(); ++i) {
        if (key.units[i] == 0) continue;  // zero, as memset left it
        gpu::GpuUnit& u = out.units[i];
        const TextureUnit& unit = draw.units[i];
        u.flags = glm::ivec4(key.units[i], 0, 0, 0);
        u.textureMatrix = unit.matrix ? *unit.matrix : glm::mat4(1.0f);
        u.texEnvColor = unit.env.color;
        for (size_t c = 0; c < 4; ++c) {
            const int mode = (key.units[i] >> (3 * c)) & 7;
            if (mode == LAMPA_TEXGEN_OBJECT || mode == LAMPA_TEXGEN_EYE) u.texGenPlanes[c] = unit.texGen.coord[c].plane;
        }
    }
    out.flags = key.drawFlags();
    if (key.fog) {
        // STATE_FOG_PARAMS_OPTIMIZED (prog_statevars.c), in its float and double steps: LINEAR's f is then one
        // MAD, z * -1/(end - start) + end/(end - start) (1 and -end when end == start); EXP's and EXP2's
        // exponents are 2's (density / ln 2, density / sqrt(ln 2)).
        const FogState& fog = draw.fog;
        const float scale = fog.end == fog.start ? 1.0f : -1.0f / (fog.end - fog.start);
        constexpr double kLog2e = 1.4426950408889634074, kOneDivSqrtLn2 = 1.201122408786449815;
        out.fogParams = glm::vec4(scale, fog.end * -scale, float(double(fog.density) * kLog2e),
                                  float(double(fog.density) * kOneDivSqrtLn2));
        out.fogColor = fog.color;
    }
    // glPointSize, clamped (scene/draw_rules.cpp), as llvmpipe's aliased points round it (lp_setup_point.c:
    // 1/256-pixel fixed point, then to a whole pixel with halves down, at least 1): the point draw's width
    // (fixed_function.vert glPoint).
    const int fixedSize = int(std::lrint(double(draw.point.size) * 256.0));
    out.flags.w = std::max(1, (fixedSize + 127) >> 8);
    if (draw.point.smooth) {
        // GL_POINT_SMOOTH as llvmpipe's draw module draws it (draw_pipe_aapoint.c aapoint_first_point, in its
        // float steps): the radius is half the size, 1 for sizes up to 2; k, where the coverage starts to fall,
        // is (1 - 1/r)^2 of the squared distance, computed 1 - 2/r + 1/r^2.
        const float radius = draw.point.size <= 2.0f ? 1.0f : 0.5f * draw.point.size;
        float k = 1.0f / radius;
        k = 1.0f - 2.0f * k + k * k;
        out.smoothPoint = glm::vec4(radius, k, 0, 0);
    }

    for (int i = 0; i < key.lightCount; ++i) {
        if (key.light[size_t(i)] == 0) continue;  // disabled
        const GlLight& l = gl.lights[size_t(i)];
        gpu::GpuLight& g = out.lights[i];
        const mesa::LightSource& src = frame.lights[size_t(i)];
        const mesa::LightDerived dl = mesa::deriveLight(src, mv, space, key.lighting.localViewer);
        if (src.positional()) {
            g.position = v4(dl.position);
        } else {
            g.position = v4(dl.positionNormalized);
            g.halfVector = v4(dl.halfVector);
        }
        g.spotDirection = v4(dl.spotDirNormalized);
        g.attenuation = glm::vec4(l.constantAttenuation, l.linearAttenuation, l.quadraticAttenuation, l.spotExponent);
        g.ambient = l.ambient;
        g.diffuse = l.diffuse;
        g.specular = l.specular;
        g.flags = glm::ivec4(key.light[size_t(i)], 0, 0, 0);
    }
}

}  // namespace lampa
