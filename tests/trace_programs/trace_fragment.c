#define GL_GLEXT_PROTOTYPES 1
/* Per-fragment state: blending with every GL 1.x factor, the ones that read the destination alpha over a
 * backdrop of alpha 0.3 (this mode's visual asks for alpha bits), glBlendFuncSeparate, glBlendEquation(Separate) and glBlendColor; the depth
 * test off, every depth function, glDepthMask(GL_FALSE); glColorMask; translucent, overlapping, lit and unlit
 * quads. `trace_fragment alpha`: the alpha test, each of the eight functions against references 0, 0.25, 0.5
 * (0.5 * 255 is a tie for the 8-bit rounding), 0.6 and 1.5 (glAlphaFunc clamps it to 1), over alpha
 * gradients, lit and unlit, one function changed between draws of one frame. `trace_fragment clears`: glClear
 * between draws, of colour and depth (what was drawn is gone), of depth only, of colour only (the depths stay),
 * of depth under glDepthMask(GL_FALSE) (nothing), a glClearDepth other than 1, and under glColorMask (some
 * channels; none: nothing; with depth in a scissor box). `trace_fragment scissor`:
 * GL_SCISSOR_TEST per draw with boxes inside, across the window's edges, of zero width, one pixel, and
 * glScissor's GL_INVALID_VALUE (ignored); lines and points in a box; clears within a box between draws.
 * `trace_fragment offset`: GL_POLYGON_OFFSET_FILL, glPolygonOffset factors and units pulling a quad set just
 * behind a tilted one in front of it or not, pushing a coplanar one back; lines not offset. `trace_fragment
 * picking`: a GL_SELECT pass (name stack, draws, a glClear, a colour and a light changed) and a GL_FEEDBACK
 * pass before the frame's own draws: they draw and clear nothing, their state changes stay. `trace_fragment
 * stencil`: the stencil test with every function and operation, masks, a ref GL clamps, the depth-fail
 * operation, a first stencil clear to 3, one within a scissor box between draws and one under glStencilMask(0xF0)
 * in a box, the values shown by
 * GL_EQUAL passes. `trace_fragment ranges`: glDepthRange halves, a reversed range with GL_GREATER, a range
 * of one value, tilted quads crossing, values GL clamps. `trace_fragment logic`: GL_COLOR_LOGIC_OP with each of
 * the sixteen glLogicOp operations over colour bars, with blending on as well (the logic op wins).
 * `trace_fragment wire`: glPolygonMode GL_LINE of triangles, strips and fans, widths 1 to 3, stippled, smooth,
 * lit, flat, culled (front GL_LINE and back GL_FILL with the back faces culled), depth-tested against a quad;
 * glPolygonMode GL_POINT of strips and fans, sizes 1 to 4, lit, flat, culled, depth-tested.
 * `trace_fragment edges`: GL_POLYGON_OFFSET_LINE and _POINT pulling polygons drawn as lines and points in front
 * of a coplanar quad (GL_POLYGON_OFFSET_FILL, which does not act on them, beside), flat and tilted; two-sided
 * lighting of triangles drawn as lines and points, front and back faces in their own materials; quads, a twisted
 * quad strip and polygons drawn as lines and as points (their own edges only), lit two-sided, wide, culled.
 * `trace_fragment faces`: front and back faces in different polygon modes without culling (FILL and LINE,
 * LINE and POINT lit two-sided, POINT and FILL), twisted triangle and quad strips. `trace_fragment trails`:
 * frames after the first draw over the previous frame's pixels without clearing (a fade, moving quads added).
 * `trace_fragment nodepth PPM [no-linear]`: a window without depth, stencil and alpha bits, both tests on,
 * blending with the destination-alpha factors (which read 1); frame 2 writes its own pixels to PPM;
 * `no-linear`: llvmpipe's linear rasterizer off. */
#include "trace_glx.h"
#include "trace_trails.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <GL/glext.h>

static void quad(float x, float y, float w, float h, float z, float r, float g, float b, float a) {
    glColor4f(r, g, b, a);
    glBegin(GL_QUADS);
    glVertex3f(x, y, z); glVertex3f(x + w, y, z); glVertex3f(x + w, y + h, z); glVertex3f(x, y + h, z);
    glEnd();
}

static const GLenum kSrc[] = {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR,
                              GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_CONSTANT_COLOR,
                              GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA};
static const GLenum kDepth[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};

/* A quad whose alpha runs from 0 (left) to 1 (right), the colour from (r, g, b). */
static void gradient(float x, float y, float w, float h, float r, float g, float b) {
    glBegin(GL_QUADS);
    glColor4f(r, g, b, 0.0f); glVertex3f(x, y, 0);
    glColor4f(g, b, r, 1.0f); glVertex3f(x + w, y, 0);
    glColor4f(b, r, g, 1.0f); glVertex3f(x + w, y + h, 0);
    glColor4f(r, b, g, 0.0f); glVertex3f(x, y + h, 0);
    glEnd();
}

