/* GL state changed between the draws of one frame: GL_LIGHT0 moved between two objects, GL_LIGHT1 disabled for
 * one object, GL_LIGHTING off for one, glCullFace(GL_FRONT) for one, GL_CULL_FACE off with
 * GL_LIGHT_MODEL_TWO_SIDE on for one, no light enabled for one, and an overlay drawn last with a second projection (glOrtho), all under a
 * glFrustum camera. `trace_lights_between light-w`: GL_LIGHT0's positions have w = 0.1 and 2.5 (their x, y, z
 * divided by w are the positions of the default run). */
#include "trace_glx.h"

/* A 6x6 quad-strip patch over [-0.5, 0.5]^2 at z = 0, facing +z, with bulging normals (not unit). */
static void patch(int coloured) {
    for (int j = 0; j < 6; ++j) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= 6; ++i) {
            for (int k = 1; k >= 0; --k) {
                const float x = -0.5f + (float)i / 6.0f, y = -0.5f + (float)(j + k) / 6.0f;
                if (coloured) glColor3f(0.5f + x, 0.5f + y, 0.7f - x * y);
                glNormal3f(0.9f * x, 0.9f * y, 1.0f);
                glVertex3f(x, y, 0.0f);
            }
        }
        glEnd();
    }
}

static void at(float x, float y, float turn) {
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);
    glTranslatef(x, y, 0.0f);
    glRotatef(turn, 0.0f, 1.0f, 0.0f);
    glScalef(1.2f, 1.0f, 1.0f);
}

static void draw(int frame, int argc, char** argv) {
    (void)frame;
    const int lightW = argc > 1 && argv[1][0] == 'l';
    trace_frame_start(); /* clear, depth test; the projection is replaced before the first draw */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 2.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    static const GLfloat p0[4] = {-2.0f, 2.0f, -2.0f, 1.0f}, p0moved[4] = {3.0f, -1.0f, -3.0f, 1.0f};
    static const GLfloat p1[4] = {0.3f, 0.5f, 1.0f, 0.0f}, d1[4] = {0.2f, 0.35f, 0.7f, 1.0f};
    static const GLfloat front[4] = {0.9f, 0.5f, 0.2f, 1.0f}, back[4] = {0.2f, 0.8f, 0.3f, 1.0f};
    static const GLfloat spec[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    static const GLfloat p0w[4] = {-0.2f, 0.2f, -0.2f, 0.1f}, p0movedW[4] = {7.5f, -2.5f, -7.5f, 2.5f};
    glLightfv(GL_LIGHT0, GL_POSITION, lightW ? p0w : p0);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.02f);
    glLightfv(GL_LIGHT1, GL_POSITION, p1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, d1);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);
    glEnable(GL_CULL_FACE);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, front);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back);

    at(-1.6f, 0.7f, 20.0f); /* both lights */
    patch(0);
    glLoadIdentity();        /* GL_LIGHT0 moved: its position under another modelview */
    glTranslatef(0.5f, 0.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, lightW ? p0movedW : p0moved);
    at(0.0f, 0.7f, 0.0f);
    patch(0);
    glDisable(GL_LIGHT1);    /* one light off for one object */
    at(1.6f, 0.7f, -20.0f);
    patch(0);
    glEnable(GL_LIGHT1);
    glDisable(GL_LIGHTING);  /* an unlit object: its vertex colours */
    at(-1.6f, -0.7f, 0.0f);
    patch(1);
    glEnable(GL_LIGHTING);
    glCullFace(GL_FRONT);    /* culled differently: a patch turned away shows its back faces */
    at(0.0f, -0.7f, 160.0f);
    patch(0);
    glCullFace(GL_BACK);
    glDisable(GL_CULL_FACE); /* two-sided lighting for one object, seen from behind */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    at(1.6f, -0.7f, 200.0f);
    patch(0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glEnable(GL_CULL_FACE);
    /* Lighting on and no light enabled for one object: the emission and the ambient terms alone. */
    static const GLfloat emission[4] = {0.15f, 0.05f, 0.3f, 1.0f};
    glDisable(GL_LIGHT0);
    glDisable(GL_LIGHT1);
    glMaterialfv(GL_FRONT, GL_EMISSION, emission);
    glLoadIdentity();
    glTranslatef(2.45f, 0.0f, -6.0f);
    glScalef(0.8f, 0.35f, 1.0f);
    patch(0);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);

    /* The overlay: a second projection, pixel space, in front of the scene. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, kTraceWidth, 0.0, kTraceHeight, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(285.0f, 205.0f, 5.0f);
    glScalef(50.0f, 50.0f, 1.0f);
    patch(0);
}

int main(int argc, char** argv) { return trace_glx_run("trace_lights_between", draw, argc, argv); }
