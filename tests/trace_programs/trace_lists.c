/* Display lists: GL_COMPILE and GL_COMPILE_AND_EXECUTE, lists calling lists (nested glCallList), glListBase
 * with glCallLists (unsigned byte and int offsets), glDeleteLists and a list defined again, lit and smooth. */
#include "trace_glx.h"

static void light(void) {
    static const GLfloat pos[4] = {0.3f, 0.5f, 1.0f, 0.0f}, diffuse[4] = {0.9f, 0.8f, 0.7f, 1.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
}

static GLuint base;

static void define(int frame) {
    if (frame == 0) base = glGenLists(6);
    /* base+0: a quad; base+1: a triangle fan; base+2 (compiled and executed at once): calls both, moved. */
    glNewList(base, GL_COMPILE);
    glBegin(GL_QUADS);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex2f(0, 0); glVertex2f(30, 2); glNormal3f(0.4f, 0.2f, 0.9f); glVertex2f(28, 31); glVertex2f(1, 29);
    glEnd();
    glEndList();
    glNewList(base + 1, GL_COMPILE);
    glBegin(GL_TRIANGLE_FAN);
    glNormal3f(-0.3f, 0.1f, 0.95f);
    glVertex2f(15, 15); glVertex2f(0, 0); glVertex2f(30, 5); glNormal3f(0.2f, -0.5f, 0.8f); glVertex2f(25, 30); glVertex2f(3, 28);
    glEnd();
    glEndList();
    static const GLfloat mat[4] = {0.2f, 0.6f, 0.9f, 1.0f};
    glNewList(base + 2, GL_COMPILE_AND_EXECUTE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat);
    glPushMatrix();
    glTranslatef(20, 20, 0);
    glCallList(base);
    glTranslatef(40, 0, 0);
    glCallList(base + 1);
    glPopMatrix();
    glEndList();
    /* base+3: calls base+2 moved up (two levels of nesting). */
    glNewList(base + 3, GL_COMPILE);
    glPushMatrix();
    glTranslatef(0, 60, 0);
    glCallList(base + 2);
    glPopMatrix();
    glEndList();
    /* base+5: defined, deleted, defined again with another material. */
    glNewList(base + 5, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0); glVertex2f(10, 0); glVertex2f(0, 10);
    glEnd();
    glEndList();
    glDeleteLists(base + 5, 1);
    static const GLfloat red[4] = {0.9f, 0.2f, 0.1f, 1.0f};
    glNewList(base + 5, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glTranslatef(45, 0, 0);
    glCallList(base);
    glEndList();
}

static void draw(int frame, int argc, char** argv) {
    (void)argc;
    (void)argv;
    trace_frame_start();
    light();
    define(frame); /* draws once itself (GL_COMPILE_AND_EXECUTE) */
    glCallList(base + 3);
    /* glCallLists: base+offset, offsets as unsigned bytes, then as ints with another base. */
    static const GLubyte offsets[3] = {5, 5, 5};
    glPushMatrix();
    glTranslatef(10, 150, 0);
    glListBase(base);
    glCallLists(3, GL_UNSIGNED_BYTE, offsets);
    glPopMatrix();
    static const GLint more[2] = {3, 2};
    glPushMatrix();
    glTranslatef(150, 0, 0);
    glListBase(base - 1);
    glCallLists(2, GL_INT, more);
    glPopMatrix();
    glListBase(0);
}

int main(int argc, char** argv) { return trace_glx_run("trace_lists", draw, argc, argv); }
