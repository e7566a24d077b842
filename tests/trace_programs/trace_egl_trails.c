/* Frames that draw before they clear (trace_trails.h), in an EGL window (xscreensaver flurry draws through EGL):
 * glretrace's window holds nothing of frame 0 after the first swap and keeps its pixels from then on, as a GLX
 * window does (trace_fragment trails).
 * Usage: trace_egl_trails (320x240, 3 frames, under an X server). */
#include <EGL/egl.h>
#include <GL/gl.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>

#include "trace_trails.h"

enum { kWidth = 320, kHeight = 240, kFrames = 3 };

int main(void) {
    Display* dpy = XOpenDisplay(NULL);
    if (!dpy) {
        fprintf(stderr, "trace_egl_trails: no X display\n");
        return 1;
    }
    EGLDisplay egl = eglGetDisplay((EGLNativeDisplayType)dpy);
    if (egl == EGL_NO_DISPLAY || !eglInitialize(egl, NULL, NULL) || !eglBindAPI(EGL_OPENGL_API)) {
        fprintf(stderr, "trace_egl_trails: no EGL with desktop GL\n");
        return 1;
    }
    const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_WINDOW_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                              EGL_DEPTH_SIZE, 16, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!eglChooseConfig(egl, attribs, &config, 1, &count) || count < 1) {
        fprintf(stderr, "trace_egl_trails: no EGL config\n");
        return 1;
    }
    EGLint visualId = 0;
    eglGetConfigAttrib(egl, config, EGL_NATIVE_VISUAL_ID, &visualId);
    XVisualInfo want = {0}, *vi;
    int n = 0;
    want.visualid = (VisualID)visualId;
    vi = XGetVisualInfo(dpy, VisualIDMask, &want, &n);
    if (!vi) {
        fprintf(stderr, "trace_egl_trails: no X visual for the EGL config\n");
        return 1;
    }
    XSetWindowAttributes swa = {0};
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, kWidth, kHeight, 0, vi->depth, InputOutput,
                               vi->visual, CWColormap, &swa);
    XMapWindow(dpy, win);
    XSync(dpy, False);
    EGLSurface surface = eglCreateWindowSurface(egl, config, (EGLNativeWindowType)win, NULL);
    EGLContext ctx = eglCreateContext(egl, config, EGL_NO_CONTEXT, NULL);
    if (surface == EGL_NO_SURFACE || ctx == EGL_NO_CONTEXT || !eglMakeCurrent(egl, surface, surface, ctx)) {
        fprintf(stderr, "trace_egl_trails: no EGL window context\n");
        return 1;
    }
    glViewport(0, 0, kWidth, kHeight);
    for (int frame = 0; frame < kFrames; ++frame) {
        trace_trails_draw(frame, kWidth, kHeight);
        eglSwapBuffers(egl, surface);
    }
    eglMakeCurrent(egl, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(egl, ctx);
    eglDestroySurface(egl, surface);
    eglTerminate(egl);
    XFree(vi);
    XDestroyWindow(dpy, win);
    XCloseDisplay(dpy);
    return 0;
}
