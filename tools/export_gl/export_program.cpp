#include "export_gl/export_program.h"

#include <cstdio>
#include <cstring>

#include "io/error.h"
#include "export_gl/c_text.h"
#include "export_gl/call_writer.h"
#include "reference/gl_draw_sequence.h"

namespace lampa::export_gl {
namespace {

// The parts of the program that do not depend on the scene: the OSMesa context (as the reference's
// osmesa_context.cpp makes it), the error check, the readback and the PNG writer.
const char* kSupport = R"(/* ---- Support: the data, GL errors, the OSMesa context, the readback, the PNG file. ---- */

/* `bytes` bytes of base64 text (RFC 4648, '=' padded) into `out`; exit 3 if the text holds another count. */
static void decode_base64(const char *text, void *out, size_t bytes)
{
    unsigned char *o = (unsigned char *)out;
    size_t n = 0;
    unsigned bits = 0, value = 0;
    for (; *text && *text != '='; ++text) {
        const char c = *text;
        unsigned d;
        if (c >= 'A' && c <= 'Z') d = (unsigned)(c - 'A');
        else if (c >= 'a' && c <= 'z') d = (unsigned)(c - 'a') + 26;
        else if (c >= '0' && c <= '9') d = (unsigned)(c - '0') + 52;
        else if (c == '+') d = 62;
        else if (c == '/') d = 63;
        else break;
        value = ((value << 6) | d) & 0xFFFFu;
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            if (n == bytes) break;
            o[n++] = (unsigned char)(value >> bits);
        }
    }
    if (n != bytes) {
        fprintf(stderr, "corrupt data: %lu bytes of %lu\n", (unsigned long)n, (unsigned long)bytes);
        exit(3);
    }
}

static void check_gl(const char *what)
{
    GLenum error = glGetError();
    if (error != GL_NO_ERROR) {
        fprintf(stderr, "GL error 0x%04X while %s\n", (unsigned)error, what);
        exit(3);
    }
}

#ifndef LAMPA_EXPORT_GLX
/* A compatibility-profile context on llvmpipe with a 24-bit depth buffer, STENCIL_BITS of stencil, no
   accumulation buffer: the reference renderer's OSMesa context (tools/reference/osmesa_context.cpp). */
static OSMesaContext create_context(void)
{
    static const int attribs[] = {
        OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, STENCIL_BITS, OSMESA_ACCUM_BITS, 0,
        OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5,
        0};
    OSMesaContext context;
    setenv("GALLIUM_DRIVER", "llvmpipe", 0); /* softpipe would draw other pixels; a user's choice wins */
    context = OSMesaCreateContextAttribs(attribs, NULL);
    if (!context) {
        fprintf(stderr, "cannot create an OSMesa GL 4.5 compatibility-profile context\n");
        exit(3);
    }
    return context;
}
#endif

#ifdef LAMPA_EXPORT_GLX
/* Alternative target, for capturing the program with apitrace (which traces GLX, not OSMesa): a
   WIDTH x HEIGHT double-buffered GLX window with a 24-bit depth buffer. Build with -DLAMPA_EXPORT_GLX and
   -lGL -lX11 instead of -lOSMesa; frames 0-2 are drawn, each ended by glXSwapBuffers, then once more
   for the PNG (so no glReadPixels is part of a captured frame). */
struct glx_window {
    Display *display;
    Window window;
    GLXContext context;
};

static int open_glx_window(struct glx_window *w)
{
    int attribs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                     GLX_DEPTH_SIZE, 24, GLX_STENCIL_SIZE, STENCIL_BITS, None};
    XVisualInfo *visual;
    XSetWindowAttributes window_attribs;
    w->display = XOpenDisplay(NULL);
    if (!w->display) return 0;
    visual = glXChooseVisual(w->display, DefaultScreen(w->display), attribs);
    if (!visual) return 0;
    memset(&window_attribs, 0, sizeof window_attribs);
    window_attribs.colormap = XCreateColormap(w->display, RootWindow(w->display, visual->screen), visual->visual,
                                              AllocNone);
    w->window = XCreateWindow(w->display, RootWindow(w->display, visual->screen), 0, 0, WIDTH, HEIGHT, 0,
                              visual->depth, InputOutput, visual->visual, CWColormap, &window_attribs);
    XMapWindow(w->display, w->window);
    XSync(w->display, False);
    w->context = glXCreateContext(w->display, visual, NULL, True);
    XFree(visual);
    return w->context && glXMakeCurrent(w->display, w->window, w->context);
}
#endif

