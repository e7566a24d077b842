/* Texture environments (GL 2.1 section 3.8.13, tables 3.22-3.23): GL_REPLACE, GL_MODULATE, GL_DECAL, GL_ADD and
 * GL_BLEND (with GL_TEXTURE_ENV_COLOR) over textures of every base format -- ALPHA, LUMINANCE, LUMINANCE_ALPHA,
 * INTENSITY, RGB, RGBA (DECAL of RGB and RGBA only; ADD and BLEND but INTENSITY) --, each on a quad with a colour
 * per corner and alpha below 1, blended over the backdrop so that the alpha shows; a row lit with separate
 * specular; the environment set inside a display list and restored by glPopAttrib(GL_TEXTURE_BIT). Beside them,
 * glTexImage2D without pixels filled in part by glTexSubImage2D. Argument "combine": GL 1.3's GL_COMBINE, 24 combiner
 * states (every RGB and alpha function, every source and operand, the scales 1, 2 and 4; the alpha operands
 * SRC_ALPHA and ONE_MINUS_SRC_ALPHA) over textures of every base format in turn, blended over the backdrop; the
 * combiner set in part inside glPushAttrib(GL_TEXTURE_BIT) and restored by the pop. Argument "units": GL 1.3's
 * multitexture, up to four units at once -- each unit's own environment (MODULATE, REPLACE, DECAL, BLEND with its own
 * colour, ADD, COMBINE from TEXTURE, PREVIOUS, PRIMARY_COLOR and CONSTANT), unit 0 off with unit 1 on, texgen and a
 * texture matrix on unit 1, a texture coordinate array per unit, glPushAttrib(GL_TEXTURE_BIT) over unit 1, a display
 * list selecting unit 1, a lit row -- in five rows of 40x40 quads on a dark grey backdrop. */
#include <stdlib.h>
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

/* Argument "units": GL 1.3 multitexture (GL 2.1 sections 2.7, 3.8.13, 3.8.16). Each unit its own enable,
 * binding, environment (mode, colour, combiner), texgen, texture matrix and current texture coordinates, the
 * unit the calls name the active one (glActiveTexture), the arrays' the client active one (glClientActiveTexture);
 * unit n's PREVIOUS is unit n - 1's result, or the primary colour where unit n is the first one enabled. */
enum { kUnitRgb, kUnitLum, kUnitRgba, kUnitLumAlpha, kUnitAlpha, kUnitIntensity, kUnitRgb2, kUnitTextures };
static GLuint unitTex[kUnitTextures];

/* 8x8 textures, a pattern each, so that every unit's texels show through the others'. LUMINANCE_ALPHA clamps to
 * the edge (its coordinates beyond 1 stretch the edge texels), the others repeat. */
static void defineUnits(void) {
    static const GLenum formats[kUnitTextures] = {GL_RGB,   GL_LUMINANCE, GL_RGBA, GL_LUMINANCE_ALPHA,
                                                  GL_ALPHA, GL_INTENSITY, GL_RGB};
    static unsigned char packed[8 * 8 * 4];
    glGenTextures(kUnitTextures, unitTex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int k = 0; k < kUnitTextures; ++k) {
        const GLenum format = formats[k];
        /* The pixel format the program passes: INTENSITY from luminance pixels, the others as they are. */
        const GLenum pixels = format == GL_INTENSITY ? GL_LUMINANCE : format;
        const int n = pixels == GL_RGBA ? 4 : pixels == GL_RGB ? 3 : pixels == GL_LUMINANCE_ALPHA ? 2 : 1;
        for (int i = 0; i < 64; ++i) {
            const int x = i & 7, y = i >> 3, d = abs(2 * x - 7) + abs(2 * y - 7);
            int c[4] = {0, 0, 0, 0};
            switch (k) {
            case kUnitRgb: { /* a 2x2 checker over gradients */
                const int on = ((x >> 1) ^ (y >> 1)) & 1;
                c[0] = on ? 235 : 50 + 22 * x, c[1] = on ? 150 : 200 - 18 * y, c[2] = on ? 50 : 90 + 11 * (x + y);
                break;
            }
            case kUnitLum: c[0] = (x & 1) ? 250 : 60 + 20 * y; break;  /* vertical stripes */
            case kUnitRgba: { /* diagonal bands, alpha falling with t */
                const int band = ((x + y) >> 1) & 1;
                c[0] = band ? 60 : 240, c[1] = band ? 220 : 60 + 20 * x, c[2] = band ? 240 : 120, c[3] = 255 - 18 * y;
                break;
            }
            case kUnitLumAlpha: c[0] = 255 - 10 * d, c[1] = 255 - 8 * d; break;  /* a diamond */
            case kUnitAlpha: c[0] = 60 + 25 * ((x ^ y) & 7); break;
            case kUnitIntensity: c[0] = 10 + 30 * ((x + 2 * y) & 3); break;  /* dark: it is added */
            default: { /* kUnitRgb2: a blue cross over a gradient */
                const int cross = x == 3 || x == 4 || y == 3 || y == 4;
                c[0] = cross ? 30 : 200 - 20 * x, c[1] = cross ? 90 : 40 + 25 * y, c[2] = cross ? 255 : 60;
                break;
            }
            }
            for (int j = 0; j < n; ++j) packed[n * i + j] = (unsigned char)c[j];
        }
        const GLint wrap = format == GL_LUMINANCE_ALPHA ? GL_CLAMP_TO_EDGE : GL_REPEAT;
        glBindTexture(GL_TEXTURE_2D, unitTex[k]);
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)format, 8, 8, 0, pixels, GL_UNSIGNED_BYTE, packed);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    }
}