static void drawAlpha(int frame) {
    static const GLfloat refs[5] = {0.0f, 0.25f, 0.5f, 0.6f, 1.5f};
    static const GLfloat light[4] = {0.3f, 0.4f, 1.0f, 0.0f};
    trace_frame_start();
    glEnable(GL_ALPHA_TEST);
    for (int f = 0; f < 8; ++f)
        for (int r = 0; r < 5; ++r) {
            if (r >= 3) { /* the last two columns lit: the alpha is the material diffuse's, tracked */
                glEnable(GL_LIGHTING);
                glEnable(GL_LIGHT0);
                glLightfv(GL_LIGHT0, GL_POSITION, light);
                glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
                glEnable(GL_COLOR_MATERIAL);
                glNormal3f(0.0f, 0.0f, 1.0f);
            }
            glAlphaFunc(kDepth[f], refs[r] + 0.001f * (float)frame * (r == 3));
            gradient(4.0f + 63.0f * (float)r, 2.0f + 29.5f * (float)f, 60.0f, 27.0f, 0.9f, 0.5f, 0.2f);
            if (r >= 3) {
                glDisable(GL_COLOR_MATERIAL);
                glDisable(GL_LIGHTING);
            }
        }
    glDisable(GL_ALPHA_TEST);
}