/* WIDTH x HEIGHT RGBA8 bytes, or NULL after a message. Image buffers are allocated at run time, never
   static: static arrays of WIDTH * HEIGHT * 4 bytes do not link past 2 GiB of data (x86-64's default code
   model), which two of them reach at 16384x16384. */
static GLubyte *allocate_image(const char *what)
{
    GLubyte *pixels = malloc((size_t)WIDTH * HEIGHT * 4);
    if (!pixels) fprintf(stderr, "cannot allocate %lu bytes for %s\n", (unsigned long)WIDTH * HEIGHT * 4, what);
    return pixels;
}

/* glReadPixels gives the bottom row first; PNG wants the top row first: the rows are swapped in place.
   Returns 0 on success. */
static int read_pixels_top_first(GLubyte *pixels)
{
    GLubyte *row = malloc((size_t)WIDTH * 4);
    int y;
    if (!row) {
        fprintf(stderr, "cannot allocate a row of %d pixels\n", WIDTH);
        return 1;
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, WIDTH, HEIGHT, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    check_gl("reading the pixels");
    for (y = 0; y < HEIGHT / 2; ++y) {
        GLubyte *top = pixels + (size_t)y * WIDTH * 4, *bottom = pixels + (size_t)(HEIGHT - 1 - y) * WIDTH * 4;
        memcpy(row, top, (size_t)WIDTH * 4);
        memcpy(top, bottom, (size_t)WIDTH * 4);
        memcpy(bottom, row, (size_t)WIDTH * 4);
    }
    free(row);
    return 0;
}

/* An 8-bit RGBA PNG, rows top first. Returns 0 on success. */
static int write_png(const char *path, const GLubyte *rgba)
{
    FILE *file = fopen(path, "wb");
    png_structp png;
    png_infop info;
    int y;
    if (!file) {
        perror(path);
        return 1;
    }
    png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        fclose(file);
        fprintf(stderr, "%s: cannot write the PNG\n", path);
        return 1;
    }
    png_init_io(png, file);
    png_set_IHDR(png, info, WIDTH, HEIGHT, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (y = 0; y < HEIGHT; ++y) png_write_row(png, rgba + (size_t)y * WIDTH * 4);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return fclose(file) == 0 ? 0 : 1;
}
)";

// The data functions append to the program's text (one copy of the largest array's text, not two). Vertices,
// indices and texels are the bytes lampa holds, as base64 (c_text.h appendBase64Literal) that load_data decodes
// into the arrays at the start: a compiler reads that text ten times faster than lists of numbers.
void appendVertexData(std::string& s, const Scene& scene, int k) {
    const Primitive& p = scene.primitives[size_t(k)];
    const std::string name = primitiveArrayName(k);
    s += "/* Primitive " + std::to_string(k) + ": " + std::to_string(p.vertices.size()) + " vertices, " +
         std::to_string(p.indices.size() / 3) + " triangles (load_data fills both arrays). */\n";
    s += "static struct vertex " + name + "_vertices[" + std::to_string(p.vertices.size()) + "];\n";
    s += "static GLuint " + name + "_indices[" + std::to_string(p.indices.size()) + "];\n";
    s += "static const char " + name + "_vertices_base64[] =\n";
    appendBase64Literal(s, reinterpret_cast<const unsigned char*>(p.vertices.data()), p.vertices.size() * sizeof(Vertex));
    s += "    ;\nstatic const char " + name + "_indices_base64[] =\n";
    appendBase64Literal(s, reinterpret_cast<const unsigned char*>(p.indices.data()), p.indices.size() * sizeof(uint32_t));
    s += "    ;\n";
    for (size_t n = 0; n < p.texCoordSets.size(); ++n) {  // the sets texture units past 0 read
        const std::vector<glm::vec2>& set = p.texCoordSets[n];
        if (set.empty()) continue;
        const std::string sn = texCoordSetName(k, int(n));
        s += "/* Its TEXCOORD_" + std::to_string(n) + " (a texture unit past 0 reads it). */\n";
        s += "static GLfloat " + sn + "[" + std::to_string(set.size()) + "][2];\n";
        s += "static const char " + sn + "_base64[] =\n";
        appendBase64Literal(s, reinterpret_cast<const unsigned char*>(set.data()), set.size() * sizeof(glm::vec2));
        s += "    ;\n";
    }
    s += "\n";
}

