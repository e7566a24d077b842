/* What llvmpipe (Mesa 22.3, OSMesa) draws for GL_POINT_SMOOTH, and the rule lampa reproduces
 * (shaders/fixed_function.frag smoothPoint; docs/trace-import.md "Lines and points"): 20,000 random points of
 * sizes 2 to 12, alpha 0.6, in a 60x60 viewport whose window transform rounds, compared pixel by pixel with
 *   rule 0: the draw module's aapoint stage rebuilt -- its window position (x / w, then a fused multiply-add
 *           with the viewport's scale and translation, rows from the top), its two triangles, their coverage
 *           from corners snapped to 1/256 pixel (left and bottom edges in), llvmpipe's plane setup of the
 *           coordinate (the clockwise triangles' first two vertices swapped), fused multiply-add
 *           interpolation, dist = s^2 + t^2 discarded past 1, the alpha times (1 - dist) / (1 - k) where
 *           k >= dist (k = (1 - 1/r)^2) and converted to 8 bits as llvmpipe converts;
 *   rule 1: the same, interpolated with separate multiplies and adds;
 *   rule 2: the circle alone, (pixel centre - centre)^2 <= r^2 in float, alpha unchanged.
 * Prints the pixels drawn and, per rule, the pixels drawn differently and the drawn pixels whose alpha differs.
 * Measured: rule 0 0 and 0; rule 1 1 and 13; rule 2 12 and 520,610 (of 897,874 pixels drawn).
 *   cc -std=c99 -O1 tools/mesa_probes/smooth_points.c -o /tmp/smooth_points -lOSMesa -lm && /tmp/smooth_points */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum { W = 60 };
typedef struct { float x, y, a; } Vtx;
static float v(float x) { volatile float r = x; return r; } /* one float rounding per operation */

/* One attribute's plane over (a, b, c) as llvmpipe's setup computes it: (dadx, dady, value at pixel 0, 0). */
static void plane(Vtx a, Vtx b, Vtx c, float out[3]) {
    float dx01 = v(a.x - b.x), dy01 = v(a.y - b.y), dx20 = v(c.x - a.x), dy20 = v(c.y - a.y);
    float ooa = v(1.0f / v(v(dx01 * dy20) - v(dx20 * dy01)));
    float dy20o = v(dy20 * ooa), dy01o = v(dy01 * ooa), dx20o = v(dx20 * ooa), dx01o = v(dx01 * ooa);
    float da01 = v(a.a - b.a), da20 = v(c.a - a.a);
    out[0] = v(v(da01 * dy20o) - v(da20 * dy01o));
    out[1] = v(v(da20 * dx01o) - v(da01 * dx20o));
    out[2] = v(a.a - v(v(out[0] * v(a.x - 0.5f)) + v(out[1] * v(a.y - 0.5f))));
}

static float interp(const float p[3], float px, float py, int fused) {
    if (fused) return fmaf(p[1], py, fmaf(p[0], px, p[2]));
    return v(v(p[2] + v(p[0] * px)) + v(p[1] * py));
}

static int unorm8(float x) { /* lp_build_clamped_float_to_unsigned_norm */
    union { float f; unsigned u; } c;
    c.f = v(v((x < 0 ? 0 : x > 1 ? 1 : x) * (255.0f / 256.0f)) + 32768.0f);
    return (int)(c.u & 255u);
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    static unsigned char buf[W * W * 4];
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, W)) return 1;
    const double right = W * 1.1, top = W * 0.9;
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, right, 0, top, -1, 1);
    glEnable(GL_POINT_SMOOTH);
    glClearColor(0, 0, 0, 0);
    srand(11);
    long drawn = 0, cover[3] = {0}, alpha[3] = {0};
    /* Mesa's glOrtho matrix in float, and the clip position as its vertex program computes it (w = 1). */
    const float m0 = v(2.0f / (float)right), m12 = -1.0f, m5 = v(2.0f / (float)top), m13 = -1.0f;
    for (int it = 0; it < 20000; ++it) {
        float size = 2.0f + (float)(rand() % 1000) / 100.0f;
        float cx = 20.0f + (float)(rand() % 1000) / 100.0f, cy = 20.0f + (float)(rand() % 1000) / 100.0f;
        glClear(GL_COLOR_BUFFER_BIT);
        glPointSize(size);
        glBegin(GL_POINTS); glColor4f(1, 1, 1, 0.6f); glVertex2f(cx, cy); glEnd();
        glFinish();
        float r = size <= 2 ? 1.0f : 0.5f * size, k = v(1.0f / r);
        k = v(v(1.0f - v(2.0f * k)) + v(k * k));
        const float hs = 0.5f * W, X = fmaf(v(v(cx * m0) + m12), hs, hs), Y = fmaf(v(v(cy * m5) + m13), -hs, hs);
        Vtx v0 = {v(X - r), v(Y - r), 0}, v1 = {v(X + r), v(Y - r), 0}, v2 = {v(X + r), v(Y + r), 0}, v3 = {v(X - r), v(Y + r), 0};
        long x0 = lrintf(v(v0.x - 0.5f) * 256), x1 = lrintf(v(v1.x - 0.5f) * 256);
        long y0 = lrintf(v(v0.y - 0.5f) * 256), y1 = lrintf(v(v2.y - 0.5f) * 256);
        for (int py = 10; py < 50; ++py)
            for (int px = 10; px < 50; ++px) {
                const unsigned char* pixel = buf + 4 * ((W - 1 - py) * W + px); /* rows from the top */
                int lit = pixel[0] != 0, a = pixel[3];
                drawn += lit;
                int inSquare = px * 256 >= x0 && px * 256 < x1 && py * 256 > y0 && py * 256 <= y1;
                int first = v(px + 0.5f - v0.x) > v(py + 0.5f - v0.y);
                Vtx a0 = first ? v1 : v2, b0 = v0, c0 = first ? v2 : v3;
                float ps[3], pt[3];
                a0.a = 1; b0.a = -1; c0.a = first ? 1 : -1; /* s: -1 at x - r, 1 at x + r */
                plane(a0, b0, c0, ps);
                a0.a = first ? -1 : 1; c0.a = 1; /* t: -1 at y - r, 1 at y + r */
                plane(a0, b0, c0, pt);
                for (int rule = 0; rule < 3; ++rule) {
                    int in;
                    float factor = 1.0f;
                    if (rule < 2) {
                        float s = interp(ps, (float)px, (float)py, rule == 0), t = interp(pt, (float)px, (float)py, rule == 0);
                        float dist = v(v(s * s) + v(t * t));
                        in = inSquare && !(1.0f < dist);
                        if (k >= dist) factor = v(v(1.0f / v(1.0f - k)) * v(1.0f - dist));
                    } else {
                        float dx = v(px + 0.5f - X), dy = v(py + 0.5f - Y);
                        in = v(v(dx * dx) + v(dy * dy)) <= v(r * r);
                    }
                    cover[rule] += in != lit;
                    alpha[rule] += in && lit && unorm8(v(0.6f * factor)) != a;
                }
            }
    }
    printf("drawn %ld\n", drawn);
    for (int rule = 0; rule < 3; ++rule) printf("rule %d: drawn differently %ld, alpha differs %ld\n", rule, cover[rule], alpha[rule]);
    OSMesaDestroyContext(ctx);
    return 0;
}
