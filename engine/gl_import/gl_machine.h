// A GL 1.x state machine over apitrace calls: it executes the fixed-function calls lampa reproduces (matrix
// stacks with Mesa's float operations, lights stored as Mesa stores them, materials, switches, display lists,
// glBegin/glEnd) and collects each frame's draws in eye space. Queries change nothing. A call that changes
// pixels and is not reproduced, or malformed input (unbalanced glBegin/glEnd, stack under/overflow, an
// undefined or recursive display list), throws InputError naming the call. No global state.
#pragma once

#include <cstdint>
#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "io/error.h"
#include "gl/gl_groups.h"
#include "gl/gl_state.h"
#include "gl/mesa_math.h"
#include "gl/mesa_matrix_ops.h"
#include "gl_import/client_arrays.h"
#include "gl_import/framebuffer_config.h"
#include "gl_import/import_limits.h"
#include "gl_import/primitive_assembly.h"
#include "gl_import/refusal.h"
#include "gl_import/textures.h"
#include "gl_import/vbo_format.h"
#include "trace/trace_value.h"

namespace lampa::gl_import {

// Immediate smooth GL_QUADS glBegin/glEnd pairs that Mesa's immediate mode merges into one primitive (vbo),
// whose runs of kQuadSegment vertices decide their split (primitive_assembly.h). Parts: the frame's draws and
// their offsets into the merged primitive. (At namespace scope: clang cannot construct a nested struct with
// member initialisers inside std::optional of its enclosing class.)
struct MergedQuads {
    struct Part {
        size_t draw;
        uint32_t offset, count;
    };
    std::vector<Part> parts;
    uint32_t vertices = 0;
    std::vector<bool> clipped;  // per run of kQuadSegment vertices of the merged primitive
};

struct ImportVertex {
    glm::vec3 position{0};  // object space, as glVertex gave it (w = 1)
    glm::vec3 normal{0, 0, 1};
    glm::vec4 color{1, 1, 1, 1};
    glm::vec2 texCoord{0, 0};  // glTexCoord's s, t (r ignored by 2D textures, q = 1)
    std::array<glm::vec2, kMaxTextureUnits - 1> unitTexCoord{};  // glMultiTexCoord of units 1 .. 7 (s, t)
    float fogCoord = 0;        // glFogCoord (GL 1.4), read by fog under GL_FOG_COORD_SRC GL_FOG_COORD
};

// One glBegin/glEnd, as a triangle list whose last vertex per triangle is GL's provoking vertex.
struct ImportedDraw {
    uint64_t call = 0;  // the glEnd
    PrimitiveMode mode = PrimitiveMode::Triangles;
    std::vector<ImportVertex> vertices;
    std::vector<uint32_t> indices;
    mesa::Matrix modelview{};  // the modelview at the draw, as Mesa computed it
    bool projective = false;   // its last row is not (0, 0, 0, 1): no node matrix (gltf_export: modelview.matrix)
    GlMaterial material;
    ShadeModel shadeModel = ShadeModel::Smooth;
    bool colorsMatter = false;  // lighting off or colour material on: COLOR_0 shows
    // Mesa stores the colour with each vertex (vbo_format.h); false: every fragment gets the current colour as it
    // is (gltf_export then writes the one colour as the material's, without COLOR_0).
    bool colorVaries = true;
    GlState gl;                 // the draw's lights (eye space), light model and switches; shadeModel unused
    mesa::Matrix projection{};  // the projection at the draw
    std::shared_ptr<const Texture> texture;  // what the draw samples (GL_MODULATE); null: untextured
    // GL 1.3: what units 1 .. gl.textureUnits.size() sample (null: the unit is off); gl.textureUnits holds their
    // state, its texture indices unset (gltf_export names the textures).
    std::vector<std::shared_ptr<const Texture>> unitTextures;
    // The glTranslatef / glRotatef / glScalef calls that built `modelview` from glLoadIdentity, where it was
    // built so (and Mesa's inverse of it then differs from glLoadMatrixf's: gltf_export writes them).
    std::optional<mesa::ModelviewCalls> modelviewCalls;
    // glClear calls right before this draw that the scene's own start (the clear colour, depth 1) is not: a
    // clear between draws, or a first depth clear to a glClearDepth other than 1 (LAMPA_fixed_function 1.2).
    std::optional<ClearState> clear;
    // glCopyTexImage2D / glCopyTexSubImage2D calls right before this draw, before its clear (1.2 node "copies").
    std::vector<std::shared_ptr<FramebufferCopy>> copies;
    // Quads (and quad strips) or a polygon drawn in glPolygonMode GL_LINE / GL_POINT: the GL primitive the
    // triangles are Mesa's split of (1.2 node "primitiveMode"); TRIANGLES otherwise.
    PrimitiveMode split = PrimitiveMode::Triangles;
};

// What a frame drew, and the state it drew it with.
struct ImportedFrame {
    GlState gl;  // the first draw's state: lights in eye space (as glLight stored them), switches
    mesa::Matrix projection{};  // the first draw's projection
    glm::ivec2 viewport{0, 0};
    glm::vec4 clearColor{0, 0, 0, 0};
    std::vector<ImportedDraw> draws;
};

// A call skipped under --skip-unsupported: its number and the refusal it would have been.
struct SkippedCall {
    uint64_t call = 0;
    std::string message;  // "call 1842 glFogfv: not supported"
    uint64_t ranBy = 0;   // the trace's call that ran it: itself, or the glCallList whose list holds it
};

// The typed form of an entry point's arguments (the suffix of its name: glColor4ub is 4 unsigned bytes given
// one by one), decoded once, when the call table is built (gl_calls.cpp), not by each handler.
enum class ArgType : uint8_t { None, Byte, UByte, Short, UShort, Int, UInt, Float, Double };
// An integer argument of glColor / glNormal as a float, as Mesa 22.3 converts it (BYTE_TO_FLOAT and the
// like; floats and doubles as they are): gl_machine_state.cpp.
float convertComponent(ArgType type, double v);
struct CallForm {
    uint8_t count = 0;  // components (glVertex3f: 3); 0: not a typed family
    ArgType type = ArgType::None;
    bool vector = false;  // the v form: one array argument
};

class GlMachine;
// One entry of the call table: an entry point the machine knows, how GL treats it and what runs it.
struct CallEntry {
    // GL 2.1 section 5.4: executed at once even while a display list is being defined (never compiled).
    static constexpr uint8_t kImmediate = 1;
    // GL 2.1 section 2.6.3: allowed between glBegin and glEnd.
    static constexpr uint8_t kInsideBegin = 2;
    // Between glBegin and glEnd GL_INVALID_OPERATION, which Mesa answers by ignoring the call: so does lampa.
    // (Calls without either flag are refused there, naming the glBegin.)
    static constexpr uint8_t kIgnoredInsideBegin = 4;
    // A draw from the client arrays (GL 2.1 section 2.8): refused inside a display list ("not supported yet").
    static constexpr uint8_t kArrayDraw = 8;