// A draw's quads or polygon in GL's vertex order (DrawItem::glIndices), the indices its glDrawElements reads.
void appendDrawIndexData(std::string& s, const Scene& scene, int d) {
    const std::vector<uint32_t>& ix = scene.draws[size_t(d)].glIndices;
    const std::string name = drawIndicesName(d);
    s += "/* Draw " + std::to_string(d) + ": its primitive's vertices as GL_" + toString(scene.draws[size_t(d)].primitiveMode) +
         " (load_data fills it). */\n";
    s += "static GLuint " + name + "[" + std::to_string(ix.size()) + "];\n";
    s += "static const char " + name + "_base64[] =\n";
    appendBase64Literal(s, reinterpret_cast<const unsigned char*>(ix.data()), ix.size() * sizeof(uint32_t));
    s += "    ;\n\n";
}

void appendTexelData(std::string& s, const Scene& scene, int t, int level) {
    const TexLevel& l = scene.textures[size_t(t)].levels[size_t(level)];
    const std::string name = textureLevelArrayName(t, level);
    s += "/* Texture " + std::to_string(t) + " level " + std::to_string(level) + ": " + std::to_string(l.width) +
         "x" + std::to_string(l.height) + " RGBA8, rows from v = 0 (the image's top row) on (load_data fills it). */\n";
    s += "static GLubyte " + name + "[" + std::to_string(l.pixels.size()) + "];\n";
    s += "static const char " + name + "_base64[] =\n";
    appendBase64Literal(s, l.pixels.data(), l.pixels.size());
    s += "    ;\n\n";
}

// load_data: every array above from its base64 text, after checking that this machine stores floats and
// integers in the byte order of the machine that wrote them.
std::string loadDataFunction(const CallWriter& writer) {
    std::string s = "/* The data arrays from their base64 text (lampa's bytes: IEEE-754 floats and 32-bit indices in the\n"
                    "   byte order of the machine that exported the scene). */\n"
                    "static void load_data(void)\n{\n"
                    "    const GLuint one = 1;\n"
                    "    if (*(const unsigned char *)&one != DATA_LITTLE_ENDIAN) {\n"
                    "        fprintf(stderr, \"the data was exported on a machine of the other byte order\\n\");\n"
                    "        exit(3);\n"
                    "    }\n";
    for (int k : writer.primitivesUsed()) {
        const std::string name = primitiveArrayName(k);
        s += "    decode_base64(" + name + "_vertices_base64, " + name + "_vertices, sizeof " + name + "_vertices);\n";
        s += "    decode_base64(" + name + "_indices_base64, " + name + "_indices, sizeof " + name + "_indices);\n";
        const std::vector<std::vector<glm::vec2>>& sets = writer.scene().primitives[size_t(k)].texCoordSets;
        for (size_t n = 0; n < sets.size(); ++n)
            if (!sets[n].empty()) {
                const std::string sn = texCoordSetName(k, int(n));
                s += "    decode_base64(" + sn + "_base64, " + sn + ", sizeof " + sn + ");\n";
            }
    }
    for (int d : writer.drawIndicesUsed()) {
        const std::string name = drawIndicesName(d);
        s += "    decode_base64(" + name + "_base64, " + name + ", sizeof " + name + ");\n";
    }
    for (const auto& [t, l] : writer.textureLevelsUsed()) {
        const std::string name = textureLevelArrayName(t, l);
        s += "    decode_base64(" + name + "_base64, " + name + ", sizeof " + name + ");\n";
    }
    return s + "}\n\n";
}

