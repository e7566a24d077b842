/* glVertex, glNormal and glColor in every form lampa takes: glVertex{2,3,4}{s,i,f,d}[v],
 * glNormal3{b,s,i,f,d}[v], glColor{3,4}{b,s,i,f,d,ub,us,ui}[v]; lit with colour material (ambient and
 * diffuse) so both the colour and the normal conversions show, one triangle per form. */
#include "trace_glx.h"

static int cellNo;

/* The next 24x24 cell; the triangle's three vertices come from the caller. */
static void origin(float* x, float* y) {
    *x = 8.0f + (float)(cellNo % 12) * 26.0f;
    *y = 8.0f + (float)(cellNo / 12) * 28.0f;
    ++cellNo;
}

/* `trace_vertex_forms rect`: glRect in each argument form, reversed corners, lit by a positional light with a
 * local viewer (so the quad's split shows), immediate and in a display list. */
static void drawRects(int frame) {
    static const GLfloat pos[4] = {120.0f, 90.0f, 60.0f, 1.0f};
    trace_frame_start();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.01f);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glNormal3f(0.1f, 0.2f, 1.0f);
    glColor3f(0.9f, 0.6f, 0.2f);
    glRectf(10.5f, 10.25f, 90.0f, 70.0f);
    glColor3f(0.2f, 0.7f, 0.9f);
    glRecti(100, 10, 190, 75);
    static const GLshort s1[2] = {200, 12}, s2[2] = {300, 80};
    glRectsv(s1, s2);
    static const GLdouble d1[2] = {95.5, 170.0}, d2[2] = {10.25, 100.5}; /* reversed: the back face */
    glRectdv(d1, d2);
    if (frame == 0) {
        glNewList(1, GL_COMPILE);
        glColor3f(0.8f, 0.3f, 0.7f);
        glRectd(110.0, 100.0, 230.0, 200.0);
        glEndList();
    }
    glCallList(1);
    glRecti(310, 230, 240, 120); /* reversed both ways: the front face again */
}

/* Part of `trace_vertex_forms colours`: lines and a triangle of one unlit colour, 0.1 and 0.5 (x 255 lands on .5, where
 * interpolating equal colours rounds either way), in perspective. Where Mesa keeps the colour out of its vertices
 * the fragment program reads the current colour itself (exact); where the colour is stored per vertex it is
 * interpolated. Which one each strip gets (vbo_format.h), as measured: */
static void oneColourStrip(int row, int perVertex, float blue) {
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 24; ++i) {
        if (perVertex) glColor3f(0.1f, 0.5f, blue);
        glVertex3f(-6.0f + 0.9f * (float)i, 4.5f - 0.8f * (float)row + 0.2f * (float)(i % 3), -6.0f - 1.7f * (float)i);
    }
    glEnd();
}