/* glOrtho(..., -10, 10) puts eye z at window depth 0.5 - z / 20: z = 3 at 0.35, -3 at 0.65, -4 at 0.7. */
static void drawClears(int frame) {
    trace_frame_start();
    quad(0, 0, 320, 240, 0, 1, 1, 1, 1);  /* wiped by the next clear */
    glClearColor(0.15f, 0.1f, 0.05f, 1.0f);
    glClearDepth(0.45);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glClearDepth(1.0);
    quad(10, 10, 100, 100, 3, 0.9f, 0.2f, 0.1f, 1);   /* depth 0.35 < 0.45: drawn */
    quad(60, 60, 100, 100, -3, 0.1f, 0.9f, 0.2f, 1);  /* 0.65: behind the cleared depth, not drawn */
    glClear(GL_DEPTH_BUFFER_BIT);
    quad(80, 80, 100, 100, -3, 0.2f, 0.3f, 0.9f, 1);  /* drawn over the first quad */
    glClearColor(0.3f, 0.3f, 0.05f * (float)frame, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    quad(0, 0, 320, 240, -4, 0.8f, 0.8f, 0.8f, 1);    /* 0.7: everywhere but where the last quad's 0.65 is */
    glDepthMask(GL_FALSE);
    glClear(GL_DEPTH_BUFFER_BIT);                      /* clears nothing */
    glDepthMask(GL_TRUE);
    quad(200, 20, 60, 60, -4.5f, 0.9f, 0.1f, 0.9f, 1); /* 0.725 behind 0.7: not drawn */
    /* Clears under glColorMask: green and alpha kept; then no channel (clears nothing); then colour without
     * red, with depth, in a scissor box (st_cb_clear.c draws both as a quad). */
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glClearColor(0.1f, 0.9f, 0.6f + 0.05f * (float)frame, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);                      /* clears nothing */
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    quad(20, 150, 80, 60, 2, 0.9f, 0.9f, 0.2f, 1);     /* in front of everything */
    glEnable(GL_SCISSOR_TEST);
    glScissor(150, 100, 120, 90);
    glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearColor(0.7f, 0.35f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    quad(130, 80, 100, 70, -4.8f, 0.3f, 0.2f, 0.9f, 1);  /* 0.74: behind the grey quad, drawn in the box only */
}

/* No depth buffer and no stencil buffer (trace_glx_depth_bits 0): both tests on pass every fragment and write
 * nothing, a depth clear changes nothing, a colour clear alone wipes the draws before it. argv[2]: where frame
 * 2 writes its own pixels (glretrace replays with both buffers, so its snapshot is not this program's). */
static void drawNoDepth(int frame, int argc, char** argv) {
    trace_frame_start();                               /* clears colour and depth, the depth test on */
    quad(0, 0, 320, 240, 0, 1, 1, 1, 1);               /* wiped by the colour clear below */
    glClearColor(0.2f, 0.1f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    quad(20, 20, 120, 120, 5, 0.9f, 0.2f, 0.1f, 1);    /* near */
    quad(60, 60, 120, 120, -5, 0.1f, 0.9f, 0.2f, 1);   /* farther, drawn over it */
    glDepthFunc(GL_NEVER);
    quad(100, 30, 60, 60, 0, 0.2f, 0.3f, 0.9f, 1);     /* GL_NEVER passes too */
    glDepthFunc(GL_LESS);
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT);                      /* clears nothing */
    glClearDepth(1.0);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NEVER, 1, 0xFF);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    quad(180, 100, 100, 100, 1, 0.9f, 0.8f, 0.1f, 1);  /* the stencil test passes every fragment */
    glClear(GL_STENCIL_BUFFER_BIT);                    /* clears nothing */
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    quad(200, 20, 80, 60 + 10.0f * frame, -2, 0.8f, 0.3f, 0.8f, 1);
    glDisable(GL_STENCIL_TEST);
    /* No alpha bits: the destination alpha reads 1 (Mesa replaces the factors), over a backdrop whose alpha
     * 0.3 is not stored (lampa's RGBA8 buffer stores it: the replaced factors never read it). */
    quad(8, 193, 160, 34, -1, 0.3f, 0.6f, 0.5f, 0.3f);
    static const GLenum src[4] = {GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE, GL_SRC_ALPHA};
    static const GLenum dst[4] = {GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA, GL_ONE, GL_DST_ALPHA};
    glEnable(GL_BLEND);
    for (int k = 0; k < 4; ++k) {
        glBlendFunc(src[k], dst[k]);
        quad(10.0f + 40.0f * (float)k, 195, 34, 30, 0, 0.6f, 0.5f, 0.2f + 0.1f * (float)k, 0.4f);
    }
    glDisable(GL_BLEND);
    if (frame == 2 && argc > 2) trace_glx_dump(argv[2]);
}

static void drawScissor(int frame) {
    trace_frame_start();
    quad(0, 0, 320, 240, -5, 0.2f, 0.4f, 0.3f, 1);        /* the backdrop, the test off */
    glEnable(GL_SCISSOR_TEST);                              /* the box the last frame left */
    quad(280, 200, 40, 40, -4, 0.9f, 0.9f, 0.2f, 1);
    glScissor(20, 30, 100, 80);
    quad(0, 0, 320, 240, 0, 0.9f, 0.3f, 0.2f, 1);          /* only the box */
    glScissor(250 + frame, -20, 400, 100);                  /* across the right and bottom edges */
    quad(0, 0, 320, 240, 1, 0.2f, 0.3f, 0.9f, 1);
    glScissor(10, 150, 0, 50);                              /* zero width: nothing drawn */
    quad(0, 0, 320, 240, 2, 1, 1, 1, 1);
    glScissor(10, 150, -5, 50);                             /* GL_INVALID_VALUE: the box stays */
    quad(0, 0, 320, 240, 2, 1, 1, 1, 1);
    glScissor(160, 120, 1, 1);                              /* one pixel */
    quad(0, 0, 320, 240, 2, 1, 0, 1, 1);
    glScissor(130, 140, 90, 60);                            /* lines and points in a box */
    glColor3f(1, 1, 1);
    glLineWidth(3);
    glBegin(GL_LINES);
    for (int i = 0; i < 8; ++i) {
        glVertex3f(100.0f + 17.0f * (float)i, 130, 3);
        glVertex3f(140.0f + 11.0f * (float)i, 215, 3);
    }
    glEnd();
    glLineWidth(1);
    glPointSize(5);
    glBegin(GL_POINTS);
    for (int i = 0; i < 10; ++i) glVertex3f(120.0f + 11.3f * (float)i, 135.0f + 7.1f * (float)i, 3);
    glEnd();
    glPointSize(1);
    /* Clears within a box between draws: colour and depth, then a farther quad drawn into it only. */
    glScissor(40, 140, 70, 60);
    glClearColor(0.6f, 0.1f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glScissor(0, 0, 320, 240);                              /* the whole window: no limit */
    quad(30, 130, 100, 90, -6, 0.9f, 0.6f, 0.1f, 1);        /* behind the backdrop: inside the cleared box only */
    glScissor(200, 30, 50, 50);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    quad(180, 10, 100, 90, -6, 0.1f, 0.9f, 0.9f, 1);        /* only where depth was cleared */
    glScissor(290, 210, 30, 30);                            /* for the next frame's first scissored draw */
}

/* A quad from (x, y) of w x h whose z runs from z0 (left) to z1 (right). */
static void tilted(float x, float y, float w, float h, float z0, float z1) {
    glBegin(GL_QUADS);
    glVertex3f(x, y, z0); glVertex3f(x + w, y, z1); glVertex3f(x + w, y + h, z1); glVertex3f(x, y + h, z0);
    glEnd();
}

static void drawOffset(int frame) {
    static const float factors[6] = {0, 0, -1, -2, -1, 1}, units[6] = {-4, -16, 0, 0, -1, 1};
    static const float slopes[4] = {0, 0.5f, 2, 6};
    trace_frame_start();
    for (int s = 0; s < 4; ++s)
        for (int k = 0; k < 6; ++k) {
            const float x = 4.0f + 52.0f * (float)k, y = 4.0f + 58.0f * (float)s, z0 = -slopes[s], z1 = slopes[s];
            glColor3f(0.3f, 0.3f + 0.1f * (float)s, 0.4f);
            tilted(x, y, 48, 54, z0, z1);
            /* just behind: 0.000012 eye units, about 10 steps of a 24-bit depth buffer (glOrtho -10..10) */
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(factors[k], units[k] - 0.5f * (float)frame);
            glColor3f(0.9f, 0.5f, 0.1f + 0.15f * (float)k);
            tilted(x + 6, y + 6, 36, 20, z0 - 0.000012f + (z1 - z0) * 6 / 48, z0 - 0.000012f + (z1 - z0) * 42 / 48);
            glPolygonOffset(factors[k], units[k]);
            glColor3f(0.2f, 0.8f, 0.9f);
            tilted(x + 6, y + 30, 36, 18, z0 + (z1 - z0) * 6 / 48, z0 + (z1 - z0) * 42 / 48);  /* coplanar */
            glDisable(GL_POLYGON_OFFSET_FILL);
        }
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-4, -64);
    glColor3f(1, 1, 1);
    glBegin(GL_LINES);  /* not offset: hidden where it is behind */
    glVertex3f(2, 120, -8); glVertex3f(318, 121, 8);
    glEnd();
    glDisable(GL_POLYGON_OFFSET_FILL);
}

static void drawPicking(int frame) {
    static GLuint hits[64];
    static GLfloat feedback[256];
    trace_frame_start();
    quad(0, 0, 320, 240, -5, 0.2f, 0.3f, 0.4f, 1);
    glSelectBuffer(64, hits);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(1);
    quad(20, 20, 100, 100, 2, 1, 0, 0, 1);  /* no pixel */
    glLoadName(2);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);  /* clears nothing */
    glEnable(GL_LIGHTING);                                /* state changes stay */
    glEnable(GL_LIGHT0);
    glNormal3f(0, 0, 1);
    quad(100, 100, 100, 100, 2, 0, 1, 0, 1);
    glPopName();
    glRenderMode(GL_RENDER);
    glFeedbackBuffer(256, GL_3D_COLOR, feedback);
    glRenderMode(GL_FEEDBACK);
    glPassThrough(1.0f);
    quad(150, 20, 100, 100, 2, 0, 0, 1, 1);  /* no pixel */
    glRenderMode(GL_RENDER);
    quad(40 + (float)frame, 60, 200, 120, 0, 0.9f, 0.8f, 0.2f, 1);  /* lit: the light from the select pass */
    glDisable(GL_LIGHTING);
    quad(60, 30, 80, 50, 1, 0.9f, 0.2f, 0.6f, 1);
}