    struct Context {
        const trace::Call& call;
        const CallEntry& entry;
        uint64_t callNo;  // the call that ran it: itself, or the glCallList that runs its list
        int listDepth;
    };
    using Handler = void (GlMachine::*)(const Context&);

    std::string name;
    Handler handler = nullptr;
    CallForm form;
    uint8_t flags = 0;
};

class GlMachine {
public:
    // skipUnsupported: a call refused as UnsupportedCall is skipped (and listed in skipped()) instead.
    // limits: the budgets checked as the calls run (import_limits.h).
    explicit GlMachine(std::string traceName, bool skipUnsupported = false, const ImportLimits& limits = {});

    // Executes one call (compiling it instead while a display list is being defined).
    void execute(const trace::Call& call);
    // A swap call ends the frame: the draws collected so far are the frame's.
    void endFrame();
    // The frame collected since the last endFrame (or the start).
    const ImportedFrame& frame() const { return frame_; }
    // Takes the frame collected so far; `at`: the call that ends it (a clear after the frame's last draw that
    // keeps part of a buffer, within a scissor box or under a mask, is refused there).
    ImportedFrame takeFrame(const trace::Call& at);
    bool hasContext() const { return hasContext_; }
    // The framebuffer of the program's context: whether it has depth and stencil buffers (framebuffer_config.h).
    const FramebufferConfig& framebuffer() const { return framebuffer_; }
    // Off for the frames before the one imported: a frame's pixels are its own clear and draws (a draw needs
    // the frame's own colour-and-depth clear first), so an earlier frame's clears and draws cannot change the
    // imported frame and what lampa would refuse in them does not apply; the state they set still does.
    void collect(bool on) { collecting_ = on; }
    // On for the frames from an earlier one to the one imported, when the latter draws before it clears: after
    // the first swap glretrace's window keeps its pixels from frame to frame, so the scene is every draw and
    // clear since that frame's start (importTrace's second pass; EarlierFramesNeeded says from which frame).
    void carryFrames(bool on) { carrying_ = on; }
    // Whether a collected frame that draws before its clear, after a frame it can start from, is signalled
    // (EarlierFramesNeeded: importTrace's first pass) or taken as importable (coverage and state queries).
    void signalEarlierFrames(bool on) { signalEarlier_ = on; }
    // The skipped calls (the first kMaxSkippedListed of them) and how many there were.
    const std::vector<SkippedCall>& skipped() const { return skipped_; }
    uint64_t skippedCount() const { return skippedCount_; }
    // The skipped calls listed since the last takeSkipped (trace-info --coverage groups them per frame).
    std::vector<SkippedCall> takeSkipped() { return std::exchange(skipped_, {}); }
    static constexpr size_t kMaxSkippedListed = 10000;  // bounded memory
    // What GL ignores without an error and lampa ignores too (glCallList of an undefined list): one line per
    // kind of warning, its first call and how many calls gave it; at most kMaxWarnings kinds.
    struct Warning {
        std::string what;  // "glCallList: list 1 is not defined: GL runs nothing for it (GL 2.1 section 5.4)"
        uint64_t firstCall = 0, count = 0;
    };
    const std::vector<Warning>& warnings() const { return warnings_; }
    static constexpr size_t kMaxWarnings = 100;
    // The most of each budget used so far.
    ImportUsage usage() const;
    // The GL state now, group by group (gl/gl_groups.h).
    const GlGroups& state() const { return state_; }
    // The tops of the matrix stacks and their depths (Mesa keeps them beside the groups, GL_TRANSFORM_BIT
    // holds only the mode).
    struct Matrices {
        mesa::Matrix modelview, projection, texture;
        size_t modelviewDepth, projectionDepth, textureDepth;
    };
    Matrices matrices() const {
        const std::vector<mesa::Matrix>& t = texture_[textures_.active()];
        return {modelview_.back(), projection_.back(), t.back(), modelview_.size(), projection_.size(), t.size()};
    }
    // The texture state the attribute stacks save (binding, the bound object's parameters, unpack).
    GlTextures::Saved textureState() const { return textures_.save(); }
    size_t displayLists() const { return lists_.size(); }

