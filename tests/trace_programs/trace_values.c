/* A GL 1.x program for lampa's trace-reader tests: a GLX window, a few calls with exact float, double, enum,
 * bitmask and string arguments (trace_values_data.h), three swapped frames. Captured at test time with
 * `xvfb-run -a apitrace trace -o T.trace trace_values`. */
#include <stdio.h>

#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>

#include "trace_values_data.h"

int main(void) {
    Display* dpy = XOpenDisplay(NULL);
    if (!dpy) {
        fprintf(stderr, "trace_values: no X display\n");
        return 1;
    }
    int attribs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                     GLX_DEPTH_SIZE, 16, None};
    XVisualInfo* vi = glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
    if (!vi) {
        fprintf(stderr, "trace_values: no visual\n");
        return 1;
    }
    XSetWindowAttributes swa = {0};
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, 64, 48, 0, vi->depth, InputOutput,
                               vi->visual, CWColormap, &swa);
    XMapWindow(dpy, win);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    glXMakeCurrent(dpy, win, ctx);

    void (*multMatrixd)(const GLdouble*) =
        (void (*)(const GLdouble*))glXGetProcAddressARB((const GLubyte*)kProcName);

    for (int frame = 0; frame < kFrames; ++frame) {
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_LIGHTING);
        glLightfv(GL_LIGHT0, GL_POSITION, kLightPosition);
        glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, kSpotExponent);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, kMaterialDiffuse);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        if (multMatrixd) multMatrixd(kMatrix);
        glColor3f(kColor[0], kColor[1], kColor[2]);
        glBegin(GL_TRIANGLES);
        glVertex3f(-1.0f, -1.0f, 0.0f);
        glVertex3f(1.0f, -1.0f, 0.0f);
        glVertex3f(0.0f, 1.0f, 0.0f);
        glEnd();
        glXSwapBuffers(dpy, win);
    }
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XCloseDisplay(dpy);
    return 0;
}
