/* Every glBegin primitive that becomes triangles (triangles, strips, fans, quads, quad strips, polygons),
 * smooth and flat, drawn immediately and from a display list, each vertex its own colour, lighting off: the
 * interpolated colours and the flat (provoking-vertex) colours show how Mesa splits each primitive. (Lines and
 * points: trace_lines.c.) */
#include "trace_glx.h"

static void colour(int i) {
    /* Distinct colours with fractional parts, so a different split or provoking vertex changes pixels. */
    glColor3f((float)((i * 53) % 256) / 255.0f, (float)((i * 97 + 40) % 256) / 255.0f,
              (float)((i * 151 + 90) % 256) / 255.0f);
}

/* One cell of 40x56 pixels at (x, y): the mode drawn with n vertices on an irregular convex outline. */
static void cell(GLenum mode, float x, float y) {
    static const float ring[8][2] = {{2, 3}, {37, 1}, {39, 20}, {33, 52}, {20, 55}, {4, 47}, {1, 30}, {1.5f, 12}};
    static const float zig[8][2] = {{1, 2}, {38, 5}, {3, 17}, {36, 21}, {2, 33}, {39, 38}, {5, 52}, {37, 55}};
    glBegin(mode);
    for (int i = 0; i < 8; ++i) {
        const float* v = (mode == GL_TRIANGLE_STRIP || mode == GL_QUAD_STRIP || mode == GL_TRIANGLES) ? zig[i] : ring[i];
        colour(i + (int)mode * 8);
        glVertex3f(x + v[0], y + v[1], 0.0f);
    }
    if (mode == GL_QUADS || mode == GL_TRIANGLES) { /* a second primitive, not sharing vertices */
        colour(99);
        glVertex2f(x + 10.0f, y + 30.0f);
        colour(7);
        glVertex2f(x + 30.0f, y + 28.0f);
        colour(123);
        glVertex2f(x + 33.0f, y + 45.0f);
        colour(200);
        glVertex2f(x + 8.0f, y + 50.0f);
    }
    glEnd();
}

static const GLenum kModes[6] = {GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};

static void draw(int frame, int argc, char** argv) {
    (void)frame;
    (void)argc;
    (void)argv;
    trace_frame_start();
    static GLuint lists = 0;
    if (!lists) {
        lists = glGenLists(2);
        for (int flat = 0; flat < 2; ++flat) {
            glNewList(lists + (GLuint)flat, GL_COMPILE);
            glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
            for (int m = 0; m < 6; ++m) cell(kModes[m], 10.0f + 50.0f * (float)m, flat ? 60.0f : 0.0f);
            glEndList();
        }
    }
    /* Rows 0-1: smooth, flat from display lists; rows 2-3: smooth, flat immediate. */
    glCallList(lists);
    glCallList(lists + 1);
    for (int flat = 0; flat < 2; ++flat) {
        glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
        for (int m = 0; m < 6; ++m) cell(kModes[m], 10.0f + 50.0f * (float)m, flat ? 180.0f : 120.0f);
    }
}

int main(int argc, char** argv) { return trace_glx_run("trace_primitives", draw, argc, argv); }
