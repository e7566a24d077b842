/* Materials: glColorMaterial (GL_DIFFUSE on the front, then GL_AMBIENT_AND_DIFFUSE) with per-vertex colours,
 * and glMaterial inside glBegin between quads and between triangles, two lights, lit and smooth.
 * `trace_materials per-vertex`: glMaterial between the vertices of one primitive (a per-vertex material, as
 * xscreensaver's hacks set glColor and glMaterial(GL_AMBIENT_AND_DIFFUSE) per vertex): each of the five
 * channels alone on the front, both faces seen from the back (two-sided), smooth and flat, in a quad strip, a
 * fan and lines, and with lighting off. (A back-only one is refused: gl_machine_state.cpp perVertexMaterial.) */
#include "trace_glx.h"

static void lights(void) {
    static const GLfloat p0[4] = {0.5f, 0.5f, 1.0f, 0.0f}, p1[4] = {200.0f, 50.0f, 60.0f, 1.0f};
    static const GLfloat d1[4] = {0.3f, 0.6f, 0.9f, 1.0f}, s[4] = {1, 1, 1, 1};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_POSITION, p0);
    glLightfv(GL_LIGHT1, GL_POSITION, p1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, d1);
    glLightfv(GL_LIGHT1, GL_SPECULAR, s);
}

static void vtx(float x, float y) {
    glNormal3f(0.2f * (x - 160.0f) / 160.0f, 0.2f * (y - 120.0f) / 120.0f, 1.0f);
    glVertex2f(x, y);
}

/* A quad strip whose `pname` of `face` changes at every vertex. */
static void perVertexStrip(float x, float y, GLenum face, GLenum pname, int frame) {
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 8; ++i) {
        const GLfloat m[4] = {0.1f + 0.1f * (float)i, 0.9f - 0.1f * (float)i, 0.3f + 0.02f * (float)frame, 0.5f + 0.05f * (float)i};
        glColor4fv(m);
        glMaterialfv(face, pname, m);
        vtx(x + 16.0f * (float)(i / 2), y + ((i & 1) ? 40.0f : 0.0f));
    }
    glEnd();
}

static void drawPerVertex(int frame) {
    trace_frame_start();
    lights();
    static const GLfloat dim[4] = {0.45f, 0.45f, 0.45f, 1};
    glDisable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dim);
    glLightfv(GL_LIGHT0, GL_SPECULAR, dim);
    static const GLfloat spec[4] = {0.5f, 0.5f, 0.5f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
    static const GLenum pnames[5] = {GL_AMBIENT_AND_DIFFUSE, GL_DIFFUSE, GL_AMBIENT, GL_EMISSION, GL_SPECULAR};
    for (int k = 0; k < 5; ++k) perVertexStrip(8.0f + 62.0f * (float)k, 190.0f, GL_FRONT, pnames[k], frame);
    /* Both faces, seen from behind (two-sided: the strips wind clockwise); flat. */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    perVertexStrip(8.0f, 130.0f, GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, frame);
    perVertexStrip(70.0f, 130.0f, GL_FRONT_AND_BACK, GL_DIFFUSE, frame);
    glShadeModel(GL_FLAT);
    perVertexStrip(132.0f, 130.0f, GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, frame);
    glShadeModel(GL_SMOOTH);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    /* A fan and lines. */
    glBegin(GL_TRIANGLE_FAN);
    for (int i = 0; i < 7; ++i) {
        const GLfloat m[4] = {0.2f + 0.1f * (float)i, 0.4f, 0.8f - 0.1f * (float)i, 1.0f};
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, m);
        vtx(250.0f + (i ? 40.0f * (float)(i % 2 ? 1 : 0.7f) * (i < 4 ? 1.0f : -1.0f) : 0.0f), 150.0f + 8.0f * (float)(i - 3));
    }
    glEnd();
    glLineWidth(2.0f);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 10; ++i) {
        const GLfloat m[4] = {1.0f - 0.08f * (float)i, 0.5f, 0.08f * (float)i, 1.0f};
        glMaterialfv(GL_FRONT, GL_DIFFUSE, m);
        vtx(10.0f + 30.0f * (float)i, 60.0f + ((i & 1) ? 20.0f : 0.0f));
    }
    glEnd();
    glLineWidth(1.0f);
    /* Per-vertex alphas from 1.2 down to -0.34, blended (xscreensaver sonar fades a strip below 0): the lit alpha
     * is the diffuse material's, clamped. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 8; ++i) {
        const GLfloat m[4] = {0.6f, 0.3f + 0.05f * (float)i, 0.2f, 1.2f - 0.22f * (float)i};
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, m);
        vtx(260.0f + 8.0f * (float)(i / 2), 90.0f + ((i & 1) ? 30.0f : 0.0f));
    }
    glEnd();
    glDisable(GL_BLEND);
    /* Lighting off: the material is unused, the colours show. */
    glDisable(GL_LIGHTING);
    perVertexStrip(200.0f, 10.0f, GL_FRONT, GL_AMBIENT_AND_DIFFUSE, frame);
}

static void draw(int frame, int argc, char** argv) {
    if (argc > 1 && argv[1][0] == 'p') {
        drawPerVertex(frame);
        return;
    }
    trace_frame_start();
    lights();
    glEnable(GL_NORMALIZE);
    static const GLfloat spec[4] = {0.8f, 0.8f, 0.8f, 1}, amb[4] = {0.3f, 0.1f, 0.1f, 1};
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
    /* Colour material on the front diffuse: per-vertex colours. */
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(0.9f, 0.1f, 0.2f); vtx(10, 10);
    glColor3f(0.1f, 0.9f, 0.3f); vtx(20, 100);
    glColor3f(0.2f, 0.3f, 0.9f); vtx(90, 15);
    glColor3f(0.7f, 0.7f, 0.1f); vtx(100, 110);
    glEnd();
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glBegin(GL_POLYGON);
    glColor4f(0.3f, 0.5f, 0.7f, 1.0f); vtx(120, 10);
    glColor4f(0.8f, 0.5f, 0.2f, 1.0f); vtx(200, 20);
    glColor4f(0.2f, 0.9f, 0.5f, 1.0f); vtx(210, 100);
    glColor4f(0.6f, 0.2f, 0.8f, 1.0f); vtx(130, 110);
    glEnd();
    glDisable(GL_COLOR_MATERIAL);
    /* glMaterial inside glBegin, at primitive boundaries. */
    static const GLfloat a[4] = {0.8f, 0.3f, 0.2f, 1}, b[4] = {0.2f, 0.7f, 0.4f, 1}, c[4] = {0.3f, 0.3f, 0.9f, 1};
    glBegin(GL_QUADS);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, a);
    vtx(10, 130); vtx(60, 130); vtx(60, 180); vtx(10, 180);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, b);
    glMaterialfv(GL_FRONT, GL_EMISSION, amb);
    vtx(70, 130); vtx(120, 135); vtx(115, 185); vtx(70, 180);
    glEnd();
    glBegin(GL_TRIANGLES);
    vtx(140, 130); vtx(200, 130); vtx(170, 200);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c);
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
    vtx(210, 130); vtx(300, 140); vtx(250, 230);
    glEnd();
}

int main(int argc, char** argv) { return trace_glx_run("trace_materials", draw, argc, argv); }
