/* Client vertex arrays and the attribute stacks: glDrawArrays, glDrawElements and glDrawRangeElements over
 * triangles, strips, fans, quads (smooth and flat), quad strips and polygons, with GLfloat, GLdouble, GLint and
 * GLshort positions, GLubyte / GLushort / GLshort colours, GLbyte / GLshort / GLfloat normals, tightly packed
 * and interleaved (struct) strides, glInterleavedArrays, glArrayElement inside glBegin; and glPushAttrib /
 * glPopAttrib (and glPushClientAttrib) around state changes that would break the frame if they were not
 * undone. Lighting on (GL_LIGHT0, colour material), so that colours and normals from the arrays both show.
 * The frame's lights and switches are the same at every draw (per-draw state is not imported yet).
 * `trace_arrays vbo` draws from GL 1.5 buffer objects instead (drawFromBuffer);
 * `trace_arrays lists` draws arrays compiled into display lists (drawLists). */
#define GL_GLEXT_PROTOTYPES 1
#include <string.h>

#include "trace_glx.h"

/* An irregular convex outline and a zig-zag (strips), in pixels, integers so every type can hold them. */
static const int kRing[8][2] = {{2, 3}, {37, 1}, {39, 20}, {33, 52}, {20, 55}, {4, 47}, {1, 30}, {2, 12}};
static const int kZig[8][2] = {{1, 2}, {38, 5}, {3, 17}, {36, 21}, {2, 33}, {39, 38}, {5, 52}, {37, 55}};

static const int* outline(GLenum mode, int i) {
    return (mode == GL_TRIANGLE_STRIP || mode == GL_QUAD_STRIP || mode == GL_TRIANGLES) ? kZig[i] : kRing[i];
}

/* Colours with no simple relation between vertices, as bytes. */
static GLubyte channel(int i, int c) { return (GLubyte)((i * (53 + 44 * c) + 40 * c + 17) % 256); }

/* Byte normals tilted differently per vertex (normalised by GL as c / 127 for arrays). */
static GLbyte tilt(int i, int c) {
    static const GLbyte n[8][3] = {{10, -20, 120}, {-40, 5, 100}, {60, 30, 90}, {0, 0, 127},
                                   {-70, -10, 80}, {25, 60, 95}, {-5, 45, 110}, {80, -60, 70}};
    return n[i % 8][c];
}

static void cellFloat(GLenum mode, float x, float y) {
    /* GLfloat positions (size 3), GLubyte colours (size 4), GLfloat normals, stride 0. */
    GLfloat v[8][3], n[8][3];
    GLubyte c[8][4];
    for (int i = 0; i < 8; ++i) {
        v[i][0] = x + (float)outline(mode, i)[0] + 0.25f;
        v[i][1] = y + (float)outline(mode, i)[1] + 0.5f;
        v[i][2] = 0.0f;
        for (int k = 0; k < 3; ++k) n[i][k] = (float)tilt(i, k) / 127.0f;
        for (int k = 0; k < 4; ++k) c[i][k] = channel(i + (int)mode * 8, k);
    }
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, v);
    glNormalPointer(GL_FLOAT, 0, n);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, c);
    glDrawArrays(mode, 0, 8);
    glDisableClientState(GL_NORMAL_ARRAY);
}

static void cellDouble(GLenum mode, float x, float y) {
    /* GLdouble positions (size 2), GLubyte colours (size 3), GLbyte normals. */
    GLdouble v[8][2];
    GLubyte c[8][3];
    GLbyte n[8][3];
    for (int i = 0; i < 8; ++i) {
        v[i][0] = x + outline(mode, i)[0] + 0.1;
        v[i][1] = y + outline(mode, i)[1] + 0.3;
        for (int k = 0; k < 3; ++k) {
            c[i][k] = channel(i * 3 + (int)mode, k);
            n[i][k] = tilt(i, k);
        }
    }
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(2, GL_DOUBLE, 0, v);
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, c);
    glNormalPointer(GL_BYTE, 0, n);
    glDrawArrays(mode, 0, 8);
    glDisableClientState(GL_NORMAL_ARRAY);
}

