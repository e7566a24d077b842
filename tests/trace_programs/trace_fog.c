/* Fog, as a GL 1.x program uses it (GL 2.1 section 3.10): GL_LINEAR, GL_EXP and GL_EXP2 over grids that recede
 * under a perspective projection, unlit and lit -- a directional light alone (the fog distance is the program's
 * own DP4 of the modelview's third row), a positional light and a local viewer (the distance is the lighting's
 * eye position) --, separate specular, a GL_MODULATE texture, flat shading, lines and points, blending (the
 * alpha is not fogged), a draw with fog off between fogged ones, start == end, glFog in a display list and in
 * every argument form, a fog colour outside [0, 1] (clamped), a negative density (GL_INVALID_VALUE: no effect),
 * glHint(GL_FOG_HINT) (llvmpipe takes no hint), a grid through the near plane (the clipper interpolates the
 * distance) and one draw cut by a user clip plane.
 * Mode "coord": GL 1.4's fog coordinate (GL_FOG_COORD_SRC GL_FOG_COORD): glFogCoordf per vertex in immediate mode
 * (negative values: the distance is their absolute value), glFogCoordd / glFogCoordfv in a display list, one
 * current coordinate for a whole draw, a GL_FOG_COORD_ARRAY drawn with glDrawArrays and glDrawElements under a
 * positional light, EXP and EXP2, and GL_FRAGMENT_DEPTH again inside glPushAttrib(GL_FOG_BIT) (Mesa 22.3's pop
 * does not restore GL_FOG_COORD_SRC: the grid after it is fogged by its depth). */
#define GL_GLEXT_PROTOTYPES 1
#include "trace_glx.h"

#include <math.h>
#include <string.h>

/* A grid of quads from z0 to z1 (eye space, the modelview is a translation), as triangle strips, coloured by
 * position, a normal per vertex tilted towards +z. */
static void grid(float x0, float x1, float y, float z0, float z1, int n, float tilt) {
    for (int j = 0; j < n; ++j) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= n; ++i) {
            for (int k = 0; k < 2; ++k) {
                const float u = (float)i / (float)n, v = (float)(j + k) / (float)n;
                glColor4f(0.3f + 0.7f * u, 0.9f - 0.6f * v, 0.4f + 0.3f * u * v, 0.6f + 0.4f * u);
                glNormal3f(tilt * (u - 0.5f), 1.0f, 0.3f + v);
                glTexCoord2f(2.0f * u, 2.0f * v);
                glVertex3f(x0 + (x1 - x0) * u, y + 0.15f * sinf(7.0f * u + 3.0f * v), z0 + (z1 - z0) * v);
            }
        }
        glEnd();
    }
}

/* The grid above with a fog coordinate per vertex, glFogCoordf of a value that runs from -c0 to c1 across it. */
static void coordGrid(float x0, float x1, float y, float z0, float z1, int n, float c0, float c1) {
    for (int j = 0; j < n; ++j) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= n; ++i) {
            for (int k = 0; k < 2; ++k) {
                const float u = (float)i / (float)n, v = (float)(j + k) / (float)n;
                glColor4f(0.3f + 0.7f * u, 0.9f - 0.6f * v, 0.4f + 0.3f * u * v, 1.0f);
                glNormal3f(0.2f * (u - 0.5f), 1.0f, 0.3f + v);
                glFogCoordf(-c0 + (c0 + c1) * (0.6f * u + 0.4f * v * v));
                glVertex3f(x0 + (x1 - x0) * u, y + 0.15f * sinf(7.0f * u + 3.0f * v), z0 + (z1 - z0) * v);
            }
        }
        glEnd();
    }
}