static void stencilPass(GLenum func, GLint ref, GLuint mask, GLenum fail, GLenum zfail, GLenum zpass) {
    glStencilFunc(func, ref, mask);
    glStencilOp(fail, zfail, zpass);
}

static void drawStencil(int frame) {
    static const GLenum ops[6] = {GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP, GL_ZERO};
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    trace_frame_start();  /* colour and depth; the stencil buffer next, to 3 */
    glClearStencil(3);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    /* Each operation twice over overlapping quads (the colour not written), values from 3. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    for (int k = 0; k < 6; ++k) {
        stencilPass(GL_ALWAYS, 0, 0xFF, GL_KEEP, GL_KEEP, ops[k]);
        quad(10.0f + 50.0f * (float)k, 10, 40, 40, 0, 1, 1, 1, 1);
        quad(20.0f + 50.0f * (float)k, 20, 40, 40, 0, 1, 1, 1, 1);
    }
    /* Replace through a value mask and a write mask: 0x5A written as its low half. */
    glStencilMask(0x0F);
    stencilPass(GL_ALWAYS, 0x5A, 0xFF, GL_KEEP, GL_KEEP, GL_REPLACE);
    quad(10, 70, 60, 40, 0, 1, 1, 1, 1);
    glStencilMask(0xFF);
    /* A clear under glStencilMask(0xF0) within a box across the function bands: 3 there becomes 0x53. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(200, 95, 50, 60);
    glStencilMask(0xF0);
    glClearStencil(0x5C);
    glClear(GL_STENCIL_BUFFER_BIT);
    glStencilMask(0xFF);
    glDisable(GL_SCISSOR_TEST);
    /* The depth-fail operation: a quad behind a depth-only quad. */
    quad(80, 70, 40, 40, 2, 1, 1, 1, 1);                  /* depth only */
    stencilPass(GL_ALWAYS, 0, 0xFF, GL_KEEP, GL_INCR, GL_DECR);
    quad(90, 80, 40, 40, -2 + 0.001f * (float)frame, 1, 1, 1, 1);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    /* A clear of the stencil within a box, between draws. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(140, 70, 30, 30);
    glClearStencil(7);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    /* Every function against ref 3 over the whole area, each in its own colour band: a value shows where the
     * function passes; KEEP, so the next band reads the same values. */
    for (int f = 0; f < 8; ++f) {
        stencilPass(funcs[f], f == 7 ? 300 : 3, f == 2 ? 0x0F : 0xFF, GL_KEEP, GL_KEEP, GL_KEEP);  /* 300: ref 255 */
        glDisable(GL_DEPTH_TEST);
        quad(0, 120.0f + 15.0f * (float)f, 320, 15, 0, 0.1f + 0.1f * (float)f, 0.9f - 0.1f * (float)f, 0.5f, 1);
        glEnable(GL_DEPTH_TEST);
    }
    /* The values themselves: GL_EQUAL passes for 0..8, 0x0A, 0x5A & 0x0F | 3 & 0xF0, 252..255 (wrap). */
    static const int values[8] = {2, 3, 4, 5, 0, 10, 7, 255};
    for (int v = 0; v < 8; ++v) {
        stencilPass(GL_EQUAL, values[v], 0xFF, GL_KEEP, GL_KEEP, GL_KEEP);
        glDisable(GL_DEPTH_TEST);
        quad(0, 0, 320, 118, 0, 0.12f * (float)v, 0.3f + 0.08f * (float)v, 1.0f - 0.1f * (float)v, 1);
        glEnable(GL_DEPTH_TEST);
    }
    glDisable(GL_STENCIL_TEST);
}