static void cellInt(GLenum mode, int x, int y) {
    /* GLint positions (size 3), drawn from element 2 on (first = 2); GLubyte colours; the current normal. */
    GLint v[10][3];
    GLubyte c[10][4];
    for (int i = 0; i < 10; ++i) {
        const int* p = outline(mode, i < 2 ? 0 : i - 2);
        v[i][0] = x + p[0] + (i < 2 ? 100 : 0);
        v[i][1] = y + p[1];
        v[i][2] = 0;
        for (int k = 0; k < 4; ++k) c[i][k] = channel(i * 5 + (int)mode, k);
    }
    glVertexPointer(3, GL_INT, 0, v);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, c);
    glDrawArrays(mode, 2, 8);
}

static void cellShortElements(GLenum mode, short x, short y, GLenum indexType) {
    /* GLshort positions (size 2, stride 8: two shorts of padding), GLushort colours, drawn by glDrawElements
     * through an index list that visits the vertices out of order. */
    GLshort v[8][4];
    GLushort c[8][4];
    for (int i = 0; i < 8; ++i) {
        const int* p = outline(mode, i);
        v[7 - i][0] = (GLshort)(x + p[0]);
        v[7 - i][1] = (GLshort)(y + p[1]);
        v[7 - i][2] = v[7 - i][3] = 12345; /* padding the stride skips */
        for (int k = 0; k < 4; ++k) c[7 - i][k] = (GLushort)(channel(i * 7 + (int)mode, k) * 257 + 128);
    }
    static const GLubyte ub[8] = {7, 6, 5, 4, 3, 2, 1, 0};
    static const GLushort us[8] = {7, 6, 5, 4, 3, 2, 1, 0};
    static const GLuint ui[8] = {7, 6, 5, 4, 3, 2, 1, 0};
    glVertexPointer(2, GL_SHORT, 8, v);
    glColorPointer(4, GL_UNSIGNED_SHORT, 0, c);
    if (indexType == GL_UNSIGNED_BYTE) glDrawElements(mode, 8, GL_UNSIGNED_BYTE, ub);
    else if (indexType == GL_UNSIGNED_SHORT) glDrawElements(mode, 8, GL_UNSIGNED_SHORT, us);
    else glDrawRangeElements(mode, 0, 7, 8, GL_UNSIGNED_INT, ui);
}

/* An interleaved vertex: position, normal (GLshort, normalised by GL), colour (GLshort, normalised). */
struct Vertex {
    GLfloat position[3];
    GLshort normal[3];
    GLshort color[3];
};

static void cellInterleaved(GLenum mode, float x, float y) {
    struct Vertex v[8];
    for (int i = 0; i < 8; ++i) {
        v[i].position[0] = x + (float)outline(mode, i)[0];
        v[i].position[1] = y + (float)outline(mode, i)[1] + 0.75f;
        v[i].position[2] = 0.0f;
        for (int k = 0; k < 3; ++k) {
            v[i].normal[k] = (GLshort)(tilt(i + 3, k) * 258);
            v[i].color[k] = (GLshort)(channel(i * 11 + (int)mode, k) * 128 + 64);
        }
    }
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, sizeof(struct Vertex), v[0].position);
    glNormalPointer(GL_SHORT, sizeof(struct Vertex), v[0].normal);
    glColorPointer(3, GL_SHORT, sizeof(struct Vertex), v[0].color);
    glDrawArrays(mode, 0, 8);
    glDisableClientState(GL_NORMAL_ARRAY);
}

