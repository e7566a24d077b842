// Pixel rectangles for lampa import-trace (GL 2.1 sections 2.13 and 3.7): the current raster position
// (glRasterPos, glWindowPos) and glBitmap, the way GLUT and glXUseXFont draw text. A bitmap becomes the quad of
// its pixels in window coordinates, drawn with its mask as a texture (GL_MODULATE of the raster colour, the
// alpha test GL_GREATER 0 keeping the fragments of the bits that are 1): exactly the fragments GL makes, each
// of the raster colour. What that quad cannot carry is refused by name (glBitmap's comments). glDrawPixels and
// glCopyPixels are not in the call table (refused as not supported).
#include <cmath>

#include <GL/gl.h>

#include "gl/gl_enums.h"
#include "gl/mesa_matrix_ops.h"
#include "gl_import/call_args.h"
#include "gl_import/gl_machine.h"

namespace lampa::gl_import {
namespace {

// A pixel rectangle's texels as the texture its quad samples: one level, GL_NEAREST (a texel per pixel centre),
// clamped to the edge.
std::shared_ptr<const Texture> rectangleTexture(std::string name, TexLevel level) {
    auto tex = std::make_shared<Texture>();
    tex->name = std::move(name);
    tex->sampler.mag = TexFilter::Nearest;
    tex->sampler.min = TexFilter::Nearest;
    tex->sampler.mipmapped = false;
    tex->sampler.wrapS = tex->sampler.wrapT = TexWrap::ClampToEdge;
    tex->levels.push_back(std::move(level));
    return tex;
}

}  // namespace

// glRasterPos{2,3,4}{s,i,f,d}[v] (GL 2.1 section 2.13): the position transformed as a vertex (the modelview, then
// the projection, as Mesa's program does: the product of the two times the position), clip-tested against the
// view volume and the user clip planes (outside: the raster position is invalid and glBitmap draws nothing), then
// divided and mapped by the viewport and depth range as llvmpipe's draw module maps a vertex (ndc * scale +
// translate). The raster colour is the current colour, clamped (lighting off; lit raster colours are refused at
// glBitmap).
void GlMachine::onRasterPos(const Context& c) {
    const CallForm& f = c.entry.form;
    const std::vector<double> v = argValues(c.call, 0, f.count, f.vector);
    const float p[4] = {float(v[0]), float(v[1]), f.count >= 3 ? float(v[2]) : 0.0f, f.count == 4 ? float(v[3]) : 1.0f};
    mesa::Matrix mv = modelview_.back(), pr = projection_.back();
    const mesa::Matrix mvp = mesa::modelProject(pr, mv);
    float clip[4], eye[4];
    mesa::transformPoint(clip, mvp.m, p);
    mesa::transformPoint(eye, modelview_.back().m, p);
    CurrentGroup& cur = state_.current;
    bool inside = true;
    for (int i = 0; i < 3; ++i) inside = inside && clip[i] <= clip[3] && -clip[3] <= clip[i];
    for (int i = 0; i < kMaxClipPlanes; ++i) {
        if (!state_.transform.clipPlaneEnabled[size_t(i)]) continue;
        const glm::vec4& q = state_.transform.clipPlanes[size_t(i)];
        inside = inside && q.x * eye[0] + q.y * eye[1] + q.z * eye[2] + q.w * eye[3] >= 0;
    }
    cur.rasterValid = inside;
    cur.rasterLit = state_.lighting.enabled;
    cur.rasterColor = glm::clamp(cur.color, 0.0f, 1.0f);
    if (!inside) return;
    const glm::ivec4 box = state_.viewport.box;
    const DepthRange& dr = state_.viewport.depthRange;
    const float invW = 1.0f / clip[3];
    const float sx = 0.5f * float(box.z), sy = 0.5f * float(box.w), sz = 0.5f * (dr.far - dr.near);
    cur.rasterPos = glm::vec4(clip[0] * invW * sx + (float(box.x) + sx), clip[1] * invW * sy + (float(box.y) + sy),
                              clip[2] * invW * sz + 0.5f * (dr.near + dr.far), clip[3]);
}

// glWindowPos{2,3}{s,i,f,d}[v] (GL 1.4 section 2.13): the window position given, z mapped by the depth range
// (glWindowPos2's z is 0), always valid; the raster colour the current colour (no lighting: GL 1.4).
void GlMachine::onWindowPos(const Context& c) {
    const CallForm& f = c.entry.form;
    const std::vector<double> v = argValues(c.call, 0, f.count, f.vector);
    CurrentGroup& cur = state_.current;
    const DepthRange& dr = state_.viewport.depthRange;
    const float z = f.count == 3 ? std::clamp(float(v[2]), 0.0f, 1.0f) : 0.0f;
    cur.rasterPos = glm::vec4(float(v[0]), float(v[1]), dr.near + z * (dr.far - dr.near), 1.0f);
    cur.rasterValid = true;
    cur.rasterLit = false;
    cur.rasterColor = glm::clamp(cur.color, 0.0f, 1.0f);
}

// glBitmap(width, height, xorig, yorig, xmove, ymove, bitmap) (GL 2.1 section 3.7): with a valid raster position,
// a fragment of the raster colour at each bit that is 1, the image's lower left at (floor(x_r - xorig),
// floor(y_r - yorig)) (Mesa 22.3's _mesa_Bitmap adds 1e-4 before the floor); then the raster position moves by
// (xmove, ymove), valid or not. The bits are unpacked as GL's GL_BITMAP pixels: rows of ceil(row length / 8)
// bytes padded to GL_UNPACK_ALIGNMENT, GL_UNPACK_SKIP_ROWS / _PIXELS, the most significant bit first unless
// GL_UNPACK_LSB_FIRST; compiled into a display list with the unpack state of that moment (section 5.4).
//
// The quad: its four corners at the image's pixel edges under an orthographic projection of the drawable, texture
// coordinates from (0, 0) to (1, 1) reading one texel per pixel centre (GL_NEAREST), the draw unlit in the raster
// colour, GL_MODULATE, the alpha test GL_GREATER 0, filled, not culled, offset or clipped (a bitmap's fragments are
// not polygons); every other per-fragment state is the program's. Refused by name: a raster colour computed with
// lighting on, and at the glBitmap texturing (a bitmap's fragments are textured), fog, the depth test, the alpha
// test on (lampa's quad uses it), a raster colour of alpha 0 (the quad's alpha test would drop it).
void GlMachine::onBitmap(const Context& c) {
    const trace::Call& call = c.call;
    const int64_t w = call.args.at(0).toSInt(), h = call.args.at(1).toSInt();
    if (w < 0 || h < 0) return rejected(call, "GL_INVALID_VALUE");
    const std::vector<double> moves = {argNum(call, 2), argNum(call, 3), argNum(call, 4), argNum(call, 5)};
    CurrentGroup& cur = state_.current;
    const glm::vec4 raster = cur.rasterPos;
    const auto move = [&] {
        cur.rasterPos.x = raster.x + float(moves[2]);
        cur.rasterPos.y = raster.y + float(moves[3]);
    };
    if (!cur.rasterValid || w == 0 || h == 0 || !rendering_) return move();
    if (w > 16384 || h > 16384) fail(call, "a bitmap over 16384 pixels: not supported");
    checkRasterPosition(call);
    if (!std::isfinite(moves[0]) || !std::isfinite(moves[1]) || std::fabs(moves[0]) > 16777216.0 || std::fabs(moves[1]) > 16777216.0)
        fail(call, "an xorig or yorig that is not a finite number within 2^24 pixels: not supported");
    // The bits, as the unpack state says.
    const auto listed = compiledBitmaps_.find(call.no);
    const PixelUnpack unpack = inList() && listed != compiledBitmaps_.end() ? listed->second : textures_.unpackState();
    const int64_t rowPixels = unpack.rowLength > 0 ? unpack.rowLength : w;
    const int64_t rowBytes = (rowPixels + 7) / 8, stride = (rowBytes + unpack.alignment - 1) / unpack.alignment * unpack.alignment;
    const uint64_t need = uint64_t(unpack.skipRows + h - 1) * uint64_t(stride) + uint64_t((unpack.skipPixels + w + 7) / 8);
    const trace::Value& blob = call.args.at(6);
    const std::vector<uint8_t>* bytes = blob.kind() == trace::ValueKind::Blob ? &blob.asBlob() : nullptr;
    if (!bytes || bytes->size() < need)
        fail(call, "a bitmap of " + std::to_string(w) + "x" + std::to_string(h) + " needs " + std::to_string(need) +
                       " bytes; the trace holds " + std::to_string(bytes ? bytes->size() : 0));
    if (cur.rasterLit) fail(call, "a raster position set with lighting on (a lit raster colour): not supported");
    for (size_t u = 0; u < size_t(kMaxTextureUnits); ++u)
        if (textures_.forDraw(call, u)) fail(call, "a bitmap with texturing on (its fragments are textured): not supported");
    if (state_.fog.enabled) fail(call, "a bitmap with GL_FOG on: not supported");
    if (state_.depth.test) fail(call, "a bitmap with the depth test on: not supported");
    if (state_.color.alphaTest) fail(call, "a bitmap with the alpha test on: not supported");
    if (cur.rasterColor.a <= 0) fail(call, "a bitmap of a raster colour whose alpha is 0: not supported");
    if (!drawable_) fail(call, "a bitmap before any glViewport (the window's size is not known): not supported");
    chargePixels(call, uint64_t(w * h * 4));  // bounded memory: each mask is an RGBA8 texture of the frame
    TexLevel level{uint32_t(w), uint32_t(h), std::vector<uint8_t>(size_t(w * h * 4), 255)};
    for (int64_t y = 0; y < h; ++y)
        for (int64_t x = 0; x < w; ++x) {
            const int64_t bit = unpack.skipPixels + x;
            const uint8_t byte = (*bytes)[size_t((unpack.skipRows + y) * stride + bit / 8)];
            const int shift = unpack.lsbFirst ? int(bit % 8) : 7 - int(bit % 8);
            level.pixels[size_t((y * w + x) * 4 + 3)] = (byte >> shift) & 1 ? 255 : 0;
        }
    const std::shared_ptr<const Texture> tex = rectangleTexture("bitmap (call " + std::to_string(call.no) + ")", std::move(level));
    const float x0 = std::floor(raster.x + 1e-4f - float(moves[0])), y0 = std::floor(raster.y + 1e-4f - float(moves[1]));
    windowQuad(call, glm::vec2(x0, y0), glm::vec2(float(w), float(h)), tex, cur.rasterColor, true);
    move();
}

// A raster position the quad can stand on: finite, within 2^24 pixels of the window (a float's whole numbers).
void GlMachine::checkRasterPosition(const trace::Call& call) const {
    const glm::vec4& p = state_.current.rasterPos;
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(p[i]) || std::fabs(p[i]) > 16777216.0f)
            fail(call, "a raster position that is not a finite number within 2^24 pixels: not supported");
}