std::string matrixData(const CallWriter::NamedMatrix& m) {
    std::string s = "/* " + m.comment + ": column-major (GL's order), one column per line. */\n";
    s += "static const GLfloat " + m.name + "[16] = {\n";
    for (int c = 0; c < 4; ++c) {
        s += "    ";
        for (int r = 0; r < 4; ++r) s += floatLiteral(m.values[c * 4 + r], m.comment) + (r < 3 ? ", " : "");
        s += c < 3 ? ",\n" : "\n";
    }
    return s + "};\n\n";
}

// The size budget: the text the functions above write, from the scene's counts alone (the data's base64 text
// exactly; headers, comments and matrices generously), so that an oversized program is refused at once and the
// text is reserved in one piece. Matrices at their longest float ("-1.17549435e-38f": 9 significant digits, a
// sign, an exponent, the suffix).
constexpr uint64_t kMaxFloatLiteralBytes = 16;
constexpr uint64_t kHeaderBytes = 512;  // comments, declarations and load_data's lines (per primitive, texture level, matrix)

struct ProgramEstimate {
    uint64_t bytes = 0, vertices = 0, indices = 0, texelBytes = 0;
};

ProgramEstimate estimateProgram(const Scene& scene, const CallWriter& writer, const ExportInfo& info) {
    ProgramEstimate e;
    e.bytes = std::strlen(kSupport) + writer.mainBody().size() + 8 * kHeaderBytes + info.source.size() +
              info.camera.size() + info.version.size();
    for (const CFunction& f : writer.functions()) e.bytes += f.name.size() + f.comment.size() * 4 + f.body.size() + 64;
    e.bytes += writer.matricesUsed().size() * (kHeaderBytes + 16 * (kMaxFloatLiteralBytes + 2));
    for (int k : writer.primitivesUsed()) {
        const Primitive& p = scene.primitives[size_t(k)];
        e.vertices += p.vertices.size();
        e.indices += p.indices.size();
        e.bytes += 2 * kHeaderBytes + base64TextBytes(p.vertices.size() * sizeof(Vertex)) +
                   base64TextBytes(p.indices.size() * sizeof(uint32_t));
        for (const std::vector<glm::vec2>& set : p.texCoordSets)
            if (!set.empty()) e.bytes += 2 * kHeaderBytes + base64TextBytes(set.size() * sizeof(glm::vec2));
    }
    for (int d : writer.drawIndicesUsed()) {
        const size_t n = scene.draws[size_t(d)].glIndices.size();
        e.indices += n;
        e.bytes += kHeaderBytes + base64TextBytes(n * sizeof(uint32_t));
    }
    for (const auto& [t, l] : writer.textureLevelsUsed()) {
        const uint64_t n = scene.textures[size_t(t)].levels[size_t(l)].pixels.size();
        e.texelBytes += n;
        e.bytes += kHeaderBytes + base64TextBytes(n);
    }
    return e;
}

std::string functionText(const CFunction& f) {
    std::string s = "/* ";
    for (char c : f.comment) s += c == '\n' ? std::string("\n   ") : std::string(1, c);
    s += " */\nstatic void " + f.name + "(void)\n{\n" + f.body + "}\n\n";
    return s;
}

}  // namespace

