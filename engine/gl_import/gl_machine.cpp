// GL 1.x calls as Mesa 22.3 executes them, for the state lampa reproduces. Enum values: GL 2.1's gl.h.
#include "gl_import/call_args.h"
#include "gl_import/gl_machine.h"

#include <GL/gl.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "io/error.h"
#include "gl/mesa_matrix_ops.h"

namespace lampa::gl_import {
namespace {

constexpr int kMaxListNesting = 64;  // GL_MAX_LIST_NESTING (Mesa MAX_LIST_NESTING)

// A list name given as a number (glCallLists' GL_FLOAT lists, an array of any values): GL converts it to an
// integer. NaN, the infinities and values past int64 name no list; converting them would be undefined
// behaviour, so they are refused (nullopt).
std::optional<uint64_t> listNameOf(double v) {
    if (!(v > -9.2e18 && v < 9.2e18)) return std::nullopt;
    return uint64_t(int64_t(v));
}

// Window-system calls (glX*, egl*) and queries (glGet*, glIs*): not in the call table, by prefix. GL executes
// them at once even while a list is being defined (GL 2.1 section 5.4).
bool isWindowSystem(const std::string& n) { return n.starts_with("glX") || n.starts_with("egl"); }
bool isQuery(const std::string& n) { return n.starts_with("glGet") || n.starts_with("glIs"); }

// GL 1.5+ buffer objects and GL 2.0 shaders (and their ARB forms): a program built on them is not a GL 1.x
// fixed-function program; the name of the feature, or nullptr.
const char* gl2Feature(const std::string& n) {
    if (n.starts_with("glCreateShader") || n.starts_with("glShaderSource") || n.starts_with("glCompileShader") ||
        n.starts_with("glCreateProgram") || n.starts_with("glLinkProgram") || n.starts_with("glAttachShader") ||
        n.starts_with("glAttachObject") || n.starts_with("glVertexAttribPointer") ||
        n.starts_with("glEnableVertexAttribArray") || n == "glProgramStringARB" || n == "glBindProgramARB")
        return "shaders (GL 2.0)";
    if (n.starts_with("glBindVertexArray")) return "vertex array objects (GL 3.0)";
    return nullptr;
}

}  // namespace

GlMachine::GlMachine(std::string traceName, bool skipUnsupported, const ImportLimits& limits)
    : trace_(std::move(traceName)),
      skipUnsupported_(skipUnsupported),
      limits_(limits),
      textures_(trace_, limits.maxTexelBytes, gl_import::overBudget(&ImportLimits::maxTexelBytes, limits)),
      modelview_{mesa::identityMatrix()},
      projection_{mesa::identityMatrix()},
      texture_{},
      modelviewCalls_{mesa::ModelviewCalls{}} {
    for (std::vector<mesa::Matrix>& t : texture_) t.assign(1, mesa::identityMatrix());
}

ImportUsage GlMachine::usage() const {
    ImportUsage u = usage_;
    u.texelBytes = textures_.peakBytes();
    return u;
}

void GlMachine::overBudget(const trace::Call& call, const std::string& what, uint64_t ImportLimits::*field) const {
    // Never "not supported": a budget hit is not skipped by --skip-unsupported (fail()).
    fail(call, what + ", " + gl_import::overBudget(field, limits_));
}

void GlMachine::countFrameCalls(const trace::Call& call, uint64_t calls) {
    frameCalls_ += calls;
    usage_.frameCalls = std::max(usage_.frameCalls, frameCalls_);
    if (frameCalls_ > limits_.maxFrameCalls)
        overBudget(call, "frame " + std::to_string(frameNo_) + " runs " + std::to_string(frameCalls_) +
                             " calls (display lists expanded)", &ImportLimits::maxFrameCalls);
}

void GlMachine::countListCall(const trace::Call& call, uint64_t runs) {
    // Checked before the list runs: a list whose calls would go over a budget is refused at its glCallList,
    // however deeply the lists nest.
    ++frameListCalls_;
    usage_.frameListCalls = std::max(usage_.frameListCalls, frameListCalls_);
    if (frameListCalls_ > limits_.maxFrameListCalls)
        overBudget(call, "frame " + std::to_string(frameNo_) + " expands " + std::to_string(frameListCalls_) +
                             " list calls", &ImportLimits::maxFrameListCalls);
    listExpansion_ += runs;
    usage_.listExpansion = listExpansion_;
    if (listExpansion_ > limits_.maxListExpansion)
        overBudget(call, "display lists run " + std::to_string(listExpansion_) + " calls in frames 0.." +
                             std::to_string(frameNo_), &ImportLimits::maxListExpansion);
    countFrameCalls(call, runs);
}

void GlMachine::countDraw(const trace::Call& call) {
    const uint64_t draws = frame_.draws.size() + 1;
    if (draws > limits_.maxFrameDraws)
        overBudget(call, "frame " + std::to_string(frameNo_) + " has " + std::to_string(draws) + " draws",
                   &ImportLimits::maxFrameDraws);
    usage_.frameDraws = std::max(usage_.frameDraws, draws);
}

void GlMachine::countVertices(const trace::Call& call, uint64_t vertices) {
    if (frameVertices_ + vertices > limits_.maxFrameVertices)
        overBudget(call, "frame " + std::to_string(frameNo_) + " has " + std::to_string(frameVertices_ + vertices) +
                             " vertices", &ImportLimits::maxFrameVertices);
    frameVertices_ += vertices;
    usage_.frameVertices = std::max(usage_.frameVertices, frameVertices_);
}

void GlMachine::fail(const trace::Call& call, const std::string& what) const {
    refuse(trace_ + ": call " + std::to_string(call.no) + " " + call.name() + ": " + what, what);
}

void GlMachine::runOrSkip(const trace::Call& call, uint64_t callNo, int listDepth, const std::function<void()>& body) {
    if (skippedBegin_ && call.name() == "glEnd") {  // the end of a glBegin that was skipped
        const uint64_t begin = *skippedBegin_;
        skippedBegin_.reset();
        skip(call, callNo, listDepth, "call " + std::to_string(call.no) + " glEnd: the end of skipped glBegin call " +
                                          std::to_string(begin));
        return;
    }
    try {
        body();
    } catch (const UnsupportedCall& e) {
        if (!skipUnsupported_) throw;
        if (call.name() == "glBegin") skippedBegin_ = call.no;
        skip(call, callNo, listDepth, withoutTraceName(e.what()));
    }
}

std::string GlMachine::withoutTraceName(std::string message) const {
    if (message.rfind(trace_ + ": ", 0) == 0) message.erase(0, trace_.size() + 2);
    return message;
}

void GlMachine::skip(const trace::Call& call, uint64_t callNo, int listDepth, std::string what) {
    if (listDepth > 0) what += " (in a display list called by call " + std::to_string(callNo) + ")";
    ++skippedCount_;
    if (skipped_.size() < kMaxSkippedListed) skipped_.push_back({call.no, std::move(what), callNo});
}

void GlMachine::execute(const trace::Call& call) {
    const std::string& name = call.name();
    countFrameCalls(call, 1);
    try {
        const CallEntry* entry = findCall(name);
        const bool immediate = entry ? (entry->flags & CallEntry::kImmediate) != 0 : isWindowSystem(name) || isQuery(name);
        if (defining_ && !immediate) {
            // Compiled first, then (GL_COMPILE_AND_EXECUTE) run: a call skipped when it runs is still in the list
            // (its glEnd too, whose glBegin was skipped), so the list's later runs see every call.
            try {
                if (listedCalls_ + 1 > limits_.maxListedCalls)
                    overBudget(call, "display lists hold " + std::to_string(listedCalls_ + 1) + " calls",
                               &ImportLimits::maxListedCalls);
                if (name == "glTexImage2D" || name == "glTexImage1D") textures_.compile(call);  // unpacked now (GL 2.1 section 5.4)
                if (name == "glBitmap" || name == "glDrawPixels") compiledBitmaps_[call.no] = textures_.unpackState();  // likewise
                // An array draw compiled into a list copies the arrays' contents now (section 5.4); from buffer objects
                // the importer reads them at the draw, which could be later contents: refused.
                if (entry && (entry->flags & CallEntry::kArrayDraw) &&
                    (arrays_.elementArrayBuffer != 0 || (arrays_.vertex.enabled && arrays_.vertex.buffer != 0) ||
                     (arrays_.normal.enabled && arrays_.normal.buffer != 0) || (arrays_.color.enabled && arrays_.color.buffer != 0) ||
                     (arrays_.texCoord.enabled && arrays_.texCoord.buffer != 0) ||
                     (arrays_.fogCoord.enabled && arrays_.fogCoord.buffer != 0)))
                    fail(call, "an array draw from buffer objects compiled into a display list: not supported");
            } catch (const UnsupportedCall& e) {
                if (!skipUnsupported_) throw;
                skip(call, call.no, 0, withoutTraceName(e.what()));  // neither compiled nor run
                return;
            }
            if (entry && (entry->flags & CallEntry::kArrayDraw))
                compiledArrays_[call.no] = std::make_shared<const ClientArrays>(arrays_);
            lists_[*defining_].push_back(call);
            usage_.listedCalls = std::max(usage_.listedCalls, ++listedCalls_);
            if (compileAndExecute_) runOrSkip(call, call.no, 0, [&] { run(call, entry, call.no, 0); });
            return;
        }
        runOrSkip(call, call.no, 0, [&] { run(call, entry, call.no, 0); });
    } catch (const std::bad_variant_access&) {
        fail(call, "argument missing or of the wrong type");
    } catch (const std::out_of_range&) {  // call.args.at: fewer arguments than the function takes
        fail(call, "argument missing or of the wrong type");
    }
}

void GlMachine::endFrame() {
    mergedQuads_.reset();
    bitmapBytes_ = 0;
    vbo_ = VboFormat{};  // the swap flushes
    frameDrawn_ = false;
    // Carried frames (carryFrames): the next frame continues this one's pixels, draws, clears and pending clear,
    // and the draw and vertex budgets count the scene they make together.
    if (!(carrying_ && collecting_)) {
        frame_ = ImportedFrame{};
        frameState_.reset();
        colorCleared_ = depthCleared_ = stencilCleared_ = stencilDrawn_ = false;
        pendingClear_.reset();
        pendingCopies_.clear();
        frameCopies_ = false;
        frameVertices_ = 0;
    }
    textures_.endFrame();
    ++frameNo_;
    frameCalls_ = frameListCalls_ = 0;
}

ImportedFrame GlMachine::takeFrame(const trace::Call& at) {
    if (pendingClear_ && pendingClear_->color && (pendingClear_->scissor || pendingClear_->masked()))
        fail(at, "the frame ends with the clear of call " + std::to_string(pendingClearCall_) +
                     " (within a scissor box or under a mask) after its last draw: not supported");
    if (pendingClear_ && pendingClear_->color) {
        // A colour clear after the frame's last draw: what the frame shows is that colour alone.
        frame_.draws.clear();
        frame_.clearColor = *pendingClear_->color;
    }
    if (frame_.draws.empty()) {
        // A frame that drew nothing (every draw skipped by --skip-unsupported, or --call before the first
        // draw) carries the state at its last call, so that its scene still has a camera and a size.
        frame_.gl = drawState();
        frame_.projection = projection_.back();
        frame_.viewport = drawable_.value_or(glm::ivec2(state_.viewport.box.z, state_.viewport.box.w));
    }
    ImportedFrame f = std::move(frame_);
    endFrame();
    return f;
}

void GlMachine::refuseUnknown(const trace::Call& call) const {
    if (const char* feature = gl2Feature(call.name()))  // never skipped: the frame would not mean what it drew
        throw InputError(trace_ + ": call " + std::to_string(call.no) + " " + call.name() + ": " + feature + ": not supported");
    fail(call, "not supported");
}

void GlMachine::run(const trace::Call& call, const CallEntry* entry, uint64_t callNo, int listDepth) {
    const std::string& n = call.name();
    if (isWindowSystem(n)) {
        // Window-system calls: only the framebuffer configuration chosen and context creation matter (a trace
        // without a context replays nothing).
        if (auto f = chosenConfig(call)) chosen_ = std::move(*f);
        if (n.find("CreateContext") != std::string::npos || n.find("CreateNewContext") != std::string::npos) {
            hasContext_ = true;
            framebuffer_ = chosen_;
        }
        return;
    }
    if (!hasContext_)
        fail(call, "no context-creation call before it: glretrace would replay nothing (no current context)");
    const bool query = !entry && isQuery(n);
    if (begun_) {
        // GL 2.1 section 2.6.3: only vertex attributes, glMaterial, glCallList(s), glArrayElement and glEnd
        // inside glBegin; Mesa ignores the calls flagged kIgnoredInsideBegin (and queries) there.
        if (query || (entry && (entry->flags & CallEntry::kIgnoredInsideBegin))) return;
        if (!entry || !(entry->flags & CallEntry::kInsideBegin))
            fail(call, "inside glBegin/glEnd (GL_INVALID_OPERATION); glBegin was call " + std::to_string(beginCall_));
    }
    if (query) return;  // queries change nothing
    if (!entry) refuseUnknown(call);
    runTrackingFormat(call, *entry, callNo, listDepth);
}

namespace {

bool startsWith(const std::string& name, const char* prefix) { return name.rfind(prefix, 0) == 0; }

// `n` is `family` followed by one of `next` (glColor4ubv: "glColor" then a digit), not a longer name that
// shares the prefix (glColorMask, glColorMaterial, glEndList, glVertexPointer).
bool inFamily(const std::string& n, const char* family, const char* next) {
    const size_t k = std::strlen(family);
    return startsWith(n, family) && n.size() > k && std::strchr(next, n[k]) != nullptr;
}

// The calls that leave Mesa's buffered immediate vertices as they are (vbo_format.h): the vertices and current
// attributes themselves (the attribute calls act on the format in their handlers), glRect (a glBegin/glEnd of
// its own), glPushMatrix (it changes no matrix in use).
bool keepsVertexFormat(const std::string& n) {
    if (n == "glBegin" || n == "glEnd" || n == "glArrayElement" || n == "glPushMatrix") return true;
    for (const char* family : {"glVertex", "glColor", "glNormal", "glTexCoord", "glMultiTexCoord"})
        if (inFamily(n, family, "1234")) return true;
    return inFamily(n, "glMaterial", "fi") || inFamily(n, "glRect", "sifd");
}

// The calls that flush them whatever they change: clears, draws and finishes, the matrix operations (Mesa 22.3
// flushes before it multiplies, even by the identity: measured, glTranslatef(0, 0, 0)), and the texture calls
// (GlTextures' state, which the GlGroups comparison does not see) but glBindTexture and GL_TEXTURE_2D's switch,
// which flush only when they change the binding or the switch (runTrackingFormat).
bool alwaysFlushes(const std::string& n) {
    for (const char* name : {"glClear", "glFlush", "glFinish", "glCallList", "glCallLists", "glLoadIdentity",
                             "glFrustum", "glOrtho", "glDrawArrays", "glDrawElements", "glDrawRangeElements",
                             "glDeleteTextures"})
        if (n == name) return true;
    for (const char* prefix : {"glTranslate", "glRotate", "glScale", "glMultMatrix"})
        if (startsWith(n, prefix)) return true;
    return false;
}

bool sameTop(const std::vector<mesa::Matrix>& a, const mesa::Matrix& b) {
    return std::memcmp(a.back().m, b.m, sizeof b.m) == 0;
}

}  // namespace

void GlMachine::runTrackingFormat(const trace::Call& call, const CallEntry& entry, uint64_t callNo, int listDepth) {
    const std::string& n = call.name();
    const auto handle = [&] { (this->*entry.handler)(Context{call, entry, callNo, listDepth}); };
    if (inList()) {
        // A list's run of primitives goes on through glBegin and what lies between glBegin and glEnd only.
        if (!begun_ && n != "glBegin") vbo_.listBoundary();
        return handle();
    }
    // A flush also ends Mesa's merge of consecutive immediate quads (mergedQuads_): both are its buffered vertices
    // drawn. Nothing buffered, nothing to track.
    if (keepsVertexFormat(n) || (vbo_.execIdle() && !mergedQuads_)) return handle();
    const auto flush = [&] {
        vbo_.flush(false);
        mergedQuads_.reset();
    };
    if (alwaysFlushes(n)) {
        flush();
        return handle();
    }
    // Any other call flushes when it changes the state: Mesa's setters return before their FLUSH_VERTICES when
    // given the value they hold (measured: glShadeModel, glEnable of an enabled switch, glPopMatrix restoring
    // the same matrix flush nothing; glBindTexture of the bound texture returns early in bind_texture_object).
    const GlGroups before = state_;
    const size_t unit = textures_.active();
    const mesa::Matrix modelview = modelview_.back(), projection = projection_.back(), texture = texture_[unit].back();
    const GlTextures::Bindings textures = textures_.bindings();
    handle();
    // A unit's switches, bindings, environment or the active unit changed (a glTexEnv flushes anyway, below).
    const bool texturesChanged = !(textures_.bindings() == textures);
    // The other texture calls and switches (GlTextures' state beyond the binding and GL_TEXTURE_2D): flushed.
    const bool otherTextureCall = startsWith(n, "glTex") || startsWith(n, "glPixelStore") || startsWith(n, "glCopyTex") ||
                                  ((n == "glEnable" || n == "glDisable") && !findCapability(argUInt(call, 0)) &&
                                   argUInt(call, 0) != GL_TEXTURE_2D && argUInt(call, 0) != GL_TEXTURE_1D);
    if (!(state_ == before) || !sameTop(modelview_, modelview) || !sameTop(projection_, projection) ||
        !sameTop(texture_[unit], texture) || texturesChanged || otherTextureCall)
        flush();
}

void GlMachine::onRefused(const Context& c) { fail(c.call, "not supported"); }

void GlMachine::onBindTexture(const Context& c) { textures_.bindTexture(c.call); }
void GlMachine::onDeleteTextures(const Context& c) { textures_.deleteTextures(c.call); }
void GlMachine::onTexImage(const Context& c) { textures_.texImage(c.call); }
// glCopyTexImage2D, glCopyTexSubImage2D (GL 2.1 section 3.8.2; textures.cpp copyTexImage): in the imported frame,
// the copy runs before its next draw; it reads what this frame drew (the scene's pixels), so the frame must have
// cleared its colour buffer first (else the pixels are an earlier frame's) and no clear may wait between it and
// an earlier draw. Of an earlier frame, the texels are unknown: GlTextures refuses a draw that samples them.
void GlMachine::onCopyTexImage(const Context& c) {
    const bool imported = collecting_ && rendering_;  // checked before the texture changes (a refusal leaves none)
    if (imported && !colorCleared_)
        fail(c.call, "a copy of pixels this frame has not drawn (no clear of its colour buffer before it): not supported");
    if (imported && pendingClear_)
        fail(c.call, "a copy after the clear of call " + std::to_string(pendingClearCall_) + " with no draw between them: not supported");
    std::shared_ptr<FramebufferCopy> copy = textures_.copyTexImage(c.call, framebuffer_.alpha.value_or(false));
    if (!copy || !imported) return;
    frameCopies_ = true;
    pendingCopies_.push_back(std::move(copy));
}

void GlMachine::onTexSubImage(const Context& c) {
    // GL unpacks a listed glTexSubImage2D when the list is compiled (GL 2.1 section 5.4), which the importer
    // does for glTexImage2D only.
    if (c.listDepth > 0) fail(c.call, "glTexSubImage2D in a display list: not supported yet");
    textures_.texSubImage(c.call);
}
void GlMachine::onGenerateMipmap(const Context& c) { textures_.generateMipmap(c.call); }
void GlMachine::onTexParameter(const Context& c) { textures_.texParameter(c.call); }
void GlMachine::onTexEnv(const Context& c) { textures_.texEnv(c.call); }
void GlMachine::onPixelStore(const Context& c) { textures_.pixelStore(c.call, c.entry.form.type == ArgType::Float); }

void GlMachine::onBegin(const Context& c) {
    const trace::Call& call = c.call;
    if (begun_) fail(call, "glBegin inside glBegin (call " + std::to_string(beginCall_) + ")");
    const auto mode = primitiveMode(argUInt(call, 0));
    if (!mode) fail(call, "not a primitive mode (GL_INVALID_ENUM)");
    beginPrimitive(call, *mode);
}

void GlMachine::beginPrimitive(const trace::Call& call, PrimitiveMode mode) {
    begun_ = mode;
    beginCall_ = call.no;
    texCoordR_ = false;
    unitTexCoordR_ = 0;
    vertices_.clear();
    vertexMaterial_.clear();
    beginMaterials_.assign(1, state_.lighting.material);
}

void GlMachine::onEnd(const Context& c) { end(c.call); }

// glRect{s,i,f,d}[v](x1, y1, x2, y2) (GL 2.1 section 2.10.1): the rectangle (x1, y1) (x2, y1) (x2, y2) (x1, y2)
// at z = 0. Mesa 22.3 draws it as Begin(GL_QUADS), those four Vertex2f, End (vbo _mesa_Rectf; the other forms
// convert to float first), so it is that glBegin here: the current colour and normal, the quad split.
void GlMachine::onRect(const Context& c) {
    std::vector<double> v;
    if (c.entry.form.vector) {  // glRect*v(v1, v2)
        v = argValues(c.call, 0, 2, true);
        const std::vector<double> w = argValues(c.call, 1, 2, true);
        v.insert(v.end(), w.begin(), w.end());
    } else {
        v = argValues(c.call, 0, 4, false);
    }
    if (v.size() != 4) throw std::bad_variant_access();
    const float x1 = float(v[0]), y1 = float(v[1]), x2 = float(v[2]), y2 = float(v[3]);
    beginPrimitive(c.call, PrimitiveMode::Quads);
    for (const glm::vec2 p : {glm::vec2(x1, y1), glm::vec2(x2, y1), glm::vec2(x2, y2), glm::vec2(x1, y2)})
        emitVertex(c.call, glm::vec3(p, 0.0f));
    end(c.call);
}

void GlMachine::onClearColor(const Context& c) {
    // Clamped to [0, 1] for the fixed-point colour buffer (GL 2.1 section 4.2.3).
    for (int i = 0; i < 4; ++i)
        state_.color.clearColor[i] = std::min(std::max(float(argNum(c.call, size_t(i))), 0.0f), 1.0f);
}

void GlMachine::onClearDepth(const Context& c) {
    // Clamped to [0, 1] (GL 2.1 section 4.2.3); a NaN has no place in [0, 1] (GL leaves it undefined).
    const double d = argNum(c.call, 0);
    if (std::isnan(d)) fail(c.call, "a clear depth that is not a number: not supported");
    state_.depth.clear = std::min(std::max(d, 0.0), 1.0);
}

void GlMachine::onClear(const Context& c) {
    const trace::Call& call = c.call;
    const uint64_t mask = argUInt(call, 0);
    if (!collecting_ || !rendering_) {  // an earlier frame's pixels (collect()); selection or feedback
        // Of an earlier frame only whether it clears its whole colour buffer before its first draw (startFrame_).
        if (rendering_ && (mask & GL_COLOR_BUFFER_BIT) && state_.color.colorMask == kAllChannels) {
            const glm::ivec4 b = state_.scissor.box;
            const glm::ivec2 v = drawable_.value_or(glm::ivec2(state_.viewport.box.z, state_.viewport.box.w));
            const bool whole = !(state_.scissor.test && scissorBoxSet_) ||
                               (b.x <= 0 && b.y <= 0 && int64_t(b.x) + b.z >= v.x && int64_t(b.y) + b.w >= v.y);
            if (whole) colorCleared_ = true;
        }
        return;
    }
    // GL 2.1 section 4.2.3: glClear clears the buffers its mask names, honouring the masks and the scissor
    // box: under glDepthMask(GL_FALSE) the depth buffer is not cleared, as if the bit were not given
    // (xscreensaver hypnowheel, polytopes); a colour mask of no channel, or a stencil mask of no bit, the same.
    const bool color = (mask & GL_COLOR_BUFFER_BIT) && state_.color.colorMask != ColorMask{};
    // A buffer the framebuffer does not have is not cleared (GlMachine::framebuffer_).
    const bool depth = (mask & GL_DEPTH_BUFFER_BIT) && state_.depth.mask && framebuffer_.depth;
    // The stencil buffer (8 bits) under glStencilMask: the bits the mask names are written.
    const uint32_t stencilMask = state_.stencil.writeMask & 0xFFu;
    const bool stencil = (mask & GL_STENCIL_BUFFER_BIT) && stencilMask != 0 && framebuffer_.stencil;
    if (!color && !depth && !stencil) return;
    const float depthValue = float(state_.depth.clear);  // Mesa stores the clear depth as a float
    ClearState next;
    if (color) {
        next.color = state_.color.clearColor;
        next.colorMask = state_.color.colorMask;
    }
    if (depth) next.depth = depthValue;
    const int32_t stencilValue = state_.stencil.clear & 0xFF;  // GL masks it to the buffer's bits
    if (stencil) {
        next.stencil = stencilValue;
        next.stencilMask = stencilMask;
    }
    // GL_SCISSOR_TEST limits the clear to the box, unless the box holds the whole window (the scene's
    // framebuffer) or was never set (GL's initial box is the window's).
    if (state_.scissor.test && scissorBoxSet_) {
        const glm::ivec4 b = state_.scissor.box;
        const glm::ivec2 v = drawable_.value_or(glm::ivec2(state_.viewport.box.z, state_.viewport.box.w));
        if (b.x > 0 || b.y > 0 || int64_t(b.x) + b.z < v.x || int64_t(b.y) + b.w < v.y) next.scissor = b;
    }
    if (next.scissor || next.masked()) {
        // Outside the box, or in the channels and bits masked, the buffer keeps what it held: this frame's clear
        // and draws, or the last frame's.
        const bool colorKept = color && (next.scissor || next.colorMask != kAllChannels);
        const bool stencilKept = stencil && (next.scissor || next.stencilMask != 0xFFu);
        if ((colorKept && !colorCleared_) || (depth && next.scissor && !depthCleared_) || (stencilKept && !stencilCleared_))
            fail(call, std::string(next.scissor ? "a clear within the scissor box" : "a clear under glColorMask or glStencilMask") +
                       " of a buffer this frame has not cleared whole: not supported");
        if (depth && !next.scissor) depthCleared_ = true;
        pendClear(call, next);
        return;
    }
    // A clear of colour and depth (or of colour alone, without a depth buffer) leaves nothing of the draws
    // before it unless they wrote stencil values it keeps.
    const bool wipes = color && (depth || !framebuffer_.depth) && (stencil || !stencilDrawn_);
    if (!pendingCopies_.empty() && frame_.draws.empty())  // the copy would read the scene's start, which this changes
        fail(call, "a clear after the framebuffer copy of call " + std::to_string(pendingCopies_.back()->call) +
                       " before the frame's first draw: not supported");
    if (frameCopies_ && !frame_.draws.empty()) {
        // The draws before it made the pixels a copy took: they stay, and the clear is one between draws.
        if (depth) depthCleared_ = true;
        if (color) colorCleared_ = true;
        pendClear(call, next);
        return;
    }
    if (frame_.draws.empty() || wipes) {
        // Before the frame's first draw, or a clear of both buffers that leaves nothing of the draws before
        // it (they are dropped): the scene starts from this clear. lampa's scene starts from the clear colour
        // and a depth buffer of 1s; a frame that clears only its colour buffer is that scene as long as no
        // draw reads depth (end() refuses one that does); a depth other than 1 is a clear before the first draw.
        if (wipes && !frame_.draws.empty()) {
            frame_.draws.clear();
            frameState_.reset();
            pendingClear_.reset();
            stencilDrawn_ = false;
        }
        if (pendingClear_) {  // a pending clear (within a box) of the buffers this one clears whole is gone
            if (color) pendingClear_->color.reset();
            if (depth) pendingClear_->depth.reset();
            if (stencil) pendingClear_->stencil.reset();
            if (!pendingClear_->color && !pendingClear_->depth && !pendingClear_->stencil) pendingClear_.reset();
        }
        if (color) {
            colorCleared_ = true;
            frame_.clearColor = state_.color.clearColor;
        }
        if (depth) {
            depthCleared_ = true;
            if (depthValue != 1) pendClear(call, ClearState{.depth = depthValue});
        }
        if (stencil) {  // the scene starts from a stencil buffer of 0s
            stencilCleared_ = true;
            if (stencilValue != 0) pendClear(call, ClearState{.stencil = stencilValue});
        }
        return;
    }
    // Between draws: the next draw runs this clear first.
    if (depth) depthCleared_ = true;
    if (stencil) stencilCleared_ = true;
    pendClear(call, next);
}

// A clear the next recorded draw runs first (ImportedDraw::clear). A later clear with the same box replaces
// the buffers it names; one of the whole framebuffer replaces an earlier one it covers; anything else (two
// boxes with no draw between) is refused.
void GlMachine::pendClear(const trace::Call& call, const ClearState& next) {
    pendingClearCall_ = call.no;
    if (!pendingClear_) {
        pendingClear_ = next;
        return;
    }
    ClearState& p = *pendingClear_;
    // The same box, and the same masks for a buffer both name (or the later one's masks writing everything).
    const bool colorMerges = !p.color || !next.color || next.colorMask == kAllChannels || next.colorMask == p.colorMask;
    const bool stencilMerges = !p.stencil || !next.stencil || next.stencilMask == 0xFFu || next.stencilMask == p.stencilMask;
    if (p.scissor == next.scissor && colorMerges && stencilMerges) {
        if (next.color) {
            p.color = next.color;
            p.colorMask = next.colorMask;
        }
        if (next.depth) p.depth = next.depth;
        if (next.stencil) {
            p.stencil = next.stencil;
            p.stencilMask = next.stencilMask;
        }
    } else if (!next.scissor && !next.masked() && (next.color || !p.color) && (next.depth || !p.depth) &&
               (next.stencil || !p.stencil)) {
        p = next;
    } else {
        fail(call, "clears within different scissor boxes or under different masks with no draw between them: not supported");
    }
}

void GlMachine::onDrawBuffer(const Context& c) {
    if (argUInt(c.call, 0) != GL_BACK) fail(c.call, "a buffer other than GL_BACK: not supported");
}

void GlMachine::onViewport(const Context& c) {
    const auto i = [&](size_t k) { return int(c.call.args.at(k).toSInt()); };
    const glm::ivec4 box(i(0), i(1), i(2), i(3));
    state_.viewport.box = box;
    if (box.z > 0 && box.w > 0) {  // glretrace ignores viewports without an area
        const glm::ivec2 reach(int(std::clamp<int64_t>(int64_t(box.x) + box.z, 0, 1 << 30)),
                               int(std::clamp<int64_t>(int64_t(box.y) + box.w, 0, 1 << 30)));
        drawable_ = glm::max(drawable_.value_or(glm::ivec2(0)), reach);
    }
}

void GlMachine::onNewList(const Context& c) {
    const trace::Call& call = c.call;
    if (defining_) fail(call, "glNewList while list " + std::to_string(*defining_) + " is being defined (GL_INVALID_OPERATION)");
    const uint64_t list = argUInt(call, 0), mode = argUInt(call, 1);
    if (list == 0) fail(call, "list 0 (GL_INVALID_VALUE)");
    if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) fail(call, "not GL_COMPILE or GL_COMPILE_AND_EXECUTE (GL_INVALID_ENUM)");
    defining_ = list;
    compileAndExecute_ = mode == GL_COMPILE_AND_EXECUTE;
    forgetList(lists_[list]);
    lists_[list].clear();
}

