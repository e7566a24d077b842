/* Textures with GL_MODULATE: texture objects (glGenTextures, glBindTexture, glDeleteTextures), glTexImage2D of
 * GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA and GL_ALPHA unsigned bytes read with glPixelStorei unpack
 * alignment 4 and 1, row length and skips; nearest and linear filters, GL_REPEAT, GL_CLAMP (nearest),
 * GL_CLAMP_TO_EDGE and GL_MIRRORED_REPEAT; a gluBuild2DMipmaps texture drawn minified; a glTexImage2D compiled
 * into a display list; a deleted name bound again (no image: GL draws untextured); every glTexCoord form.
 * Mip levels of the program's own that are not a 2x2 box filter (each level its own pattern), sampled
 * trilinearly with GL_TEXTURE_LOD_BIAS 0.6 and -0.8; GL_TEXTURE_MAX_ANISOTROPY_EXT on the default texture,
 * which is never drawn with an image; the unit's GL_TEXTURE_LOD_BIAS (glTexEnv GL_TEXTURE_FILTER_CONTROL) 0.35 on
 * one quad, inside glPushAttrib(GL_TEXTURE_BIT); GL_TEXTURE_BASE_LEVEL / MAX_LEVEL / MIN_LOD / MAX_LOD at values
 * that change nothing. GL_GENERATE_MIPMAP (GL 1.4): a 32x16 RGBA image whose levels Mesa derives,
 * derived again after a glTexSubImage2D of level 0, drawn minified and trilinear; a 7x5 one (odd: lampa does not
 * reproduce those levels) drawn without a mipmap filter, so never read; glGenerateMipmap of a 16x8 one. Argument "formats": only textures of the
 * sized internal formats Mesa keeps in fewer bits (RGBA4, RGBA2, RGB4, RGB5 with a sub-image, RGB5_A1, R3_G3_B2,
 * LUMINANCE4_ALPHA4; and ALPHA4, LUMINANCE4, LUMINANCE6_ALPHA2, INTENSITY4, which it keeps in 8), nearest and
 * linear, and an RGBA4 one with GL_GENERATE_MIPMAP drawn trilinear. Argument "types": one 16x16 texture per pixel
 * type of GL 1.x (bytes, shorts and ints signed and unsigned, floats in and out of [0, 1], every packed type),
 * random values, drawn nearest. Argument "lit": the same quads lit by GL_LIGHT0 (the frame holds one lighting state); "clamp-linear": the
 * GL_CLAMP texture filtered with GL_LINEAR (blends the border colour in). Argument "copies" (a window
 * with alpha bits): textures copied from the frame's own pixels: a scene of coloured quads (alpha 0.6 on some)
 * in the lower left, glCopyTexImage2D of it as RGBA, RGB, LUMINANCE, ALPHA, LUMINANCE_ALPHA, INTENSITY and
 * RGB8, glCopyTexSubImage2D into an uploaded image, and into one texture twice with a draw sampling it between;
 * then a clear of both buffers and the copies drawn GL_REPLACE (nearest, and one linear), GL_MODULATE blended. */
#include <string.h>

#include <GL/glu.h>
#include <GL/glext.h>

#include "trace_glx.h"

#include <GL/glx.h>

enum { kTextures = 11 };
static GLuint tex[kTextures], tex1d;
static GLuint list;
static int lit, clampLinear, formats, types;
enum { kTypes = 18 };
static GLuint typeTex[kTypes];
static const GLenum kTypeList[kTypes] = {GL_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT,
                                         GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_SHORT_5_6_5,
                                         GL_UNSIGNED_SHORT_5_6_5_REV, GL_UNSIGNED_SHORT_4_4_4_4,
                                         GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_UNSIGNED_SHORT_5_5_5_1,
                                         GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_INT_8_8_8_8,
                                         GL_UNSIGNED_INT_8_8_8_8_REV, GL_UNSIGNED_INT_10_10_10_2,
                                         GL_UNSIGNED_INT_2_10_10_10_REV};
