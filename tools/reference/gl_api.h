// The GL entry points the reference renderer calls, loaded from the backend's own get-proc-address
// (OSMesaGetProcAddress / eglGetProcAddress). Nothing links GL symbols directly: libOSMesa and GLVND's
// libOpenGL both export gl*, and a call through the wrong one would silently go to no context.
#pragma once

#include <GL/gl.h>  // GL 1.1 prototypes, used only for decltype, never linked
#include <GL/glext.h>

namespace lampa::reference {

// X(name): the GL 1.1 function gl<name>; E(name, type): a later one, typed by glext.h's PFN...PROC.
#define LAMPA_GL_FUNCTIONS(X, E)                                                                      \
    X(GetString) X(GetError) X(GetIntegerv) X(GetFloatv) X(GetLightfv) X(GetMaterialfv) X(Finish)     \
    X(Viewport) X(ClearColor) X(Clear) X(Enable) X(Disable) X(DepthFunc) X(DepthMask) X(PixelStorei)  \
    X(ReadPixels) X(MatrixMode) X(LoadMatrixf) X(MultMatrixf) X(LoadIdentity) X(Lightfv) X(Lightf)    \
    X(Translatef) X(Rotatef) X(Scalef) X(Frustum) X(ClipPlane) X(PushMatrix) X(PopMatrix)             \
    X(LightModelfv) X(LightModeli) X(Materialfv) X(Materialf) X(ColorMaterial) X(FrontFace)           \
    X(CullFace) X(ShadeModel) X(PointSize) X(EnableClientState) X(DisableClientState)                 \
    X(VertexPointer) X(NormalPointer) X(ColorPointer) X(DrawElements) X(DrawArrays)                   \
    X(TexCoordPointer) X(GenTextures) X(DeleteTextures) X(BindTexture) X(TexImage2D) X(CopyTexSubImage2D) X(TexParameteri) X(TexParameterf) \
    X(TexEnvi) X(AlphaFunc) X(BlendFunc) X(ColorMask) X(LineWidth) X(LineStipple) X(ClearDepth) X(Scissor) X(PolygonOffset) X(StencilFunc) X(StencilOp) X(StencilMask) X(ClearStencil) X(DepthRange) X(LogicOp) X(PolygonMode) X(Fogi) X(Fogf) X(Fogfv) X(TexGeni) X(TexGenfv) X(TexEnvfv) X(Color4fv) \
    E(ClipControl, PFNGLCLIPCONTROLPROC) /* GL 4.5 */                                                 \
    E(BlendFuncSeparate, PFNGLBLENDFUNCSEPARATEPROC) E(BlendEquationSeparate, PFNGLBLENDEQUATIONSEPARATEPROC) \
    E(BlendColor, PFNGLBLENDCOLORPROC) /* GL 1.4, 2.0, 1.4 */                                         \
    E(FogCoordPointer, PFNGLFOGCOORDPOINTERPROC) E(FogCoordf, PFNGLFOGCOORDFPROC) /* GL 1.4 */         \
    X(ActiveTexture) X(ClientActiveTexture) X(MultiTexCoord4f) /* GL 1.3, declared by Mesa's gl.h */  \
    E(GenFramebuffers, PFNGLGENFRAMEBUFFERSPROC) E(DeleteFramebuffers, PFNGLDELETEFRAMEBUFFERSPROC)   \
    E(BindFramebuffer, PFNGLBINDFRAMEBUFFERPROC) E(CheckFramebufferStatus, PFNGLCHECKFRAMEBUFFERSTATUSPROC) \
    E(FramebufferRenderbuffer, PFNGLFRAMEBUFFERRENDERBUFFERPROC)                                      \
    E(GenRenderbuffers, PFNGLGENRENDERBUFFERSPROC) E(DeleteRenderbuffers, PFNGLDELETERENDERBUFFERSPROC) \
    E(BindRenderbuffer, PFNGLBINDRENDERBUFFERPROC) E(RenderbufferStorage, PFNGLRENDERBUFFERSTORAGEPROC) /* GL 3.0 */ \
    E(GenQueries, PFNGLGENQUERIESPROC) E(DeleteQueries, PFNGLDELETEQUERIESPROC) E(BeginQuery, PFNGLBEGINQUERYPROC) \
    E(EndQuery, PFNGLENDQUERYPROC) E(GetQueryObjectui64v, PFNGLGETQUERYOBJECTUI64VPROC) /* GL 1.5, 3.3 */

struct GlApi {
#define LAMPA_GL_MEMBER(name) decltype(&::gl##name) name = nullptr;
#define LAMPA_GL_EXT_MEMBER(name, type) type name = nullptr;
    LAMPA_GL_FUNCTIONS(LAMPA_GL_MEMBER, LAMPA_GL_EXT_MEMBER)
#undef LAMPA_GL_MEMBER
#undef LAMPA_GL_EXT_MEMBER

    using ProcLoader = void* (*)(const char* name);
    // Fills every entry from `load`; throws DeviceError naming the first missing function.
    void load(ProcLoader load, const char* backendName);
};

// Throws DeviceError when glGetError reports an error, naming `what` and the GL error.
void checkGl(const GlApi& gl, const char* what);

}  // namespace lampa::reference