static void cellInterleavedArrays(GLenum mode, float x, float y, GLenum format) {
    /* glInterleavedArrays(GL_C4UB_V3F or GL_N3F_V3F): apitrace records the client-state calls it implies.
     * GL_N3F_V3F turns the colour array off; glPopClientAttrib turns it on again for the cells after. */
    struct {
        GLubyte c[4];
        GLfloat v[3];
    } cv[8];
    struct {
        GLfloat n[3];
        GLfloat v[3];
    } nv[8];
    for (int i = 0; i < 8; ++i) {
        for (int k = 0; k < 4; ++k) cv[i].c[k] = channel(i * 13 + (int)mode, k);
        for (int k = 0; k < 3; ++k) nv[i].n[k] = (float)tilt(i + 5, k) / 127.0f;
        cv[i].v[0] = nv[i].v[0] = x + (float)outline(mode, i)[0] + 0.5f;
        cv[i].v[1] = nv[i].v[1] = y + (float)outline(mode, i)[1];
        cv[i].v[2] = nv[i].v[2] = 0.0f;
    }
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    if (format == GL_C4UB_V3F) glInterleavedArrays(GL_C4UB_V3F, 0, cv);
    else glInterleavedArrays(GL_N3F_V3F, 0, nv);
    glDrawArrays(mode, 0, 8);
    glPopClientAttrib();
}

static void cellArrayElement(GLenum mode, float x, float y) {
    /* glArrayElement inside glBegin reads the arrays as they were at the last array draw (apitrace records the
     * bytes only at draws), so the same arrays are drawn once with glDrawArrays first, in the cell's other half. */
    GLfloat v[8][2];
    GLubyte c[8][4];
    for (int i = 0; i < 8; ++i) {
        v[i][0] = x + (float)outline(mode, i)[0] * 0.5f;
        v[i][1] = y + (float)outline(mode, i)[1];
        for (int k = 0; k < 4; ++k) c[i][k] = channel(i * 17 + (int)mode, k);
    }
    glVertexPointer(2, GL_FLOAT, 0, v);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, c);
    glDrawArrays(GL_TRIANGLES, 0, 8); /* two triangles; the last two elements are in the bytes recorded */
    glPushMatrix();
    glTranslatef(20.0f, 0.0f, 0.0f);
    glBegin(mode);
    for (int i = 7; i >= 0; --i) glArrayElement(i);
    glEnd();
    glPopMatrix();
}

static const GLenum kModes[6] = {GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};

/* `trace_arrays vbo`: GL 1.5 buffer objects as the source of the arrays and indices. One buffer holds interleaved
 * vertices (float positions, unsigned-byte colours, float normals: a stride and offsets), another GLshort
 * positions after 16 bytes of padding; an element buffer holds unsigned-short indices at an offset. Drawn with
 * glDrawArrays, glDrawElements and glDrawRangeElements, lit with colour material; glBufferSubData changes colours
 * between two draws of the same buffer; a buffer defined with no data and filled by glBufferSubData; client
 * memory again after glBindBuffer(0); a deleted buffer recreated under its name each frame. Mapped buffers:
 * glMapBuffer(GL_WRITE_ONLY) filled whole, glMapBufferRange of one vertex with GL_MAP_FLUSH_EXPLICIT_BIT between two
 * draws, indices written through a mapped element buffer (GL_READ_WRITE). */
struct BufferVertex {
    GLfloat position[3];
    GLubyte colour[4];
    GLfloat normal[3];
};