static unsigned lcg = 12345u;
static unsigned nextRandom(void) { lcg = lcg * 1664525u + 1013904223u; return lcg; }
enum { kFormats = 12 };
static GLuint fmtTex[kFormats];
static const GLenum kSized[kFormats] = {GL_RGBA4, GL_RGBA2, GL_RGB4, GL_RGB5, GL_RGB5_A1, GL_R3_G3_B2,
                                        GL_LUMINANCE4_ALPHA4, GL_ALPHA4, GL_LUMINANCE4, GL_LUMINANCE6_ALPHA2,
                                        GL_INTENSITY4, GL_RGBA4};

static unsigned char texel(int x, int y, int c, int seed) { return (unsigned char)((x * 67 + y * 29 + c * 101 + seed * 13 + ((x ^ y) & 1) * 120) & 255); }

/* w x h texels of n components, rows padded to `align`, starting `skipRows` rows and `skipPixels` pixels into
 * an image `rowLength` texels wide (0: w). */
static void fill(unsigned char* out, int w, int h, int n, int align, int rowLength, int skipPixels, int skipRows, int seed) {
    const int rl = rowLength ? rowLength : w;
    const int stride = (rl * n + align - 1) / align * align;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < n; ++c) out[(skipRows + y) * stride + (skipPixels + x) * n + c] = texel(x, y, c, seed);
}

static void params(GLint minFilter, GLint magFilter, GLint wrapS, GLint wrapT) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, minFilter);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLfloat)magFilter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrapS);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrapT);
}