static void drawFogCoords(int frame) {
    trace_frame_start_frustum(40.0);
    glTranslatef(0.05f * (float)frame, 0.0f, 0.0f);
    glRotatef(9.0f, 0.3f, 1.0f, 0.2f);
    static const GLfloat fogColour[4] = {0.7f, 0.6f, 0.5f, 1.0f};
    glFogfv(GL_FOG_COLOR, fogColour);
    glEnable(GL_FOG);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);

    /* LINEAR from per-vertex coordinates, some negative, some past the end. */
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.5f);
    glFogf(GL_FOG_END, 6.0f);
    coordGrid(-2.2f, -0.8f, -0.9f, -2.5f, -7.0f, 6, 3.0f, 8.0f);

    /* One current coordinate for a whole draw (set before glBegin), EXP. */
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.35f);
    glFogCoordf(2.5f);
    grid(-0.6f, 0.6f, -0.9f, -2.5f, -7.0f, 4, 0.5f);

    /* glFogCoordd and glFogCoordfv from a display list, EXP2. */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.3f);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 6; ++i) {
        const GLfloat c = 0.7f * (float)i;
        glColor3f(0.2f + 0.1f * (float)i, 0.8f, 0.3f);
        if (i & 1) glFogCoordfv(&c);
        else glFogCoordd(-(GLdouble)c);
        glVertex3f(0.8f + 0.3f * (float)(i % 3), 0.1f + 0.4f * (float)(i / 3) + 0.2f * (float)(i % 2), -3.0f - 0.5f * (float)i);
    }
    glEnd();
    glEndList();
    glCallList(list);
    glDeleteLists(list, 1);

    /* A GL_FOG_COORD_ARRAY, lit by a positional light: glDrawArrays, then glDrawElements. */
    static GLfloat positions[24 * 3], normals[24 * 3], coords[24];
    for (int i = 0; i < 24; ++i) {
        const float a = 0.5f * (float)i, r = 0.3f + 0.05f * (float)i;
        positions[3 * i] = 1.5f + r * cosf(a);
        positions[3 * i + 1] = -0.6f + r * sinf(a);
        positions[3 * i + 2] = -3.0f - 0.15f * (float)i;
        normals[3 * i] = 0.2f * cosf(a);
        normals[3 * i + 1] = 0.3f;
        normals[3 * i + 2] = 1.0f;
        coords[i] = 0.4f * (float)i - 2.0f;
    }
    static const GLfloat point[4] = {1.0f, 2.0f, 1.0f, 1.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, point);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.9f, 0.7f, 0.2f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_FOG_COORD_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions);
    glNormalPointer(GL_FLOAT, 0, normals);
    glFogCoordPointer(GL_FLOAT, 0, coords);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 12);
    static const GLushort indices[9] = {12, 13, 14, 15, 16, 17, 18, 19, 23};
    glDrawElements(GL_TRIANGLES, 9, GL_UNSIGNED_SHORT, indices);
    glDisableClientState(GL_FOG_COORD_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);

    /* GL_FRAGMENT_DEPTH again inside glPushAttrib(GL_FOG_BIT); the pop restores the mode and its values but, in
     * Mesa 22.3, not GL_FOG_COORD_SRC (attrib.c): the last grid is fogged by its depth, EXP2. */
    glPushAttrib(GL_FOG_BIT);
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 1.0f);
    glFogf(GL_FOG_END, 9.0f);
    grid(-2.2f, -0.8f, 0.6f, -2.5f, -7.0f, 4, 0.5f);
    glPopAttrib();
    coordGrid(-0.6f, 0.6f, 0.6f, -2.5f, -7.0f, 4, 1.0f, 5.0f);
    glDisable(GL_FOG);
}