void GlMachine::onEndList(const Context& c) {
    if (!defining_) fail(c.call, "glEndList without glNewList (GL_INVALID_OPERATION)");
    defining_.reset();
}

void GlMachine::onCallList(const Context& c) { callList(c.call, argUInt(c.call, 0), c.listDepth); }

void GlMachine::onListBase(const Context& c) { state_.list.base = uint32_t(argUInt(c.call, 0)); }

void GlMachine::onDeleteLists(const Context& c) {
    // GL 2.1 section 5.4: the lists named first .. first + range - 1 go; names without a list are ignored.
    // Only the lists that exist in the range are visited (not every name): linear in the lists deleted.
    const uint64_t first = argUInt(c.call, 0), range = argUInt(c.call, 1);
    for (auto it = lists_.lower_bound(first); it != lists_.end() && it->first - first < range;) {
        forgetList(it->second);
        it = lists_.erase(it);
    }
}

void GlMachine::forgetList(const std::vector<trace::Call>& calls) {
    textures_.forget(calls);
    for (const trace::Call& c : calls) {
        compiledArrays_.erase(c.no);
        compiledBitmaps_.erase(c.no);
    }
    listedCalls_ -= calls.size();
}

void GlMachine::runListed(const trace::Call& c, uint64_t callNo, int listDepth) {
    const auto compiled = compiledArrays_.find(c.no);
    if (compiled == compiledArrays_.end()) return run(c, findCall(c.name()), callNo, listDepth);
    // An array draw reads the arrays as they were when it was compiled; the program's own come back after.
    struct Restore {
        ClientArrays& arrays;
        ClientArrays saved;
        ~Restore() { arrays = std::move(saved); }
    } restore{arrays_, arrays_};
    arrays_ = *compiled->second;
    run(c, findCall(c.name()), callNo, listDepth);
}

