/* The frames of `trace_fragment trails` (GLX) and trace_egl_trails (EGL): frames that draw before they clear
 * (xscreensaver flurry's fade). Frame 0 clears and draws; each later frame draws over the previous frame's
 * pixels -- a translucent black rectangle that dims them, then a quad that moves and one added to what is
 * there -- in a width x height orthographic pixel space. */
#ifndef LAMPA_TRACE_TRAILS_H
#define LAMPA_TRACE_TRAILS_H

#include <GL/gl.h>

static void trace_trails_quad(float x, float y, float w, float h, float r, float g, float b) {
    glColor4f(r, g, b, 1);
    glBegin(GL_QUADS);
    glVertex2f(x, y); glVertex2f(x + w, y); glVertex2f(x + w, y + h); glVertex2f(x, y + h);
    glEnd();
}

static void trace_trails_draw(int frame, double width, double height) {
    if (frame == 0) {
        glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, width, 0.0, height, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0, 0, 0, 0.3f);
    glRectf(0, 0, (float)width, (float)height);
    glDisable(GL_BLEND);
    const float x = 20.3f + 60.0f * (float)frame;
    trace_trails_quad(x, 60.2f, 50, 40, 0.9f, 0.5f - 0.2f * (float)frame, 0.2f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    trace_trails_quad(x + 10, 140.6f, 50, 40, 0.2f, 0.3f, 0.5f);  /* added to what earlier frames left */
    glDisable(GL_BLEND);
}

#endif
