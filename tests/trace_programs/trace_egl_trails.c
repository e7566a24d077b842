/* Frames that draw before they clear, in an EGL window (xscreensaver flurry's fade, which xscreensaver draws
 * through EGL): frame 0 clears and draws, each later frame draws over the previous frame's pixels -- a
 * translucent black rectangle that dims them, then a quad that moves and one added to what is there. glretrace
 * keeps an EGL window's back buffer across eglSwapBuffers, so frame N is every draw since frame 0's clear.
 * Usage: trace_egl_trails (320x240, 3 frames, under an X server). */
#include <EGL/egl.h>
#include <GL/gl.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>

enum { kWidth = 320, kHeight = 240, kFrames = 3 };

static void quad(float x, float y, float w, float h, float r, float g, float b) {
    glColor4f(r, g, b, 1);
    glBegin(GL_QUADS);
    glVertex2f(x, y); glVertex2f(x + w, y); glVertex2f(x + w, y + h); glVertex2f(x, y + h);
    glEnd();
}

static void draw(int frame) {
    if (frame == 0) {
        glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, kWidth, 0.0, kHeight, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0, 0, 0, 0.3f);
    glRectf(0, 0, kWidth, kHeight);
    glDisable(GL_BLEND);
    const float x = 20.3f + 60.0f * (float)frame;
    quad(x, 60.2f, 50, 40, 0.9f, 0.5f - 0.2f * (float)frame, 0.2f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    quad(x + 10, 140.6f, 50, 40, 0.2f, 0.3f, 0.5f);
    glDisable(GL_BLEND);
}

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
        draw(frame);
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