static void define(void) {
    static unsigned char buf[64 * 64 * 4];
    glGenTextures(kTextures, tex);
    /* A 1-D RGBA image of 37 texels (GL_TEXTURE_1D), linear, repeat; its t wrap is GL_CLAMP, which a 1-D texture
     * ignores. */
    glGenTextures(1, &tex1d);
    glBindTexture(GL_TEXTURE_1D, tex1d);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int i = 0; i < 37 * 4; ++i) buf[i] = (unsigned char)((i * 97 + (i / 4) * 13) & 255);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 37, 0, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_T, GL_CLAMP);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    /* 0: RGB 6x5, default unpack alignment 4 (rows of 18 bytes padded to 20), nearest, repeat. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    memset(buf, 0, sizeof buf);
    fill(buf, 6, 5, 3, 4, 0, 0, 0, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 6, 5, 0, GL_RGB, GL_UNSIGNED_BYTE, buf);
    params(GL_NEAREST, GL_NEAREST, GL_REPEAT, GL_REPEAT);
    /* 1: RGBA 8x8 from a 10-wide image, skipping 1 pixel and 2 rows, alignment 1; linear, clamp to edge. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 10);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    memset(buf, 0, sizeof buf);
    fill(buf, 8, 8, 4, 1, 10, 1, 2, 2);
    glTexImage2D(GL_TEXTURE_2D, 0, 4, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    params(GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    /* 2: RGB 32x32 mipmapped by GLU (its levels arrive as glTexImage2D per level), trilinear. */
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    fill(buf, 32, 32, 3, 1, 0, 0, 0, 3);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 32, 32, GL_RGB, GL_UNSIGNED_BYTE, buf);
    params(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 8.0f);  /* anisotropic, on the tilted quad below */
    /* GL 1.2's level and LOD range at values that change nothing for a 32x32 chain (levels 0..5). */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 5);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 0.0f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 9.0f);
    /* 3: LUMINANCE 4x4, GL_CLAMP with nearest filters (GL_CLAMP samples the border only when filtering linearly). */
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    fill(buf, 4, 4, 1, 1, 0, 0, 0, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 4, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, buf);
    params(clampLinear ? GL_LINEAR : GL_NEAREST, clampLinear ? GL_LINEAR : GL_NEAREST, GL_CLAMP, GL_CLAMP);
    /* 5: ALPHA 4x4 (GL_MODULATE keeps the colour, scales alpha), mirrored repeat, mag linear, min nearest. */
    glBindTexture(GL_TEXTURE_2D, tex[5]);
    fill(buf, 4, 4, 1, 1, 0, 0, 0, 5);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, 4, 4, 0, GL_ALPHA, GL_UNSIGNED_BYTE, buf);
    params(GL_NEAREST, GL_LINEAR, GL_MIRRORED_REPEAT, GL_MIRRORED_REPEAT);
    /* 6: uploaded, deleted, bound again below: a new object without images (GL draws the quad untextured). */
    glBindTexture(GL_TEXTURE_2D, tex[6]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 6, 5, 0, GL_RGB, GL_UNSIGNED_BYTE, buf);
    glDeleteTextures(1, &tex[6]);
    /* 4: a LUMINANCE_ALPHA 3x2 image and its filters compiled into a display list (the image is unpacked at
     * compile time: alignment 1 here, rows of 6 bytes; 4 when the list runs). */
    glBindTexture(GL_TEXTURE_2D, tex[4]);
    fill(buf, 3, 2, 2, 1, 0, 0, 0, 6);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 3, 2, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, buf);
    params(GL_NEAREST, GL_NEAREST, GL_REPEAT, GL_REPEAT);
    glEndList();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    /* 7: RGB 16x8 with every level uploaded by hand, none the box filter of the one above. */
    glBindTexture(GL_TEXTURE_2D, tex[7]);
    for (int level = 0, w = 16, h = 8; w > 0 || h > 0; ++level, w /= 2, h /= 2) {
        const int lw = w > 0 ? w : 1, lh = h > 0 ? h : 1;
        fill(buf, lw, lh, 3, 4, 0, 0, 0, 7 + 5 * level);
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, lw, lh, 0, GL_RGB, GL_UNSIGNED_BYTE, buf);
        if (lw == 1 && lh == 1) break;
    }
    params(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.6f);
    /* 8: GL_GENERATE_MIPMAP: the levels below 0 derived by Mesa at the glTexImage2D, and again at the
     * glTexSubImage2D of level 0. */
    glBindTexture(GL_TEXTURE_2D, tex[8]);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    fill(buf, 32, 16, 4, 4, 0, 0, 0, 11);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    fill(buf, 8, 8, 4, 4, 0, 0, 0, 12);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    params(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    /* 10: glGenerateMipmap (GL 3.0, EXT_framebuffer_object: found through glXGetProcAddress) of a 16x8 image. */
    {
        typedef void (*GenerateMipmap)(GLenum);
        const GenerateMipmap generate = (GenerateMipmap)glXGetProcAddress((const GLubyte*)"glGenerateMipmap");
        glBindTexture(GL_TEXTURE_2D, tex[10]);
        fill(buf, 16, 8, 4, 4, 0, 0, 0, 14);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, buf);
        if (generate) generate(GL_TEXTURE_2D);
        params(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    }
    /* 9: GL_GENERATE_MIPMAP of a 7x5 luminance image, filtered without mipmaps. */
    glBindTexture(GL_TEXTURE_2D, tex[9]);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    fill(buf, 7, 5, 1, 4, 0, 0, 0, 13);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 7, 5, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, buf);
    params(GL_LINEAR, GL_NEAREST, GL_REPEAT, GL_REPEAT);
    /* The sized formats: a 16x16 RGBA image each (smooth ramps and the checker of texel()), even ones nearest, odd
     * ones linear; RGB5 gets a sub-image; the last (RGBA4) derives its levels and is drawn trilinear. */
    glGenTextures(kFormats, fmtTex);
    for (int i = 0; i < kFormats; ++i) {
        glBindTexture(GL_TEXTURE_2D, fmtTex[i]);
        if (i == kFormats - 1) glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
        fill(buf, 16, 16, 4, 4, 0, 0, 0, 20 + i);
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)kSized[i], 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, buf);
        if (kSized[i] == GL_RGB5) {
            fill(buf, 5, 3, 3, 1, 0, 0, 0, 40);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 6, 5, 3, GL_RGB, GL_UNSIGNED_BYTE, buf);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        }
        const GLint f = i % 2 ? GL_LINEAR : GL_NEAREST;
        params(i == kFormats - 1 ? GL_LINEAR_MIPMAP_LINEAR : f, f, GL_REPEAT, GL_REPEAT);
    }
    /* The pixel types: 16x16 texels of random bits (floats: random values in [-0.25, 1.25) and some not finite),
     * RGB for the 3-component packed types, RGBA else. */
    glGenTextures(kTypes, typeTex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int i = 0; i < kTypes; ++i) {
        static unsigned char bytes[16 * 16 * 4 * 4];
        const GLenum type = kTypeList[i];
        const int three = type == GL_UNSIGNED_BYTE_3_3_2 || type == GL_UNSIGNED_BYTE_2_3_3_REV ||
                          type == GL_UNSIGNED_SHORT_5_6_5 || type == GL_UNSIGNED_SHORT_5_6_5_REV;
        for (size_t b = 0; b < sizeof bytes; ++b) bytes[b] = (unsigned char)(nextRandom() >> 23);
        if (type == GL_FLOAT) {
            float* f = (float*)bytes;
            for (int k = 0; k < 16 * 16 * 4; ++k) f[k] = -0.25f + (float)(nextRandom() >> 8) / 16777216.0f * 1.5f;
            f[5] = 1.0f / 0.0f;
            f[9] = -1.0f / 0.0f;
            f[13] = 0.0f / 0.0f;
        }
        glBindTexture(GL_TEXTURE_2D, typeTex[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, three ? GL_RGB : GL_RGBA, type, bytes);
        params(GL_NEAREST, GL_NEAREST, GL_REPEAT, GL_REPEAT);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glBindTexture(GL_TEXTURE_2D, 0);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 4.0f);  /* the default texture: no image */
}