void GlMachine::chargePixels(const trace::Call& call, uint64_t bytes) {
    if (bitmapBytes_ + bytes > limits_.maxTexelBytes)
        overBudget(call, std::to_string(bitmapBytes_ + bytes) + " bytes of pixel rectangles in one frame", &ImportLimits::maxTexelBytes);
    bitmapBytes_ += bytes;
}

// The quad of a pixel rectangle: its corners at window `at` and `at + size` under an orthographic projection of the
// drawable, texture coordinates (0, 0) to (1, 1) (GL_NEAREST reads the texel whose rectangle holds the pixel
// centre), unlit in `colour`, GL_MODULATE; filled, not culled, offset or clipped (a pixel rectangle's fragments are
// not polygons'); `mask`: the alpha test GREATER 0 (glBitmap's 0 bits), else the program's. Every other
// per-fragment state is the program's; the program's state comes back after the quad.
void GlMachine::windowQuad(const trace::Call& call, glm::vec2 at, glm::vec2 size, std::shared_ptr<const Texture> texture,
                           const glm::vec4& colour, bool mask, glm::vec2 tieBias) {
    const GlGroups saved = state_;
    const size_t unit = textures_.active();
    textures_.setActive(0);
    state_.lighting.enabled = false;
    state_.current.color = colour;
    if (mask) {
        state_.color.alphaTest = true;
        state_.color.alphaFunc = CompareFunc::Greater;
        state_.color.alphaRef = 0;
    }
    state_.polygon.cullEnabled = false;
    state_.polygon.mode = {PolygonMode::Fill, PolygonMode::Fill};
    state_.polygon.offset = PolygonOffsetState{};
    state_.transform.clipPlaneEnabled = {};
    state_.texGen = TexGenGroup{};
    const glm::ivec2 window = *drawable_;
    state_.viewport.box = glm::ivec4(0, 0, window.x, window.y);
    modelview_.push_back(mesa::identityMatrix());
    modelviewCalls_.push_back(mesa::ModelviewCalls{});
    projection_.push_back(mesa::identityMatrix());
    mesa::ortho(projection_.back(), 0.0f, float(window.x), 0.0f, float(window.y), -1.0f, 1.0f);
    texture_[0].push_back(mesa::identityMatrix());
    bitmapTexture_ = std::move(texture);
    struct Restore {
        GlMachine& m;
        GlGroups groups;
        size_t unit;
        ~Restore() {
            m.state_ = groups;
            m.textures_.setActive(unit);
            m.modelview_.pop_back();
            m.modelviewCalls_.pop_back();
            m.projection_.pop_back();
            m.texture_[0].pop_back();
            m.bitmapTexture_.reset();
        }
    } restore{*this, saved, unit};
    vbo_.flush(inList());  // a pixel rectangle is drawn at once: Mesa flushes the vertices before it
    mergedQuads_.reset();
    beginPrimitive(call, PrimitiveMode::Quads);
    const glm::vec2 far = at + size;
    const glm::vec2 corners[4] = {at, {far.x, at.y}, far, {at.x, far.y}};
    const glm::vec2 st[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int k = 0; k < 4; ++k) {
        state_.current.texCoord = glm::vec4(st[k] + tieBias, 0, 1);
        emitVertex(call, glm::vec3(corners[k], 0.0f));
    }
    end(call);
}