static void drawRanges(int frame) {
    trace_frame_start();
    glDepthRange(0.5, 1.0);                         /* the backdrop in the far half */
    tilted(0, 0, 320, 240, -8, 8);
    glDepthRange(0.0, 0.5);                         /* the near half: in front wherever it is */
    glColor3f(0.9f, 0.3f, 0.2f);
    tilted(20, 20, 120, 90, 9, -9);
    glDepthRange(0.25 + 0.01 * frame, 0.75);
    glColor3f(0.2f, 0.8f, 0.3f);
    tilted(80, 60, 140, 100, -9.5f, 9.5f);          /* crosses the red one along a line */
    glDepthRange(1.0, 0.0);                         /* reversed: near is far */
    glDepthFunc(GL_GREATER);
    glColor3f(0.2f, 0.4f, 0.9f);
    tilted(170, 20, 130, 100, -6, 6);
    glDepthFunc(GL_LESS);
    glDepthRange(0.3, 0.3);                         /* one value */
    glColor3f(0.9f, 0.9f, 0.2f);
    tilted(30, 150, 120, 70, -9, 9);
    glDepthRange(-2.0, 3.0);                        /* clamped to [0, 1] */
    glColor3f(0.7f, 0.3f, 0.8f);
    tilted(170, 140, 130, 80, -2, 3);
    glDepthRange(0.0, 1.0);
    glColor3f(1, 1, 1);
}

static void drawLogic(int frame) {
    trace_frame_start();
    for (int b = 0; b < 8; ++b)  /* bars of colours whose bits differ */
        quad(40.0f * (float)b, 0, 40, 240, -5, (b & 1) ? 0.8f : 0.15f, (b & 2) ? 0.7f : 0.3f, (b & 4) ? 0.9f : 0.05f, 1);
    glEnable(GL_COLOR_LOGIC_OP);
    for (int op = 0; op < 16; ++op) {
        if (op >= 8) glEnable(GL_BLEND);  /* ignored while the logic op is on */
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glLogicOp(GL_CLEAR + (GLenum)op);
        quad(8.25f, 4.25f + 14.5f * (float)op, 304, 12, 0, 0.35f + 0.02f * (float)frame, 0.6f, 0.25f + 0.04f * (float)op, 0.5f);
        glDisable(GL_BLEND);
    }
    glDisable(GL_COLOR_LOGIC_OP);
}

static void fanAt(float cx, float cy, float r, int n, float z) {
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1);
    glVertex3f(cx, cy, z);
    for (int i = 0; i <= n; ++i) {
        const float a = 0.2f + 6.2831853f * (float)i / (float)n;
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.4f);
        glVertex3f(cx + r * cosf(a), cy + r * sinf(a), z);
    }
    glEnd();
}

