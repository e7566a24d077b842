/* Which glColor Mesa 22.3 stores per vertex (engine/gl_import/vbo_format.h), measured on OSMesa (llvmpipe): line
 * strips of colour (0.1, 0.5, b) in perspective, where 0.1 x 255 = 25.5 rounds either way when interpolated. Strip A
 * (blue 0.6) takes glColor per vertex; strip B (blue 0.4) none, after the calls of case MODE. A strip whose red
 * shows 25 somewhere was interpolated (its colour per vertex); all 26: the current colour, read as it is.
 *   cc -std=c99 tools/mesa_probes/vertex_format.c -o /tmp/vertex_format -lOSMesa && for m in 3 4 5 6 7 9 10 11 \
 *       12 13 14 15 16 17 18 19 20 21; do /tmp/vertex_format $m; done
 * prints per case "mode M: B r25 N r26 N | A r25 N r26 N". */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
static float v[40*3];
static void strip(float dy, int percolour) { float b = dy > 0 ? 0.6f : 0.4f; glBegin(GL_LINE_STRIP); for (int i=0;i<40;++i) { if (percolour) glColor3f(0.1f,0.5f,b); glVertex3f(v[3*i], v[3*i+1]+dy, v[3*i+2]);} glEnd(); }
int main(int argc, char** argv) {
    int mode = atoi(argv[1]);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    static unsigned char buf[128 * 128 * 4];
    OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-1, 1, -1, 1, 1, 200);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glRotatef(30, 1, 0.3, 0);
    for (int i = 0; i < 40; ++i) { v[3*i] = -20 + i; v[3*i+1] = (i%3) - 5; v[3*i+2] = -10 - i*3.7f; }
    /* strip A (dy=+6, upper) then strip B (dy=-2, lower), B without per-vertex colour */
    switch (mode) {
    case 3: strip(6, 1); glColor3f(0.1f,0.5f,0.4f); strip(-2, 0); break;
    case 4: strip(6, 1); glTranslatef(0,0,0); glColor3f(0.1f,0.5f,0.4f); strip(-2, 0); break;
    case 5: glNewList(1, GL_COMPILE); strip(-2, 0); glEndList(); glColor3f(0.1f,0.5f,0.6f); glCallList(1); break;
    case 6: glNewList(1, GL_COMPILE); strip(-2, 1); glEndList(); glCallList(1); break;
    case 7: glNewList(1, GL_COMPILE); glColor3f(0.1f,0.5f,0.4f); strip(-2, 0); glEndList(); glCallList(1); break;
    case 8: strip(6, 1); glColor3f(0.1f,0.5f,0.6f); glEnable(GL_DITHER); strip(-2, 0); break;
    case 9: glColor3f(0.1f,0.5f,0.6f); strip(6, 0); glColor3f(0.1f,0.5f,0.4f); strip(-2, 0); break;
    case 10: glNewList(1, GL_COMPILE); strip(6, 1); glColor3f(0.1f,0.5f,0.4f); strip(-2, 0); glEndList(); glCallList(1); break;
    case 11: glColor3f(0.1f,0.5f,0.6f); glNewList(1, GL_COMPILE_AND_EXECUTE); strip(-2, 0); glEndList(); break;
    case 12: strip(6, 1); glFlush(); glColor3f(0.1f,0.5f,0.4f); strip(-2, 0); break;
    case 13: glNewList(1, GL_COMPILE); strip(6, 1); strip(-2, 0); glEndList(); glColor3f(0.1f,0.5f,0.4f); glCallList(1); break;
    case 14: strip(6, 1); strip(-2, 0); break;
    case 15: glNewList(1, GL_COMPILE); strip(6, 0); glEndList(); strip(6, 1); glCallList(1); glColor3f(0.1f,0.5f,0.4f); strip(-2, 0); break;
    case 16: strip(6, 1); glMaterialf(GL_FRONT, GL_SHININESS, 3); glColor3f(0.1f,0.5f,0.4f); strip(-2, 0); break;
    case 17: strip(6, 1); glColor3f(0.1f,0.5f,0.4f); glNormal3f(0,1,0); glTexCoord2f(0,0); strip(-2, 0); break;
    case 18: strip(6, 1); glEnable(GL_DEPTH_TEST); glColor3f(0.1f,0.5f,0.4f); strip(-2, 0); break;
    case 19: strip(6, 1); glShadeModel(GL_SMOOTH); glColor3f(0.1f,0.5f,0.4f); strip(-2, 0); break;
    case 20: strip(6, 1); glColor3f(0.1f,0.5f,0.4f); glGetError(); strip(-2, 0); break;
    case 21: strip(6, 1); glColor3f(0.1f,0.5f,0.4f); glPushMatrix(); glPopMatrix(); strip(-2, 0); break;
    }
    glFinish();
    int n[2][2] = {{0}};
    for (int y=0;y<128;++y) for (int x=0;x<128;++x){ unsigned char*p=buf+4*(y*128+x); int h = p[2]==153; if(p[2]==153||p[2]==102){ if(p[0]==25)n[h][0]++; if(p[0]==26)n[h][1]++;} }
    printf("mode %d: B r25 %d r26 %d | A r25 %d r26 %d\n", mode, n[0][0],n[0][1],n[1][0],n[1][1]);
    return 0;
}