    // Every entry point of the call table, by name (gl_calls.cpp). Names not in it: the window-system calls
    // (glX*, egl*: only context creation matters), the queries (glGet*, glIs*: no state changes) and the rest,
    // which are refused ("not supported"; GL 1.5+ buffers and GL 2.0 shaders name the feature).
    static const std::vector<const CallEntry*>& callTable();
    static const CallEntry* findCall(const std::string& name);

private:
    using Args = std::vector<trace::Value>;
    using Context = CallEntry::Context;
    friend struct CallTableBuilder;
    [[noreturn]] void fail(const trace::Call& call, const std::string& what) const;
    // entry: the call's table entry (findCall), looked up once by the caller; nullptr when it has none.
    void run(const trace::Call& call, const CallEntry* entry, uint64_t callNo, int listDepth);
    void callList(const trace::Call& call, uint64_t list, int listDepth);
    void runListed(const trace::Call& call, uint64_t callNo, int listDepth);  // a call of a list being run
    void forgetList(const std::vector<trace::Call>& calls);                  // a list redefined or deleted
    // The budgets (import_limits.h), counted as the calls run and refused at the call that goes over them.
    void countFrameCalls(const trace::Call& call, uint64_t calls);  // calls run in this frame
    void countListCall(const trace::Call& call, uint64_t runs);     // a display list run: its calls
    void countDraw(const trace::Call& call);                        // a draw of the imported frame
    void countVertices(const trace::Call& call, uint64_t vertices); // its vertices
    [[noreturn]] void overBudget(const trace::Call& call, const std::string& what, uint64_t ImportLimits::*field) const;
    // Runs one call, skipping it when it is refused as unsupported and skipping is on.
    void runOrSkip(const trace::Call& call, uint64_t callNo, int listDepth, const std::function<void()>& body);
    void skip(const trace::Call& call, uint64_t callNo, int listDepth, std::string what);
    std::string withoutTraceName(std::string message) const;  // "call 12 glFoo: ..." from "TRACE: call 12 ..."
    // A call the table does not know: the one refusal of every such call.
    [[noreturn]] void refuseUnknown(const trace::Call& call) const;

