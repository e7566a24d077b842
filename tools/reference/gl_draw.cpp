// GL fixed-function state for a lampa::Scene, drawn through GlApi: the sequence of calls is
// gl_draw_sequence.h (shared with `lampa export-gl`), the vertex dump is here.
#include "reference/gl_draw.h"

#include <cstddef>
#include <optional>

#include "scene/draw_rules.h"
#include "io/error.h"
#include "reference/gl_draw_sequence.h"

namespace lampa::reference {

using sequence::primitiveOf;

const char* toString(ClipConvention convention) { return convention == ClipConvention::Gl ? "gl" : "vulkan"; }

glm::mat4 conventionProjection(const glm::mat4& projection, ClipConvention convention) {
    glm::mat4 p = projection;
    if (convention == ClipConvention::Vulkan)
        for (int c = 0; c < 4; ++c) p[c][1] = -p[c][1];  // diag(1,-1,1,1) * P: exact, a sign flip
    return p;
}

void drawScene(const GlApi& gl, const Scene& scene, const ViewSetup& view, const GlDrawSettings& settings) {
    sequence::drawSceneCalls(gl, scene, view, settings);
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
    sequence::setFrameState(gl);
    std::optional<sequence::LightingState> current;
    sequence::useLightingState(gl, current, scene.gl, view, view.projection, -1);
    gl.Disable(GL_DEPTH_TEST);
    gl.PointSize(1.0f);
    checkGl(gl, "setting the frame's lighting state");
    size_t k = 0;
    sequence::FragmentCalls fragment;
    for (const DrawItem& draw : scene.draws) {
        const Primitive& p = primitiveOf(scene, draw);
        if (p.vertices.empty()) continue;
        const GlState state = drawGlState(scene, draw);  // the points' own projection replaces any other
        sequence::useLightingState(gl, current, state, view, view.projection, draw.state);
        sequence::setDrawState(gl, scene, resolveDraw(scene, draw, state), draw, view, false, fragment);
        // The dump reads vertex colours: no alpha test, blending or depth test may hide or mix them.
        gl.Disable(GL_ALPHA_TEST);
        gl.Disable(GL_BLEND);
        gl.Disable(GL_DEPTH_TEST);
        gl.PointSize(1.0f);  // one pixel per vertex, whatever the draw's own glPointSize
        sequence::bindVertexArrays(gl, p);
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
