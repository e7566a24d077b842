/* Pixel rectangles (GL 2.1 sections 2.13, 3.7): glBitmap at raster positions, the way GLUT and glXUseXFont draw
 * text. A 5x7 font of its own, drawn with glRasterPos2i under an orthographic projection and xmove advancing the
 * raster position; glyphs compiled into display lists (glXUseXFont's way) and called with glCallLists; rows of
 * 13-pixel-wide bitmaps at GL_UNPACK_ALIGNMENT 1 and 4 (rows padded), GL_UNPACK_LSB_FIRST, GL_UNPACK_ROW_LENGTH
 * with GL_UNPACK_SKIP_PIXELS / _ROWS; xorig / yorig moving the image; a raster position under a perspective
 * projection (a label in 3-D), one outside the view volume (nothing drawn, the moves still move nothing: the
 * position is invalid); glWindowPos2i; a translucent colour blended, a scissor box and a colour mask over
 * bitmaps; lit quads drawn between them. Beside them glDrawPixels (drawImages). */
#include "trace_glx.h"

#include <GL/glext.h>

/* Digits and a few letters, 5 wide and 7 high, bottom row first (GL's order), the most significant bit left. */
static const unsigned char kGlyphs[12][7] = {
    {0x70, 0x88, 0xC8, 0xA8, 0x98, 0x88, 0x70}, {0xF8, 0x20, 0x20, 0x20, 0x20, 0x60, 0x20},
    {0xF8, 0x40, 0x20, 0x10, 0x08, 0x88, 0x70}, {0x70, 0x88, 0x08, 0x30, 0x08, 0x88, 0x70},
    {0x10, 0x10, 0xF8, 0x90, 0x50, 0x30, 0x10}, {0x70, 0x88, 0x08, 0x08, 0xF0, 0x80, 0xF8},
    {0x70, 0x88, 0x88, 0xF0, 0x80, 0x40, 0x30}, {0x40, 0x40, 0x40, 0x20, 0x10, 0x08, 0xF8},
    {0x70, 0x88, 0x88, 0x70, 0x88, 0x88, 0x70}, {0x60, 0x10, 0x08, 0x78, 0x88, 0x88, 0x70},
    {0x88, 0x88, 0xF8, 0x88, 0x88, 0x50, 0x20}, {0xF0, 0x88, 0x88, 0xF0, 0x88, 0x88, 0xF0}};

/* An orthographic projection of the window's pixels, the identity modelview. */
static void windowProjection(void) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, kTraceWidth, 0, kTraceHeight, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void text(int x, int y, const char* s) {
    glRasterPos2i(x, y);
    for (; *s; ++s) {
        const int g = *s >= '0' && *s <= '9' ? *s - '0' : *s == 'A' ? 10 : 11;
        glBitmap(5, 7, 0.0f, 0.0f, 6.0f, 0.0f, kGlyphs[g]);
    }
}

/* A 13 x 9 pattern: rows of 2 bytes (13 bits used), a border and a diagonal. */
static void wide(unsigned char out[9][2], int lsb) {
    for (int y = 0; y < 9; ++y) {
        unsigned bits = 0;
        for (int x = 0; x < 13; ++x)
            if (y == 0 || y == 8 || x == 0 || x == 12 || x == y + 2) bits |= 1u << x;
        for (int b = 0; b < 2; ++b) {
            unsigned char byte = 0;
            for (int k = 0; k < 8; ++k) {
                const int x = 8 * b + k;
                if (x < 13 && (bits >> x) & 1u) byte |= (unsigned char)(lsb ? 1u << k : 0x80u >> k);
            }
            out[y][b] = byte;
        }
    }
}

/* glDrawPixels: an RGBA image of unsigned bytes (alpha varying, blended), RGB rows of 7 pixels at alignment 4, a
 * LUMINANCE one, RGB in GL_UNSIGNED_SHORT_5_6_5, glPixelZoom 2 and 1.5, a fractional raster position, the program's
 * own alpha test, an image compiled into a display list (unpacked then, drawn later under another alignment). */
