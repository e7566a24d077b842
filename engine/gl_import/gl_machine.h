// A GL 1.x state machine over apitrace calls: it executes the fixed-function calls lampa reproduces (matrix
// stacks with Mesa's float operations, lights stored as Mesa stores them, materials, switches, display lists,
// glBegin/glEnd) and collects each frame's draws in eye space. Queries change nothing. A call that changes
// pixels and is not reproduced, or malformed input (unbalanced glBegin/glEnd, stack under/overflow, an
// undefined or recursive display list), throws InputError naming the call. No global state.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "io/error.h"
#include "gl/gl_state.h"
#include "gl/mesa_math.h"
#include "gl_import/client_arrays.h"
#include "gl_import/import_limits.h"
#include "gl_import/primitive_assembly.h"
#include "gl_import/textures.h"
#include "trace/trace_value.h"

namespace lampa::gl_import {

struct ImportVertex {
    glm::vec3 position{0};  // object space, as glVertex gave it (w = 1)
    glm::vec3 normal{0, 0, 1};
    glm::vec4 color{1, 1, 1, 1};
    glm::vec2 texCoord{0, 0};  // glTexCoord's s, t (r ignored by 2D textures, q = 1)
};

// One glBegin/glEnd, as a triangle list whose last vertex per triangle is GL's provoking vertex.
struct ImportedDraw {
    uint64_t call = 0;  // the glEnd
    PrimitiveMode mode = PrimitiveMode::Triangles;
    std::vector<ImportVertex> vertices;
    std::vector<uint32_t> indices;
    mesa::Matrix modelview{};  // the modelview at the draw, as Mesa computed it
    GlMaterial material;
    ShadeModel shadeModel = ShadeModel::Smooth;
    bool colorsMatter = false;  // lighting off or colour material on: COLOR_0 shows
    GlState gl;                 // the draw's lights (eye space), light model and switches; shadeModel unused
    mesa::Matrix projection{};  // the projection at the draw
    std::shared_ptr<const Texture> texture;  // what the draw samples (GL_MODULATE); null: untextured
};

// What a frame drew, and the state it drew it with.
struct ImportedFrame {
    GlState gl;  // the first draw's state: lights in eye space (as glLight stored them), switches
    mesa::Matrix projection{};  // the first draw's projection
    glm::ivec2 viewport{0, 0};
    glm::vec4 clearColor{0, 0, 0, 0};
    std::vector<ImportedDraw> draws;
};

// A refusal of something lampa does not reproduce yet (its reason ends in "not supported" or "not supported
// yet"), as opposed to malformed input: the kind `import-trace --skip-unsupported` may skip.
struct UnsupportedCall : InputError {
    using InputError::InputError;
};

// A call skipped under --skip-unsupported: its number and the refusal it would have been.
struct SkippedCall {
    uint64_t call = 0;
    std::string message;  // "call 1842 glFogfv: not supported"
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
    ImportedFrame takeFrame();
    bool hasContext() const { return hasContext_; }
    // Off for the frames before the one imported: a frame's pixels are its own clear and draws (a draw needs
    // the frame's own colour-and-depth clear first), so an earlier frame's clears and draws cannot change the
    // imported frame and what lampa would refuse in them does not apply; the state they set still does.
    void collect(bool on) { collecting_ = on; }
    // The skipped calls (the first kMaxSkippedListed of them) and how many there were.
    const std::vector<SkippedCall>& skipped() const { return skipped_; }
    uint64_t skippedCount() const { return skippedCount_; }
    static constexpr size_t kMaxSkippedListed = 10000;  // bounded memory
    // The most of each budget used so far.
    ImportUsage usage() const;

private:
    using Args = std::vector<trace::Value>;
    [[noreturn]] void fail(const trace::Call& call, const std::string& what) const;
    void run(const trace::Call& call, uint64_t callNo, int listDepth);
    bool compiledIntoList(const std::string& name) const;
    void callList(const trace::Call& call, uint64_t list, int listDepth);
    void callLists(const trace::Call& call, int listDepth);
    // The budgets (import_limits.h), counted as the calls run and refused at the call that goes over them.
    void countFrameCalls(const trace::Call& call, uint64_t calls);  // calls run in this frame
    void countListCall(const trace::Call& call, uint64_t runs);     // a display list run: its calls
    void countDraw(const trace::Call& call);                        // a draw of the imported frame
    void countVertices(const trace::Call& call, uint64_t vertices); // its vertices
    [[noreturn]] void overBudget(const trace::Call& call, const std::string& what, uint64_t ImportLimits::*field) const;

