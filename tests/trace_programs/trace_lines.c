/* Lines and points, as a GL 1.x program draws them: GL_LINES, GL_LINE_STRIP and GL_LINE_LOOP at every
 * angle with glLineWidth 1, 2, 3, 4.5 and 7 (and 0.5, which GL clamps to 1), glLineStipple with several
 * factors and patterns (the counter reset per segment of GL_LINES and carried along a strip and a loop's
 * closing segment), smooth and flat shading (the provoking vertex is each segment's last), lit lines (one
 * normal per vertex), glDrawArrays and glDrawElements of lines, lines in a display list, lines under a
 * perspective projection against a depth-tested quad. `trace_lines points`: GL_POINTS with glPointSize 1,
 * 2, 3, 4.5 (rounded to 4), 6 and 0.25 (clamped to 1) at fractional positions, lit and unlit, from arrays;
 * wide points whose vertex lies just outside the view volume (clipped) or just inside; then a triangle, points,
 * smooth points and a line strip through two viewports inside the window, a masked glClear between them. */
#include "trace_glx.h"

#include <math.h>

static void fan(float cx, float cy, float radius, float width, int frame) {
    glLineWidth(width);
    glBegin(GL_LINES);
    for (int k = 0; k < 16; ++k) {
        const float a = 0.13f + 0.0123f * (float)frame + (float)k * 3.14159265f / 8.0f;
        glColor3f(1.0f, 0.06f * (float)k, 0.2f);
        glVertex2f(cx + 0.3f, cy + 0.7f);
        glColor3f(0.1f, 0.5f, 1.0f - 0.05f * (float)k);
        glVertex2f(cx + radius * cosf(a), cy + radius * sinf(a));
    }
    glEnd();
}

static void zigzag(GLenum mode, float x, float y, float step, float height, int count) {
    glBegin(mode);
    for (int i = 0; i < count; ++i) {
        glColor3f(0.2f + 0.04f * (float)i, 1.0f - 0.04f * (float)i, 0.3f);
        glVertex2f(x + step * (float)i + 0.25f, y + ((i & 1) ? height : 0.0f) + 0.4f);
    }
    glEnd();
}