void GlMachine::warn(const trace::Call& call, const std::string& what) {
    const std::string text = call.name() + ": " + what;
    for (Warning& w : warnings_)
        if (w.what == text) {
            ++w.count;
            return;
        }
    if (warnings_.size() < kMaxWarnings) warnings_.push_back({text, call.no, 1});
}

void GlMachine::callList(const trace::Call& call, uint64_t list, int listDepth) {
    const auto it = lists_.find(list);
    if (it == lists_.end()) {
        // GL 2.1 section 5.4: "if the specified display list has not been defined, CallList has no effect"
        // (no error); programs rely on it (xscreensaver sierpinski3d calls list 1 before defining it).
        warn(call, "list " + std::to_string(list) + " is not defined: GL runs nothing for it (GL 2.1 section 5.4)");
        return;
    }
    for (uint64_t l : executingLists_)
        if (l == list) fail(call, "list " + std::to_string(list) + " calls itself (recursion)");
    if (listDepth + 1 > kMaxListNesting) fail(call, "display lists nested deeper than GL_MAX_LIST_NESTING (64)");
    const std::vector<trace::Call>& calls = it->second;  // a list cannot change while it runs (no glNewList inside)
    countListCall(call, calls.size());
    executingLists_.push_back(list);
    vbo_.listBoundary();
    for (const trace::Call& c : calls) {
        try {
            runOrSkip(c, call.no, listDepth + 1, [&] { runListed(c, call.no, listDepth + 1); });
        } catch (const InputError& e) {
            executingLists_.clear();
            const std::string where = std::string(e.what()) + " (in list " + std::to_string(list) + ", called by call " +
                                      std::to_string(call.no) + ")";
            // The refusal keeps its kind (refusal.h): "not supported" inside a list is still that.
            if (dynamic_cast<const UnsupportedCall*>(&e)) throw UnsupportedCall(where);
            throw InputError(where);
        }
    }
    executingLists_.pop_back();
    vbo_.listBoundary();
}