static void drawImages(void) {
    static unsigned char rgba[12][10][4], rgb[9][8][3], lum[8][11];
    static unsigned short packed[6][6];
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 10; ++x) {
            rgba[y][x][0] = (unsigned char)(25 * x), rgba[y][x][1] = (unsigned char)(20 * y);
            rgba[y][x][2] = (unsigned char)(255 - 20 * x), rgba[y][x][3] = (unsigned char)(60 + 16 * y);
        }
    for (int y = 0; y < 9; ++y)
        for (int x = 0; x < 8; ++x) rgb[y][x][0] = (unsigned char)(30 * y), rgb[y][x][1] = (unsigned char)(200 - 25 * x), rgb[y][x][2] = 90;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 11; ++x) lum[y][x] = (unsigned char)(((x ^ y) & 1) ? 240 : 40 + 10 * x);
    for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 6; ++x) packed[y][x] = (unsigned short)((5 * x) << 11 | (10 * y) << 5 | (31 - 4 * x));
    windowProjection();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glRasterPos2i(220, 130);
    glDrawPixels(10, 12, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glDisable(GL_BLEND);
    glRasterPos2i(240, 130);
    glDrawPixels(11, 8, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);  /* rows of 24 bytes: already a multiple of 4 */
    glRasterPos2i(260, 130);
    glDrawPixels(8, 9, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glRasterPos2i(280, 130);
    glDrawPixels(6, 6, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, packed);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelZoom(2.0f, 2.0f);
    glRasterPos2i(220, 95);
    glDrawPixels(10, 12, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glPixelZoom(1.5f, 1.5f);
    glRasterPos2f(250.3f, 95.6f);
    glDrawPixels(11, 8, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
    glPixelZoom(1.0f, 1.0f);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glRasterPos2i(280, 95);
    glDrawPixels(10, 12, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glDisable(GL_ALPHA_TEST);
    static GLuint list;
    if (!list) {
        list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glDrawPixels(8, 9, GL_RGB, GL_UNSIGNED_BYTE, rgb);
        glEndList();
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);  /* the list's image was unpacked at alignment 1 */
    glRasterPos2i(300, 95);
    glCallList(list);
}

static void drawPixels(int frame, int argc, char** argv) {
    (void)frame;
    (void)argc;
    (void)argv;
    /* GL 1.4's glWindowPos2i, which the Linux ABI's libGL need not export. */
    static PFNGLWINDOWPOS2IPROC windowPos2i;
    if (!windowPos2i) windowPos2i = (PFNGLWINDOWPOS2IPROC)glXGetProcAddress((const GLubyte*)"glWindowPos2i");
    glClearColor(0.1f, 0.12f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    windowProjection();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    /* Text in three colours, one raster position per line. */
    glColor3f(1.0f, 1.0f, 0.3f);
    text(8, 220, "0123456789AB");
    glColor3f(0.3f, 0.9f, 1.0f);
    text(8, 208, "31415926");
    glColor4f(1.0f, 0.4f, 0.6f, 1.0f);
    text(100, 208, "2718281828");
    /* Glyph display lists called by glCallLists (glXUseXFont's way), the raster colour set before. */
    static GLuint base;
    if (!base) {
        base = glGenLists(12);
        for (int g = 0; g < 12; ++g) {
            glNewList(base + (GLuint)g, GL_COMPILE);
            glBitmap(5, 7, 0.0f, 0.0f, 7.0f, 0.0f, kGlyphs[g]);
            glEndList();
        }
    }
    glColor3f(0.9f, 0.9f, 0.9f);
    glRasterPos2i(8, 190);
    glListBase(base);
    static const GLubyte kDigits[10] = {9, 8, 7, 6, 5, 4, 3, 2, 1, 0};
    glCallLists(10, GL_UNSIGNED_BYTE, kDigits);
    /* 13-pixel rows: alignment 1 (rows of 2 bytes), alignment 4 (padded to 4), LSB first. */
    static unsigned char msb[9][2], lsbRows[9][2], padded[9][4];
    wide(msb, 0);
    wide(lsbRows, 1);
    for (int y = 0; y < 9; ++y) padded[y][0] = msb[y][0], padded[y][1] = msb[y][1], padded[y][2] = 0xFF, padded[y][3] = 0xFF;
    glColor3f(0.2f, 1.0f, 0.3f);
    glRasterPos2i(8, 160);
    glBitmap(13, 9, 0.0f, 0.0f, 16.0f, 0.0f, &msb[0][0]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glBitmap(13, 9, 0.0f, 0.0f, 16.0f, 0.0f, &padded[0][0]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glBitmap(13, 9, 0.0f, 0.0f, 16.0f, 0.0f, &lsbRows[0][0]);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    /* Row length and skips: a 5x7 glyph cut out of the padded rows (skip 3 pixels, 1 row, rows of 32 pixels). */
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 32);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glBitmap(5, 7, 0.0f, 0.0f, 16.0f, 0.0f, &padded[0][0]);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    /* xorig / yorig move the image against the raster position (fractions: the floor picks the pixel). */
    glColor3f(1.0f, 0.6f, 0.2f);
    glRasterPos2f(100.25f, 160.5f);
    glBitmap(13, 9, 2.5f, -3.0f, 20.0f, 0.5f, &msb[0][0]);
    glBitmap(13, 9, -1.0f, 1.75f, 20.0f, 0.0f, &msb[0][0]);
    /* glWindowPos2i (GL 1.4): window coordinates as given. */
    glColor3f(0.6f, 0.6f, 1.0f);
    windowPos2i(200, 160);
    glBitmap(13, 9, 0.0f, 0.0f, 0.0f, 0.0f, &msb[0][0]);
    /* A lit quad, then a label at a raster position under a perspective projection, and one outside it. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.75, 0.75, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -0.8f, -3.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    const GLfloat light[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glBegin(GL_QUADS);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(-0.6f, -0.3f, 0.0f);
    glVertex3f(0.6f, -0.3f, 0.0f);
    glVertex3f(0.6f, 0.3f, 0.0f);
    glVertex3f(-0.6f, 0.3f, 0.0f);
    glEnd();
    glDisable(GL_LIGHTING);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos3f(-0.5f, 0.35f, 0.0f);
    glBitmap(5, 7, 0.0f, 0.0f, 6.0f, 0.0f, kGlyphs[10]);
    glBitmap(5, 7, 0.0f, 0.0f, 6.0f, 0.0f, kGlyphs[11]);
    glRasterPos3f(5.0f, 0.0f, 0.0f);  /* outside the view volume: invalid, nothing drawn */
    glBitmap(5, 7, 0.0f, 0.0f, 6.0f, 0.0f, kGlyphs[1]);
    /* Blending, a scissor box and a colour mask over bitmaps (back in window coordinates). */
    windowProjection();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1.0f, 1.0f, 1.0f, 0.5f);
    text(8, 40, "88888888");
    glDisable(GL_BLEND);
    glEnable(GL_SCISSOR_TEST);
    glScissor(100, 40, 20, 4);
    glColor3f(1.0f, 0.2f, 0.2f);
    text(100, 40, "8888");
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
    glColor3f(1.0f, 1.0f, 1.0f);
    text(160, 40, "8888");
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    drawImages();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

int main(int argc, char** argv) { return trace_glx_run("trace_pixels", drawPixels, argc, argv); }