// glPixelZoom(xfactor, yfactor) (GL 2.1 section 3.6.5): glDrawPixels' zoom.
void GlMachine::onPixelZoom(const Context& c) {
    const float x = float(argNum(c.call, 0)), y = float(argNum(c.call, 1));
    if (!std::isfinite(x) || !std::isfinite(y)) fail(c.call, "a zoom that is not a finite number: not supported");
    pixelZoom_ = glm::vec2(x, y);
}

// glDrawPixels(width, height, format, type, pixels) (GL 2.1 sections 3.6.4-3.6.5) of colour pixels at a valid
// raster position: each group's fragment at the window pixels whose centres lie in its rectangle, (x_r + zx n,
// y_r + zy m) to (x_r + zx (n + 1), y_r + zy (m + 1)) with (x_r, y_r) rounded to whole pixels as Mesa does, coloured by the group as GL converts it to RGBA (every GL 1.x
// type, through the unpack state; compiled into a display list with the state of its compilation). The scene
// carries it as the quad of the image in window coordinates, textured by the image (GL_NEAREST, GL_MODULATE of
// white: the pixel's colour exactly), through the program's per-fragment state, its alpha test included. Refused by
// name: a negative zoom (a flipped image), formats other than RGB, RGBA, LUMINANCE and LUMINANCE_ALPHA (colour index,
// depth, stencil, single components, BGR(A)), and, at the call, texturing, fog and the depth test (a rectangle's
// fragments are textured, fogged and depth-tested at the raster position). glPixelTransfer and glPixelMap are not in
// the call table (refused), so the transfer is GL's identity.
void GlMachine::onDrawPixels(const Context& c) {
    const trace::Call& call = c.call;
    const int64_t w = call.args.at(0).toSInt(), h = call.args.at(1).toSInt();
    if (w < 0 || h < 0) return rejected(call, "GL_INVALID_VALUE");
    const CurrentGroup& cur = state_.current;
    if (!cur.rasterValid || w == 0 || h == 0 || !rendering_) return;
    if (w > 16384 || h > 16384) fail(call, "an image over 16384 pixels: not supported");
    checkRasterPosition(call);
    const uint64_t format = argUInt(call, 2);
    if (format != GL_RGB && format != GL_RGBA && format != GL_LUMINANCE && format != GL_LUMINANCE_ALPHA) {
        std::string name = call.args[2].kind() == trace::ValueKind::Enum ? std::string(call.args[2].asEnum().sig->nameOf(int64_t(format))) : "";
        if (name.empty()) name = glName(uint32_t(format)) ? std::string("GL_") + glName(uint32_t(format)) : std::to_string(format);
        fail(call, "glDrawPixels of " + name + " pixels: not supported");
    }
    if (pixelZoom_.x < 0 || pixelZoom_.y < 0) fail(call, "a negative glPixelZoom (a flipped image): not supported");
    for (size_t u = 0; u < size_t(kMaxTextureUnits); ++u)
        if (textures_.forDraw(call, u)) fail(call, "glDrawPixels with texturing on (its fragments are textured): not supported");
    if (state_.fog.enabled) fail(call, "glDrawPixels with GL_FOG on: not supported");
    if (state_.depth.test) fail(call, "glDrawPixels with the depth test on: not supported");
    if (!drawable_) fail(call, "glDrawPixels before any glViewport (the window's size is not known): not supported");
    if (pixelZoom_.x == 0 || pixelZoom_.y == 0) return;  // no pixel centre lies in an empty rectangle
    chargePixels(call, uint64_t(w * h * 4));
    const auto listed = compiledBitmaps_.find(call.no);
    const PixelUnpack now = textures_.unpackState();
    if (inList() && listed != compiledBitmaps_.end()) textures_.setUnpackState(listed->second);
    std::vector<uint8_t> rgba;
    try {
        rgba = textures_.drawPixelsImage(call, uint32_t(w), uint32_t(h));
    } catch (...) {
        textures_.setUnpackState(now);
        throw;
    }
    textures_.setUnpackState(now);
    const std::shared_ptr<const Texture> tex =
        rectangleTexture("pixels (call " + std::to_string(call.no) + ")", TexLevel{uint32_t(w), uint32_t(h), std::move(rgba)});
    // Mesa 22.3's _mesa_DrawPixels rounds the raster position to whole pixels first (lroundf; measured: a 1.5 zoom at
    // (250.3, 95.6) lands a column further than GL's rectangles from the exact position would).
    const glm::vec2 at(float(std::lround(cur.rasterPos.x)), float(std::lround(cur.rasterPos.y)));
    // A zoom that puts a pixel centre on a group's edge gives it to the group above, as GL's half-open rectangles (and
    // Mesa's exact coordinates) do, where the interpolated coordinate would fall a hair short: 1/1024 texel on.
    const glm::vec2 bias(1.0f / (1024.0f * float(w)), 1.0f / (1024.0f * float(h)));
    windowQuad(call, at, glm::vec2(float(w) * pixelZoom_.x, float(h) * pixelZoom_.y), tex, glm::vec4(1.0f), false, bias);
}

}  // namespace lampa::gl_import