void GlMachine::onCallLists(const Context& c) {
    const trace::Call& call = c.call;
    const int listDepth = c.listDepth;
    // glCallLists(n, type, lists): list i is glListBase + lists[i], read as `type` (GL 2.1 section 5.4).
    const uint64_t count = argUInt(call, 0), type = argUInt(call, 1);
    // The whole call against the list-call budget first, before anything is read or run.
    if (count > limits_.maxFrameListCalls - std::min(frameListCalls_, limits_.maxFrameListCalls)) {
        const uint64_t total = count > UINT64_MAX - frameListCalls_ ? UINT64_MAX : frameListCalls_ + count;
        overBudget(call, "frame " + std::to_string(frameNo_) + " expands " + std::to_string(total) + " list calls",
                   &ImportLimits::maxFrameListCalls);
    }
    if (call.args.size() < 3) throw std::bad_variant_access();
    const auto run = [&](uint64_t id) { callList(call, uint32_t(state_.list.base + id), listDepth); };
    const auto runNumber = [&](double v) {
        const std::optional<uint64_t> id = listNameOf(v);
        if (!id) fail(call, "a list name of " + std::to_string(v) + " names no list (GL_INVALID_VALUE)");
        run(*id);
    };
    const trace::Value& a = call.args[2];
    if (a.kind() == trace::ValueKind::Array) {
        for (const trace::Value& v : a.asArray()) runNumber(v.toDouble());
    } else {
        const std::vector<uint8_t>& b = a.asBlob();
        const size_t size = type == GL_BYTE || type == GL_UNSIGNED_BYTE ? 1
                            : type == GL_SHORT || type == GL_UNSIGNED_SHORT || type == GL_2_BYTES ? 2
                            : type == GL_3_BYTES ? 3 : 4;
        if (type < GL_BYTE || type > GL_4_BYTES) fail(call, "not a list type (GL_INVALID_ENUM)");
        if (b.size() < count * size) fail(call, "the lists blob is shorter than n elements");
        for (uint64_t i = 0; i < count; ++i) {
            const uint8_t* p = b.data() + i * size;
            uint32_t u = 0;
            for (size_t k = 0; k < size; ++k) u |= uint32_t(p[k]) << (8 * k);  // little-endian host values
            switch (type) {
                case GL_BYTE: run(uint64_t(int64_t(int8_t(p[0])))); break;
                case GL_SHORT: run(uint64_t(int64_t(int16_t(u)))); break;
                case GL_INT: run(uint64_t(int64_t(int32_t(u)))); break;
                case GL_FLOAT: {
                    float f;
                    std::memcpy(&f, p, 4);
                    runNumber(f);
                    break;
                }
                case GL_2_BYTES: run(uint64_t(p[0]) * 256 + p[1]); break;  // big-endian pairs (GL 2.1 table 5.7)
                case GL_3_BYTES: run((uint64_t(p[0]) * 256 + p[1]) * 256 + p[2]); break;
                case GL_4_BYTES: run(((uint64_t(p[0]) * 256 + p[1]) * 256 + p[2]) * 256 + p[3]); break;
                default: run(u); break;  // unsigned byte, short, int
            }
        }
    }
}

}  // namespace lampa::gl_import
