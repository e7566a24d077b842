// The call table of GlMachine: every GL entry point the importer knows, as apitrace's retracer keeps one
// (retrace/retrace.hpp: a name -> callback table, filled per function by glretrace_gl.cpp). Typed families
// (glColor4ub, glVertex3fv, ...) get one entry per member with its argument form decoded here, once; the
// handler reads the form, not the name. A name not in the table is refused in one place
// (GlMachine::refuseUnknown). The test CallTable.ListsEveryEntry lists every entry with its flags.
#include <unordered_map>

#include "gl_import/gl_machine.h"

namespace lampa::gl_import {

using M = GlMachine;

struct CallTableBuilder {
    std::vector<CallEntry> entries;

    void add(std::string name, CallEntry::Handler h, uint8_t flags = 0, CallForm form = {}) {
        entries.push_back({std::move(name), h, form, flags});
    }
    // name + count + type suffix + optional "v": one entry per member of the family.
    void family(const std::string& base, std::initializer_list<int> counts,
                std::initializer_list<std::pair<const char*, ArgType>> types, CallEntry::Handler h, uint8_t flags) {
        for (int n : counts)
            for (const auto& [suffix, type] : types) {
                const std::string name = base + (n ? std::to_string(n) : "") + suffix;
                add(name, h, flags, {uint8_t(n), type, false});
                add(name + "v", h, flags, {uint8_t(n), type, true});
            }
    }