/* A quad's corners: their colours (alpha below 1), unit-length normals (lighting and GL_SPHERE_MAP, which take
 * the normal as it is without GL_NORMALIZE) and each unit's texture coordinates, a different range per unit:
 * {s, t at the first corner, s, t at the opposite one}, beyond [0, 1] and mirrored. */
static const GLfloat kUnitCorners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
static const GLfloat kUnitColours[4][4] = {
    {1.0f, 0.85f, 0.7f, 1.0f}, {0.65f, 1.0f, 0.8f, 0.45f}, {0.75f, 0.8f, 1.0f, 0.9f}, {1.0f, 1.0f, 0.6f, 0.7f}};
static const GLfloat kUnitNormals[4][3] = {
    {-0.6f, -0.48f, 0.64f}, {0.6f, -0.48f, 0.64f}, {0.6f, 0.48f, 0.64f}, {-0.6f, 0.48f, 0.64f}};
static const GLfloat kUnitCoords[4][4] = {
    {0.0f, 0.0f, 1.0f, 1.0f}, {0.25f, -0.5f, 2.25f, 1.5f}, {1.0f, 0.0f, -0.5f, 1.25f}, {0.0f, 0.5f, 1.5f, 2.5f}};
enum { kUnitSize = 40 };

static GLfloat unitCoord(int unit, int corner, int k) {
    return kUnitCoords[unit][k] + (kUnitCoords[unit][k + 2] - kUnitCoords[unit][k]) * kUnitCorners[corner][k];
}

/* A 40x40 quad with texture coordinates for units 0 .. units - 1: unit 0's by glTexCoord2f, unit 1's by
 * glMultiTexCoord2f, unit 2's by glMultiTexCoord2fv, unit 3's by glMultiTexCoord4f (r 0, q 1). */
static void unitsQuad(float x, float y, int units) {
    glBegin(GL_QUADS);
    for (int c = 0; c < 4; ++c) {
        glColor4fv(kUnitColours[c]);
        glNormal3fv(kUnitNormals[c]);
        for (int u = 0; u < units; ++u) {
            const GLfloat st[2] = {unitCoord(u, c, 0), unitCoord(u, c, 1)};
            if (u == 0) glTexCoord2f(st[0], st[1]);
            else if (u == 1) glMultiTexCoord2f(GL_TEXTURE1, st[0], st[1]);
            else if (u == 2) glMultiTexCoord2fv(GL_TEXTURE2, st);
            else glMultiTexCoord4f(GL_TEXTURE0 + (GLenum)u, st[0], st[1], 0.0f, 1.0f);
        }
        glVertex2f(x + kUnitSize * kUnitCorners[c][0], y + kUnitSize * kUnitCorners[c][1]);
    }
    glEnd();
}

/* Unit `unit` on with a texture and an environment mode; it stays the active unit. */
static void unitUse(int unit, int texture, GLenum mode) {
    glActiveTexture(GL_TEXTURE0 + (GLenum)unit);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, unitTex[texture]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)mode);
}

/* GL_COMBINE on unit 1 from its own TEXTURE, PREVIOUS (unit 0's result), PRIMARY_COLOR and CONSTANT (unit 1's
 * GL_TEXTURE_ENV_COLOR): INTERPOLATE by one minus the primary alpha (PREVIOUS where that alpha is 1); ADD_SIGNED
 * scaled by 2 with the alphas modulated; the texture by the constant with PREVIOUS alpha times the texture's. */
static const struct Combiner kUnitCombiners[3] = {
    {GL_INTERPOLATE, GL_REPLACE, {GL_TEXTURE, GL_PREVIOUS, GL_PRIMARY_COLOR},
     {GL_SRC_COLOR, GL_SRC_COLOR, GL_ONE_MINUS_SRC_ALPHA},
     {GL_PREVIOUS, GL_TEXTURE, GL_CONSTANT}, {GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA}, 1, 1},
    {GL_ADD_SIGNED, GL_MODULATE, {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT}, {GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA},
     {GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT}, {GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA}, 2, 1},
    {GL_MODULATE, GL_MODULATE, {GL_TEXTURE, GL_CONSTANT, GL_PREVIOUS}, {GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA},
     {GL_PREVIOUS, GL_TEXTURE, GL_CONSTANT}, {GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA}, 1, 1}};

