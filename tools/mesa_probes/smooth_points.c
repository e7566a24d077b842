/* What llvmpipe (Mesa 22.3, OSMesa) writes for GL_POINT_SMOOTH (docs/trace-import.md "Not done yet"): 30,000
 * random points of sizes 2 to 12, each compared pixel by pixel with candidate rules; prints the pixels written and
 * each rule's mismatches (0: d^2 <= r^2 with r = size / 2 in float; 1, 2: r less 1/256, the centre snapped to 1/256;
 * 3: snapped, strict; 4, 5: (d / r)^2 <= 1 unsnapped and snapped). Sizes of 2 or less use r = 1 (measured apart).
 *   cc -std=c99 -O1 tools/mesa_probes/smooth_points.c -o /tmp/smooth_points -lOSMesa -lm && /tmp/smooth_points */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    static unsigned char buf[64 * 64 * 4];
    OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 64, 64);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 64, 0, 64, -1, 1);
    glEnable(GL_POINT_SMOOTH);
    srand(11);
    enum { N = 6 };
    long bad[N] = {0}, lits = 0;
    for (int t = 0; t < 30000; ++t) {
        float size = 2.0f + (float)(rand() % 1000) / 100.0f;
        float cx = 20.0f + (float)(rand() % 1000) / 100.0f, cy = 20.0f + (float)(rand() % 1000) / 100.0f;
        glClear(GL_COLOR_BUFFER_BIT);
        glPointSize(size);
        glBegin(GL_POINTS); glColor3f(1, 1, 1); glVertex2f(cx, cy); glEnd();
        glFinish();
        for (int y = 10; y < 45; ++y) for (int x = 10; x < 45; ++x) {
            int lit = buf[4 * (y * 64 + x)] != 0;
            lits += lit;
            float r = size * 0.5f;
            float sx = rintf(cx * 256.0f) / 256.0f, sy = rintf(cy * 256.0f) / 256.0f;
            float dx = (x + 0.5f) - cx, dy = (y + 0.5f) - cy, ex = (x + 0.5f) - sx, ey = (y + 0.5f) - sy;
            int c[N];
            c[0] = dx * dx + dy * dy <= r * r;
            c[1] = dx * dx + dy * dy <= (r - 1.0f / 256) * (r - 1.0f / 256);
            c[2] = ex * ex + ey * ey <= (r - 1.0f / 256) * (r - 1.0f / 256);
            c[3] = ex * ex + ey * ey < r * r;
            c[4] = (dx / r) * (dx / r) + (dy / r) * (dy / r) <= 1.0f;
            c[5] = (ex / r) * (ex / r) + (ey / r) * (ey / r) <= 1.0f;
            for (int k = 0; k < N; ++k) bad[k] += c[k] != lit;
        }
    }
    printf("lit %ld; mismatches:", lits);
    for (int k = 0; k < N; ++k) printf(" %ld", bad[k]);
    printf("\n");
    return 0;
}