/* A quad at (x, y) of size w x h with texture coordinates s0..s1, t0..t1 (glTexCoord2f), a colour per corner. */
static void quad(float x, float y, float w, float h, float s0, float t0, float s1, float t1) {
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glColor3f(1.0f, 0.9f, 0.8f); glTexCoord2f(s0, t0); glVertex2f(x, y);
    glColor3f(0.7f, 1.0f, 0.9f); glTexCoord2f(s1, t0); glVertex2f(x + w, y);
    glColor3f(0.9f, 0.8f, 1.0f); glTexCoord2f(s1, t1); glVertex2f(x + w, y + h);
    glColor3f(1.0f, 1.0f, 1.0f); glTexCoord2f(s0, t1); glVertex2f(x, y + h);
    glEnd();
}

/* Every glTexCoord form, one small quad each, textured with texture 0 (1-component forms: t = 0). */
static void forms(void) {
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    const float s = 16;
    int i = 0;
#define Q(a, b, c, d)                                                                              \
    do {                                                                                           \
        float x0 = (float)(10 + (i % 16) * 19), y0 = (float)(10 + (i / 16) * 19);                  \
        glBegin(GL_TRIANGLE_FAN);                                                                  \
        a; glVertex2f(x0, y0); b; glVertex2f(x0 + s, y0); c; glVertex2f(x0 + s, y0 + s); d; glVertex2f(x0, y0 + s); \
        glEnd();                                                                                   \
        ++i;                                                                                       \
    } while (0)
    static const GLfloat f1[] = {1.7f}, f2[] = {1.7f, 0.3f}, f3[] = {0.2f, 1.4f, 9.0f}, f4[] = {1.1f, 0.6f, 5.0f, 1.0f};
    static const GLdouble d1[] = {0.3}, d2[] = {0.25, 1.75}, d3[] = {1.5, 0.5, -3.0}, d4[] = {0.9, 1.9, 0.0, 1.0};
    static const GLint i1[] = {2}, i2[] = {1, 2}, i3[] = {-1, 3, 7}, i4[] = {2, -2, 1, 1};
    static const GLshort s1[] = {-1}, s2[] = {3, 1}, s3[] = {1, -3, 2}, s4[] = {-2, 2, 4, 1};
    Q(glTexCoord1f(0.1f), glTexCoord1f(0.9f), glTexCoord1fv(f1), glTexCoord1f(1.2f));
    Q(glTexCoord1d(0.1), glTexCoord1dv(d1), glTexCoord1d(1.3), glTexCoord1d(-0.4));
    Q(glTexCoord1i(0), glTexCoord1i(1), glTexCoord1iv(i1), glTexCoord1i(-1));
    Q(glTexCoord1s(0), glTexCoord1sv(s1), glTexCoord1s(2), glTexCoord1s(1));
    Q(glTexCoord2f(0, 0), glTexCoord2f(1, 0), glTexCoord2fv(f2), glTexCoord2f(0, 1));
    Q(glTexCoord2d(0, 0), glTexCoord2d(1, 0.2), glTexCoord2dv(d2), glTexCoord2d(-0.1, 1));
    Q(glTexCoord2i(0, 0), glTexCoord2i(1, 0), glTexCoord2iv(i2), glTexCoord2i(0, 1));
    Q(glTexCoord2s(0, 0), glTexCoord2s(2, 0), glTexCoord2sv(s2), glTexCoord2s(0, 2));
    Q(glTexCoord3f(0, 0, 4), glTexCoord3f(1, 0, -2), glTexCoord3fv(f3), glTexCoord3f(0, 1, 0));
    Q(glTexCoord3d(0, 0, 1), glTexCoord3d(1.5, 0, 2), glTexCoord3dv(d3), glTexCoord3d(0, 1, 3));
    Q(glTexCoord3i(0, 0, 5), glTexCoord3i(1, 0, 0), glTexCoord3iv(i3), glTexCoord3i(0, 1, -5));
    Q(glTexCoord3s(0, 0, 1), glTexCoord3s(1, 0, 1), glTexCoord3sv(s3), glTexCoord3s(0, 1, 1));
    Q(glTexCoord4f(0, 0, 0, 1), glTexCoord4f(1, 0, 3, 1), glTexCoord4fv(f4), glTexCoord4f(0, 1, 0, 1));
    Q(glTexCoord4d(0, 0, 0, 1), glTexCoord4d(1, 0, 0, 1), glTexCoord4dv(d4), glTexCoord4d(0, 1, 0, 1));
    Q(glTexCoord4i(0, 0, 0, 1), glTexCoord4i(1, 0, 0, 1), glTexCoord4iv(i4), glTexCoord4i(0, 1, 0, 1));
    Q(glTexCoord4s(0, 0, 0, 1), glTexCoord4s(1, 0, 0, 1), glTexCoord4sv(s4), glTexCoord4s(0, 1, 0, 1));
#undef Q
}

