/* A GLX window for lampa's small GL 1.x trace programs: 320x240, RGBA, double-buffered, 16-bit depth (at
 * least; none where the program sets trace_glx_depth_bits to 0 before trace_glx_run), and an 8-bit stencil
 * buffer where it sets trace_glx_stencil_bits (lampa draws a scene that uses no stencil without one, as the
 * programs' framebuffers).
 * Each program draws kTraceFrames frames with its draw function; the test captures it with apitrace under
 * Xvfb and compares a frame from 1 on (frame 0 can be snapshotted before the window is shown). */
#ifndef LAMPA_TRACE_GLX_H
#define LAMPA_TRACE_GLX_H

#include <stdio.h>

#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>

enum { kTraceWidth = 320, kTraceHeight = 240, kTraceFrames = 3 };
static int trace_glx_stencil_bits = 0;
static int trace_glx_depth_bits = 16;
static int trace_glx_alpha_bits = 0;  /* GLX_ALPHA_SIZE: none unless the program asks (glretrace's window has them) */

/* The program's own pixels of the frame drawn so far (the back buffer), as a binary PPM, top row first: for a
 * framebuffer glretrace does not replay (it always has depth and stencil buffers). glReadPixels changes no
 * pixel, and lampa's importer takes it so. */
static inline int trace_glx_dump(const char* path) {
    static unsigned char rows[kTraceWidth * kTraceHeight * 3];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, kTraceWidth, kTraceHeight, GL_RGB, GL_UNSIGNED_BYTE, rows);
    FILE* f = fopen(path, "wb");
    if (!f) return 1;
    fprintf(f, "P6\n%d %d\n255\n", kTraceWidth, kTraceHeight);
    for (int y = kTraceHeight - 1; y >= 0; --y) fwrite(rows + (size_t)y * kTraceWidth * 3, 1, kTraceWidth * 3, f);
    return fclose(f) != 0;
}

static int trace_glx_run(const char* name, void (*draw)(int frame, int argc, char** argv), int argc, char** argv) {
    Display* dpy = XOpenDisplay(NULL);
    if (!dpy) {
        fprintf(stderr, "%s: no X display\n", name);
        return 1;
    }
    int attribs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                     GLX_ALPHA_SIZE, trace_glx_alpha_bits, GLX_DEPTH_SIZE, trace_glx_depth_bits,
                     GLX_STENCIL_SIZE, trace_glx_stencil_bits, None};
    XVisualInfo* vi = glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
    if (!vi) {
        fprintf(stderr, "%s: no visual\n", name);
        return 1;
    }
    XSetWindowAttributes swa = {0};
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, kTraceWidth, kTraceHeight, 0, vi->depth,
                               InputOutput, vi->visual, CWColormap, &swa);
    XMapWindow(dpy, win);
    XSync(dpy, False);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    glXMakeCurrent(dpy, win, ctx);
    glViewport(0, 0, kTraceWidth, kTraceHeight);
    for (int frame = 0; frame < kTraceFrames; ++frame) {
        draw(frame, argc, argv);
        glXSwapBuffers(dpy, win);
    }
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XCloseDisplay(dpy);
    return 0;
}

/* The start of a frame in perspective: clear colour and depth, depth test, glFrustum(-0.8, 0.8, -0.6, 0.6, 1, far)
 * with the modelview the identity (trace_fog, trace_texgen, trace_clip). */
static inline void trace_frame_start_frustum(double far) {
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8, 0.8, -0.6, 0.6, 1.0, far);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* The common start of a frame: clear colour and depth, depth test, an orthographic 320x240 pixel space. */
static inline void trace_frame_start(void) {
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, kTraceWidth, 0.0, kTraceHeight, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

#endif