static void drawFromBuffer(int frame) {
    static GLuint buffers[4];
    trace_frame_start();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    if (frame == 0) glGenBuffers(4, buffers);
    struct BufferVertex v[12];
    for (int k = 0; k < 12; ++k) {
        const float x = 20.0f + 24.0f * (float)(k % 6), y = 30.0f + 50.0f * (float)(k / 6) + (float)((k * 7) % 11);
        v[k] = (struct BufferVertex){{x, y, 0.0f}, {(GLubyte)(40 + 18 * k), (GLubyte)(220 - 15 * k), (GLubyte)(90 + 11 * k), 255},
                                     {0.2f * (float)(k % 3) - 0.2f, 0.1f * (float)(k % 4), 1.0f}};
    }
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, sizeof(struct BufferVertex), (const void*)0);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(struct BufferVertex), (const void*)(3 * sizeof(GLfloat)));
    glNormalPointer(GL_FLOAT, sizeof(struct BufferVertex), (const void*)(3 * sizeof(GLfloat) + 4));
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 12);
    /* New colours for the first six vertices, the same buffer drawn again higher up. */
    for (int k = 0; k < 6; ++k) {
        const GLubyte c[4] = {(GLubyte)(250 - 30 * k), (GLubyte)(60 + 25 * k), 200, 255};
        glBufferSubData(GL_ARRAY_BUFFER, (GLintptr)(k * sizeof(struct BufferVertex) + 3 * sizeof(GLfloat)), 4, c);
    }
    glPushMatrix();
    glTranslatef(160.0f, 0.0f, 0.0f);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 6);
    glPopMatrix();
    /* Indices from an element buffer, 6 bytes in. */
    static const GLushort indices[] = {0xFFFF, 0xFFFF, 0xFFFF, 0, 6, 1, 7, 2, 8, 3, 9, 4, 10, 5, 11};
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
    glPushMatrix();
    glTranslatef(0.0f, 120.0f, 0.0f);
    glDrawElements(GL_QUAD_STRIP, 12, GL_UNSIGNED_SHORT, (const void*)6);
    glTranslatef(160.0f, 0.0f, 0.0f);
    glDrawRangeElements(GL_TRIANGLES, 0, 11, 9, GL_UNSIGNED_SHORT, (const void*)8);
    glPopMatrix();
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    /* GLshort positions 16 bytes into a buffer defined without data and filled by glBufferSubData. */
    const GLshort tri[6] = {250, 10, 310, 20, 280, 70};
    glBindBuffer(GL_ARRAY_BUFFER, buffers[2]);
    glBufferData(GL_ARRAY_BUFFER, 16 + sizeof tri, NULL, GL_DYNAMIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 16, sizeof tri, tri);
    glVertexPointer(2, GL_SHORT, 0, (const void*)16);
    glColor3f(0.9f, 0.7f, 0.2f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    /* Client memory again. */
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    static const GLfloat client[] = {250, 90, 310, 100, 280, 150};
    glVertexPointer(2, GL_FLOAT, 0, client);
    glColor3f(0.3f, 0.8f, 0.9f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableClientState(GL_VERTEX_ARRAY);
    /* Deleted: next frame's glBufferData gives the name a new store. */
    glDeleteBuffers(1, &buffers[2]);
    /* Mapped: positions written through glMapBuffer, one vertex moved through glMapBufferRange and drawn again,
     * indices through a mapped element buffer. */
    glEnableClientState(GL_VERTEX_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[3]);
    glBufferData(GL_ARRAY_BUFFER, 8 * sizeof(GLfloat), NULL, GL_DYNAMIC_DRAW);
    GLfloat* p = (GLfloat*)glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    const GLfloat mapped[8] = {20, 200, 80 + (float)frame, 204, 50, 236, 100, 230};
    memcpy(p, mapped, sizeof mapped);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glVertexPointer(2, GL_FLOAT, 0, (const void*)0);
    glColor3f(0.9f, 0.3f, 0.5f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    GLfloat* q = (GLfloat*)glMapBufferRange(GL_ARRAY_BUFFER, 2 * sizeof(GLfloat), 2 * sizeof(GLfloat),
                                            GL_MAP_WRITE_BIT | GL_MAP_FLUSH_EXPLICIT_BIT);
    q[0] = 140.0f;
    q[1] = 210.0f;
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, 2 * sizeof(GLfloat));
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glPushMatrix();
    glTranslatef(10.0f, 0.0f, 0.0f);
    glColor3f(0.4f, 0.9f, 0.3f);
    glDrawArrays(GL_LINE_LOOP, 0, 3);
    glPopMatrix();
    static const GLubyte mappedIndices[3] = {1, 2, 3};
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, 4, NULL, GL_DYNAMIC_DRAW);
    GLubyte* ip = (GLubyte*)glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_READ_WRITE);
    memcpy(ip, mappedIndices, sizeof mappedIndices);
    glUnmapBuffer(GL_ELEMENT_ARRAY_BUFFER);
    glPushMatrix();
    glTranslatef(150.0f, 0.0f, 0.0f);
    glColor3f(0.2f, 0.5f, 0.9f);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, (const void*)0);
    glPopMatrix();
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
}