/* Argument "ranges": GL 1.2's GL_TEXTURE_BASE_LEVEL and GL_TEXTURE_MAX_LEVEL over 32x32 chains whose every level
 * is its own pattern (uploaded by hand), drawn trilinear and minified at several scales: base level 1; maximum
 * level 2 with only levels 0-2 uploaded; base 1 and maximum 3; base 2 without a mipmap filter. Beside them
 * GL_TEXTURE_MIN_LOD / MAX_LOD: MIN_LOD 1.3, MAX_LOD 0.7, MIN_LOD 0.2 with MAX_LOD 1.1, and
 * MIN_LOD 0.5 without a mipmap filter, min GL_NEAREST and mag GL_LINEAR (the clamp makes every pixel minify). */
static void ranges(int frame) {
    static GLuint rt[8];
    static unsigned char img[32 * 32 * 4];
    if (frame == 0) {
        glGenTextures(8, rt);
        for (int k = 0; k < 8; ++k) {
            glBindTexture(GL_TEXTURE_2D, rt[k]);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            for (int level = 0, size = 32; size >= 1; ++level, size /= 2) {
                if (k == 1 && level > 2) break;  /* GL_TEXTURE_MAX_LEVEL 2: levels 0-2 complete the texture */
                fill(img, size, size, 4, 1, 0, 0, 0, 20 + 7 * level + 3 * k);
                glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
            }
            params(k == 3 ? GL_LINEAR : k == 7 ? GL_NEAREST : GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
            if (k == 0 || k == 2 || k == 3) glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, k == 3 ? 2 : 1);
            if (k == 1 || k == 2) glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, k == 1 ? 2 : 3);
            if (k == 4) glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 1.3f);
            if (k == 5) glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 0.7f);
            if (k == 6) {
                glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 0.2f);
                glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1.1f);
            }
            if (k == 7) glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 0.5f);
        }
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    for (int k = 0; k < 8; ++k) {
        glBindTexture(GL_TEXTURE_2D, rt[k]);
        for (int j = 0; j < 4; ++j) {
            /* Four columns of four scales; the LOD textures in the right halves of the columns, magnified too. */
            const float size = 36.0f / (float)(1 << j), x = 4.0f + 39.0f * (float)k, y = 6.0f + (float)(j * 60);
            quad(x, y, size, size * 1.2f, 0, 0, (k >= 4 ? 0.4f : 2.0f) + (float)j * 2.5f, (k >= 4 ? 0.3f : 1.5f) + (float)j * 1.5f);
        }
    }
    glDisable(GL_TEXTURE_2D);
}

