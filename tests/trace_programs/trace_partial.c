/* A program lampa takes only in part, as a porting user first meets one: translucent quads (GL_BLEND), a wide
 * line strip and points, which lampa reproduces, and a Bezier patch drawn through GL 1.x evaluators
 * (glMap2f, glMapGrid2f, glEvalMesh2), which it refuses by name. The porting tests (test_trace_porting.cpp)
 * capture it with `lampa capture`, read its coverage, and compare it with and without --skip-unsupported. */
#include "trace_glx.h"

static void patch(int frame) {
    /* A 3x3 control net bowed towards the viewer, drawn as a 6x6 grid of quads by the evaluator. */
    GLfloat net[3][3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            net[i][j][0] = 200.0f + 50.0f * (float)j;
            net[i][j][1] = 40.0f + 50.0f * (float)i + 2.0f * (float)frame;
            net[i][j][2] = (i == 1 && j == 1) ? 4.0f : 0.0f;
        }
    glColor3f(0.9f, 0.8f, 0.2f);
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 3, 0.0f, 1.0f, 9, 3, &net[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid2f(6, 0.0f, 1.0f, 6, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 6, 0, 6);
    glDisable(GL_MAP2_VERTEX_3);
}

static void draw(int frame, int argc, char** argv) {
    (void)argc;
    (void)argv;
    trace_frame_start();
    /* An opaque quad, then two translucent ones over it. */
    glColor3f(0.2f, 0.6f, 0.3f);
    glRectf(20.0f, 20.0f, 180.0f, 140.0f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.9f, 0.2f, 0.2f, 0.5f);
    glRectf(60.0f + 3.0f * (float)frame, 60.0f, 150.0f, 200.0f);
    glColor4f(0.2f, 0.3f, 1.0f, 0.35f);
    glRectf(100.0f, 90.0f, 240.0f, 170.0f);
    glDisable(GL_BLEND);
    /* A wide line strip and points. */
    glLineWidth(3.0f);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 8; ++i) {
        glColor3f(1.0f, 0.1f * (float)i, 0.6f);
        glVertex2f(20.5f + 38.0f * (float)i, 215.5f - ((i & 1) ? 20.0f : 0.0f));
    }
    glEnd();
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 6; ++i) {
        glColor3f(0.3f, 1.0f, 0.1f * (float)i);
        glVertex2f(30.25f + 45.0f * (float)i, 175.25f);
    }
    glEnd();
    patch(frame);
}

int main(int argc, char** argv) { return trace_glx_run("trace_partial", draw, argc, argv); }