static void drawFog(int frame, int argc, char** argv) {
    if (argc > 1 && strcmp(argv[1], "coord") == 0) {
        drawFogCoords(frame);
        return;
    }
    trace_frame_start_frustum(40.0);
    glTranslatef(0.05f * (float)frame, 0.0f, 0.0f);
    glRotatef(9.0f, 0.3f, 1.0f, 0.2f); /* every matrix entry non-zero: DP4 and MAD chains round apart */
    glHint(GL_FOG_HINT, GL_NICEST);

    /* LINEAR, unlit, glFogi / glFogf / glFogfv. */
    static const GLfloat fogColour[4] = {0.7f, 0.6f, 0.5f, 0.3f};
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogfv(GL_FOG_COLOR, fogColour);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 14.0f);
    grid(-3.5f, -1.2f, -1.6f, -1.5f, -18.0f, 10, 0.0f);

    /* EXP, lit by a directional light (no eye position in the program), the mode as a float. */
    static const GLfloat dir[4] = {0.3f, 0.8f, 0.5f, 0.0f};
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glFogf(GL_FOG_MODE, (GLfloat)GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.11f);
    glFogf(GL_FOG_DENSITY, -1.0f); /* GL_INVALID_VALUE: no effect */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glEnable(GL_COLOR_MATERIAL);
    grid(-1.1f, 1.1f, -1.6f, -1.5f, -18.0f, 10, 0.8f);

    /* EXP2 with a positional light and separate specular (the distance is the lighting's eye position). */
    static const GLfloat point[4] = {1.0f, 1.5f, -4.0f, 1.0f};
    glFogi(GL_FOG_MODE, GL_EXP2);
    const GLint density[1] = {0};
    glFogiv(GL_FOG_DENSITY, density);
    glFogf(GL_FOG_DENSITY, 0.09f);
    glLightfv(GL_LIGHT0, GL_POSITION, point);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
    grid(1.2f, 3.5f, -1.6f, -1.5f, -18.0f, 10, 0.8f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);

    /* A local viewer with a directional light (its eye vector is the eye position), EXP, a fog colour outside
     * [0, 1] (clamped), flat shading. */
    static const GLfloat wild[4] = {1.5f, -0.2f, 0.45f, 2.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogfv(GL_FOG_COLOR, wild);
    glShadeModel(GL_FLAT);
    static const GLdouble cut[4] = {1.0, 0.0, 0.2, 2.6};  /* a user clip plane on this draw only: the frame's other
                                                           * draws, the near-plane grid included, clip by none */
    glClipPlane(GL_CLIP_PLANE1, cut);
    glEnable(GL_CLIP_PLANE1);
    glPushMatrix();
    glTranslatef(0.0f, 2.6f, 0.0f);
    grid(-3.5f, -1.2f, -1.0f, -2.0f, -16.0f, 8, 0.8f);
    glPopMatrix();
    glDisable(GL_CLIP_PLANE1);
    glShadeModel(GL_SMOOTH);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);

    /* Fog off between fogged draws. */
    glDisable(GL_FOG);
    glPushMatrix();
    glTranslatef(0.0f, 2.6f, 0.0f);
    grid(-1.1f, 1.1f, -1.0f, -2.0f, -16.0f, 6, 0.0f);
    glPopMatrix();
    glEnable(GL_FOG);

    /* A GL_MODULATE texture, LINEAR with start == end (Mesa's scale 1: f = z - end), blended. */
    static unsigned char texels[8 * 8 * 4];
    for (int i = 0; i < 8 * 8; ++i) {
        texels[4 * i + 0] = (unsigned char)(((i ^ (i >> 3)) & 1) ? 250 : 90);
        texels[4 * i + 1] = (unsigned char)(40 + 25 * (i & 7));
        texels[4 * i + 2] = (unsigned char)(200 - 20 * (i >> 3));
        texels[4 * i + 3] = (unsigned char)(120 + 16 * (i & 7));
    }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glFogfv(GL_FOG_COLOR, fogColour);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 6.0f);
    glFogf(GL_FOG_END, 6.0f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glPushMatrix();
    glTranslatef(0.0f, 2.6f, 0.0f);
    grid(1.2f, 3.5f, -1.0f, -5.0f, -7.0f, 6, 0.0f);
    glPopMatrix();
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);

    /* Lines and points in a display list, EXP2, the list setting the fog itself. */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.14f);
    glLineWidth(2.0f);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 24; ++i) {
        glColor3f(1.0f, 0.2f + 0.03f * (float)i, 0.1f);
        glVertex3f(-3.0f + 0.26f * (float)i, 0.4f + 0.3f * sinf((float)i), -2.0f - 0.7f * (float)i);
    }
    glEnd();
    glLineWidth(1.0f);
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 24; ++i) {
        glColor3f(0.2f, 1.0f, 0.3f + 0.02f * (float)i);
        glVertex3f(-3.0f + 0.26f * (float)i, -0.2f + 0.3f * cosf((float)i), -2.0f - 0.7f * (float)i);
    }
    glEnd();
    glPointSize(1.0f);
    glEndList();
    glCallList(list);
    glDeleteLists(list, 1);

    /* A grid through the near plane (z from +0.5 to -6 in eye space): clipped, its distance interpolated. */
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 8.0f);
    grid(-0.6f, 0.6f, -0.9f, 0.5f, -6.0f, 6, 0.0f);
    glDisable(GL_FOG);
}

int main(int argc, char** argv) { return trace_glx_run("trace_fog", drawFog, argc, argv); }
