/* Texgen and the texture matrix, as a GL 1.x program uses them (GL 2.1 sections 2.11.2, 2.12.4): GL_SPHERE_MAP
 * on spheres, unlit with GL_NORMALIZE and lit with GL_RESCALE_NORMAL under a scaled modelview; GL_OBJECT_LINEAR
 * under a rotated, scaled, translated texture matrix; GL_EYE_LINEAR with its planes given under another modelview
 * than the draw's and a positional light; s sphere-mapped with t object-linear; a projective texture matrix
 * (q != 1); glTexGen in a display list; glPushAttrib(GL_TEXTURE_BIT) around a texgen change. Beside them, packed
 * texels: GL_UNSIGNED_INT_8_8_8_8_REV and GL_UNSIGNED_INT_8_8_8_8.
 * Mode "maps": the r and q coordinates and GL 1.3's GL_REFLECTION_MAP and GL_NORMAL_MAP: reflection-mapped s and t
 * unlit with GL_NORMALIZE; s, t, r normal-mapped, lit with GL_RESCALE_NORMAL, under a texture matrix that turns r
 * into s and t; s, t, r reflection-mapped under a local viewer and a positional light; a projector (s, t and q
 * EYE_LINEAR: the lookup divides by q); r OBJECT_LINEAR moved into s by the texture matrix; s OBJECT_LINEAR, t
 * NORMAL_MAP and q OBJECT_LINEAR in one draw; r and q switched inside glPushAttrib(GL_ENABLE_BIT | GL_TEXTURE_BIT). */
#include "trace_glx.h"

#include <math.h>
#include <string.h>

static void sphere(float radius, int slices, int stacks) {
    for (int j = 0; j < stacks; ++j) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= slices; ++i) {
            for (int k = 1; k >= 0; --k) {
                const float a = 6.2831853f * (float)i / (float)slices, b = 3.14159265f * ((float)(j + k) / (float)stacks - 0.5f);
                const float x = cosf(b) * cosf(a), y = sinf(b), z = cosf(b) * sinf(a);
                glColor3f(0.6f + 0.4f * x, 0.7f, 0.6f + 0.4f * y);
                glNormal3f(x, y, z);
                glTexCoord2f((float)i / (float)slices, (float)(j + k) / (float)stacks);
                glVertex3f(radius * x, radius * y, radius * z);
            }
        }
        glEnd();
    }
}

static void quadGrid(float size, int n) {
    for (int j = 0; j < n; ++j) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= n; ++i) {
            for (int k = 0; k < 2; ++k) {
                const float u = (float)i / (float)n - 0.5f, v = (float)(j + k) / (float)n - 0.5f;
                glColor3f(0.9f, 0.8f + 0.2f * u, 0.7f + 0.3f * v);
                glNormal3f(0.3f * u, 0.2f * v, 1.0f);
                glVertex3f(size * u, size * v, 0.2f * sinf(4.0f * u + 3.0f * v));
            }
        }
        glEnd();
    }
}

static void texGenMode(GLenum mode) {
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, (GLint)mode);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, (GLint)mode);
}

static void texImageChecker(void) {
    static unsigned char texels[16 * 16 * 3];
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            unsigned char* p = texels + 3 * (16 * y + x);
            const int c = ((x >> 2) ^ (y >> 2)) & 1;
            p[0] = (unsigned char)(c ? 240 : 40 + 12 * x);
            p[1] = (unsigned char)(c ? 200 : 30 + 10 * y);
            p[2] = (unsigned char)(c ? 60 : 220);
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
}

static void textureMatrix(float angle, float x, float y, float z) {
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    if (angle != 0.0f) {
        glTranslatef(0.5f, 0.5f, 0.0f);
        glRotatef(angle, x, y, z);
        glScalef(0.5f, 0.5f, 0.5f);
    }
    glMatrixMode(GL_MODELVIEW);
}