    // The handlers of the call table, one per entry point or typed family. gl_machine.cpp: lists, clears,
    // framebuffer, glBegin; gl_machine_state.cpp: matrices, switches, lights, materials, polygon, depth,
    // per-fragment state, vertex attributes, glEnd; client_arrays.cpp: arrays and array draws;
    // attrib_stack.cpp: the attribute stacks.
    void onNothing(const Context&) {}
    void onRefused(const Context& c);
    void onBindTexture(const Context& c);
    void onDeleteTextures(const Context& c);
    void onTexImage(const Context& c);
    void onTexSubImage(const Context& c);
    void onCopyTexImage(const Context& c);
    void onGenerateMipmap(const Context& c);
    void onTexParameter(const Context& c);
    void onTexEnv(const Context& c);
    void onPixelStore(const Context& c);
    void onBegin(const Context& c);
    void onRect(const Context& c);
    void onEnd(const Context& c);
    void onNewList(const Context& c);
    void onEndList(const Context& c);
    void onCallList(const Context& c);
    void onCallLists(const Context& c);
    void onListBase(const Context& c);
    void onDeleteLists(const Context& c);
    void onClear(const Context& c);
    void pendClear(const trace::Call& call, const ClearState& next);
    std::shared_ptr<const Texture> texturedDraw(const trace::Call& call, ImportedDraw& d);
    // While glBitmap records its quad (pixel_rectangles.cpp): the bitmap's mask as a texture, which the draw
    // samples in place of unit 0's.
    std::shared_ptr<const Texture> bitmapTexture_;
    // glBitmap calls compiled into display lists: the unpack state at compile time (GL 2.1 section 5.4), by call.
    std::map<uint64_t, PixelUnpack> compiledBitmaps_;
    uint64_t bitmapBytes_ = 0;  // the RGBA8 bytes of this frame's pixel rectangles (bounded by ImportLimits::maxTexelBytes)
    glm::vec2 pixelZoom_{1, 1};  // glPixelZoom (GL_PIXEL_MODE_BIT: not in the attribute stacks here)
    void texturedUnits(const trace::Call& call, ImportedDraw& d);
    void onClearColor(const Context& c);
    void onClearDepth(const Context& c);
    void onDrawBuffer(const Context& c);
    void onViewport(const Context& c);
    void onMatrixMode(const Context& c);
    void onPushMatrix(const Context& c);
    void onPopMatrix(const Context& c);
    void onLoadIdentity(const Context& c);
    void onLoadMatrix(const Context& c);
    void onMultMatrix(const Context& c);
    void onTranslate(const Context& c);
    void onScale(const Context& c);
    void onRotate(const Context& c);
    void onFrustum(const Context& c);
    void onOrtho(const Context& c);
    void onEnable(const Context& c);
    void onDisable(const Context& c);
    void onLight(const Context& c);
    void onLightModel(const Context& c);
    void onMaterial(const Context& c);
    void onColorMaterial(const Context& c);
    void onShadeModel(const Context& c);
    void onFrontFace(const Context& c);
    void onCullFace(const Context& c);
    void onPolygonMode(const Context& c);
    void onPolygonOffset(const Context& c);
    void onRenderMode(const Context& c);
    void onDepthRange(const Context& c);
    void onLogicOp(const Context& c);
    void onFog(const Context& c);
    void onTexGen(const Context& c);
    void onClipPlane(const Context& c);
    void rejected(const trace::Call& call, const char* error);
    void onStencilFunc(const Context& c);
    void onStencilOp(const Context& c);
    void onStencilMask(const Context& c);
    void onClearStencil(const Context& c);
    void onDepthFunc(const Context& c);
    void onDepthMask(const Context& c);
    void onScissor(const Context& c);
    void onLineWidth(const Context& c);
    void onLineStipple(const Context& c);
    void onPointSize(const Context& c);
    void onBlendFunc(const Context& c);
    void onBlendFuncSeparate(const Context& c);
    void onBlendEquation(const Context& c);
    void onBlendEquationSeparate(const Context& c);
    void setBlendFactors(const trace::Call& call, size_t count);
    void setBlendEquations(const trace::Call& call, size_t count);
    void onBlendColor(const Context& c);
    void onColorMask(const Context& c);
    void onAlphaFunc(const Context& c);
    void onVertex(const Context& c);
    void onNormal(const Context& c);
    void onColor(const Context& c);
    void onTexCoord(const Context& c);
    void onMultiTexCoord(const Context& c);   // glMultiTexCoord{1,2,3,4}{s,i,f,d}[v](ARB) (GL 1.3)
    // Pixel rectangles (pixel_rectangles.cpp): the raster position and glBitmap.
    void onRasterPos(const Context& c);   // glRasterPos{2,3,4}{s,i,f,d}[v]
    void onWindowPos(const Context& c);   // glWindowPos{2,3}{s,i,f,d}[v](ARB, MESA) (GL 1.4)
    void onBitmap(const Context& c);      // glBitmap
    void onDrawPixels(const Context& c);  // glDrawPixels
    void onPixelZoom(const Context& c);   // glPixelZoom
    // The quad of a pixel rectangle at window (x, y), w x h texels of `texture` zoomed by `zoom`, drawn through
    // glBegin/glEnd's path in `colour` under GL_MODULATE; `mask`: glBitmap's alpha test GREATER 0.
    // tieBias: added to the texture coordinates (glDrawPixels' zoom ties).
    void windowQuad(const trace::Call& call, glm::vec2 at, glm::vec2 size, std::shared_ptr<const Texture> texture,
                    const glm::vec4& colour, bool mask, glm::vec2 tieBias = glm::vec2(0.0f));
    // The frame's pixel rectangles' bytes, refused past ImportLimits::maxTexelBytes before they are made.
    void chargePixels(const trace::Call& call, uint64_t bytes);
    void checkRasterPosition(const trace::Call& call) const;  // finite and within 2^24 pixels, or refused
    void onActiveTexture(const Context& c);   // glActiveTexture(ARB)
    // Unit `unit`'s current texture coordinate (GL 1.3; unit 0: glTexCoord's); q must be 1.
    void setUnitTexCoord(const trace::Call& call, size_t unit, const glm::vec4& t);
    // The glTexGen state of the active texture unit.
    TexGenGroup& texGenGroup();
    void onFogCoord(const Context& c);
    void onPushAttrib(const Context& c);
    void onPopAttrib(const Context& c);
    void onPushClientAttrib(const Context& c);
    void onPopClientAttrib(const Context& c);
    void onUseProgram(const Context& c);
    void onBindBuffer(const Context& c);
    void onBufferData(const Context& c);     // glBufferData(ARB)
    void onBufferSubData(const Context& c);  // glBufferSubData(ARB)
    void onDeleteBuffers(const Context& c);  // glDeleteBuffers(ARB)
    void onMapBuffer(const Context& c);      // glMapBuffer(ARB), glMapBufferRange
    void onUnmapBuffer(const Context& c);    // glUnmapBuffer(ARB)
    void onMemcpy(const Context& c);         // apitrace's fake memcpy into a mapped buffer
    // The buffer bound to the call's target (argument 0): GL_ARRAY_BUFFER or GL_ELEMENT_ARRAY_BUFFER, not 0.
    std::shared_ptr<std::vector<uint8_t>>& boundBuffer(const trace::Call& call);
    // Before an array draw: each enabled array sourced from a buffer reads its bytes as they are now.
    void bindArrayBuffers(const trace::Call& call);
    void onEnableClientState(const Context& c);
    void onDisableClientState(const Context& c);
    void setClientState(const trace::Call& call, bool on);
    void onClientActiveTexture(const Context& c);
    void onVertexPointer(const Context& c);
    void onNormalPointer(const Context& c);
    void onColorPointer(const Context& c);
    void onTexCoordPointer(const Context& c);
    void onFogCoordPointer(const Context& c);
    void onArrayElement(const Context& c);
    void onDrawArrays(const Context& c);
    void onDrawElements(const Context& c);       // glDrawElements(mode, count, type, indices)
    void onDrawRangeElements(const Context& c);  // glDrawRangeElements(mode, start, end, count, type, indices)
    void drawElements(const trace::Call& call, size_t countArg);