static void drawOneColour(int frame) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8, 0.8, -0.6, 0.6, 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    const float b = 0.3f + 0.1f * (float)frame;
    oneColourStrip(0, 1, b);                               /* per vertex */
    glColor3f(0.1f, 0.5f, b);
    oneColourStrip(1, 0, b);                               /* in the format still: per vertex */
    glTranslatef(0, 0, 0);
    glColor3f(0.1f, 0.5f, b);
    oneColourStrip(2, 0, b);                               /* flushed: the current colour */
    oneColourStrip(3, 1, b);
    glShadeModel(GL_SMOOTH);                                /* unchanged: no flush */
    glPushMatrix();
    glPopMatrix();                                          /* the same matrix: no flush */
    oneColourStrip(4, 0, b);                               /* per vertex */
    glNormal3f(0, 1, 0);                                    /* not in the format, 24 buffered: a new format */
    oneColourStrip(5, 0, b);                               /* the current colour */
    oneColourStrip(6, 1, b);
    glFlush();
    oneColourStrip(7, 0, b);                               /* the current colour */
    if (frame == 0) {
        glNewList(1, GL_COMPILE);
        oneColourStrip(8, 1, b);
        oneColourStrip(9, 0, b);                           /* merged with the strip before: per vertex */
        glColor3f(0.1f, 0.5f, b);
        oneColourStrip(10, 0, b);                          /* after a list entry of its own: the current colour */
        glEndList();
    }
    glCallList(1);
    glColor3f(0.1f, 0.5f, b);
    glBegin(GL_TRIANGLES);                                  /* the current colour */
    glVertex3f(-5.0f, -4.5f, -6.0f); glVertex3f(8.0f, -5.0f, -40.0f); glVertex3f(-1.0f, -2.5f, -20.0f);
    glEnd();
    glBegin(GL_TRIANGLES);                                  /* per vertex */
    glColor3f(0.1f, 0.5f, b); glVertex3f(-6.0f, -1.0f, -6.0f);
    glColor3f(0.1f, 0.5f, b); glVertex3f(9.0f, -1.5f, -40.0f);
    glColor3f(0.1f, 0.5f, b); glVertex3f(0.0f, 1.0f, -20.0f);
    glEnd();
    glEnable(GL_DEPTH_TEST);
}

/* `trace_vertex_forms colours`: colour components outside [0, 1] (GL keeps the current colour unclamped and
 * clamps each vertex's colour before interpolation, GL 2.1 section 2.14.9), immediate and from a client array,
 * smooth and flat, a line and a point; lit without colour material (the colour unused); lit with colour
 * material (the colour is the material, unclamped); then drawOneColour. */
static void drawColours(int frame) {
    trace_frame_start();
    glBegin(GL_TRIANGLES);
    glColor3f(2.0f, -1.0f, 0.5f); glVertex2f(10, 10);
    glColor3f(-0.5f, 3.0f, 0.25f + 0.1f * (float)frame); glVertex2f(150, 10);
    glColor4f(0.5f, 0.5f, 1.5f, -2.0f); glVertex2f(80, 110);
    glEnd();
    static const GLfloat verts[6] = {170, 10, 310, 10, 240, 110};
    static const GLfloat cols[9] = {1.8f, 0.2f, -0.3f, 0.1f, -4.0f, 2.5f, 0.6f, 1.0001f, 0.4f};
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, verts);
    glColorPointer(3, GL_FLOAT, 0, cols);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glShadeModel(GL_FLAT);
    glColor3f(5.0f, 0.3f, -5.0f);
    glRectf(10, 130, 100, 220);
    glShadeModel(GL_SMOOTH);
    glLineWidth(3);
    glBegin(GL_LINES);
    glColor3f(-1, 2, 2); glVertex2f(110, 130);
    glColor3f(2, -1, 0.5f); glVertex2f(200, 220);
    glEnd();
    glLineWidth(1);
    glPointSize(6);
    glBegin(GL_POINTS);
    glColor3f(1.5f, 1.5f, -0.5f); glVertex2f(150.5f, 200.5f);
    glEnd();
    glPointSize(1);
    static const GLfloat pos[4] = {0.2f, 0.4f, 1.0f, 0.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glNormal3f(0, 0, 1);
    glColor3f(4, 4, -4);
    glRectf(220, 130, 310, 160);
    glEnable(GL_COLOR_MATERIAL);  /* GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE: the material is the colour */
    glNormal3f(-0.6f, -0.3f, 0.3f);  /* nearly edge-on to the light: the lit colour stays below 1 */
    glBegin(GL_TRIANGLES);
    glColor3f(1.6f, 0.3f, -0.4f); glVertex2f(220, 170);
    glColor3f(0.2f, 2.5f + 0.1f * (float)frame, 0.5f); glVertex2f(310, 170);
    glColor4f(0.7f, -0.2f, 3.0f, 1.5f); glVertex2f(265, 225);
    glEnd();
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    drawOneColour(frame);
}