    mesa::Matrix& top();
    void matrixCall(const trace::Call& call, const std::string& name);
    void enable(const trace::Call& call, uint64_t cap, bool on);
    void light(const trace::Call& call, const std::string& name);
    void lightModel(const trace::Call& call, const std::string& name);
    void material(const trace::Call& call, const std::string& name);
    void vertexAttribute(const trace::Call& call, const std::string& name);
    void texCoord(const trace::Call& call, const std::string& name);
    // indexed: a glDrawElements / glDrawRangeElements (Mesa splits its quads as in display lists).
    void end(const trace::Call& call, bool indexed = false);
    void colorMaterialTrack();
    // Runs one call, skipping it when it is refused as unsupported and skipping is on.
    void runOrSkip(const trace::Call& call, uint64_t callNo, int listDepth, const std::function<void()>& body);
    void skip(const trace::Call& call, uint64_t callNo, int listDepth, std::string what);
    // Client arrays and array draws (client_arrays.cpp); each returns false for a call that is not its own.
    bool clientArrayCall(const trace::Call& call, const std::string& name);
    void arrayPointer(const trace::Call& call, ClientArray& array, int size, uint64_t type, int64_t stride, size_t pointerArg);
    void arrayVertex(const trace::Call& call, uint64_t element);
    void arrayDraw(const trace::Call& call, uint64_t mode, const std::vector<uint64_t>& elements, bool indexed);
    // glPushAttrib/glPopAttrib, glPushClientAttrib/glPopClientAttrib (attrib_stack.cpp).
    bool attribCall(const trace::Call& call, const std::string& name);

    std::string trace_;
    bool skipUnsupported_ = false;
    ImportLimits limits_;
    // What the budgets count: this frame (from 0, as apitrace numbers them) and the import so far.
    uint64_t frameNo_ = 0, frameCalls_ = 0, frameListCalls_ = 0, frameVertices_ = 0;
    uint64_t listExpansion_ = 0, listedCalls_ = 0;
    ImportUsage usage_;
    std::vector<SkippedCall> skipped_;
    uint64_t skippedCount_ = 0;
    bool hasContext_ = false;
    // Matrix stacks (Mesa: MAX_MODELVIEW_STACK_DEPTH 32, MAX_PROJECTION_STACK_DEPTH 32, texture 10).
    std::vector<mesa::Matrix> modelview_, projection_, texture_;
    uint64_t matrixMode_ = 0x1700;  // GL_MODELVIEW
    GlState gl_;
    GlTextures textures_;
    GlMaterial material_;
    bool colorMaterialOn_ = false;
    Face colorMaterialFace_ = Face::FrontAndBack;
    ColorMaterialMode colorMaterialMode_ = ColorMaterialMode::AmbientAndDiffuse;
    bool depthTest_ = false;
    uint64_t depthFunc_ = 0x0201;  // GL_LESS
    bool depthMask_ = true;
    bool cullEnabled_ = false;
    CullMode cullMode_ = CullMode::Back;  // glCullFace's default
    bool scissorTest_ = false;
    glm::ivec4 viewport_{0, 0, 0, 0};
    glm::vec4 clearColor_{0, 0, 0, 0};
    uint64_t polygonMode_[2] = {0x1B02, 0x1B02};  // glPolygonMode front, back (GL_FILL)
    bool collecting_ = true;
    bool cleared_ = false;  // colour and depth cleared in this frame before its first draw
    ImportVertex current_;
    // glBegin in progress.
    std::optional<PrimitiveMode> begun_;
    uint64_t beginCall_ = 0;
    std::vector<ImportVertex> vertices_;
    std::vector<GlMaterial> beginMaterials_;  // [0]: at glBegin; one more per glMaterial inside it
    std::vector<uint32_t> vertexMaterial_;     // per vertex: its index in beginMaterials_
    uint64_t listBase_ = 0;                    // glListBase
    // Display lists: their calls, compiled; the one being defined.
    std::map<uint64_t, std::vector<trace::Call>> lists_;
    std::optional<uint64_t> defining_;
    bool compileAndExecute_ = false;
    std::vector<uint64_t> executingLists_;
    // Client arrays and the attribute stacks (Mesa MAX_ATTRIB_STACK_DEPTH, MAX_CLIENT_ATTRIB_STACK_DEPTH: 16).
    ClientArrays arrays_;
    std::optional<uint64_t> skippedBegin_;  // a glBegin skipped under --skip-unsupported: its glEnd is skipped too
    std::vector<ServerAttribs> attribStack_;
    std::vector<ClientAttribs> clientAttribStack_;
    // The frame.
    ImportedFrame frame_;
    std::optional<GlState> frameState_;  // the state of the frame's first draw (set: the frame has one)
};

}  // namespace lampa::gl_import