/* `trace_arrays lists`: array draws compiled into display lists (GL 2.1 section 5.4: the arrays are read when
 * the list is compiled). The lists are compiled in frame 0 from arrays on the stack that are gone (and the
 * pointers set to other arrays) when frames 1 and 2 call them; list 3 is compiled and executed at once. After
 * each list an immediate triangle without glColor shows the current colour: an array draw in a list leaves it
 * (Mesa compiles it with no_current_update), a glArrayElement in a list sets it. */
static void compileArrayLists(void) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glNewList(1, GL_COMPILE);
    for (int m = 0; m < 6; ++m) cellFloat(kModes[m], 10.0f + 50.0f * (float)m, 0.0f);
    glEndList();
    glNewList(2, GL_COMPILE);
    for (int m = 0; m < 6; ++m) {
        const GLenum types[3] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT};
        cellShortElements(kModes[m], (short)(10 + 50 * m), 0, types[m % 3]);
    }
    glEndList();
    glNewList(3, GL_COMPILE);
    cellArrayElement(GL_QUADS, 10.0f, 0.0f);
    cellArrayElement(GL_POLYGON, 60.0f, 0.0f);
    glEndList();
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

static void currentColourTriangle(float x, float y) {
    glBegin(GL_TRIANGLES);
    glVertex2f(x, y);
    glVertex2f(x + 18.0f, y);
    glVertex2f(x + 9.0f, y + 18.0f);
    glEnd();
}