static void drawMaps(int frame) {
    trace_frame_start_frustum(30.0);
    texImageChecker();
    glEnable(GL_TEXTURE_2D);
    const float spin = 20.0f + 7.0f * (float)frame;

    /* 1. Reflection map of s and t, unlit, GL_NORMALIZE under a non-uniform scale. */
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_NORMALIZE);
    glPushMatrix();
    glTranslatef(-1.6f, 0.9f, -5.0f);
    glRotatef(spin, 0.3f, 1.0f, 0.1f);
    glScalef(1.2f, 0.9f, 1.0f);
    sphere(0.7f, 24, 12);
    glPopMatrix();
    glDisable(GL_NORMALIZE);

    /* 2. Normal map of s, t and r, lit by a directional light, GL_RESCALE_NORMAL; the texture matrix turns r into
     *    s and t. */
    static const GLfloat dir[4] = {0.4f, 0.7f, 0.6f, 0.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_RESCALE_NORMAL);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glEnable(GL_TEXTURE_GEN_R);
    textureMatrix(35.0f, 1.0f, 0.4f, 0.0f);
    glPushMatrix();
    glTranslatef(0.0f, 0.9f, -5.0f);
    glRotatef(-spin, 1.0f, 0.2f, 0.0f);
    glScalef(0.8f, 0.8f, 0.8f);
    sphere(0.9f, 24, 12);
    glPopMatrix();
    glDisable(GL_RESCALE_NORMAL);

    /* 3. Reflection map of s, t and r under a local viewer and a positional light, the texture matrix as above. */
    static const GLfloat point[4] = {1.0f, 2.0f, -3.0f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, point);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glPushMatrix();
    glTranslatef(1.6f, 0.9f, -5.0f);
    glRotatef(spin, 0.0f, 1.0f, 0.4f);
    sphere(0.7f, 20, 10);
    glPopMatrix();
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    textureMatrix(0.0f, 0.0f, 0.0f, 0.0f);

    /* 4. A projector: s, t and q EYE_LINEAR, the planes given under another modelview; the lookup divides by q. */
    static const GLfloat eyeS[4] = {0.6f, 0.0f, 0.3f, 0.5f}, eyeT[4] = {0.0f, 0.8f, 0.1f, 0.4f};
    static const GLfloat eyeQ[4] = {0.1f, 0.05f, -0.2f, 0.3f};
    glPushMatrix();
    glRotatef(10.0f, 0.0f, 1.0f, 0.0f);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_EYE_PLANE, eyeS);
    glTexGenfv(GL_T, GL_EYE_PLANE, eyeT);
    glTexGenfv(GL_Q, GL_EYE_PLANE, eyeQ);
    glPopMatrix();
    glEnable(GL_TEXTURE_GEN_Q);
    glPushMatrix();
    glTranslatef(-1.7f, -0.9f, -5.5f);
    glRotatef(-25.0f, 1.0f, 0.0f, 0.0f);
    quadGrid(1.6f, 8);
    glPopMatrix();
    glDisable(GL_TEXTURE_GEN_Q);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);

    /* 5. r OBJECT_LINEAR, s and t the TEXCOORD's; the texture matrix moves r into s. */
    static const GLfloat objR[4] = {0.5f, 0.3f, 0.9f, 0.1f};
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_R, GL_OBJECT_PLANE, objR);
    glEnable(GL_TEXTURE_GEN_R);
    textureMatrix(40.0f, 0.0f, 1.0f, 0.2f);
    glPushMatrix();
    glTranslatef(0.0f, -0.9f, -5.0f);
    glRotatef(spin, 0.2f, 1.0f, 0.0f);
    sphere(0.7f, 20, 10);
    glPopMatrix();
    textureMatrix(0.0f, 0.0f, 0.0f, 0.0f);
    glDisable(GL_TEXTURE_GEN_R);

    /* 6. s OBJECT_LINEAR, t NORMAL_MAP, q OBJECT_LINEAR in one draw, switched inside
     *    glPushAttrib(GL_ENABLE_BIT | GL_TEXTURE_BIT) (popped: all off again). */
    static const GLfloat objS[4] = {0.7f, 0.2f, 0.0f, 0.1f}, objQ[4] = {0.05f, 0.1f, 0.0f, 1.2f};
    glPushAttrib(GL_ENABLE_BIT | GL_TEXTURE_BIT);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, objS);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_Q, GL_OBJECT_PLANE, objQ);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_Q);
    glPushMatrix();
    glTranslatef(1.7f, -0.9f, -5.5f);
    glRotatef(-25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(spin, 0.0f, 0.0f, 1.0f);
    quadGrid(1.6f, 8);
    glPopMatrix();
    glPopAttrib();

    /* 7. After the pop: the TEXCOORD as given, a small sphere at the top. */
    glPushMatrix();
    glTranslatef(0.0f, 2.2f, -6.0f);
    sphere(0.5f, 16, 8);
    glPopMatrix();
    glDisable(GL_TEXTURE_2D);
}