/* The lower-left 96x64 pixels the copies read: four overlapping quads, two with alpha 0.6 written as is. */
static void copySource(float shift) {
    glDisable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glColor4f(0.9f, 0.2f, 0.1f, 1.0f); glVertex2f(0, 0); glVertex2f(60, 0); glVertex2f(60, 40); glVertex2f(0, 40);
    glColor4f(0.1f, 0.8f, 0.3f, 0.6f); glVertex2f(30 + shift, 10); glVertex2f(96, 10); glVertex2f(96, 64); glVertex2f(30 + shift, 64);
    glColor4f(0.2f, 0.3f, 0.95f, 0.6f); glVertex2f(5, 30); glVertex2f(50, 24); glVertex2f(44, 60); glVertex2f(8, 64);
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.9f, 0.2f, 0.8f); glVertex2f(70, 2); glColor4f(0.5f, 0.1f, 0.7f, 0.3f); glVertex2f(94, 30);
    glColor4f(0.0f, 1.0f, 1.0f, 1.0f); glVertex2f(62 - shift, 50);
    glEnd();
}

static void copies(int frame) {
    enum { kCopyTextures = 9 };
    static GLuint ct[kCopyTextures];
    static const GLenum kCopyFormats[7] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB8};
    static unsigned char img[64 * 64 * 4];
    if (frame == 0) {
        glGenTextures(kCopyTextures, ct);
        for (int i = 0; i < kCopyTextures; ++i) {
            glBindTexture(GL_TEXTURE_2D, ct[i]);
            params(GL_NEAREST, i == 1 ? GL_LINEAR : GL_NEAREST, GL_REPEAT, GL_REPEAT);
        }
    }
    /* 7: an uploaded image the sub-copy goes into; 8: the one copied into twice. Uploaded every frame: what the
     * last frame copied into them is gone (a draw sampling it would be refused: the scene has no earlier frame). */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    fill(img, 64, 64, 4, 4, 0, 0, 0, 7);
    glBindTexture(GL_TEXTURE_2D, ct[7]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glBindTexture(GL_TEXTURE_2D, ct[8]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDisable(GL_DEPTH_TEST);
    copySource(0);
    for (int i = 0; i < 7; ++i) {
        glBindTexture(GL_TEXTURE_2D, ct[i]);
        if (i == 0) glCopyTexImage2D(GL_TEXTURE_2D, 0, kCopyFormats[i], 0, 0, 96, 64, 0);
        else glCopyTexImage2D(GL_TEXTURE_2D, 0, kCopyFormats[i], 2 * i, i, 64, 32, 0);
    }
    glBindTexture(GL_TEXTURE_2D, ct[7]);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 16, 8, 4, 4, 40, 24);
    glBindTexture(GL_TEXTURE_2D, ct[8]);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 32, 32);
    /* Drawn over the source: texture 8 after its first copy, then the source moved and copied again. */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    quad(100, 0, 64, 64, 0, 0, 1, 1);
    copySource(12);
    glBindTexture(GL_TEXTURE_2D, ct[8]);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 32, 32, 24, 20, 32, 32);
    /* The picture: every copy, on a cleared frame. */
    glClearColor(0.3f, 0.25f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    for (int i = 0; i < kCopyTextures; ++i) {
        glBindTexture(GL_TEXTURE_2D, ct[i]);
        const float x = 4.0f + (float)(i % 4) * 79.0f, y = 4.0f + (float)(i / 4) * 78.0f;
        if (i == 1) quad(x, y, 75, 74, 0.1f, 0.05f, 0.6f, 0.9f);  /* magnified, linear */
        else quad(x, y, 75, 74, 0, 0, 1, 1);
    }
    /* GL_MODULATE blended by the copied alpha over the RGBA copy. */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_BLEND);
    glBindTexture(GL_TEXTURE_2D, ct[0]);
    quad(250, 170, 66, 66, 0, 0, 1, 1);
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
}

