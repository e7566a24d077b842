/* Texture environments (GL 2.1 section 3.8.13, tables 3.22-3.23): GL_REPLACE, GL_MODULATE, GL_DECAL, GL_ADD and
 * GL_BLEND (with GL_TEXTURE_ENV_COLOR) over textures of every base format -- ALPHA, LUMINANCE, LUMINANCE_ALPHA,
 * INTENSITY, RGB, RGBA (DECAL of RGB and RGBA only; ADD and BLEND but INTENSITY) --, each on a quad with a colour
 * per corner and alpha below 1, blended over the backdrop so that the alpha shows; a row lit with separate
 * specular; the environment set inside a display list and restored by glPopAttrib(GL_TEXTURE_BIT). Beside them,
 * glTexImage2D without pixels filled in part by glTexSubImage2D. Argument "combine": GL 1.3's GL_COMBINE, 24 combiner
 * states (every RGB and alpha function, every source and operand, the scales 1, 2 and 4; the alpha operands
 * SRC_ALPHA and ONE_MINUS_SRC_ALPHA) over textures of every base format in turn, blended over the backdrop; the
 * combiner set in part inside glPushAttrib(GL_TEXTURE_BIT) and restored by the pop. */
#include <string.h>

#include "trace_glx.h"

static const GLenum kFormats[6] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA};
static GLuint tex[6];

static void define(void) {
    static unsigned char texels[8 * 8 * 4];
    glGenTextures(6, tex);
    for (int f = 0; f < 6; ++f) {
        for (int i = 0; i < 64; ++i) {
            const int x = i & 7, y = i >> 3, on = ((x >> 1) ^ (y >> 1)) & 1;
            texels[4 * i + 0] = (unsigned char)(on ? 230 : 30 + 20 * x);
            texels[4 * i + 1] = (unsigned char)(on ? 180 : 200 - 15 * y);
            texels[4 * i + 2] = (unsigned char)(on ? 40 : 120 + 10 * (x + y));
            texels[4 * i + 3] = (unsigned char)(on ? 250 : 60 + 12 * x);
        }
        const GLenum format = kFormats[f];
        /* The pixel format the program passes: INTENSITY from luminance pixels, the others as they are. */
        const GLenum pixels = format == GL_INTENSITY ? GL_LUMINANCE : format;
        static unsigned char packed[8 * 8 * 4];
        const int n = pixels == GL_ALPHA || pixels == GL_LUMINANCE ? 1 : pixels == GL_LUMINANCE_ALPHA ? 2 : pixels == GL_RGB ? 3 : 4;
        for (int i = 0; i < 64; ++i)
            for (int k = 0; k < n; ++k) packed[n * i + k] = texels[4 * i + (n == 1 && pixels == GL_ALPHA ? 3 : n == 2 && k == 1 ? 3 : k)];
        glBindTexture(GL_TEXTURE_2D, tex[f]);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)format, 8, 8, 0, pixels, GL_UNSIGNED_BYTE, packed);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
}

static void quad(float x, float y, float s) {
    glBegin(GL_QUADS);
    glNormal3f(0.2f, 0.1f, 1.0f);
    glColor4f(1.0f, 0.4f, 0.2f, 0.9f); glTexCoord2f(0, 0); glVertex2f(x, y);
    glColor4f(0.3f, 1.0f, 0.5f, 0.5f); glTexCoord2f(1.5f, 0); glVertex2f(x + s, y);
    glColor4f(0.4f, 0.5f, 1.0f, 0.7f); glTexCoord2f(1.5f, 1.5f); glVertex2f(x + s, y + s);
    glColor4f(0.9f, 0.9f, 0.2f, 1.0f); glTexCoord2f(0, 1.5f); glVertex2f(x, y + s);
    glEnd();
}

static void row(GLenum mode, float y) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)mode);
    for (int f = 0; f < 6; ++f) {
        if (mode == GL_DECAL && kFormats[f] != GL_RGB && kFormats[f] != GL_RGBA) continue;
        if ((mode == GL_ADD || mode == GL_BLEND) && kFormats[f] == GL_INTENSITY) continue;
        glBindTexture(GL_TEXTURE_2D, tex[f]);
        quad(8.0f + 52.0f * (float)f, y, 40.0f);
    }
}