static void draw(int frame, int argc, char** argv) {
    if (argc > 1 && argv[1][0] == 'r') {
        drawRects(frame);
        return;
    }
    if (argc > 1 && argv[1][0] == 'c') {
        drawColours(frame);
        return;
    }
    trace_frame_start();
    static const GLfloat pos[4] = {0.2f, 0.4f, 1.0f, 0.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    cellNo = 0;
    float x, y;
    glBegin(GL_TRIANGLES);
    /* Vertex forms (colour and normal fixed). */
    glColor3f(0.6f, 0.5f, 0.4f);
    glNormal3f(0.1f, 0.2f, 0.95f);
    origin(&x, &y); glVertex2s((GLshort)x, (GLshort)y); glVertex2s((GLshort)x + 22, (GLshort)y + 3); glVertex2s((GLshort)x + 5, (GLshort)y + 24);
    origin(&x, &y); glVertex2i((GLint)x, (GLint)y); glVertex2i((GLint)x + 22, (GLint)y + 3); glVertex2i((GLint)x + 5, (GLint)y + 24);
    origin(&x, &y); glVertex2f(x + 0.3f, y); glVertex2f(x + 22.7f, y + 3); glVertex2f(x + 5, y + 24.1f);
    origin(&x, &y); glVertex2d(x + 0.3, y); glVertex2d(x + 22.7, y + 3); glVertex2d(x + 5, y + 24.1);
    origin(&x, &y); glVertex3s((GLshort)x, (GLshort)y, 1); glVertex3s((GLshort)x + 22, (GLshort)y + 3, 1); glVertex3s((GLshort)x + 5, (GLshort)y + 24, 1);
    origin(&x, &y); glVertex3i((GLint)x, (GLint)y, 1); glVertex3i((GLint)x + 22, (GLint)y + 3, 1); glVertex3i((GLint)x + 5, (GLint)y + 24, 1);
    origin(&x, &y); glVertex3d(x + 0.3, y, 0.5); glVertex3d(x + 22.7, y + 3, 0.5); glVertex3d(x + 5, y + 24.1, 0.5);
    origin(&x, &y); glVertex4f(x + 0.3f, y, 0, 1); glVertex4f(x + 22.7f, y + 3, 0, 1); glVertex4f(x + 5, y + 24.1f, 0, 1);
    origin(&x, &y); glVertex4d(x + 0.3, y, 0, 1); glVertex4d(x + 22.7, y + 3, 0, 1); glVertex4d(x + 5, y + 24.1, 0, 1);
    origin(&x, &y); glVertex4s((GLshort)x, (GLshort)y, 0, 1); glVertex4s((GLshort)x + 22, (GLshort)y + 3, 0, 1); glVertex4s((GLshort)x + 5, (GLshort)y + 24, 0, 1);
    origin(&x, &y); glVertex4i((GLint)x, (GLint)y, 0, 1); glVertex4i((GLint)x + 22, (GLint)y + 3, 0, 1); glVertex4i((GLint)x + 5, (GLint)y + 24, 0, 1);
    {
        origin(&x, &y);
        const GLshort s2[3][2] = {{(GLshort)x, (GLshort)y}, {(GLshort)(x + 22), (GLshort)(y + 3)}, {(GLshort)(x + 5), (GLshort)(y + 24)}};
        const GLint i3[3][3] = {{(GLint)x, (GLint)y, 0}, {(GLint)x + 22, (GLint)y + 3, 0}, {(GLint)x + 5, (GLint)y + 24, 0}};
        const GLfloat f4[3][4] = {{x, y, 0, 1}, {x + 22.5f, y + 3, 0, 1}, {x + 5, y + 24.5f, 0, 1}};
        glVertex2sv(s2[0]); glVertex3iv(i3[1]); glVertex4fv(f4[2]);
        origin(&x, &y);
    }
    glEnd();
    glBegin(GL_TRIANGLES);
    {
        const GLdouble d3[3][3] = {{x, y, 0}, {x + 22.5, y + 3, 0}, {x + 5, y + 24.5, 0}};
        const GLfloat f3[3] = {x + 11, y + 12, 0};
        const GLdouble d4[4] = {x + 20, y + 20, 0, 1};
        const GLint i2[2] = {(GLint)x + 2, (GLint)y + 20};
        const GLshort s3[3] = {(GLshort)(x + 12), (GLshort)(y + 1), 0};
        const GLshort s4[4] = {(GLshort)(x + 24), (GLshort)(y + 10), 0, 1};
        const GLint i4[4] = {(GLint)x + 3, (GLint)y + 26, 0, 1};
        const GLdouble d2[2] = {x + 20.5, y + 25};
        glVertex3dv(d3[0]); glVertex3fv(f3); glVertex4dv(d4);
        glVertex2iv(i2); glVertex3sv(s3); glVertex4sv(s4);
        glVertex4iv(i4); glVertex2dv(d2); glVertex2f(x + 1, y + 1);
    }
    /* Normal forms (colour fixed). */
    origin(&x, &y); glNormal3b(20, -40, 100); glVertex2f(x, y); glNormal3b(-128, 5, 127); glVertex2f(x + 22, y + 3); glNormal3b(0, 0, 90); glVertex2f(x + 5, y + 24);
    origin(&x, &y); glNormal3s(3000, -9000, 30000); glVertex2f(x, y); glNormal3s(-32768, 0, 32767); glVertex2f(x + 22, y + 3); glNormal3s(0, 1, 20000); glVertex2f(x + 5, y + 24);
    origin(&x, &y); glNormal3i(200000000, -400000000, 2000000000); glVertex2f(x, y); glNormal3i(-2147483647 - 1, 0, 2147483647); glVertex2f(x + 22, y + 3); glNormal3i(0, 7, 1500000000); glVertex2f(x + 5, y + 24);
    origin(&x, &y); glNormal3d(0.1, -0.3, 0.9); glVertex2f(x, y); glNormal3d(-0.5, 0.1, 0.8); glVertex2f(x + 22, y + 3); glNormal3f(0.3f, 0.3f, 0.9f); glVertex2f(x + 5, y + 24);
    {
        const GLbyte b[3] = {10, 30, 110};
        const GLshort s[3] = {-5000, 2000, 28000};
        const GLint i[3] = {300000000, 100000000, 1900000000};
        origin(&x, &y); glNormal3bv(b); glVertex2f(x, y); glNormal3sv(s); glVertex2f(x + 22, y + 3); glNormal3iv(i); glVertex2f(x + 5, y + 24);
        const GLfloat f[3] = {-0.2f, -0.2f, 0.9f};
        const GLdouble d[3] = {0.25, -0.1, 0.95};
        origin(&x, &y); glNormal3fv(f); glVertex2f(x, y); glNormal3dv(d); glVertex2f(x + 22, y + 3); glNormal3f(0, 0, 1); glVertex2f(x + 5, y + 24);
    }
    /* Colour forms (normal fixed). */
    glNormal3f(0.1f, 0.2f, 0.95f);
    origin(&x, &y); glColor3b(100, 50, 20); glVertex2f(x, y); glColor3b(10, 127, 60); glVertex2f(x + 22, y + 3); glColor3b(30, 90, 126); glVertex2f(x + 5, y + 24);
    origin(&x, &y); glColor3s(30000, 10000, 2000); glVertex2f(x, y); glColor3s(1, 32767, 16000); glVertex2f(x + 22, y + 3); glColor3s(5000, 20000, 32000); glVertex2f(x + 5, y + 24);
    origin(&x, &y); glColor3i(2000000000, 700000000, 100000000); glVertex2f(x, y); glColor3i(5, 2147483647, 1000000000); glVertex2f(x + 22, y + 3); glColor3i(300000000, 900000000, 2100000000); glVertex2f(x + 5, y + 24);
    origin(&x, &y); glColor3d(0.1, 0.5, 0.9); glVertex2f(x, y); glColor3ub(200, 100, 7); glVertex2f(x + 22, y + 3); glColor3us(60000, 1000, 33333); glVertex2f(x + 5, y + 24);
    origin(&x, &y); glColor3ui(4000000000u, 100u, 2000000000u); glVertex2f(x, y); glColor4b(20, 40, 60, 127); glVertex2f(x + 22, y + 3); glColor4s(9000, 18000, 27000, 32767); glVertex2f(x + 5, y + 24);
    origin(&x, &y); glColor4i(1000000000, 1500000000, 500000000, 2147483647); glVertex2f(x, y); glColor4d(0.3, 0.6, 0.2, 1.0); glVertex2f(x + 22, y + 3); glColor4ub(10, 220, 130, 255); glVertex2f(x + 5, y + 24);
    origin(&x, &y); glColor4us(100, 40000, 65535, 65535); glVertex2f(x, y); glColor4ui(3000000000u, 1500000000u, 750000000u, 4294967295u); glVertex2f(x + 22, y + 3); glColor4f(0.49999997f, 0.25f, 0.75f, 1.0f); glVertex2f(x + 5, y + 24);
    {
        const GLbyte b[4] = {90, 10, 50, 127};
        const GLshort s[3] = {1000, 31000, 12000};
        const GLint i[4] = {1800000000, 200000000, 900000000, 2147483647};
        const GLfloat f[3] = {0.33f, 0.66f, 0.99f};
        const GLdouble d[4] = {0.7, 0.1, 0.4, 1.0};
        const GLubyte ub[3] = {250, 128, 1};
        const GLushort us[4] = {12345, 54321, 30000, 65535};
        const GLuint ui[3] = {123456789u, 3456789012u, 4000000000u};
        origin(&x, &y); glColor4bv(b); glVertex2f(x, y); glColor3sv(s); glVertex2f(x + 22, y + 3); glColor4iv(i); glVertex2f(x + 5, y + 24);
        origin(&x, &y); glColor3fv(f); glVertex2f(x, y); glColor4dv(d); glVertex2f(x + 22, y + 3); glColor3ubv(ub); glVertex2f(x + 5, y + 24);
        origin(&x, &y); glColor4usv(us); glVertex2f(x, y); glColor3uiv(ui); glVertex2f(x + 22, y + 3); glColor3bv(b); glVertex2f(x + 5, y + 24);
        const GLint i3[3] = {1, 2000000000, 1000000000};
        const GLshort s4[4] = {32767, 0, 16000, 32767};
        const GLfloat f4[4] = {0.2f, 0.4f, 0.6f, 1.0f};
        const GLdouble d3[3] = {0.9, 0.8, 0.05};
        const GLubyte ub4[4] = {3, 130, 250, 255};
        const GLushort us3[3] = {65535, 32768, 1};
        const GLuint ui4[4] = {1u, 2147483648u, 4294967295u, 4294967295u};
        origin(&x, &y); glColor3iv(i3); glVertex2f(x, y); glColor4sv(s4); glVertex2f(x + 22, y + 3); glColor4fv(f4); glVertex2f(x + 5, y + 24);
        origin(&x, &y); glColor3dv(d3); glVertex2f(x, y); glColor4ubv(ub4); glVertex2f(x + 22, y + 3); glColor3usv(us3); glVertex2f(x + 5, y + 24);
        origin(&x, &y); glColor4uiv(ui4); glVertex2f(x, y); glColor3f(1, 1, 1); glVertex2f(x + 22, y + 3); glColor3f(0, 0, 0); glVertex2f(x + 5, y + 24);
    }
    glEnd();
}

int main(int argc, char** argv) { return trace_glx_run("trace_vertex_forms", draw, argc, argv); }