static void draw(int frame, int argc, char** argv) {
    lit = argc > 1 && strcmp(argv[1], "lit") == 0;
    clampLinear = argc > 1 && strcmp(argv[1], "clamp-linear") == 0;
    formats = argc > 1 && strcmp(argv[1], "formats") == 0;
    types = argc > 1 && strcmp(argv[1], "types") == 0;
    trace_frame_start();
    if (argc > 1 && strcmp(argv[1], "copies") == 0) {
        copies(frame);
        return;
    }
    if (argc > 1 && strcmp(argv[1], "ranges") == 0) {
        ranges(frame);
        return;
    }
    if (frame == 0) define();
    if (types) {
        /* A 6 x 3 grid, GL_REPLACE: the texels as stored. */
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        glEnable(GL_TEXTURE_2D);
        for (int i = 0; i < kTypes; ++i) {
            glBindTexture(GL_TEXTURE_2D, typeTex[i]);
            quad(4.0f + (float)(i % 6) * 52.0f, 6.0f + (float)(i / 6) * 78.0f, 48, 72, 0, 0, 1, 1);
        }
        glDisable(GL_TEXTURE_2D);
        return;
    }
    if (formats) {
        /* Each format magnified over a 70x52 quad (a texel about 4 pixels) in a 4 x 3 grid, GL_MODULATE of the
         * corner colours; the mipmapped one minified. */
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glEnable(GL_TEXTURE_2D);
        for (int i = 0; i < kFormats; ++i) {
            glBindTexture(GL_TEXTURE_2D, fmtTex[i]);
            const float x = 8.0f + (float)(i % 4) * 78.0f, y = 10.0f + (float)(i / 4) * 76.0f;
            if (i == kFormats - 1) quad(x, y, 70, 60, 0, 0, 9, 7);
            else quad(x, y, 70, 60, 0.05f, 0.1f, 1.1f, 0.95f);
        }
        glDisable(GL_TEXTURE_2D);
        return;
    }
    if (lit) {
        static const GLfloat pos[4] = {0.3f, 0.5f, 1.0f, 0.0f}, diffuse[4] = {0.9f, 0.85f, 0.7f, 1.0f};
        static const GLfloat mat[4] = {0.8f, 0.9f, 1.0f, 1.0f};
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, mat);
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    quad(300, 220, 10, 10, 0, 0, 1, 1); /* texturing off: plain colours */
    glEnable(GL_TEXTURE_2D);
    forms();
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    quad(10, 60, 60, 50, 0, 0, 2, 2);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    quad(80, 60, 70, 70, -0.25f, -0.25f, 1.25f, 1.25f);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    quad(160, 60, 24, 24, 0, 0, 4, 4);
    glPushMatrix();
    glTranslatef(250, 90, 0);
    glRotatef(35, 0, 0, 1);
    glScalef(1.0f, 0.4f, 1.0f);
    quad(-30, -30, 60, 60, 0, 0, 7, 7); /* minified more along t */
    glPopMatrix();
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    quad(10, 140, 50, 50, -0.5f, -0.5f, 1.5f, 1.5f);
    glBindTexture(GL_TEXTURE_2D, tex[4]);
    glCallList(list);
    quad(70, 140, 50, 50, 0, 0, 1.5f, 2);
    glBindTexture(GL_TEXTURE_2D, tex[5]);
    quad(130, 140, 50, 50, -0.2f, 0, 3, 3);
    glBindTexture(GL_TEXTURE_2D, tex[6]); /* deleted: a new object without images */
    quad(190, 140, 30, 30, 0, 0, 1, 1);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    quad(230, 140, 40, 40, 0, 0, 1, 1);
    glBindTexture(GL_TEXTURE_2D, tex[7]);  /* its own levels, biased: minified, tilted */
    quad(10, 200, 60, 30, 0, 0, 9, 5);
    /* The unit's own LOD bias (GL_TEXTURE_FILTER_CONTROL), added to the texture's, inside a pushed texture group
     * that restores it to 0 for everything after. */
    glPushAttrib(GL_TEXTURE_BIT);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0.35f);
    glPushMatrix();
    glTranslatef(120, 215, 0);
    glRotatef(20, 0, 0, 1);
    glScalef(1.0f, 0.3f, 1.0f);
    quad(-40, -40, 80, 80, 0, 0, 11, 6);
    glPopMatrix();
    glPopAttrib();
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, -0.8f);  /* for the next quad and the next frame's */
    quad(170, 195, 40, 40, 0, 0, 6, 3);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.6f);
    /* Flat quads in perspective, trilinear, over the rest: one colour (unlit, Mesa splits them as smooth quads) and
     * a colour per corner (split around the provoking vertex). */
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glTranslatef(-0.9f, -0.45f, -3.0f);
    glRotatef(61.0f, 1.0f, 0.4f, 0.2f);
    glColor4f(1.0f, 0.5f, 0.9f, 0.95f);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(-0.7f, -0.7f);
    glTexCoord2f(3, 0); glVertex2f(0.7f, -0.7f);
    glTexCoord2f(3, 3); glVertex2f(0.7f, 0.7f);
    glTexCoord2f(0, 3); glVertex2f(-0.7f, 0.7f);
    glEnd();
    glLoadIdentity();
    glTranslatef(0.9f, -0.45f, -3.0f);
    glRotatef(-55.0f, 1.0f, 0.3f, 0.1f);
    quad(-0.7f, -0.7f, 1.4f, 1.4f, 0, 0, 3, 3);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glDisable(GL_TEXTURE_2D);
    quad(280, 140, 30, 30, 0, 0, 1, 1);
    /* GL_TEXTURE_1D: s across two quads, t of any value (ignored); with GL_TEXTURE_2D on too, the 2-D texture. */
    glEnable(GL_TEXTURE_1D);
    glBindTexture(GL_TEXTURE_1D, tex1d);
    quad(280, 60, 35, 30, -1.3f, 5.0f, 2.2f, -7.0f);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    quad(280, 100, 35, 25, 0, 0, 1, 1);
    glDisable(GL_TEXTURE_1D);
    /* The derived levels (texture 8) minified over two quads, and texture 9 magnified. */
    glDisable(GL_DEPTH_TEST);
    glBindTexture(GL_TEXTURE_2D, tex[8]);
    quad(222, 182, 44, 44, 0, 0, 5, 7);
    quad(268, 182, 22, 44, 0, 0, 9, 4);
    glBindTexture(GL_TEXTURE_2D, tex[9]);
    quad(292, 182, 26, 44, 0, 0, 1, 1);
    glBindTexture(GL_TEXTURE_2D, tex[10]);
    quad(222, 228, 96, 10, 0, 0, 12, 1);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_TEXTURE_2D);
}

int main(int argc, char** argv) {
    if (argc > 1 && strcmp(argv[1], "copies") == 0) trace_glx_alpha_bits = 8;  /* the copies read alpha */
    return trace_glx_run("trace_textures", draw, argc, argv);
}
