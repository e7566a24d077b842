/* The matrix stacks: glLoadMatrix f and d, glMultMatrix f and d, push/pop, translate/rotate/scale f and d,
 * the projection from glOrtho then multiplied by a glMultMatrixd, lit quads whose normals the matrices turn. */
#include "trace_glx.h"

static void quad(void) {
    glBegin(GL_QUADS);
    glNormal3f(0.1f, 0.2f, 1.0f);
    glVertex3f(-12, -12, 0); glVertex3f(12, -11, 0); glNormal3f(-0.3f, 0.1f, 0.9f); glVertex3f(11, 12, 0); glVertex3f(-12, 11, 0);
    glEnd();
}

static void draw(int frame, int argc, char** argv) {
    (void)argc;
    (void)argv;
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
