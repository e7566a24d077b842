/* Materials: glColorMaterial (GL_DIFFUSE on the front, then GL_AMBIENT_AND_DIFFUSE) with per-vertex colours,
 * and glMaterial inside glBegin between quads and between triangles, two lights, lit and smooth. */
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

static void draw(int frame, int argc, char** argv) {
    (void)frame;
    (void)argc;
    (void)argv;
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