static void drawWire(int frame) {
    trace_frame_start();
    glColor3f(0.3f, 0.3f, 0.35f);
    glBegin(GL_QUADS);  /* a filled quad for the wires to pass through */
    glVertex3f(100, 90, 0); glVertex3f(220, 90, 0); glVertex3f(220, 150, 0); glVertex3f(100, 150, 0);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    fanAt(50.3f, 50.2f + 0.1f * (float)frame, 40, 9, 1);
    glLineWidth(3);
    fanAt(160.3f, 105.4f, 40, 7, -1);  /* behind the quad where they cross */
    glLineWidth(1);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0F0F);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 10; ++i) {
        glColor3f(0.2f + 0.08f * (float)i, 0.9f, 0.3f);
        glVertex3f(230.25f + 9.0f * (float)i, (i & 1) ? 100.25f : 20.25f, (float)(i % 3) - 1);
    }
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    glEnable(GL_LINE_SMOOTH);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glLineWidth(1.5f);
    glBegin(GL_TRIANGLES);
    glColor3f(0.9f, 0.6f, 0.2f);
    glVertex3f(20, 130, 1); glVertex3f(90, 140, 1); glVertex3f(40, 220, 1);
    glVertex3f(60, 125, -1); glVertex3f(110, 215, -1); glVertex3f(30, 230, -1);  /* clockwise: a back face */
    glEnd();
    glLineWidth(1);
    glDisable(GL_BLEND);
    glDisable(GL_LINE_SMOOTH);
    /* Lit and flat; front faces as lines, back faces filled but culled. */
    static const GLfloat pos[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glShadeModel(GL_FLAT);
    glPolygonMode(GL_BACK, GL_FILL);
    glEnable(GL_CULL_FACE);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 12; ++i) {
        glNormal3f(0.3f * cosf((float)i), 0.3f * sinf((float)i), 1.0f);
        glVertex3f(130.25f + 15.0f * (float)i, (i & 1) ? 165.25f : 230.25f, 1);  /* counter-clockwise: front */
    }
    glEnd();
    /* GL_POINT: a strip's vertices lit and flat as points of size 3, the back faces culled. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(3);
    glEnable(GL_CULL_FACE);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 8; ++i) {
        glNormal3f(0.2f * sinf((float)i), 0.4f * cosf((float)i), 1.0f);
        glVertex3f(20.3f + 11.0f * (float)i + (float)frame, (i & 1) ? 100.6f : 115.2f, 2);  /* every other face culled */
    }
    glEnd();
    glDisable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
    glDisable(GL_LIGHTING);
    /* A fan's vertices as points of size 1, 4 and 2.5 (rounded to 2), one behind the quad. */
    glPointSize(1);
    fanAt(270.4f, 140.3f, 25, 8, 1);
    glPointSize(4);
    fanAt(160.2f, 120.7f, 30, 9, -1);  /* behind the quad where they meet */
    glPointSize(2.5f);
    fanAt(275.6f, 140.1f, 14, 5, 1);
    glPointSize(1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

/* A directional light, two-sided lighting on, an orange front material and a blue back one. */
static void twoSidedLight(void) {
    static const GLfloat pos[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    static const GLfloat front[4] = {0.9f, 0.4f, 0.2f, 1.0f}, back[4] = {0.2f, 0.5f, 0.9f, 1.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
}

static void fanAtZ(float cx, float cy, float r, int n, float z, float tilt) {
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1);
    glVertex3f(cx, cy, z);
    for (int i = 0; i <= n; ++i) {
        const float a = 0.3f + 6.2831853f * (float)i / (float)n;
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.4f);
        glVertex3f(cx + r * cosf(a), cy + r * sinf(a), z + tilt * r * cosf(a));
    }
    glEnd();
}

static void drawEdges(int frame) {
    trace_frame_start();
    /* Offset of polygons drawn as lines and points, against a filled quad in their plane (flat, then tilted
     * in x: the factor's slope term), which the depth test GL_LESS would otherwise let win. */
    for (int k = 0; k < 2; ++k) {
        const float y = 10 + 60.0f * (float)k, tilt = 0.02f * (float)k;
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glColor3f(0.3f, 0.3f, 0.35f);
        glBegin(GL_QUADS);
        glVertex3f(5, y, -tilt * 75); glVertex3f(155, y, tilt * 75); glVertex3f(155, y + 55, tilt * 75); glVertex3f(5, y + 55, -tilt * 75);
        glEnd();
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glPolygonOffset(k ? -1.0f : 0.0f, k ? 0.0f : -2.0f - (float)frame);
        glEnable(GL_POLYGON_OFFSET_LINE);
        fanAtZ(30.3f, y + 27.4f, 22, 7, tilt * (30.3f - 80), tilt);
        glDisable(GL_POLYGON_OFFSET_LINE);
        glEnable(GL_POLYGON_OFFSET_FILL);  /* not the lines' switch: they stay behind */
        fanAtZ(80.2f, y + 27.1f, 22, 7, tilt * (80.2f - 80), tilt);
        glDisable(GL_POLYGON_OFFSET_FILL);
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
        glPointSize(3);
        glEnable(GL_POLYGON_OFFSET_POINT);
        fanAtZ(130.4f, y + 27.3f, 20, 9, tilt * (130.4f - 80), tilt);
        glDisable(GL_POLYGON_OFFSET_POINT);
        glPointSize(1);
    }
    glPolygonOffset(0, 0);
    /* Two-sided lighting of triangles drawn as lines and as points: each face in its own material. */
    twoSidedLight();
    glNormal3f(0.2f, 0.1f, 1.0f);
    for (int m = 0; m < 2; ++m) {
        glPolygonMode(GL_FRONT_AND_BACK, m ? GL_POINT : GL_LINE);
        glPointSize(m ? 4.0f : 1.0f);
        glLineWidth(m ? 1.0f : 2.0f);
        const float x = 170 + 75.0f * (float)m + (float)frame;
        glBegin(GL_TRIANGLES);
        glVertex3f(x, 10.3f, 1); glVertex3f(x + 60, 20.6f, 1); glVertex3f(x + 20, 70.2f, 1);      /* counter-clockwise: front */
        glVertex3f(x + 5, 80.4f, 1); glVertex3f(x + 25, 140.7f, 1); glVertex3f(x + 65, 95.1f, 1); /* clockwise: back */
        glEnd();
    }
    glPointSize(1);
    glLineWidth(1);
    /* Quads, a quad strip and polygons as lines and points: only their own edges (Mesa's edge flags), the
     * strip twisted so that some of its quads face away (two-sided: the back material), lit, 2 wide, back faces
     * culled. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 8; ++i) {
        const float t = 0.45f * (float)i + 0.2f * (float)frame, x = 12.3f + 17.0f * (float)i;
        glNormal3f(0.3f * sinf(t), 0.2f, cosf(t));
        glVertex3f(x + 6.0f * sinf(t), 150.2f + 12.0f * cosf(t), 1);
        glVertex3f(x - 6.0f * sinf(t), 190.4f - 12.0f * cosf(t), 1);
    }
    glEnd();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLineWidth(2);
    glBegin(GL_QUADS);
    for (int i = 0; i < 3; ++i) {
        const float x = 170.4f + 30.0f * (float)i;
        glNormal3f(0.3f * (float)i, 0.1f, 1); glVertex3f(x, 150.3f, 1);
        glNormal3f(-0.2f, 0.4f, 1); glVertex3f(x + 24, 152.6f, 1);
        glNormal3f(0.1f, -0.3f, 1); glVertex3f(x + 20, 178.1f, 1);
        glNormal3f(0.5f, 0.2f, 1); glVertex3f(x + 2, 175.7f, 1);
    }
    glEnd();
    glLineWidth(1);
    glDisable(GL_LIGHTING);
    glEnable(GL_CULL_FACE);
    glBegin(GL_POLYGON);  /* counter-clockwise: drawn */
    for (int i = 0; i < 7; ++i) {
        const float a = 0.4f + 0.8975979f * (float)i;
        glColor3f(0.5f + 0.5f * cosf(a), 0.6f, 0.5f + 0.5f * sinf(a));
        glVertex3f(280.2f + 25.0f * cosf(a), 165.3f + 25.0f * sinf(a), 1);
    }
    glEnd();
    glBegin(GL_POLYGON);  /* clockwise: culled */
    for (int i = 0; i < 5; ++i) {
        const float a = -1.2566371f * (float)i;
        glVertex3f(280.2f + 12.0f * cosf(a), 165.3f + 12.0f * sinf(a), 1);
    }
    glEnd();
    glDisable(GL_CULL_FACE);
    /* As points: quads and a polygon, size 3, unlit and lit two-sided. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(3);
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; ++i) {
        const float x = 12.2f + 26.0f * (float)i + (float)frame;
        glColor3f(1, 0.3f * (float)i, 0.2f);
        glVertex3f(x, 205.3f, 1); glVertex3f(x + 20, 205.6f, 1); glVertex3f(x + 20, 228.1f, 1); glVertex3f(x, 227.7f, 1);
    }
    glEnd();
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glNormal3f(0.2f, 0.3f, 1.0f);
    glBegin(GL_POLYGON);  /* clockwise: the back material */
    for (int i = 0; i < 6; ++i) {
        const float a = -1.0471976f * (float)i;
        glVertex3f(160.3f + 20.0f * cosf(a), 215.4f + 20.0f * sinf(a), 1);
    }
    glEnd();
    glBegin(GL_POLYGON);  /* counter-clockwise: the front one */
    for (int i = 0; i < 6; ++i) {
        const float a = 1.0471976f * (float)i;
        glVertex3f(215.6f + 20.0f * cosf(a), 215.2f + 20.0f * sinf(a), 1);
    }
    glEnd();
    glPointSize(1);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glDisable(GL_LIGHTING);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

/* A strip of `n` quads twisting about its long axis (x), so that its faces turn from front to back and back. */
static void twistedStrip(GLenum mode, float x0, float y, float half, int n, float phase) {
    glBegin(mode);
    for (int i = 0; i <= n; ++i) {
        const float t = phase + 0.5f * (float)i, x = x0 + 14.0f * (float)i;
        glColor3f(0.5f + 0.5f * cosf(t), 0.4f, 0.5f + 0.5f * sinf(t));
        glNormal3f(0.2f, -sinf(t), cosf(t));
        glVertex3f(x + 0.3f, y + half * cosf(t) + 0.2f, 0.3f * half * sinf(t));  /* z within glOrtho's -10..10 */
        glVertex3f(x + 0.3f, y - half * cosf(t) + 0.2f, -0.3f * half * sinf(t));
    }
    glEnd();
}

static void drawFaces(int frame) {
    trace_frame_start();
    const float phase = 0.15f * (float)frame;
    /* Front faces filled, back faces as lines (1 and 2 wide): a triangle strip and a quad strip. */
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    twistedStrip(GL_TRIANGLE_STRIP, 10, 200, 25, 20, phase);
    glLineWidth(2);
    twistedStrip(GL_QUAD_STRIP, 10, 140, 25, 20, phase + 1.0f);
    glLineWidth(1);
    /* Front faces as lines, back faces as points, lit two-sided. */
    twoSidedLight();
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    glPointSize(3);
    twistedStrip(GL_QUAD_STRIP, 10, 80, 22, 20, phase + 2.0f);
    glPointSize(1);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glDisable(GL_LIGHTING);
    /* Front faces as points, back faces filled, over a quad. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glColor3f(0.3f, 0.3f, 0.35f);
    glBegin(GL_QUADS);
    glVertex3f(5, 5, 0); glVertex3f(315, 5, 0); glVertex3f(315, 45, 0); glVertex3f(5, 45, 0);
    glEnd();
    glPolygonMode(GL_FRONT, GL_POINT);
    glPolygonMode(GL_BACK, GL_FILL);
    glPointSize(2);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 8; ++i) {
        const float x = 12.2f + 38.0f * (float)i;
        glColor3f(0.9f, 0.2f + 0.1f * (float)i, 0.3f);
        if (i % 2) { glVertex3f(x, 10.3f, 1); glVertex3f(x + 15, 40.6f, 1); glVertex3f(x + 30, 12.1f, 1); }  /* clockwise */
        else { glVertex3f(x, 10.3f, 1); glVertex3f(x + 30, 12.1f, 1); glVertex3f(x + 15, 40.6f, 1); }
    }
    glEnd();
    glPointSize(1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}


static void draw(int frame, int argc, char** argv) {
    if (argc > 1 && argv[1][0] == 's' && argv[1][1] == 't') {
        drawStencil(frame);
        return;
    }
    if (argc > 1 && argv[1][0] == 'a') {
        drawAlpha(frame);
        return;
    }
    if (argc > 1 && argv[1][0] == 's') {
        drawScissor(frame);
        return;
    }
    if (argc > 1 && argv[1][0] == 'o') {
        drawOffset(frame);
        return;
    }
    if (argc > 1 && argv[1][0] == 'p') {
        drawPicking(frame);
        return;
    }
    if (argc > 1 && argv[1][0] == 'r') {
        drawRanges(frame);
        return;
    }
    if (argc > 1 && argv[1][0] == 'l') {
        drawLogic(frame);
        return;
    }
    if (argc > 1 && argv[1][0] == 't') {
        trace_trails_draw(frame, kTraceWidth, kTraceHeight);
        return;
    }
    if (argc > 1 && argv[1][0] == 'f') {
        drawFaces(frame);
        return;
    }
    if (argc > 1 && argv[1][0] == 'e') {
        drawEdges(frame);
        return;
    }
    if (argc > 1 && argv[1][0] == 'w') {
        drawWire(frame);
        return;
    }
    if (argc > 1 && argv[1][0] == 'c') {
        drawClears(frame);
        return;
    }
    if (argc > 1 && argv[1][0] == 'n') {
        drawNoDepth(frame, argc, argv);
        return;
    }
    trace_frame_start();
    /* A backdrop of four colours for the blends to read. */
    quad(0, 0, 160, 120, -5, 0.9f, 0.2f, 0.1f, 1.0f);
    quad(160, 0, 160, 120, -5, 0.1f, 0.8f, 0.3f, 1.0f);
    quad(0, 120, 160, 120, -5, 0.2f, 0.3f, 0.9f, 1.0f);
    quad(160, 120, 160, 120, -5, 0.7f, 0.7f, 0.2f, 1.0f);
    /* Blend factors: a grid of 12 x 12 source / destination pairs, each an 11 x 7 pixel quad over the backdrop. */
    glEnable(GL_BLEND);
    glBlendColor(0.25f, 0.5f, 0.75f, 0.4f);
    for (int i = 0; i < 12; ++i)
        for (int j = 0; j < 12; ++j) {
            glBlendFunc(kSrc[i], kSrc[j]);
            quad(4 + 13.0f * i, 20 + 8.0f * j, 11, 7, 0, 0.3f + 0.05f * i, 0.6f, 0.9f - 0.06f * j, 0.35f + 0.04f * frame);
        }
    /* Separate factors and the five equations. */
    static const GLenum kEquation[] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE, GL_ONE, GL_ZERO);
    for (int e = 0; e < 5; ++e) {
        glBlendEquation(kEquation[e]);
        quad(170 + 28.0f * e, 130, 24, 24, 1, 0.5f, 0.4f, 0.8f, 0.6f);
    }
    glBlendEquationSeparate(GL_FUNC_ADD, GL_MAX);
    quad(170, 160, 60, 20, 1, 0.2f, 0.9f, 0.4f, 0.5f);
    /* The destination-alpha factors over a backdrop of alpha 0.3 (written with blending off). */
    static const GLenum kDstAlpha[3] = {GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE};
    glDisable(GL_BLEND);
    quad(4, 124, 156, 40, -4, 0.5f, 0.6f, 0.7f, 0.3f);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) {
            const GLenum other[4] = {GL_ZERO, GL_ONE, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA};
            glBlendFunc(kDstAlpha[i], other[j]);
            quad(6 + 38.0f * j, 126 + 12.0f * i, 34, 10, 0, 0.8f, 0.4f + 0.1f * i, 0.3f, 0.45f + 0.04f * frame);
        }
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    /* Lit and blended: a translucent material. */
    static const GLfloat diffuse[4] = {0.8f, 0.5f, 0.2f, 0.5f}, pos[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glNormal3f(0, 0, 1);
    quad(240, 20, 60, 40, 2, 1, 1, 1, 1);
    glDisable(GL_LIGHTING);
    glDisable(GL_BLEND);
    /* Depth: each function against a quad at z = 0 drawn first, the tested quad at z = 0 (equal), 1 (nearer)
     * or -1 (farther); glDepthMask(GL_FALSE) and the test off. */
    for (int f = 0; f < 8; ++f) {
        for (int k = 0; k < 3; ++k) {
            const float x = 170 + 18.0f * f, y = 190 + 16.0f * k;
            glDepthFunc(GL_LESS);
            quad(x, y, 16, 14, 0, 0.4f, 0.4f, 0.4f, 1);
            glDepthFunc(kDepth[f]);
            quad(x + 3, y + 3, 10, 8, (float)(k - 1), 0.9f, 0.9f, 0.1f, 1);
        }
    }
    glDepthFunc(GL_LESS);
    glDepthMask(GL_FALSE);
    quad(10, 125, 60, 30, 3, 0.1f, 0.9f, 0.9f, 1);  /* drawn, writes no depth ... */
    glDepthMask(GL_TRUE);
    quad(30, 135, 60, 30, 2, 0.9f, 0.1f, 0.9f, 1);  /* ... so this farther quad covers it */
    glDisable(GL_DEPTH_TEST);
    quad(50, 145, 60, 30, -4, 0.9f, 0.9f, 0.9f, 1);  /* behind both, drawn over them */
    glEnable(GL_DEPTH_TEST);
    /* glColorMask: green not written; then no channel written, depth still is. */
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    quad(120, 125, 30, 30, 3, 0.9f, 0.9f, 0.9f, 1);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    quad(120, 160, 30, 20, 4, 1, 1, 1, 1);           /* writes depth only ... */
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    quad(125, 165, 30, 20, 3, 0.1f, 0.1f, 0.1f, 1);  /* ... so this farther quad shows only outside it */
}

int main(int argc, char** argv) {
    if (argc > 1 && argv[1][0] == 's' && argv[1][1] == 't') trace_glx_stencil_bits = 8;
    if (argc > 1 && argv[1][0] == 'n') trace_glx_depth_bits = 0;
    if (argc == 1) trace_glx_alpha_bits = 8;  /* the blend mode reads the destination alpha */
    /* llvmpipe draws simple draws into a window without depth and stencil buffers with its 8-bit linear
     * rasterizer (its own rounding, docs/trace-import.md "Framebuffer"); `no-linear` turns it off. */
    if (argc > 3 && strcmp(argv[3], "no-linear") == 0) setenv("LP_PERF", "no_rast_linear", 1);
    return trace_glx_run("trace_fragment", draw, argc, argv);
}
