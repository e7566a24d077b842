/* The matrix stacks: glLoadMatrix f and d, glMultMatrix f and d, push/pop, translate/rotate/scale f and d,
 * the projection from glOrtho then multiplied by a glMultMatrixd, lit quads whose normals the matrices turn.
 * `trace_matrices mirrored`: quads under mirrored modelviews (negative determinant) and not, with two-sided
 * lighting, then with back faces culled under glFrontFace GL_CCW and GL_CW (GL judges facing in the window),
 * then unlit planar shadows under projective modelviews.
 * `trace_matrices clipped`: lit, normalised, specular grids of immediate GL_QUADS, some across the window's
 * left and right edges (the last of them one glBegin per quad, which Mesa merges), one inside it, and grids
 * tilted through the near and far planes: Mesa splits the quads of a run of vertices that needs clipping along
 * the other diagonal. */
#include "trace_glx.h"

#include <math.h>

static void quad(void) {
    glBegin(GL_QUADS);
    glNormal3f(0.1f, 0.2f, 1.0f);
    glVertex3f(-12, -12, 0); glVertex3f(12, -11, 0); glNormal3f(-0.3f, 0.1f, 0.9f); glVertex3f(11, 12, 0); glVertex3f(-12, 11, 0);
    glEnd();
}

static void at(float x, float y) {
    glLoadIdentity();
    glTranslatef(x, y, 0.0f);
}

static void drawMirrored(int frame) {
    static const GLfloat pos[4] = {-0.4f, 0.6f, 1.0f, 0.0f};
    static const GLfloat front[4] = {0.9f, 0.3f, 0.2f, 1.0f}, back[4] = {0.2f, 0.8f, 0.4f, 1.0f};
    trace_frame_start();
    glDisable(GL_CULL_FACE); /* the previous frame's switches, back to GL's defaults */
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back);
    /* Row 1, no culling: the mirrored quads show their back material. */
    at(40, 60); glScalef(-1.5f, 1.5f, 1.0f); quad();
    at(100, 60); glScalef(1.2f, -1.2f, 1.0f); glRotatef(20.0f + (float)frame, 0, 0, 1); quad();
    at(160, 60); quad();                                  /* not mirrored */
    at(220, 60); glScalef(-1.0f, -1.0f, 1.0f); quad();    /* determinant +1: a half turn */
    at(280, 60); glRotatef(30.0f, 0, 1, 0); glScalef(1.0f, 1.0f, -1.0f); quad(); /* mirrored in z, flat: no change in the window */
    /* Row 2, back faces culled. */
    glEnable(GL_CULL_FACE);
    at(40, 160); glScalef(-1.5f, 1.5f, 1.0f); quad();     /* mirrored: back-facing, culled */
    at(100, 160); quad();                                 /* drawn */
    glFrontFace(GL_CW);
    at(160, 160); glScalef(-1.5f, 1.5f, 1.0f); quad();    /* mirrored under GL_CW: drawn */
    at(220, 160); quad();                                 /* culled */
    glFrontFace(GL_CCW);
    glCullFace(GL_FRONT);
    at(280, 160); glScalef(1.0f, -1.0f, 1.0f); quad();    /* mirrored, front faces culled: drawn, back lit */
    /* Row 3, unlit: planar shadows, tilted quads flattened onto z = 0 from a point light at (lx, ly, lz) by a
     * projective modelview (its last row (0, 0, -1, lz)), culled and not, one in a display list. */
    static const float lx = 30.0f, ly = 50.0f, lz = 40.0f;
    static const GLfloat shadow[16] = {lz, 0, 0, 0, 0, lz, 0, 0, -lx, -ly, 0, -1, 0, 0, 0, lz};
    glDisable(GL_LIGHTING);
    glCullFace(GL_BACK);
    glColor3f(0.15f, 0.1f, 0.3f);
    at(60, 215); glMultMatrixf(shadow); glRotatef(50.0f + (float)frame, 1, 0.3f, 0); quad();
    at(140, 215); glMultMatrixf(shadow); glRotatef(130.0f, 1, 0.3f, 0); quad();  /* seen from behind: culled */
    glDisable(GL_CULL_FACE);
    at(220, 215); glMultMatrixf(shadow); glRotatef(130.0f, 1, 0.3f, 0); quad();
    if (frame == 0) {
        glNewList(1, GL_COMPILE);
        glMultMatrixf(shadow);
        glRotatef(-35.0f, 0.2f, 1, 0);
        quad();
        glEndList();
    }
    at(290, 215); glCallList(1);
}

