/* User clip planes (GL 2.1 section 2.12): glClipPlane under a rotated, translated modelview (GL stores the plane
 * times its inverse), one, two and three planes at once on lit, smooth-shaded grids under a perspective projection,
 * a plane set inside a display list, planes kept across a projection change (GL re-derives their clip-space form),
 * lines and points clipped, glPushAttrib(GL_TRANSFORM_BIT) restoring the planes and GL_ENABLE_BIT their
 * switches, and a last draw with none. */
#include "trace_glx.h"

#include <math.h>

static void grid(float size, int n) {
    for (int j = 0; j < n; ++j) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= n; ++i)
            for (int k = 0; k < 2; ++k) {
                const float u = (float)i / (float)n - 0.5f, v = (float)(j + k) / (float)n - 0.5f;
                glColor3f(0.5f + u, 0.6f - 0.5f * v, 0.4f + 0.5f * u * v);
                glNormal3f(0.3f * u, 0.3f * v, 1.0f);
                glVertex3f(size * u, size * v, 0.3f * sinf(5.0f * u) * cosf(4.0f * v));
            }
        glEnd();
    }
}

static void drawClip(int frame, int argc, char** argv) {
    (void)argc;
    (void)argv;
    trace_frame_start_frustum(30.0);
    static const GLfloat light[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_COLOR_MATERIAL);
    const float spin = 15.0f + 6.0f * (float)frame;

    /* 1. One plane, given under a rotated and translated modelview. */
    static const GLdouble diagonal[4] = {1.0, 0.6, 0.0, 0.1};
    glPushMatrix();
    glTranslatef(-1.5f, 0.9f, -5.0f);
    glRotatef(spin, 0.0f, 0.0f, 1.0f);
    glClipPlane(GL_CLIP_PLANE0, diagonal);
    glEnable(GL_CLIP_PLANE0);
    glRotatef(-20.0f, 1.0f, 0.0f, 0.0f);
    grid(1.6f, 10);
    glPopMatrix();

    /* 2. Two planes (a slab), one set in a display list, plane 3 with 0 and 1 off. */
    static const GLdouble top[4] = {0.0, -1.0, 0.2, 0.35}, bottom[4] = {0.1, 1.0, 0.0, 0.3};
    glDisable(GL_CLIP_PLANE0);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glClipPlane(GL_CLIP_PLANE3, top);
    glEndList();
    glPushMatrix();
    glTranslatef(0.0f, 0.9f, -5.0f);
    glCallList(list);
    glClipPlane(GL_CLIP_PLANE2, bottom);
    glEnable(GL_CLIP_PLANE2);
    glEnable(GL_CLIP_PLANE3);
    glRotatef(spin, 0.3f, 1.0f, 0.0f);
    grid(1.6f, 10);
    glPopMatrix();
    glDeleteLists(list, 1);

    /* 3. Three planes, inside glPushAttrib(GL_TRANSFORM_BIT | GL_ENABLE_BIT): a wedge. */
    static const GLdouble a[4] = {1.0, 0.0, 0.0, 0.2}, b[4] = {-0.5, 1.0, 0.0, 0.3}, c[4] = {-0.3, -1.0, 0.2, 0.4};
    glPushAttrib(GL_TRANSFORM_BIT | GL_ENABLE_BIT);
    glPushMatrix();
    glTranslatef(1.5f, 0.9f, -5.0f);
    glClipPlane(GL_CLIP_PLANE0, a);
    glClipPlane(GL_CLIP_PLANE1, b);
    glClipPlane(GL_CLIP_PLANE4, c);
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE1);
    glEnable(GL_CLIP_PLANE4);
    glDisable(GL_CLIP_PLANE2);
    glDisable(GL_CLIP_PLANE3);
    glRotatef(-spin, 0.0f, 1.0f, 0.2f);
    grid(1.6f, 10);
    glPopMatrix();
    glPopAttrib(); /* planes 2 and 3 on again, 0, 1, 4 off */

    /* 4. A plane across a projection change (given before it, under the identity modelview): a narrower frustum,
     *    lines and points clipped; plane 3 off. */
    static const GLdouble low[4] = {0.3, 1.0, 0.0, 0.95};
    glDisable(GL_CLIP_PLANE3);
    glClipPlane(GL_CLIP_PLANE2, low);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.45, 0.45, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glDisable(GL_LIGHTING);
    glPushMatrix();
    glTranslatef(-0.8f, -0.8f, -4.0f);
    glLineWidth(2.0f);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 30; ++i) {
        glColor3f(1.0f, 0.3f + 0.02f * (float)i, 0.2f);
        glVertex3f(-1.2f + 0.08f * (float)i, -0.5f + 1.2f * sinf(0.4f * (float)i), 0.0f);
    }
    glEnd();
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 30; ++i) {
        glColor3f(0.2f, 1.0f, 0.4f);
        glVertex3f(-1.2f + 0.08f * (float)i, -0.6f + 1.2f * cosf(0.4f * (float)i), 0.0f);
    }
    glEnd();
    glPopMatrix();
    glEnable(GL_LIGHTING);
    glPushMatrix();
    glTranslatef(1.0f, -0.9f, -4.5f);
    glRotatef(spin, 1.0f, 0.0f, 0.0f);
    grid(1.4f, 8);
    glPopMatrix();
    glDisable(GL_CLIP_PLANE2);
    glDisable(GL_CLIP_PLANE3);
    /* 5. A draw with no plane after the first ones had some (its node block says none). */
    glPushMatrix();
    glTranslatef(-1.9f, -1.2f, -5.0f);
    grid(0.8f, 4);
    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    glLineWidth(1.0f);
    glPointSize(1.0f);
}

int main(int argc, char** argv) { return trace_glx_run("trace_clip", drawClip, argc, argv); }