static void drawTexgen(int frame, int argc, char** argv) {
    if (argc > 1 && strcmp(argv[1], "maps") == 0) {
        drawMaps(frame);
        return;
    }
    trace_frame_start_frustum(30.0);
    texImageChecker();
    glEnable(GL_TEXTURE_2D);
    const float spin = 20.0f + 7.0f * (float)frame;

    /* 1. Sphere map, unlit, GL_NORMALIZE. */
    texGenMode(GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_NORMALIZE);
    glPushMatrix();
    glTranslatef(-1.6f, 0.9f, -5.0f);
    glRotatef(spin, 0.3f, 1.0f, 0.1f);
    glScalef(1.2f, 0.9f, 1.0f);
    sphere(0.7f, 24, 12);
    glPopMatrix();
    glDisable(GL_NORMALIZE);

    /* 2. Sphere map, lit by a directional light, GL_RESCALE_NORMAL under a uniform scale. */
    static const GLfloat dir[4] = {0.4f, 0.7f, 0.6f, 0.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_RESCALE_NORMAL);
    glPushMatrix();
    glTranslatef(0.0f, 0.9f, -5.0f);
    glRotatef(-spin, 1.0f, 0.2f, 0.0f);
    glScalef(0.8f, 0.8f, 0.8f);
    sphere(0.9f, 24, 12);
    glPopMatrix();
    glDisable(GL_RESCALE_NORMAL);

    /* 3. s sphere-mapped, t object-linear; lit. */
    static const GLfloat objT[4] = {0.1f, 0.9f, 0.3f, 0.25f};
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, objT);
    glPushMatrix();
    glTranslatef(1.6f, 0.9f, -5.0f);
    glRotatef(spin, 0.0f, 1.0f, 0.4f);
    sphere(0.7f, 20, 10);
    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);

    /* 4. Object linear under a rotated, scaled, translated texture matrix; nearest filter. */
    static const GLfloat objS[4] = {0.7f, 0.2f, 0.0f, 0.1f};
    texGenMode(GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, objS);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, objT);
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.3f, 0.1f, 0.0f);
    glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
    glScalef(1.7f, 1.3f, 1.0f);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslatef(-1.7f, -0.9f, -5.5f);
    glRotatef(-25.0f, 1.0f, 0.0f, 0.0f);
    quadGrid(1.6f, 8);
    glPopMatrix();

    /* 5. A projective texture matrix (q != 1): the lookup divides by q. */
    static const GLfloat projective[16] = {1.1f, 0.1f, 0.0f, 0.15f, -0.2f, 0.9f, 0.0f, 0.1f,
                                           0.0f, 0.0f, 1.0f, 0.0f,  0.2f,  0.3f, 0.0f, 1.3f};
    glMatrixMode(GL_TEXTURE);
    glLoadMatrixf(projective);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslatef(0.0f, -0.9f, -5.5f);
    glRotatef(-25.0f, 1.0f, 0.0f, 0.0f);
    quadGrid(1.6f, 8);
    glPopMatrix();
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);

    /* 6. Eye linear, the planes given under another modelview (stored times its inverse), a positional light;
     *    set in a display list, inside glPushAttrib(GL_TEXTURE_BIT) (popped afterwards: object linear again). */
    static const GLfloat eyeS[4] = {0.6f, 0.0f, 0.3f, 0.2f}, eyeT[4] = {0.0f, 0.8f, 0.1f, -0.1f};
    static const GLfloat point[4] = {1.0f, 2.0f, -3.0f, 1.0f};
    glPushAttrib(GL_TEXTURE_BIT);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPushMatrix();
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glTranslatef(0.5f, -0.2f, 1.0f);
    texGenMode(GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_EYE_PLANE, eyeS);
    glTexGenfv(GL_T, GL_EYE_PLANE, eyeT);
    glPopMatrix();
    glEndList();
    glCallList(list);
    glDeleteLists(list, 1);
    glEnable(GL_LIGHTING);
    glLightfv(GL_LIGHT0, GL_POSITION, point);
    glEnable(GL_COLOR_MATERIAL);
    glPushMatrix();
    glTranslatef(1.7f, -0.9f, -5.5f);
    glRotatef(-25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(spin, 0.0f, 0.0f, 1.0f);
    quadGrid(1.6f, 8);
    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    glPopAttrib();

    /* 7. After the pop: object linear as before the push, a small grid at the top. */
    glPushMatrix();
    glTranslatef(0.0f, 2.2f, -6.0f);
    quadGrid(1.2f, 4);
    glPopMatrix();

    /* 8. Packed texels (GL 1.2): GL_BGRA as GL_UNSIGNED_INT_8_8_8_8_REV and GL_RGBA as GL_UNSIGNED_INT_8_8_8_8. */
    static GLuint packedTex[2];
    static GLuint words[8 * 8];
    for (int i = 0; i < 64; ++i)
        words[i] = 0xFF000000u | (GLuint)(((i * 29) & 255) << 16) | (GLuint)(((i * 7) & 255) << 8) | (GLuint)((i & 1) ? 230 : 40);
    if (!packedTex[0]) glGenTextures(2, packedTex);
    for (int k = 0; k < 2; ++k) {
        glBindTexture(GL_TEXTURE_2D, packedTex[k]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, k == 0 ? GL_BGRA : GL_RGBA,
                     k == 0 ? GL_UNSIGNED_INT_8_8_8_8_REV : GL_UNSIGNED_INT_8_8_8_8, words);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glPushMatrix();
        glTranslatef(k == 0 ? -1.9f : 1.9f, 2.2f, -6.0f);
        quadGrid(1.2f, 4);
        glPopMatrix();
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_2D);
}

int main(int argc, char** argv) { return trace_glx_run("trace_texgen", drawTexgen, argc, argv); }
