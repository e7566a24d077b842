/* The matrix stacks: glLoadMatrix f and d, glMultMatrix f and d, push/pop, translate/rotate/scale f and d,
 * the projection from glOrtho then multiplied by a glMultMatrixd, lit quads whose normals the matrices turn.
 * `trace_matrices mirrored`: quads under mirrored modelviews (negative determinant) and not, with two-sided
 * lighting, then with back faces culled under glFrontFace GL_CCW and GL_CW (GL judges facing in the window). */
#include "trace_glx.h"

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
}

static void draw(int frame, int argc, char** argv) {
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