static float unitX(int column) { return 8.0f + 44.0f * (float)column; }

static void drawUnits(void) {
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, kTraceWidth, 0.0, kTraceHeight, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    if (!unitTex[0]) defineUnits();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    /* GL_TEXTURE_ENV_COLOR is per unit: unit 0's (MODULATE throughout, so unused) differs from unit 1's and 3's. */
    static const GLfloat envColour0[4] = {0.9f, 0.15f, 0.5f, 0.5f}, envColour1[4] = {0.2f, 0.9f, 0.35f, 0.6f},
                         envColour3[4] = {1.0f, 0.8f, 0.1f, 0.5f};
    glActiveTexture(GL_TEXTURE3);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColour3);
    glActiveTexture(GL_TEXTURE1);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColour1);
    glActiveTexture(GL_TEXTURE0);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColour0);

    /* Row 1 (y 192). Two units, both MODULATE: unit 0's RGB times unit 1's LUMINANCE times the colour, unit 1's
     * coordinates beyond 1 (REPEAT); then LUMINANCE_ALPHA on unit 1 (CLAMP_TO_EDGE: the edge texels stretch). */
    unitUse(0, kUnitRgb, GL_MODULATE);
    unitUse(1, kUnitLum, GL_MODULATE);
    unitsQuad(unitX(0), 192.0f, 2);
    unitUse(0, kUnitRgb2, GL_MODULATE);
    unitUse(1, kUnitLumAlpha, GL_MODULATE);
    unitsQuad(unitX(1), 192.0f, 2);
    /* Unit 0 MODULATE of RGBA, unit 1 in turn REPLACE (RGB: unit 0's alpha kept), DECAL (RGBA over unit 0's
     * result by the texture's alpha), BLEND (unit 1's own TEXTURE_ENV_COLOR) and ADD. */
    unitUse(0, kUnitRgba, GL_MODULATE);
    static const struct {
        int texture;
        GLenum mode;
    } kUnit1Envs[4] = {{kUnitRgb2, GL_REPLACE}, {kUnitRgba, GL_DECAL}, {kUnitLum, GL_BLEND}, {kUnitLumAlpha, GL_ADD}};
    for (int i = 0; i < 4; ++i) {
        unitUse(1, kUnit1Envs[i].texture, kUnit1Envs[i].mode);
        unitsQuad(unitX(2 + i), 192.0f, 2);
    }

    /* Row 2 (y 146). GL_COMBINE on unit 1 over unit 0's MODULATE (RGB_SCALE back to 1 by the last one). */
    unitUse(0, kUnitRgb, GL_MODULATE);
    static const int kCombineTextures[3] = {kUnitRgb2, kUnitLumAlpha, kUnitRgba};
    for (int i = 0; i < 3; ++i) {
        unitUse(1, kCombineTextures[i], GL_COMBINE);
        useCombiner(&kUnitCombiners[i]);
        unitsQuad(unitX(i), 146.0f, 2);
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    /* Three units (MODULATE, MODULATE of INTENSITY, MODULATE), then four (MODULATE, ADD, MODULATE of ALPHA, BLEND by unit 3's
     * colour), each unit with its own coordinates. */
    unitUse(0, kUnitRgb, GL_MODULATE);
    unitUse(1, kUnitIntensity, GL_MODULATE);
    unitUse(2, kUnitLum, GL_MODULATE);
    unitsQuad(unitX(3), 146.0f, 3);
    unitUse(0, kUnitRgba, GL_MODULATE);
    unitUse(2, kUnitAlpha, GL_MODULATE);
    unitUse(3, kUnitLumAlpha, GL_BLEND);
    unitsQuad(unitX(4), 146.0f, 4);
    glActiveTexture(GL_TEXTURE3);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE2);
    glDisable(GL_TEXTURE_2D);
    /* Unit 0 off, unit 1 on: unit 1's PREVIOUS is the primary colour. */
    unitUse(1, kUnitRgba, GL_MODULATE);
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    unitsQuad(unitX(5), 146.0f, 2);

    /* Row 3 (y 100). Texgen on unit 1 only (unit 0 takes its glTexCoord2f): OBJECT_LINEAR s and t from object
     * planes (GL 2.1 section 2.11.4), then SPHERE_MAP from the eye-space normals and positions. */
    unitUse(0, kUnitRgb, GL_MODULATE);
    unitUse(1, kUnitLum, GL_MODULATE);
    static const GLfloat planeS[4] = {0.04f, 0.015f, 0.0f, 0.1f}, planeT[4] = {-0.01f, 0.05f, 0.0f, 0.0f};
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, planeS);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, planeT);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    unitsQuad(unitX(0), 100.0f, 2);
    unitUse(1, kUnitRgb2, GL_MODULATE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    unitsQuad(unitX(1), 100.0f, 2);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    /* Unit 1's texture matrix (GL 2.1 section 2.11.2: the active unit's): rotated, scaled and moved about the
     * coordinates' centre; back to the identity after. */
    unitUse(1, kUnitLum, GL_MODULATE);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.0f);
    glRotatef(35.0f, 0.0f, 0.0f, 1.0f);
    glScalef(1.5f, 0.75f, 1.0f);
    glTranslatef(-0.5f, -0.5f, 0.0f);
    glMatrixMode(GL_MODELVIEW);
    unitsQuad(unitX(2), 100.0f, 2);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    /* Client arrays (GL 2.1 section 2.8): positions, colours and a texture coordinate array per unit, each set
     * and enabled with its unit the client active one; two quads by one glDrawArrays. */
    static GLfloat positions[8][2], colours[8][4], coords0[8][2], coords1[8][2];
    for (int i = 0; i < 8; ++i) {
        const int q = i / 4, c = i % 4;
        positions[i][0] = unitX(3 + q) + kUnitSize * kUnitCorners[c][0];
        positions[i][1] = 100.0f + kUnitSize * kUnitCorners[c][1];
        memcpy(colours[i], kUnitColours[(c + q) % 4], sizeof colours[i]);
        coords0[i][0] = unitCoord(0, c, 0), coords0[i][1] = unitCoord(0, c, 1);
        coords1[i][0] = unitCoord(q ? 3 : 1, c, 0), coords1[i][1] = unitCoord(q ? 3 : 1, c, 1);
    }
    unitUse(0, kUnitRgba, GL_MODULATE);
    unitUse(1, kUnitLum, GL_MODULATE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, positions);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, colours);
    glClientActiveTexture(GL_TEXTURE0);
    glTexCoordPointer(2, GL_FLOAT, 0, coords0);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE1);
    glTexCoordPointer(2, GL_FLOAT, 0, coords1);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glDrawArrays(GL_QUADS, 0, 8);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);

    /* Row 4 (y 54). glPushAttrib(GL_TEXTURE_BIT) saves every unit's binding and environment and the active unit
     * (GL 2.1 table 6.20): unit 1 DECAL of RGBA inside, MODULATE of LUMINANCE again after the pop, with unit 0
     * the active one again. */
    unitUse(0, kUnitRgb, GL_MODULATE);
    unitUse(1, kUnitLum, GL_MODULATE);
    glActiveTexture(GL_TEXTURE0);
    glPushAttrib(GL_TEXTURE_BIT);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, unitTex[kUnitRgba]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    unitsQuad(unitX(0), 54.0f, 2);
    glPopAttrib();
    unitsQuad(unitX(1), 54.0f, 2);
    /* A display list holding unit 1's selection, binding and environment (all compiled: GL 2.1 section 5.4) and
     * a quad with glMultiTexCoord2f; it leaves unit 0 the active one. Compiled once, called every frame. */
    static GLuint list;
    if (!list) {
        list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, unitTex[kUnitAlpha]);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
        unitsQuad(unitX(2), 54.0f, 2);
        glActiveTexture(GL_TEXTURE0);
        glEndList();
    }
    unitUse(0, kUnitRgb2, GL_MODULATE);
    glCallList(list);

    /* Row 5 (y 8). Lit (GL_COLOR_MATERIAL, a normal per vertex): the lit colour is the primary colour unit 0
     * takes, through two units. */
    static const GLfloat light[4] = {0.3f, 0.4f, 1.0f, 0.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_COLOR_MATERIAL);
    static const int kLitTextures[3][2] = {
        {kUnitRgb, kUnitLum}, {kUnitRgba, kUnitRgb2}, {kUnitLumAlpha, kUnitIntensity}};
    static const GLenum kLitModes[3] = {GL_MODULATE, GL_ADD, GL_MODULATE};
    for (int i = 0; i < 3; ++i) {
        unitUse(0, kLitTextures[i][0], GL_MODULATE);
        unitUse(1, kLitTextures[i][1], kLitModes[i]);
        unitsQuad(unitX(i), 8.0f, 2);
    }
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);

    /* Every unit off, unit 1 back to MODULATE, unit 0 the active one. */
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_BLEND);
}

static void drawTexenv(int frame, int argc, char** argv) {
    if (argc > 1 && strcmp(argv[1], "units") == 0) {
        drawUnits();
        return;
    }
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
