/* How Mesa 22.3 splits an immediate GL_QUADS (engine/gl_import/gl_machine_state.cpp end(), docs/trace-import.md),
 * measured on OSMesa: one textured (linear) quad in perspective, drawn as the quad and as the two splits, the
 * differing bytes printed. Argument 1: GL_FLAT (1) or GL_SMOOTH (0). Vertex colours per corner (a flat-shaded
 * colour): flat quads split (a, b, d), (b, c, d); built with -DONE_COLOUR (the current colour) they split as smooth.
 *   cc -std=c99 tools/mesa_probes/flat_quad_split.c -o /tmp/split -lOSMesa && /tmp/split 1 && /tmp/split 0 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
static unsigned char buf[3][256*256*4];
static const float V[4][3] = {{-1,-1,0},{1,-1,0},{1,1,0},{-1,1,0}};
static const float T[4][2] = {{0,0},{1,0},{1,1},{0,1}};
static const float C[4][4] = {{1,0.1f,0.2f,0.9f},{0.2f,1,0.3f,0.95f},{0.3f,0.2f,1,0.85f},{0.9f,0.5f,0.7f,0.95f}};
static int same3 = 0;  /* the second split, flat: every corner given the quad's provoking (last) colour */
#ifdef ONE_COLOUR
static void vtx(int i) { glTexCoord2fv(T[i]); glVertex3fv(V[i]); }
#else
static void vtx(int i) { glColor4fv(C[same3 ? 3 : i]); glTexCoord2fv(T[i]); glVertex3fv(V[i]); }
#endif
int main(int argc, char** argv) {
    int flat = atoi(argv[1]);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    static unsigned char tex[64*64*2];
    for (int i = 0; i < 64*64*2; ++i) tex[i] = (unsigned char)((i * 73 + (i >> 7) * 31) & 255);
    for (int m = 0; m < 3; ++m) {
        OSMesaMakeCurrent(ctx, buf[m], GL_UNSIGNED_BYTE, 256, 256);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 64, 64, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, tex);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glEnable(GL_TEXTURE_2D);
        glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 50);
        glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0.1f, 0.05f, -3.0f); glRotatef(61.0f, 1, 0.4f, 0.2f);
#ifdef ONE_COLOUR
        glColor4fv(C[3]);
#endif
        if (m == 0) { glBegin(GL_QUADS); for (int i = 0; i < 4; ++i) vtx(i); glEnd(); }
        if (m == 1) { glBegin(GL_TRIANGLES); vtx(0); vtx(1); vtx(3); vtx(1); vtx(2); vtx(3); glEnd(); }
        if (m == 2) { same3 = 1; glBegin(GL_TRIANGLES); vtx(0); vtx(1); vtx(2); vtx(0); vtx(2); vtx(3); glEnd(); }
        glFinish();
    }
    int d1 = 0, d2 = 0;
    for (int i = 0; i < 256*256*4; ++i) { d1 += buf[0][i] != buf[1][i]; d2 += buf[0][i] != buf[2][i]; }
    printf("flat %d: quad vs (0,1,3)(1,2,3): %d   vs (0,1,2)(0,2,3): %d\n", flat, d1, d2);
    return 0;
}