static void drawLists(int frame) {
    trace_frame_start();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glNormal3f(0.0f, 0.0f, 1.0f);
    if (frame == 0) compileArrayLists();
    {
        /* Other arrays behind the same pointers: a list must not read these. */
        static GLfloat junk[64];
        for (int i = 0; i < 64; ++i) junk[i] = 1000.0f;
        glVertexPointer(3, GL_FLOAT, 0, junk);
        glColorPointer(4, GL_FLOAT, 0, junk);
    }
    glColor3f(0.9f, 0.6f, 0.1f);
    glCallList(1);
    currentColourTriangle(300.0f, 2.0f);
    glTranslatef(0.0f, 60.0f, 0.0f);
    glCallList(2);
    currentColourTriangle(300.0f, 2.0f);
    glTranslatef(0.0f, 60.0f, 0.0f);
    glCallList(3);
    currentColourTriangle(300.0f, 2.0f);
    glTranslatef(0.0f, 60.0f, 0.0f);
    /* Compiled and executed at once, redefined each frame. */
    glColor3f(0.2f, 0.8f, 0.5f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glNewList(4, GL_COMPILE_AND_EXECUTE);
    cellInterleaved(GL_QUADS, 10.0f, 0.0f);
    cellDouble(GL_TRIANGLE_FAN, 60.0f, 0.0f);
    glEndList();
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    currentColourTriangle(300.0f, 2.0f);
    glTranslatef(150.0f, 0.0f, 0.0f);
    glCallList(4);
}

static void draw(int frame, int argc, char** argv) {
    if (argc > 1 && strcmp(argv[1], "vbo") == 0) {
        drawFromBuffer(frame);
        return;
    }
    if (argc > 1 && strcmp(argv[1], "lists") == 0) {
        drawLists(frame);
        return;
    }
    (void)trace_frame_start; /* not used: this frame's clear colour goes through glPushAttrib */
    /* GL_COLOR_BUFFER_BIT restores the clear colour: the frame clears to (0.1, 0.2, 0.3). */
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glPopAttrib();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, kTraceWidth, 0.0, kTraceHeight, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);

    /* Row 0: glDrawArrays, GLfloat positions and normals, smooth. */
    for (int m = 0; m < 6; ++m) cellFloat(kModes[m], 10.0f + 50.0f * (float)m, 0.0f);

    /* Row 1: GLdouble (even cells) and GLint from first = 2 (odd cells; the last: glDrawElements); flat inside a GL_LIGHTING_BIT push
     * that also moves the light and changes the material: the pop puts the light and shade model back. */
    glPushAttrib(GL_LIGHTING_BIT);
    glShadeModel(GL_FLAT);
    for (int m = 0; m < 6; ++m) {
        if (m % 2 == 0) cellDouble(kModes[m], 10.0f + 50.0f * (float)m, 60.0f);
        else if (m < 5) cellInt(kModes[m], 10 + 50 * m, 60);
        else cellShortElements(GL_QUADS, 10 + 50 * 5, 60, GL_UNSIGNED_SHORT); /* flat quads by glDrawElements */
    }
    {
        const GLfloat elsewhere[4] = {1.0f, 0.0f, 0.2f, 0.0f}, red[4] = {1.0f, 0.0f, 0.0f, 1.0f};
        glLightfv(GL_LIGHT0, GL_POSITION, elsewhere);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, red);
        glDisable(GL_COLOR_MATERIAL);
    }
    glPopAttrib();

    /* State pushed and popped before any further draw: each would break the frame if it stayed. */
    glPushAttrib(GL_ENABLE_BIT | GL_TRANSFORM_BIT | GL_POLYGON_BIT | GL_DEPTH_BUFFER_BIT | GL_VIEWPORT_BIT);
    glDisable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glEnable(GL_CULL_FACE);
    glFrontFace(GL_CW);
    glDepthFunc(GL_ALWAYS);
    glDepthMask(GL_FALSE);
    glViewport(10, 10, 100, 100);
    glMatrixMode(GL_PROJECTION);
    glPopAttrib();
    glTranslatef(0.0f, 120.0f, 0.0f); /* the modelview again: GL_TRANSFORM_BIT restored the matrix mode */

    /* GL_CURRENT_BIT: Mesa 22.3 does not restore a colour or normal changed since the push after an array draw
     * (measured; lampa refuses such a pop), so the push here only brackets a draw with the current values. */
    glPushAttrib(GL_CURRENT_BIT);
    glBegin(GL_TRIANGLES);
    glVertex2f(300.0f, 2.0f);
    glVertex2f(318.0f, 2.0f);
    glVertex2f(310.0f, 20.0f);
    glEnd();
    glPopAttrib();

    /* Row 2 (y 120): glDrawElements / glDrawRangeElements with every index type, GLshort positions. */
    for (int m = 0; m < 6; ++m) {
        const GLenum types[3] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT};
        cellShortElements(kModes[m], (short)(10 + 50 * m), 0, types[m % 3]);
    }

    /* Row 3 (y 180): interleaved structs, glInterleavedArrays, glArrayElement; GL_ALL_ATTRIB_BITS restores
     * everything. */
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glShadeModel(GL_FLAT);
    glDisable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glPopAttrib();
    cellInterleaved(GL_TRIANGLE_STRIP, 10.0f, 60.0f);
    cellInterleaved(GL_QUADS, 60.0f, 60.0f);
    cellInterleavedArrays(GL_TRIANGLE_FAN, 110.0f, 60.0f, GL_C4UB_V3F);
    cellInterleavedArrays(GL_QUAD_STRIP, 160.0f, 60.0f, GL_N3F_V3F);
    cellArrayElement(GL_QUADS, 210.0f, 60.0f);
    cellArrayElement(GL_POLYGON, 260.0f, 60.0f);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

int main(int argc, char** argv) { return trace_glx_run("trace_arrays", draw, argc, argv); }