    CallTableBuilder() {
        using E = CallEntry;
        constexpr uint8_t kImm = E::kImmediate, kIn = E::kInsideBegin, kIgn = E::kIgnoredInsideBegin;
        const std::initializer_list<std::pair<const char*, ArgType>> sifd = {
            {"s", ArgType::Short}, {"i", ArgType::Int}, {"f", ArgType::Float}, {"d", ArgType::Double}};
        const std::initializer_list<std::pair<const char*, ArgType>> bsifd = {
            {"b", ArgType::Byte}, {"s", ArgType::Short}, {"i", ArgType::Int}, {"f", ArgType::Float}, {"d", ArgType::Double}};
        const std::initializer_list<std::pair<const char*, ArgType>> colour = {
            {"b", ArgType::Byte}, {"s", ArgType::Short}, {"i", ArgType::Int}, {"f", ArgType::Float},
            {"d", ArgType::Double}, {"ub", ArgType::UByte}, {"us", ArgType::UShort}, {"ui", ArgType::UInt}};
        const std::initializer_list<std::pair<const char*, ArgType>> fi = {{"f", ArgType::Float}, {"i", ArgType::Int}};
        const std::initializer_list<std::pair<const char*, ArgType>> fd = {{"f", ArgType::Float}, {"d", ArgType::Double}};

        // Vertex attributes (GL 2.1 section 2.7).
        family("glVertex", {2, 3, 4}, sifd, &M::onVertex, kIn);
        family("glNormal", {3}, bsifd, &M::onNormal, kIn);
        family("glColor", {3, 4}, colour, &M::onColor, kIn);
        family("glTexCoord", {1, 2, 3, 4}, sifd, &M::onTexCoord, kIn);
        // GL 1.3 multitexture (and ARB_multitexture's names): the unit's coordinate, the active unit.
        for (const char* ext : {"", "ARB"})
            for (int n : {1, 2, 3, 4})
                for (const auto& [suffix, type] : sifd) {
                    const std::string base = "glMultiTexCoord" + std::to_string(n) + suffix;
                    add(base + ext, &M::onMultiTexCoord, kIn, {uint8_t(n), type, false});
                    add(base + "v" + ext, &M::onMultiTexCoord, kIn, {uint8_t(n), type, true});
                }
        for (const char* n : {"glActiveTexture", "glActiveTextureARB"}) add(n, &M::onActiveTexture);
        // Pixel rectangles (GL 2.1 sections 2.13, 3.7; pixel_rectangles.cpp): the raster position, glBitmap.
        family("glRasterPos", {2, 3, 4}, sifd, &M::onRasterPos, 0);
        for (const char* ext : {"", "ARB", "MESA"})
            for (int n : {2, 3})
                for (const auto& [suffix, type] : sifd) {
                    const std::string base = "glWindowPos" + std::to_string(n) + suffix;
                    add(base + ext, &M::onWindowPos, 0, {uint8_t(n), type, false});
                    add(base + "v" + ext, &M::onWindowPos, 0, {uint8_t(n), type, true});
                }
        add("glBitmap", &M::onBitmap);
        add("glDrawPixels", &M::onDrawPixels);
        add("glPixelZoom", &M::onPixelZoom);
        for (const char* ext : {"", "EXT"})  // GL 1.4 (EXT_fog_coord): glFogCoord{f,d}[v]
            for (const auto& [suffix, type] : fd) {
                add(std::string("glFogCoord") + suffix + ext, &M::onFogCoord, kIn, {1, type, false});
                add(std::string("glFogCoord") + suffix + "v" + ext, &M::onFogCoord, kIn, {1, type, true});
            }
        family("glRect", {0}, sifd, &M::onRect, 0);  // section 2.10
        // Lighting (section 2.14).
        family("glMaterial", {0}, fi, &M::onMaterial, kIn);
        family("glLight", {0}, fi, &M::onLight, 0);
        family("glLightModel", {0}, fi, &M::onLightModel, 0);
        add("glColorMaterial", &M::onColorMaterial);
        add("glShadeModel", &M::onShadeModel);
        // Matrices (section 2.11).
        add("glMatrixMode", &M::onMatrixMode);
        add("glPushMatrix", &M::onPushMatrix);
        add("glPopMatrix", &M::onPopMatrix);
        add("glLoadIdentity", &M::onLoadIdentity);
        for (const auto& [suffix, type] : fd) {
            add(std::string("glLoadMatrix") + suffix, &M::onLoadMatrix, 0, {16, type, true});  // a pointer, no "v"
            add(std::string("glMultMatrix") + suffix, &M::onMultMatrix, 0, {16, type, true});
            add(std::string("glTranslate") + suffix, &M::onTranslate, 0, {3, type, false});
            add(std::string("glScale") + suffix, &M::onScale, 0, {3, type, false});
            add(std::string("glRotate") + suffix, &M::onRotate, 0, {4, type, false});
        }
        add("glFrustum", &M::onFrustum);
        add("glOrtho", &M::onOrtho);
        add("glViewport", &M::onViewport);
        // Switches and rasterisation state (sections 2.15, 3.3-3.5, 4.1).
        add("glEnable", &M::onEnable);
        add("glDisable", &M::onDisable);
        add("glFrontFace", &M::onFrontFace);
        add("glCullFace", &M::onCullFace);
        add("glPolygonMode", &M::onPolygonMode);
        add("glPolygonOffset", &M::onPolygonOffset, kIgn);
        add("glStencilFunc", &M::onStencilFunc, kIgn);
        add("glDepthRange", &M::onDepthRange, kIgn);
        add("glLogicOp", &M::onLogicOp, kIgn);
        add("glClipPlane", &M::onClipPlane, kIgn);
        family("glFog", {0}, fi, &M::onFog, kIgn);
        add("glStencilOp", &M::onStencilOp, kIgn);
        add("glStencilMask", &M::onStencilMask, kIgn);
        add("glClearStencil", &M::onClearStencil, kIgn);
        add("glDepthFunc", &M::onDepthFunc);
        add("glDepthMask", &M::onDepthMask);
        add("glScissor", &M::onScissor, kIgn);
        add("glLineWidth", &M::onLineWidth, kIgn);
        add("glLineStipple", &M::onLineStipple, kIgn);
        add("glPointSize", &M::onPointSize, kIgn);
        add("glBlendFunc", &M::onBlendFunc, kIgn);
        for (const char* n : {"glBlendFuncSeparate", "glBlendFuncSeparateEXT"}) add(n, &M::onBlendFuncSeparate, kIgn);
        for (const char* n : {"glBlendEquation", "glBlendEquationEXT"}) add(n, &M::onBlendEquation, kIgn);
        for (const char* n : {"glBlendEquationSeparate", "glBlendEquationSeparateEXT"})
            add(n, &M::onBlendEquationSeparate, kIgn);
        for (const char* n : {"glBlendColor", "glBlendColorEXT"}) add(n, &M::onBlendColor, kIgn);
        add("glColorMask", &M::onColorMask, kIgn);
        add("glAlphaFunc", &M::onAlphaFunc, kIgn);
        add("glHint", &M::onNothing, kIgn);  // llvmpipe takes no hint
        // Framebuffer (section 4.2).
        add("glClear", &M::onClear);
        add("glClearColor", &M::onClearColor);
        add("glClearDepth", &M::onClearDepth);
        add("glDrawBuffer", &M::onDrawBuffer);
        add("glReadBuffer", &M::onDrawBuffer);
        add("glFinish", &M::onNothing, kImm | kIgn);
        add("glFlush", &M::onNothing, kImm | kIgn);
        // Primitives.
        add("glBegin", &M::onBegin);
        add("glEnd", &M::onEnd, kIn);
        // Display lists (section 5.4).
        add("glNewList", &M::onNewList, kImm);
        add("glEndList", &M::onEndList, kImm);
        add("glGenLists", &M::onNothing, kImm | kIgn);
        add("glDeleteLists", &M::onDeleteLists, kImm);
        add("glCallList", &M::onCallList, kIn);
        add("glCallLists", &M::onCallLists, kIn);
        add("glListBase", &M::onListBase);
        // Attribute stacks (section 6.1.14).
        add("glPushAttrib", &M::onPushAttrib);
        add("glPopAttrib", &M::onPopAttrib);
        add("glPushClientAttrib", &M::onPushClientAttrib, kImm);
        add("glPopClientAttrib", &M::onPopClientAttrib, kImm);
        // Textures (sections 3.6, 3.8; textures.h).
        add("glGenTextures", &M::onNothing, kImm);  // names only
        add("glDeleteTextures", &M::onDeleteTextures, kImm);
        add("glAreTexturesResident", &M::onNothing, kImm);  // a query
        add("glPrioritizeTextures", &M::onNothing);         // no pixel
        add("glBindTexture", &M::onBindTexture);
        add("glTexImage2D", &M::onTexImage);
        add("glTexImage1D", &M::onTexImage);
        add("glTexSubImage2D", &M::onTexSubImage);
        add("glCopyTexImage2D", &M::onCopyTexImage);
        add("glCopyTexSubImage2D", &M::onCopyTexImage);
        // GL 3.0 / EXT_framebuffer_object, which GL 1.x programs use where present (xscreensaver glslideshow): not
        // compiled into display lists (Mesa's dlist.c saves no GenerateMipmap).
        add("glGenerateMipmap", &M::onGenerateMipmap, kImm);
        add("glGenerateMipmapEXT", &M::onGenerateMipmap, kImm);
        family("glTexParameter", {0}, fi, &M::onTexParameter, 0);
        family("glTexEnv", {0}, fi, &M::onTexEnv, 0);
        family("glTexGen", {0}, {{"i", ArgType::Int}, {"f", ArgType::Float}, {"d", ArgType::Double}}, &M::onTexGen, kIgn);
        add("glPixelStorei", &M::onPixelStore, kImm, {1, ArgType::Int, false});
        add("glPixelStoref", &M::onPixelStore, kImm, {1, ArgType::Float, false});
        // Client arrays (section 2.8; client_arrays.cpp).
        add("glEnableClientState", &M::onEnableClientState, kImm);
        add("glDisableClientState", &M::onDisableClientState, kImm);
        add("glVertexPointer", &M::onVertexPointer, kImm);
        add("glNormalPointer", &M::onNormalPointer, kImm);
        add("glColorPointer", &M::onColorPointer, kImm);
        add("glTexCoordPointer", &M::onTexCoordPointer, kImm);
        for (const char* n : {"glFogCoordPointer", "glFogCoordPointerEXT"}) add(n, &M::onFogCoordPointer, kImm);
        for (const char* n : {"glArrayElement", "glArrayElementEXT"}) add(n, &M::onArrayElement, kIn | E::kArrayDraw);
        for (const char* n : {"glDrawArrays", "glDrawArraysEXT"}) add(n, &M::onDrawArrays, E::kArrayDraw);
        add("glDrawElements", &M::onDrawElements, E::kArrayDraw);
        for (const char* n : {"glDrawRangeElements", "glDrawRangeElementsEXT"}) add(n, &M::onDrawRangeElements, E::kArrayDraw);
        for (const char* n : {"glClientActiveTexture", "glClientActiveTextureARB"}) add(n, &M::onClientActiveTexture, kImm);
        for (const char* n : {"glBindBuffer", "glBindBufferARB"}) add(n, &M::onBindBuffer, kImm);
        for (const char* n : {"glGenBuffers", "glGenBuffersARB"}) add(n, &M::onNothing, kImm);  // names only: no pixel
        for (const char* n : {"glDeleteBuffers", "glDeleteBuffersARB"}) add(n, &M::onDeleteBuffers, kImm);
        // GL 1.5 buffer objects (section 2.9): not compiled into display lists (section 5.4).
        for (const char* n : {"glBufferData", "glBufferDataARB"}) add(n, &M::onBufferData, kImm);
        for (const char* n : {"glBufferSubData", "glBufferSubDataARB"}) add(n, &M::onBufferSubData, kImm);
        for (const char* n : {"glMapBuffer", "glMapBufferARB", "glMapBufferRange"}) add(n, &M::onMapBuffer, kImm);
        for (const char* n : {"glUnmapBuffer", "glUnmapBufferARB"}) add(n, &M::onUnmapBuffer, kImm);
        add("glFlushMappedBufferRange", &M::onNothing, kImm);  // the bytes come in the memcpy before it
        add("memcpy", &M::onMemcpy, kImm);  // apitrace's record of the program's writes into a mapping
        for (const char* n : {"glUseProgram", "glUseProgramObjectARB"}) add(n, &M::onUseProgram);
        // Known and refused: they change pixels or the frame's meaning in ways lampa does not reproduce. They
        // are immediate (GL 2.1 section 5.4), so a list being defined does not hide them.
        add("glInterleavedArrays", &M::onRefused, kImm);
        // glReadPixels (GL 2.1 section 4.3.2) copies pixels into the program's memory and changes none; what
        // the program makes of them reaches the trace as the data of its later calls (lampa refuses pixel
        // buffer objects, the one way a read could feed GL directly).
        add("glReadPixels", &M::onNothing, kImm);
        // Selection and feedback (GL 2.1 sections 5.2, 5.3): glRenderMode and the buffers are immediate; the
        // name stack and glPassThrough change no pixel (they fill the buffers lampa does not keep).
        add("glRenderMode", &M::onRenderMode, kImm);
        for (const char* n : {"glSelectBuffer", "glFeedbackBuffer"}) add(n, &M::onNothing, kImm);
        for (const char* n : {"glInitNames", "glLoadName", "glPushName", "glPopName", "glPassThrough"})
            add(n, &M::onNothing, kIgn);
    }
};

namespace {

struct CallTable {
    std::vector<CallEntry> entries;
    std::vector<const CallEntry*> sorted;
    std::unordered_map<std::string, const CallEntry*> byName;

    CallTable() : entries(CallTableBuilder().entries) {
        for (const CallEntry& e : entries) {
            byName.emplace(e.name, &e);
            sorted.push_back(&e);
        }
        std::sort(sorted.begin(), sorted.end(), [](const CallEntry* a, const CallEntry* b) { return a->name < b->name; });
    }
};

// Built once, then only read: constant data, not state.
const CallTable& table() {
    static const CallTable t;
    return t;
}

}  // namespace

const std::vector<const CallEntry*>& GlMachine::callTable() { return table().sorted; }

const CallEntry* GlMachine::findCall(const std::string& name) {
    const auto& m = table().byName;
    const auto it = m.find(name);
    return it == m.end() ? nullptr : it->second;
}

}  // namespace lampa::gl_import