    std::vector<mesa::Matrix>& stack();  // the stack glMatrixMode selects
    mesa::Matrix& top() { return stack().back(); }
    void setSwitch(const trace::Call& call, uint64_t cap, bool on);
    // indexed: a glDrawElements / glDrawRangeElements (Mesa splits its quads as in display lists).
    // A primitive starts (glBegin, an array draw, glRect): no vertex yet, the material as it is now.
    void beginPrimitive(const trace::Call& call, PrimitiveMode mode);
    void end(const trace::Call& call, bool indexed = false);
    void colorMaterialTrack();
    // The draw's state as the renderers take it: GlState (lights, light model, switches) and the material.
    GlState drawState() const;
    GlMaterial drawMaterial() const;
    // glMaterial between the vertices of draw `d` as GL_COLOR_MATERIAL of the one channel that varies (its
    // vertex colours replaced by their materials); false where more varies (gl_machine_state.cpp end()).
    bool perVertexMaterial(ImportedDraw& d) const;
    std::pair<PolygonMode, PolygonMode> drawnPolygonMode(const trace::Call& call, PrimitiveMode mode) const;
    PolygonMode shownPolygonMode() const;
    std::vector<bool> verticesClipped() const;
    void clampVertexColours(const trace::Call& call, ImportedDraw& d) const;
    // Client arrays and array draws (client_arrays.cpp).
    // typeOk: the array's types (GL 2.1 table 2.4); minSize: its fewest components.
    void arrayPointer(const trace::Call& call, ClientArray& array, int size, uint64_t type, int64_t stride,
                      size_t pointerArg, bool typeOk, int minSize);
    void arrayVertex(const trace::Call& call, uint64_t element, bool asCalls);
    void arrayDraw(const trace::Call& call, uint64_t mode, const std::vector<uint64_t>& elements, bool indexed);
    // A vertex of the glBegin in progress at object position p, with the current attributes.
    void emitVertex(const trace::Call& call, const glm::vec3& p);