/* One GL_COMBINE state: the RGB and alpha functions, their sources and operands, the scales. */
struct Combiner {
    GLenum rgb, alpha, src[3], opr[3], asrc[3], aopr[3];
    GLint rgbScale, alphaScale;
};
#define T GL_TEXTURE
#define K GL_CONSTANT
#define P GL_PRIMARY_COLOR
#define V GL_PREVIOUS
#define C GL_SRC_COLOR
#define NC GL_ONE_MINUS_SRC_COLOR
#define A GL_SRC_ALPHA
#define NA GL_ONE_MINUS_SRC_ALPHA
static const struct Combiner kCombiners[24] = {
    {GL_REPLACE, GL_REPLACE, {T, V, K}, {C, C, A}, {T, V, K}, {A, A, A}, 1, 1},
    {GL_MODULATE, GL_MODULATE, {T, V, K}, {C, C, A}, {T, V, K}, {A, A, A}, 1, 1},
    {GL_MODULATE, GL_MODULATE, {T, P, K}, {C, C, A}, {T, P, K}, {A, A, A}, 2, 1},
    {GL_ADD, GL_ADD, {T, K, P}, {C, C, A}, {T, K, P}, {A, A, A}, 1, 1},
    {GL_ADD, GL_REPLACE, {T, P, K}, {NC, C, A}, {P, T, K}, {NA, A, A}, 1, 2},
    {GL_ADD_SIGNED, GL_ADD_SIGNED, {T, V, K}, {C, C, A}, {T, V, K}, {A, A, A}, 1, 1},
    {GL_ADD_SIGNED, GL_MODULATE, {T, P, K}, {C, C, A}, {T, K, P}, {A, A, A}, 4, 2},
    {GL_INTERPOLATE, GL_INTERPOLATE, {T, K, P}, {C, C, A}, {T, K, P}, {A, A, A}, 1, 1},
    {GL_INTERPOLATE, GL_INTERPOLATE, {T, P, T}, {C, C, A}, {K, T, P}, {A, NA, A}, 2, 1},
    {GL_INTERPOLATE, GL_REPLACE, {K, T, V}, {C, NC, NC}, {V, T, K}, {A, A, A}, 1, 4},
    {GL_SUBTRACT, GL_SUBTRACT, {T, P, K}, {C, C, A}, {T, P, K}, {A, A, A}, 1, 1},
    {GL_SUBTRACT, GL_SUBTRACT, {P, T, K}, {C, A, A}, {K, T, P}, {A, NA, A}, 2, 2},
    {GL_DOT3_RGB, GL_MODULATE, {T, P, K}, {C, C, A}, {T, P, K}, {A, A, A}, 1, 1},
    {GL_DOT3_RGB, GL_REPLACE, {T, K, P}, {C, C, A}, {P, K, T}, {A, A, A}, 2, 1},
    {GL_DOT3_RGBA, GL_MODULATE, {T, P, K}, {C, C, A}, {T, P, K}, {A, A, A}, 1, 1},
    {GL_DOT3_RGBA, GL_MODULATE, {T, K, P}, {NC, C, A}, {T, P, K}, {A, A, A}, 1, 4},
    {GL_REPLACE, GL_REPLACE, {T, V, K}, {A, C, A}, {T, V, K}, {NA, A, A}, 1, 1},
    {GL_REPLACE, GL_REPLACE, {K, V, K}, {NC, C, A}, {K, V, K}, {NA, A, A}, 4, 1},
    {GL_MODULATE, GL_ADD, {T, T, K}, {C, A, A}, {T, T, K}, {A, A, A}, 1, 1},
    {GL_MODULATE, GL_MODULATE, {P, K, T}, {NC, NA, A}, {P, K, T}, {NA, NA, A}, 2, 2},
    {GL_ADD, GL_ADD_SIGNED, {V, K, T}, {C, C, A}, {V, K, T}, {A, A, A}, 2, 1},
    {GL_ADD_SIGNED, GL_INTERPOLATE, {T, T, P}, {C, NC, A}, {T, K, P}, {A, A, NA}, 1, 1},
    {GL_INTERPOLATE, GL_SUBTRACT, {T, V, K}, {C, C, NC}, {V, T, K}, {A, A, A}, 1, 1},
    {GL_SUBTRACT, GL_ADD, {K, T, P}, {NC, NC, A}, {K, T, P}, {NA, NA, A}, 4, 4}};
#undef T
#undef K
#undef P
#undef V
#undef C
#undef NC
#undef A
#undef NA