static void drawLines(int frame) {
    trace_frame_start();
    /* Widths, every angle. */
    static const float widths[6] = {1.0f, 2.0f, 3.0f, 4.5f, 7.0f, 0.5f};
    for (int i = 0; i < 6; ++i) fan(28.0f + 52.0f * (float)i, 206.0f, 22.0f, widths[i], frame);
    glLineWidth(1.0f);
    /* Stipple: a strip, a loop and independent segments, each pattern restarting where GL restarts it. */
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0F0F);
    zigzag(GL_LINE_STRIP, 8.0f, 150.0f, 19.0f, 14.0f, 16);
    glLineStipple(1, 0x3333);
    glLineWidth(3.0f);
    zigzag(GL_LINE_STRIP, 8.0f, 124.0f, 19.0f, 10.0f, 16);
    glLineStipple(3, 0xF0A5);
    glLineWidth(1.0f);
    zigzag(GL_LINES, 8.0f, 104.0f, 19.0f, 12.0f, 16);
    glLineStipple(1, 0x00FF);
    glBegin(GL_LINE_LOOP);
    for (int k = 0; k < 7; ++k) {
        const float a = (float)k * 2.0f * 3.14159265f / 7.0f;
        glColor3f(1.0f, 0.5f, 0.1f * (float)k);
        glVertex2f(280.0f + 28.0f * cosf(a), 130.0f + 22.0f * sinf(a));
    }
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    /* Flat shading: each segment has its last vertex's colour. */
    glShadeModel(GL_FLAT);
    zigzag(GL_LINE_STRIP, 8.0f, 80.0f, 12.0f, 12.0f, 18);
    glShadeModel(GL_SMOOTH);
    /* Lit lines: a normal per vertex, GL_LIGHT0 and colour material. */
    static const GLfloat light[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_COLOR_MATERIAL);
    glLineWidth(2.0f);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 20; ++i) {
        const float a = (float)i * 0.4f;
        glNormal3f(cosf(a), sinf(a), 0.6f);
        glColor3f(0.9f, 0.7f, 0.3f);
        glVertex2f(230.0f + 4.0f * (float)i, 70.0f + 10.0f * sinf(a));
    }
    glEnd();
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    /* Arrays: glDrawArrays(GL_LINES) and glDrawElements(GL_LINE_STRIP). */
    static GLfloat pos[24];
    static const GLubyte order[8] = {0, 2, 4, 6, 7, 5, 3, 1};
    for (int i = 0; i < 8; ++i) {
        pos[3 * i] = 12.0f + 13.0f * (float)i + 0.5f;
        pos[3 * i + 1] = 20.0f + (float)((i * 7) % 5) * 6.0f + 0.2f * (float)frame;
        pos[3 * i + 2] = 0.0f;
    }
    glColor3f(0.8f, 0.8f, 1.0f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glDrawArrays(GL_LINES, 0, 8);
    glTranslatef(110.0f, 0.0f, 0.0f);
    glColor3f(1.0f, 0.8f, 0.4f);
    glDrawElements(GL_LINE_STRIP, 8, GL_UNSIGNED_BYTE, order);
    glDisableClientState(GL_VERTEX_ARRAY);
    glLoadIdentity();
    /* A display list of lines. */
    static GLuint list = 0;
    if (!list) {
        list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glLineWidth(2.0f);
        glColor3f(0.3f, 1.0f, 0.6f);
        glBegin(GL_LINE_LOOP);
        glVertex2f(0.0f, 0.0f); glVertex2f(30.0f, 4.0f); glVertex2f(26.0f, 30.0f); glVertex2f(3.0f, 24.0f);
        glEnd();
        glLineWidth(1.0f);
        glEndList();
    }
    glTranslatef(240.0f, 8.0f, 0.0f);
    glCallList(list);
    glLoadIdentity();
    /* Perspective lines through a depth-tested quad. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.55f, -0.1f, -3.0f);
    glRotatef(30.0f + (float)frame, 0.3f, 1.0f, 0.0f);
    glColor3f(0.4f, 0.4f, 0.45f);
    glBegin(GL_QUADS);
    glVertex3f(-0.3f, -0.3f, 0.0f); glVertex3f(0.3f, -0.3f, 0.0f); glVertex3f(0.3f, 0.3f, 0.0f); glVertex3f(-0.3f, 0.3f, 0.0f);
    glEnd();
    glLineWidth(2.0f);
    glBegin(GL_LINES);
    for (int k = 0; k < 9; ++k) {
        glColor3f(1.0f, 1.0f - 0.1f * (float)k, 0.1f * (float)k);
        glVertex3f(-0.5f, -0.4f + 0.1f * (float)k, -0.4f);
        glVertex3f(0.5f, -0.4f + 0.1f * (float)k, 0.4f);
    }
    glEnd();
    glLineWidth(1.0f);
}

/* `count` points of size 5 in a row from (20.3, y), each with its own normal (for the lit points). */
static void litPointRow(int count, float y) {
    glPointSize(5.0f);
    glBegin(GL_POINTS);
    for (int k = 0; k < count; ++k) {
        glNormal3f(cosf((float)k), sinf((float)k), 0.4f);
        glVertex2f(20.0f + 18.0f * (float)k + 0.3f, y + 0.55f * (float)k);
    }
    glEnd();
}

static void drawPoints(int frame) {
    trace_frame_start();
    static const float sizes[6] = {1.0f, 2.0f, 3.0f, 4.5f, 6.0f, 0.25f};
    for (int s = 0; s < 6; ++s) {
        glPointSize(sizes[s]);
        glBegin(GL_POINTS);
        for (int k = 0; k < 12; ++k) {
            glColor3f(1.0f, 0.08f * (float)k, 0.15f * (float)s);
            /* Fractional positions, every 4th at x on a pixel centre; no y on a pixel edge or centre (a tie of
             * odd or even widths, broken by the framebuffer convention: docs/trace-import.md "Lines and points"). */
            const float fx = (k % 4 == 0) ? 0.5f : 0.37f * (float)k + 0.011f * (float)frame;
            const float fy = (k % 4 == 0) ? 0.3f : 0.23f * (float)k + 0.05f;
            glVertex2f(20.0f + 50.0f * (float)s + (float)(k % 4) * 10.0f + fx, 200.0f - (float)(k / 4) * 12.0f + fy);
        }
        glEnd();
    }
    /* Lit points, two-sided lighting on (points are front-facing). */
    static const GLfloat light[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    litPointRow(16, 100.1f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glDisable(GL_LIGHTING);
    /* From an array, size 3. */
    static GLfloat pos[40];
    for (int i = 0; i < 20; ++i) {
        pos[2 * i] = 15.0f + 14.5f * (float)i;
        pos[2 * i + 1] = 50.3f + (float)((i * 3 + frame) % 7) * 2.0f;  /* never on a pixel edge */
    }
    glPointSize(3.0f);
    glColor3f(0.6f, 1.0f, 0.9f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glDrawArrays(GL_POINTS, 0, 20);
    glDisableClientState(GL_VERTEX_ARRAY);
    /* Size 6 with the centre just off each edge (nothing drawn: GL clips a point by its vertex) and just inside. */
    glPointSize(6.0f);
    glColor3f(1.0f, 1.0f, 0.2f);
    glBegin(GL_POINTS);
    glVertex2f(-0.6f, 120.3f); glVertex2f(1.4f, 140.3f); glVertex2f(320.4f, 120.3f); glVertex2f(318.6f, 140.3f);
    glVertex2f(100.3f, -0.7f); glVertex2f(120.3f, 1.6f); glVertex2f(100.3f, 240.5f); glVertex2f(120.3f, 238.4f);
    glEnd();
    /* At the eye (w = 0), behind it and beyond the far plane of a perspective projection (nothing drawn), and
     * one inside. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_POINTS);
    glVertex3f(0.0f, 0.0f, 0.0f);
    glVertex3f(0.1f, 0.05f, 2.0f);
    glVertex3f(0.5f, 0.2f, -60.0f);
    glVertex3f(-0.3f, 0.1f, -5.0f);
    glEnd();
    /* Two viewports inside the window (GL 2.1 section 2.11.1): a triangle, points, smooth points and a line
     * strip through each box, and between them a glClear under glColorMask, which ignores the viewport. */
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 100.0, 0.0, 80.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    for (int v = 0; v < 2; ++v) {
        if (v == 0) glViewport(10, 150, 130, 80);
        else glViewport(171, 23, 140, 85);
        glColor3f(0.3f, 0.6f + 0.2f * (float)v, 0.9f);
        glBegin(GL_TRIANGLES);
        glVertex2f(5.0f, 5.0f); glVertex2f(60.3f, 12.7f); glVertex2f(30.1f, 70.9f);
        glEnd();
        glColor3f(1.0f, 0.9f, 0.3f);
        glPointSize(4.0f);
        glBegin(GL_POINTS);
        for (int k = 0; k < 6; ++k) glVertex2f(70.0f + 4.1f * (float)k, 10.0f + 9.3f * (float)k);
        glEnd();
        glEnable(GL_POINT_SMOOTH);
        glPointSize(5.5f);
        glBegin(GL_POINTS);
        for (int k = 0; k < 5; ++k) glVertex2f(85.0f + 2.3f * (float)k, 60.0f - 7.7f * (float)k);
        glEnd();
        glDisable(GL_POINT_SMOOTH);
        glBegin(GL_LINE_STRIP);
        for (int k = 0; k < 5; ++k) glVertex2f(5.0f + 20.0f * (float)k, 40.0f + 13.0f * (float)(k % 2));
        glEnd();
        if (v == 0) {
            glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE);
            glClearColor(0.5f, 0.0f, 0.0f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        }
    }
    glViewport(0, 0, kTraceWidth, kTraceHeight);
    glEnable(GL_DEPTH_TEST);
    glPointSize(1.0f);
}

/* `trace_lines smooth`: GL_LINE_SMOOTH with source-alpha blending (GL 2.1 section 3.4.2: coverage as alpha),
 * every angle at widths 0.5, 1, 1.5, 2.5 and 4 over two backdrops, smooth strips, stippled and lit, and a
 * smooth line depth-tested against a quad; then GL_POINT_SMOOTH's points, blended (section 3.3.2). */
static void drawSmooth(int frame) {
    trace_frame_start();
    glColor3f(0.3f, 0.3f, 0.5f);
    glRectf(160, 0, 320, 240);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_LINE_SMOOTH);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    fan(55, 55, 45, 1, frame);
    fan(170, 55, 45, 1.5f, frame);
    fan(55, 180, 45, 2.5f, frame);
    fan(170, 180, 45, 4, frame);
    fan(115, 118, 20, 0.5f, frame);
    glLineWidth(1);
    zigzag(GL_LINE_STRIP, 235, 10, 11.3f, 50, 7);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x33FF);
    glLineWidth(2);
    zigzag(GL_LINE_STRIP, 235, 80, 9.7f, 60, 7);
    glDisable(GL_LINE_STIPPLE);
    static const GLfloat pos[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLineWidth(3);
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < 9; ++i) {
        const float a = 0.3f + (float)i * 0.7f;
        glNormal3f(cosf(a), sinf(a), 0.5f);
        glVertex2f(280.0f + 30.0f * cosf(a), 190.0f + 30.0f * sinf(a));
    }
    glEnd();
    glDisable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.8f, 0.8f, 0.8f);
    glBegin(GL_QUADS);
    glVertex3f(100, 200, 1); glVertex3f(150, 200, 1); glVertex3f(150, 235, 1); glVertex3f(100, 235, 1);
    glEnd();
    glColor3f(0.9f, 0.2f, 0.2f);
    glBegin(GL_LINES);
    glVertex3f(90, 205, 0); glVertex3f(160, 230, 2);  /* through the quad */
    glEnd();
    glLineWidth(1);
    glDisable(GL_LINE_SMOOTH);
    /* GL_POINT_SMOOTH (section 3.3.2): sizes 0.5 to 12 at fractional positions, opaque and translucent (llvmpipe
     * raises the alpha of the inner circle: docs/trace-import.md "Lines and points"), lit, and in perspective. */
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_POINT_SMOOTH);
    static const float sizes[8] = {0.5f, 1.0f, 2.0f, 2.5f, 3.0f, 4.5f, 7.3f, 12.0f};
    for (int s = 0; s < 8; ++s) {
        glPointSize(sizes[s]);
        glBegin(GL_POINTS);
        for (int k = 0; k < 6; ++k) {
            glColor4f(1.0f, 0.15f * (float)k, 0.12f * (float)s, k < 3 ? 1.0f : 0.6f);
            glVertex2f(14.0f + 38.0f * (float)s + 0.37f * (float)k + 0.013f * (float)frame,
                       96.0f + 14.0f * (float)k + 0.29f * (float)s);
        }
        glEnd();
    }
    glEnable(GL_LIGHTING);
    litPointRow(10, 14.1f);
    glDisable(GL_LIGHTING);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glPointSize(6.5f);
    glBegin(GL_POINTS);
    for (int k = 0; k < 8; ++k) {
        glColor4f(0.2f, 1.0f, 0.5f, 0.7f);
        glVertex3f(-0.8f + 0.21f * (float)k, -0.5f + 0.03f * (float)k, -2.0f - 0.7f * (float)k);
    }
    glEnd();
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPointSize(1.0f);
    glDisable(GL_POINT_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
}

static void draw(int frame, int argc, char** argv) {
    if (argc > 1 && argv[1][0] == 'p') drawPoints(frame);
    else if (argc > 1 && argv[1][0] == 's') drawSmooth(frame);
    else drawLines(frame);
}

int main(int argc, char** argv) { return trace_glx_run("trace_lines", draw, argc, argv); }