    std::string trace_;
    bool skipUnsupported_ = false;
    ImportLimits limits_;
    // What the budgets count: this frame (from 0, as apitrace numbers them) and the import so far.
    uint64_t frameNo_ = 0, frameCalls_ = 0, frameListCalls_ = 0, frameVertices_ = 0;
    uint64_t listExpansion_ = 0, listedCalls_ = 0;
    ImportUsage usage_;
    std::vector<SkippedCall> skipped_;
    uint64_t skippedCount_ = 0;
    std::vector<Warning> warnings_;
    void warn(const trace::Call& call, const std::string& what);
    bool hasContext_ = false;
    // The configuration the last chooser call asked for, and the one the context was created with. Without a
    // depth buffer the depth test passes every fragment and writes nothing (GL 2.1 section 4.1.6); without a
    // stencil buffer the stencil test passes and nothing is written (4.1.5); glClear of either changes nothing.
    FramebufferConfig chosen_, framebuffer_;
    // The server state, in glPushAttrib's groups (gl/gl_groups.h), and the texture objects (GL_TEXTURE_BIT).
    GlGroups state_;
    GlTextures textures_;
    // Matrix stacks (Mesa: MAX_MODELVIEW_STACK_DEPTH 32, MAX_PROJECTION_STACK_DEPTH 32, texture 10).
    std::vector<mesa::Matrix> modelview_, projection_;
    // One GL_TEXTURE stack per texture unit (GL 1.3; glMatrixMode(GL_TEXTURE) names the active unit's).
    std::array<std::vector<mesa::Matrix>, kMaxTextureUnits> texture_;
    // Per modelview stack entry: the calls since glLoadIdentity when only glTranslate/glRotate/glScale followed
    // it (Mesa then inverts by the flags they set), else none (a glLoadMatrix, glMultMatrix, glFrustum, glOrtho,
    // or more than mesa::kMaxMatrixCalls calls).
    std::vector<std::optional<mesa::ModelviewCalls>> modelviewCalls_;
    void recordMatrixCall(std::optional<mesa::MatrixCall> call);  // none: the chain ends
    bool collecting_ = true;
    bool carrying_ = false;       // carryFrames
    bool signalEarlier_ = false;  // signalEarlierFrames
    bool frameDrawn_ = false;     // the current frame has drawn (startFrame_ is decided)
    // The last frame so far whose pixels start from nothing earlier: its first draw came after its whole colour
    // clear, or it is frame 1, which starts black (glretrace's window after the first swap).
    std::optional<uint64_t> startFrame_;
    // Which buffers this frame has cleared (a draw needs the colour buffer cleared, and the
    // depth buffer too when it reads it: GlMachine::end).
    bool colorCleared_ = false, depthCleared_ = false, stencilCleared_ = false;
    bool stencilDrawn_ = false;  // a recorded draw of this frame has the stencil test on (its writes count)
    // The clears since the last recorded draw that the next one must run first (ImportedDraw::clear).
    std::optional<ClearState> pendingClear_;
    // Copies from the colour buffer since the last draw of the imported frame (the next draw runs them first).
    std::vector<std::shared_ptr<FramebufferCopy>> pendingCopies_;
    bool frameCopies_ = false;  // the imported frame has copied from its colour buffer
    // Immediate smooth GL_QUADS glBegin/glEnd pairs since the last call that ends Mesa's merge of them
    // (MergedQuads, above the class).
    std::optional<MergedQuads> mergedQuads_;
    void mergeQuads(size_t draw, const std::vector<bool>& outside);
    uint64_t pendingClearCall_ = 0;  // the call of the latest clear in pendingClear_
    bool scissorBoxSet_ = false;  // glScissor called: the box is the program's, not the window's (unknown)
    // The drawable glretrace replays into, whose pixels the snapshots are: it grows to hold every viewport
    // so far (apitrace's glretrace_ws.cpp updateDrawable, called by its glViewport with x + width, y + height;
    // the first is the fake glViewport apitrace writes after MakeCurrent with the window's size). A viewport
    // reaching past the program's window draws there in the replay; lampa draws the replay. Unset before any
    // glViewport with an area.
    std::optional<glm::ivec2> drawable_;
    // glRenderMode (GL 2.1 section 5.2): in GL_SELECT or GL_FEEDBACK no fragment reaches the framebuffer and
    // glClear clears nothing (Mesa's _mesa_Clear); draws keep their state effects.
    bool rendering_ = true;
    // glBegin in progress.
    std::optional<PrimitiveMode> begun_;
    uint64_t beginCall_ = 0;
    bool texCoordR_ = false;  // a vertex of the primitive being assembled has glTexCoord's r other than 0
    // ... and for units 1 .. 7, glMultiTexCoord's r, per unit (bit u - 1)
    uint32_t unitTexCoordR_ = 0;
    std::vector<ImportVertex> vertices_;
    using MaterialFaces = std::array<GlMaterialFace, 2>;
    std::vector<MaterialFaces> beginMaterials_;  // [0]: at glBegin; one more per glMaterial inside it
    std::vector<uint32_t> vertexMaterial_;       // per vertex: its index in beginMaterials_
    // Display lists: their calls, compiled; the one being defined.
    std::map<uint64_t, std::vector<trace::Call>> lists_;
    // The client arrays each array draw compiled into a list read (by call number): GL 2.1 section 5.4
    // dereferences vertex array pointers when the list is compiled, so a later run of the list draws these
    // elements whatever the arrays are then. The bytes are the trace's own blobs, shared, not copied.
    std::map<uint64_t, std::shared_ptr<const ClientArrays>> compiledArrays_;
    std::optional<uint64_t> defining_;
    bool compileAndExecute_ = false;
    std::vector<uint64_t> executingLists_;
    // Which attributes Mesa's immediate vertices and the running list's vertices store per vertex (vbo_format.h).
    VboFormat vbo_;
    bool inList() const { return !executingLists_.empty(); }
    // run(): how the call acts on vbo_ around its handler.
    void runTrackingFormat(const trace::Call& call, const CallEntry& entry, uint64_t callNo, int listDepth);
    // Client arrays and the attribute stacks (Mesa MAX_ATTRIB_STACK_DEPTH, MAX_CLIENT_ATTRIB_STACK_DEPTH: 16).
    ClientArrays arrays_;
    // GL 1.5 buffer objects by name: their bytes (glBufferData, glBufferSubData), all of them at most
    // kMaxBufferBytes (bounded memory: a declared size is refused before it is allocated).
    std::map<uint64_t, std::shared_ptr<std::vector<uint8_t>>> buffers_;
    uint64_t bufferBytes_ = 0;
    static constexpr uint64_t kMaxBufferBytes = uint64_t(256) << 20;
    // The buffers mapped now (glMapBuffer, glMapBufferRange), by name: the program's pointer to the mapped range,
    // the range's offset in the buffer and its length, and whether it may be written.
    struct BufferMapping {
        uint64_t pointer = 0, offset = 0, length = 0;
        bool write = false;
    };
    std::map<uint64_t, BufferMapping> mappings_;
    std::optional<uint64_t> skippedBegin_;  // a glBegin skipped under --skip-unsupported: its glEnd is skipped too
    std::vector<ServerAttribs> attribStack_;
    std::vector<ClientAttribs> clientAttribStack_;
    // The frame.
    ImportedFrame frame_;
    std::optional<GlState> frameState_;  // the state of the frame's first draw (set: the frame has one)
};

}  // namespace lampa::gl_import