std::string exportProgram(const Scene& scene, const ViewSetup& view, const FrameSettings& frame,
                          const ExportInfo& info, const ExportLimits& limits) {
    if (frame.width <= 0 || frame.height <= 0 || frame.width > 16384 || frame.height > 16384)
        throw UsageError("export-gl: image size " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                         " is out of range (1..16384)");
    CallWriter writer(scene, view, frame.width, frame.height);
    const reference::GlDrawSettings settings{.width = frame.width,
                                             .height = frame.height,
                                             .background = frame.background,
                                             .convention = reference::ClipConvention::Gl,
                                             .framebufferObject = false};
    reference::sequence::drawSceneCalls(writer, scene, view, settings);
    const ProgramEstimate estimate = estimateProgram(scene, writer, info);
    if (estimate.bytes > limits.maxProgramBytes)
        throw InputError(info.source + ": export-gl: the program would be up to " + std::to_string(estimate.bytes) +
                         " bytes of C (" + std::to_string(estimate.vertices) + " vertices, " +
                         std::to_string(estimate.indices) + " indices, " + std::to_string(estimate.texelBytes) +
                         " texel bytes), over the budget of " + std::to_string(limits.maxProgramBytes) +
                         " bytes (LAMPA_MAX_EXPORT_BYTES=BYTES raises it)");

    const std::string w = std::to_string(frame.width), h = std::to_string(frame.height);
    std::string s;
    s.reserve(estimate.bytes);  // one allocation (the estimate is an upper bound): no copies as the text grows
    s += "/* " + commentText(info.source, 200) + " as a GL 1.x program: written by lampa export-gl " +
         commentText(info.version) + ",\n   camera \"" + commentText(info.camera) + "\", " + w + "x" + h + ".\n\n";
    s += "   It makes the calls `lampa reference --convention gl` makes for this scene, in the same order, and\n"
         "   writes the image it draws (OSMesa, llvmpipe) as a PNG: the same pixels, bit for bit.\n"
         "   Build and run (Debian: libosmesa6-dev, libpng-dev):\n"
         "       cc -std=c99 -Wall -Wextra -O2 scene.c -o scene -lOSMesa -lpng -lm\n"
         "       ./scene out.png\n"
         "   For apitrace (it traces GLX): cc ... -DLAMPA_EXPORT_GLX scene.c -lGL -lX11 -lpng -lm, run under X.\n"
         "   Every float below reads back as exactly the value lampa used; the vertices, indices and texels are\n"
         "   lampa's own bytes, as base64 text that load_data decodes. */\n";
    s += "#define _POSIX_C_SOURCE 200112L /* setenv */\n"
         "#define GL_GLEXT_PROTOTYPES 1 /* glBlendFuncSeparate, glBlendEquationSeparate, glBlendColor (GL 1.4, 2.0) */\n"
         "#ifdef LAMPA_EXPORT_GLX\n#include <GL/glx.h>\n#include <X11/Xlib.h>\n#else\n#include <GL/osmesa.h>\n#endif\n"
         "#include <GL/gl.h>\n#include <png.h>\n"
         "#include <stdio.h>\n#include <stdlib.h>\n#include <string.h>\n\n";
    s += "#define WIDTH " + w + "\n#define HEIGHT " + h + "\n";
    // The reference's framebuffer: an 8-bit stencil buffer only for a scene that uses it (usesStencil).
    s += std::string("#define STENCIL_BITS ") + (usesStencil(scene) ? "8" : "0") + "\n";
    const uint32_t one = 1;
    s += std::string("#define DATA_LITTLE_ENDIAN ") + (*reinterpret_cast<const unsigned char*>(&one) == 1 ? "1" : "0") +
         " /* the byte order of the data's floats and integers */\n\n";
    s += "/* One vertex as lampa holds it (52 bytes, interleaved): the arrays below are GL client arrays with this\n"
         "   stride. color is COLOR_0, (1, 1, 1, 1) when the glTF primitive has none; uv is TEXCOORD_0; fog_coord is\n"
         "   _LAMPA_FOG_COORD (glFogCoord), 0 when the primitive has none. */\n"
         "struct vertex {\n    GLfloat position[3];\n    GLfloat normal[3];\n    GLfloat color[4];\n"
         "    GLfloat uv[2];\n    GLfloat fog_coord;\n};\n"
         "typedef char vertex_is_52_bytes[sizeof(struct vertex) == 52 ? 1 : -1];\n\n";
    s += "/* ---- Data: matrices, geometry, texels. ---- */\n\n";
    for (const auto& m : writer.matricesUsed()) s += matrixData(m);
    for (int k : writer.primitivesUsed()) appendVertexData(s, scene, k);
    for (int d : writer.drawIndicesUsed()) appendDrawIndexData(s, scene, d);
    for (const auto& [t, l] : writer.textureLevelsUsed()) appendTexelData(s, scene, t, l);
    if (writer.textureNameCount() > 0)
        s += "static GLuint texture_names[" + std::to_string(writer.textureNameCount()) + "];\n\n";
    s += kSupport;
    s += loadDataFunction(writer);
    s += "\n/* ---- The GL calls, in the reference renderer's order (tools/reference/gl_draw_sequence.h). ---- */\n\n";
    for (const CFunction& f : writer.functions()) s += functionText(f);
    s += "/* The whole frame: every call of `lampa reference --convention gl`, in its order. */\n"
         "static void draw_frame(void)\n{\n" + writer.mainBody() + "}\n\n";
    s += "int main(int argc, char **argv)\n{\n"
         "    const char *out = argc > 1 ? argv[1] : \"scene.png\";\n"
         "    GLubyte *image = allocate_image(\"the image\"); /* the PNG's pixels, top row first */\n"
         "    int status;\n"
         "    load_data();\n"
         "#ifdef LAMPA_EXPORT_GLX\n"
         "    struct glx_window w;\n"
         "    int frame;\n"
         "    if (!image) return 3;\n"
         "    if (!open_glx_window(&w)) {\n"
         "        fprintf(stderr, \"no GLX window (is DISPLAY set?)\\n\");\n"
         "        return 3;\n"
         "    }\n"
         "    for (frame = 0; frame < 3; ++frame) { /* frames 0-2 for the trace, each ended by a swap */\n"
         "        draw_frame();\n"
         "        glXSwapBuffers(w.display, w.window);\n"
         "    }\n"
         "    draw_frame(); /* once more for the PNG, read from the back buffer (after frame 2) */\n"
         "    if (read_pixels_top_first(image) != 0) return 3;\n"
         "    glXMakeCurrent(w.display, None, NULL);\n"
         "    glXDestroyContext(w.display, w.context);\n"
         "    XDestroyWindow(w.display, w.window);\n"
         "    XCloseDisplay(w.display);\n"
         "#else\n"
         "    GLubyte *buffer = allocate_image(\"the OSMesa buffer\"); /* OSMesa draws here, bottom row first */\n"
         "    OSMesaContext context;\n"
         "    if (!image || !buffer) return 3;\n"
         "    context = create_context();\n"
         "    if (!OSMesaMakeCurrent(context, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {\n"
         "        fprintf(stderr, \"OSMesaMakeCurrent failed\\n\");\n"
         "        return 3;\n"
         "    }\n"
         "    OSMesaPixelStore(OSMESA_Y_UP, 1);\n"
         "    draw_frame();\n"
         "    if (read_pixels_top_first(image) != 0) return 3;\n"
         "    OSMesaDestroyContext(context);\n"
         "    free(buffer);\n"
         "#endif\n"
         "    status = write_png(out, image);\n"
         "    free(image);\n"
         "    if (status != 0) return 4;\n"
         "    printf(\"%s: %dx%d\\n\", out, WIDTH, HEIGHT);\n"
         "    return 0;\n}\n";
    return s;
}

}  // namespace lampa::export_gl