/* An n x n grid of 2-unit quads from (-24, -24), a unit normal per vertex swept over a hemisphere; `each`: one
 * glBegin/glEnd per quad (Mesa merges them into one primitive). */
static void gridOf(int n, int each) {
    glBegin(GL_QUADS);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const int c[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
            if (each && (i || j)) {
                glEnd();
                glBegin(GL_QUADS);
            }
            for (int k = 0; k < 4; ++k) {
                const float u = (float)c[k][0] / (float)n - 0.5f, v = (float)c[k][1] / (float)n - 0.5f;
                const float nx = 1.3f * u, ny = 1.1f * v, nz = 0.6f, l = sqrtf(nx * nx + ny * ny + nz * nz);
                glNormal3f(nx / l, ny / l, nz / l);
                glVertex3f(2.0f * (float)c[k][0] - 24.0f, 2.0f * (float)c[k][1] - 24.0f, 0.0f);
            }
        }
    glEnd();
}

static void grid(int n) { gridOf(n, 0); }

static void drawClipped(int frame) {
    static const GLfloat pos[4] = {-0.3f, 0.4f, 1.0f, 0.0f};
    static const GLfloat spec[4] = {1, 1, 1, 1}, diffuse[4] = {0.7f, 0.45f, 0.2f, 1};
    trace_frame_start();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
    for (int k = 0; k < 6; ++k) {  /* the first and last across the window's left and right edges */
        glLoadIdentity();
        glTranslatef(30.0f + 52.0f * (float)k, 170.0f, 0.0f);
        glScalef(1.16f + 0.01f * (float)k, 1.16f + 0.01f * (float)k, 1.0f);
        glRotatef(103.0f + 17.0f * (float)k + (float)frame, 0.0f, 0.0f, 1.0f);
        gridOf(24, k == 5);  /* the last one quad per glBegin: merged, the clipped run splits them all */
    }
    glLoadIdentity();  /* inside the window: the other split */
    glTranslatef(50.0f + 0.1f * (float)frame, 70.0f, 0.0f);
    glScalef(0.9f, 0.9f, 1.0f);
    glRotatef(52.0f, 0.0f, 0.0f, 1.0f);
    grid(24);
    for (int k = 0; k < 2; ++k) {  /* tilted through the near and far planes of glOrtho(..., -10, 10) */
        glLoadIdentity();
        glTranslatef(150.0f + 120.0f * (float)k, 60.0f, 0.0f);
        glRotatef(70.0f + 5.0f * (float)k, 1.0f, 0.2f, 0.0f);
        glScalef(0.8f, 0.8f, 0.8f);
        grid(24);
    }
}

static void draw(int frame, int argc, char** argv) {
    if (argc > 1 && argv[1][0] == 'c') {
        drawClipped(frame);
        return;
    }
    if (argc > 1 && argv[1][0] == 'm') {
        drawMirrored(frame);
        return;
    }
    trace_frame_start();
    static const GLdouble skew[16] = {1, 0.05, 0, 0, 0.1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    glMatrixMode(GL_PROJECTION);
    glMultMatrixd(skew);
    glMatrixMode(GL_MODELVIEW);
    static const GLfloat pos[4] = {-0.4f, 0.6f, 1.0f, 0.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    static const GLfloat m1[16] = {0.9f, 0.3f, 0, 0, -0.3f, 0.9f, 0, 0, 0, 0, 1, 0, 40, 50, 0, 1};
    static const GLdouble m2[16] = {1.1, 0, 0, 0, 0, 0.8, 0.2, 0, 0, -0.2, 0.8, 0, 100.25, 60.5, 0, 1};
    glLoadMatrixf(m1);
    quad();
    glLoadMatrixd(m2);
    quad();
    glPushMatrix();
    glTranslated(60.0, 0.0, 0.0);
    glRotated(33.3 + frame, 0.2, 0.3, 1.0);
    glScaled(1.2, 0.9, 1.0);
    quad();
    glPushMatrix();
    glMultMatrixf(m1);
    glTranslatef(10, 60, 0);
    quad();
    glPopMatrix();
    glMultMatrixd(m2);
    glRotatef(-20.0f, 0, 0, 1);
    glScalef(0.7f, 0.7f, 1);
    quad();
    glPopMatrix();
    glLoadIdentity();
    glTranslatef(250, 180, 0);
    glRotatef(70.0f, 1, 0.2f, 0);
    quad();
}

int main(int argc, char** argv) { return trace_glx_run("trace_matrices", draw, argc, argv); }