static void useCombiner(const struct Combiner* c) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, (GLint)c->rgb);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, (GLint)c->alpha);
    for (int i = 0; i < 3; ++i) {
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB + i, (GLint)c->src[i]);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + i, (GLint)c->opr[i]);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + i, (GLint)c->asrc[i]);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + i, (GLint)c->aopr[i]);
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_RGB_SCALE, c->rgbScale);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, (GLfloat)c->alphaScale);
}

static void drawCombine(void) {
    static const GLfloat envColour[4] = {0.7f, 0.3f, 0.55f, 0.45f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColour);
    for (int i = 0; i < 24; ++i) {
        /* The last row's combiners set inside glPushAttrib(GL_TEXTURE_BIT), the pop restoring the one before. */
        if (i == 20) glPushAttrib(GL_TEXTURE_BIT);
        useCombiner(&kCombiners[i]);
        glBindTexture(GL_TEXTURE_2D, tex[(i + i / 6) % 6]);
        quad(8.0f + 52.0f * (float)(i % 6), 8.0f + 58.0f * (float)(i / 6), 44.0f);
    }
    glPopAttrib();
    glBindTexture(GL_TEXTURE_2D, tex[5]);
    quad(290.0f, 210.0f, 24.0f);  /* kCombiners[19] again: restored by the pop */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

static void drawTexenv(int frame, int argc, char** argv) {
    const int combine = argc > 1 && strcmp(argv[1], "combine") == 0;
    glClearColor(0.15f, 0.25f, 0.35f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, kTraceWidth, 0.0, kTraceHeight, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    if (frame == 0) define();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_TEXTURE_2D);
    if (combine) {
        drawCombine();
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_BLEND);
        return;
    }
    static const GLfloat envColour[4] = {0.9f, 0.2f, 0.6f, 0.4f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColour);
    row(GL_REPLACE, 196.0f);
    row(GL_MODULATE, 152.0f);
    row(GL_DECAL, 108.0f);
    row(GL_ADD, 64.0f);
    /* BLEND, set in a display list inside glPushAttrib(GL_TEXTURE_BIT): MODULATE again after the pop. */
    glPushAttrib(GL_TEXTURE_BIT);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    glEndList();
    glCallList(list);
    glDeleteLists(list, 1);
    for (int f = 0; f < 6; ++f) {
        if (kFormats[f] == GL_INTENSITY) continue;
        glBindTexture(GL_TEXTURE_2D, tex[f]);
        quad(8.0f + 52.0f * (float)f, 20.0f, 40.0f);
    }
    glPopAttrib();
    /* Lit, separate specular, REPLACE and ADD: the environment before the colour sum. */
    static const GLfloat light[4] = {0.2f, 0.3f, 1.0f, 0.0f}, white[4] = {1, 1, 1, 1};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 8.0f);
    glEnable(GL_COLOR_MATERIAL);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glBindTexture(GL_TEXTURE_2D, tex[5]);
    quad(8.0f, 2.0f, 14.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBindTexture(GL_TEXTURE_2D, tex[4]);
    quad(30.0f, 2.0f, 14.0f);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    /* glTexImage2D without pixels (llvmpipe's zeroed texels), then glTexSubImage2D of part of it, RGBA and
     * LUMINANCE_ALPHA, with the unpack alignment 1 and a row length. */
    static GLuint subTex[2];
    if (!subTex[0]) glGenTextures(2, subTex);
    static unsigned char sub[6 * 5 * 4];
    for (int i = 0; i < 6 * 5 * 4; ++i) sub[i] = (unsigned char)(37 * i + 11 * frame);
    for (int k = 0; k < 2; ++k) {
        glBindTexture(GL_TEXTURE_2D, subTex[k]);
        glTexImage2D(GL_TEXTURE_2D, 0, k == 0 ? GL_RGBA : GL_LUMINANCE_ALPHA, 8, 8, 0, k == 0 ? GL_RGBA : GL_LUMINANCE_ALPHA,
                     GL_UNSIGNED_BYTE, NULL);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 6);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 2, 5, 5, k == 0 ? GL_RGBA : GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, sub);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, k == 0 ? GL_REPLACE : GL_MODULATE);
        quad(60.0f + 30.0f * (float)k, 2.0f, 14.0f);
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_BLEND);
}

int main(int argc, char** argv) { return trace_glx_run("trace_texenv", drawTexenv, argc, argv); }
