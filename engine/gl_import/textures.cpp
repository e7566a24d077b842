// Texture calls as GL 2.1 (Mesa 22.3) executes them, for unsigned-byte 2D textures sampled with GL_MODULATE.
#include "gl_import/textures.h"

#include "gl_import/call_args.h"
#include "gl_import/refusal.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <tuple>

#include "io/error.h"

namespace lampa::gl_import {
namespace {

constexpr int64_t kMaxTextureSize = 16384;  // llvmpipe's GL_MAX_TEXTURE_SIZE (Mesa: GL_INVALID_VALUE above it)
constexpr int kMaxLevel = 14;               // log2(16384)

// Names of arguments for messages: the trace's own name when it has one (its signature's), else gl_enums'.
std::string hexName(uint64_t value) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "0x%04llx", static_cast<unsigned long long>(value));
    return buf;
}
std::string traceName(const trace::Value& v, uint64_t value) {
    if (v.kind() == trace::ValueKind::Enum) {
        const std::string_view n = v.asEnum().sig->nameOf(int64_t(value));
        if (!n.empty()) return std::string(n);
    }
    return std::string();
}
// A value of gl_enums' table E: "GL_" + its name there, else the value in hex.
template <typename E>
std::string enumName(const trace::Value& v, uint64_t value) {
    if (std::string n = traceName(v, value); !n.empty()) return n;
    if (const std::optional<E> e = enumFromGl<E>(value)) return std::string("GL_") + toString(*e);
    return hexName(value);
}
// A pname or target no lampa enum holds: the trace's name or hex.
std::string argName(const trace::Value& v, uint64_t value) {
    std::string n = traceName(v, value);
    return n.empty() ? hexName(value) : n;
}
bool isTarget(uint64_t value, TexTarget t) { return enumFromGl<TexTarget>(value) == t; }
// GL_PROXY_TEXTURE_2D or GL_PROXY_TEXTURE_1D (0x8063, which TexTarget does not name).
bool isProxy(uint64_t value) { return isTarget(value, TexTarget::Proxy2D) || value == 0x8063; }

// A scalar or the first element of an array argument (the v forms).
double scalarArg(const trace::Call& c, size_t i) {
    if (i >= c.args.size()) throw std::bad_variant_access();
    const trace::Value& v = c.args[i];
    if (v.kind() == trace::ValueKind::Array) {
        if (v.asArray().empty()) throw std::bad_variant_access();
        return v.asArray()[0].toDouble();
    }
    return v.toDouble();
}
uint64_t uintArg(const trace::Call& c, size_t i) {
    if (i >= c.args.size()) throw std::bad_variant_access();
    return c.args[i].toUInt();
}

// GL 2.1 tables 3.15-3.16: the base internal format of an unsigned-byte glTexImage2D internalformat (1-4: GL
// 1.0's component counts); nullopt for those lampa refuses (more than 8 bits per component, compressed, depth,
// sRGB: Mesa may store and filter other values). The sized ones with fewer bits keep fewer (storedBits).
std::optional<InternalFormat> baseInternalFormat(uint64_t internal) {
    using F = InternalFormat;
    switch (internal) {
        case 1: return F::Luminance;
        case 2: return F::LuminanceAlpha;
        case 3: return F::Rgb;
        case 4: return F::Rgba;
        default: break;
    }
    const std::optional<F> f = enumFromGl<F>(internal);
    if (!f) return std::nullopt;
    switch (*f) {
        case F::Luminance: case F::Luminance8: return F::Luminance;
        case F::LuminanceAlpha: case F::Luminance8Alpha8: return F::LuminanceAlpha;
        case F::Rgb: case F::Rgb8: return F::Rgb;
        case F::Rgba: case F::Rgba8: return F::Rgba;
        case F::Alpha: case F::Alpha8: return F::Alpha;
        case F::Intensity: case F::Intensity8: return F::Intensity;
        case F::Alpha4: return F::Alpha;
        case F::Luminance4: return F::Luminance;
        case F::Luminance4Alpha4: case F::Luminance6Alpha2: return F::LuminanceAlpha;
        case F::Intensity4: return F::Intensity;
        case F::R3G3B2: case F::Rgb4: case F::Rgb5: return F::Rgb;
        case F::Rgba2: case F::Rgba4: case F::Rgb5A1: return F::Rgba;
    }
    return std::nullopt;
}

// GL 2.1 section 3.8.1: a sized internal format asks for a resolution, the implementation chooses its own. Mesa
// 22.3 on llvmpipe (st_choose_format: the first format of the list that llvmpipe samples) keeps, measured by
// glGetTexLevelParameter sizes and by drawing a 256-texel gradient of every component with GL_REPLACE and
// GL_NEAREST: RGBA2, RGBA4 and RGB4 4 bits a component, RGB5 5, RGB5_A1 5 and 1, R3_G3_B2 3, 3 and 2,
// LUMINANCE4_ALPHA4 4 and 4; ALPHA4, LUMINANCE4, LUMINANCE6_ALPHA2 and INTENSITY4 all 8 (A8, L8, L8A8, I8).
StoredBits storedBits(uint64_t internal) {
    using F = InternalFormat;
    switch (enumFromGl<F>(internal).value_or(F::Rgba)) {
        case F::Rgba2: case F::Rgba4: return {4, 4, 4, 4};
        case F::Rgb4: return {4, 4, 4, 8};
        case F::Rgb5: return {5, 5, 5, 8};
        case F::Rgb5A1: return {5, 5, 5, 1};
        case F::R3G3B2: return {3, 3, 2, 8};
        case F::Luminance4Alpha4: return {4, 4, 4, 4};  // L is R, G and B here (expand)
        default: return {};
    }
}

// A field of n <= 8 bits as 8: its bits repeated to fill them (q * 17 for 4 bits, (q << 3) | (q >> 2) for 5), as
// util_format unpacks a small field into 8 bits: Mesa's packed pixel types and the texels it keeps in fewer bits.
uint8_t replicateBits(unsigned q, unsigned n) {
    unsigned out = 0;
    for (int shift = 8 - int(n); shift > -int(n); shift -= int(n)) out |= shift >= 0 ? q << shift : q >> -shift;
    return uint8_t(out & 255);
}

// A component v kept in n bits: rounded, q = (v (2^n - 1) + 127) / 255, then sampled as q's bits repeated
// (replicateBits), which the gradient drawn above showed for every format; linear filtering of such a texture
// equals that of an 8-bit texture of those values (the same gradient drawn GL_LINEAR a quarter texel off the
// centres: 0 channels differ).
uint8_t keepBits(uint8_t v, unsigned n) {
    if (n >= 8) return v;
    return replicateBits((unsigned(v) * ((1u << n) - 1) + 127) / 255, n);
}

void keepBits(std::vector<uint8_t>& rgba, const StoredBits& b) {
    if (b.r >= 8 && b.g >= 8 && b.b >= 8 && b.a >= 8) return;
    for (size_t i = 0; i + 3 < rgba.size(); i += 4) {
        rgba[i] = keepBits(rgba[i], b.r);
        rgba[i + 1] = keepBits(rgba[i + 1], b.g);
        rgba[i + 2] = keepBits(rgba[i + 2], b.b);
        rgba[i + 3] = keepBits(rgba[i + 3], b.a);
    }
}

constexpr uint64_t kUnsignedByte = 0x1401;

// A pixel group in memory (GL 2.1 section 3.6.4, tables 3.5 and 3.8): its bytes, and for a packed type the
// components it packs (0: one element per component). nullopt: a type lampa does not unpack.
struct PixelGroup {
    uint64_t bytes = 0;
    int packedComponents = 0;
};
std::optional<PixelGroup> pixelGroup(uint64_t type, int n) {
    const uint64_t k = uint64_t(n);
    switch (type) {
        case 0x1400: case 0x1401: return PixelGroup{k, 0};      // GL_BYTE, GL_UNSIGNED_BYTE
        case 0x1402: case 0x1403: return PixelGroup{2 * k, 0};  // GL_SHORT, GL_UNSIGNED_SHORT
        case 0x1404: case 0x1405: case 0x1406: return PixelGroup{4 * k, 0};  // GL_INT, GL_UNSIGNED_INT, GL_FLOAT
        case 0x8032: case 0x8362: return PixelGroup{1, 3};  // _BYTE_3_3_2, _2_3_3_REV
        case 0x8363: case 0x8364: return PixelGroup{2, 3};  // _SHORT_5_6_5, _REV
        case 0x8033: case 0x8365: case 0x8034: case 0x8366: return PixelGroup{2, 4};  // 4_4_4_4, 5_5_5_1 and _REVs
        case 0x8035: case 0x8367: case 0x8036: case 0x8368: return PixelGroup{4, 4};  // 8_8_8_8, 10_10_10_2 and _REVs
        default: return std::nullopt;
    }
}

// A packed field of n bits as 8, as Mesa 22.3 unpacks it into an 8-bit texture: 6 bits or fewer repeated
// (replicateBits), 10 bits rounded, (q 255 + 511) / 1023.
uint8_t fieldTo8(uint32_t q, unsigned n) {
    return n == 10 ? uint8_t((uint64_t(q) * 510 + 1023) / 2046) : replicateBits(q, n);
}

// The n components of one group of `type` at `at` (little-endian: apitrace records the bytes as the program's
// memory held them), each as the 8 bits Mesa 22.3 stores in an 8-bit texture. Measured on OSMesa with
// glTexImage2D into GL_RGBA8 and glGetTexImage of every value of the 8- and 16-bit types and of the 10-bit
// fields, and of values beside every rounding boundary of the 32-bit ones and of floats: unsigned integers of b
// bits are rounded, (v 255 + (2^b - 1) / 2) / (2^b - 1); signed ones are max(c / (2^(b-1) - 1), -1) (the newer
// rule, not GL 2.1's (2c + 1) / (2^b - 1): 64 of 65,536 shorts tell them apart) clamped to 0, then rounded;
// floats are clamped to [0, 1] (NaN: 0), multiplied by 255 in single precision and rounded half to even (add 0.5
// and truncate: 130 of 5,804 off); the packed types as fieldTo8.
void decodeGroup(uint64_t type, const uint8_t* at, int n, uint8_t out[4]) {
    auto le16 = [&](int i) { return uint32_t(at[2 * i]) | uint32_t(at[2 * i + 1]) << 8; };
    auto le32 = [&](int i) {
        uint32_t v;
        std::memcpy(&v, at + 4 * i, 4);
        return v;
    };
    auto fields = [&](uint32_t v, std::initializer_list<std::pair<int, unsigned>> f) {  // (shift, bits), in order
        int i = 0;
        for (const auto& [shift, bits] : f) out[i++] = fieldTo8((v >> shift) & ((1u << bits) - 1), bits);
    };
    switch (type) {
        case 0x1401: std::copy_n(at, n, out); return;
        case 0x1400:
            for (int i = 0; i < n; ++i) {
                const int c = int8_t(at[i]);
                out[i] = c <= 0 ? 0 : uint8_t((c * 510 + 127) / 254);
            }
            return;
        case 0x1403:
            for (int i = 0; i < n; ++i) out[i] = uint8_t((le16(i) * 255 + 32767) / 65535);
            return;
        case 0x1402:
            for (int i = 0; i < n; ++i) {
                const int c = int16_t(le16(i));
                out[i] = c <= 0 ? 0 : uint8_t((int64_t(c) * 510 + 32767) / 65534);
            }
            return;
        case 0x1405:
            for (int i = 0; i < n; ++i) out[i] = uint8_t((uint64_t(le32(i)) * 510 + 4294967295ull) / 8589934590ull);
            return;
        case 0x1404:
            for (int i = 0; i < n; ++i) {
                const int64_t c = int32_t(le32(i));
                out[i] = c <= 0 ? 0 : uint8_t((uint64_t(c) * 510 + 2147483647ull) / 4294967294ull);
            }
            return;
        case 0x1406:
            for (int i = 0; i < n; ++i) {
                float f;
                std::memcpy(&f, at + 4 * i, 4);
                f = std::isnan(f) ? 0.0f : std::min(std::max(f, 0.0f), 1.0f);
                const float scaled = f * 255.0f;  // single precision, as Mesa's _mesa_float_to_unorm
                out[i] = uint8_t(std::nearbyint(scaled));
            }
            return;
        case 0x8032: fields(at[0], {{5, 3}, {2, 3}, {0, 2}}); return;
        case 0x8362: fields(at[0], {{0, 3}, {3, 3}, {6, 2}}); return;
        case 0x8363: fields(le16(0), {{11, 5}, {5, 6}, {0, 5}}); return;
        case 0x8364: fields(le16(0), {{0, 5}, {5, 6}, {11, 5}}); return;
        case 0x8033: fields(le16(0), {{12, 4}, {8, 4}, {4, 4}, {0, 4}}); return;
        case 0x8365: fields(le16(0), {{0, 4}, {4, 4}, {8, 4}, {12, 4}}); return;
        case 0x8034: fields(le16(0), {{11, 5}, {6, 5}, {1, 5}, {0, 1}}); return;
        case 0x8366: fields(le16(0), {{0, 5}, {5, 5}, {10, 5}, {15, 1}}); return;
        case 0x8035: fields(le32(0), {{24, 8}, {16, 8}, {8, 8}, {0, 8}}); return;   // the first in the high byte
        case 0x8367: fields(le32(0), {{0, 8}, {8, 8}, {16, 8}, {24, 8}}); return;   // the bytes' own order
        case 0x8036: fields(le32(0), {{22, 10}, {12, 10}, {2, 10}, {0, 2}}); return;
        case 0x8368: fields(le32(0), {{0, 10}, {10, 10}, {20, 10}, {30, 2}}); return;
        default: return;
    }
}

// Components per pixel of an unpack format (GL 2.1 table 3.6); 0 for formats lampa refuses (RED, GREEN, BLUE).
int formatComponents(PixelFormat format) {
    switch (format) {
        case PixelFormat::Alpha: case PixelFormat::Luminance: return 1;
        case PixelFormat::LuminanceAlpha: return 2;
        case PixelFormat::Rgb: case PixelFormat::Bgr: return 3;
        case PixelFormat::Rgba: case PixelFormat::Bgra: return 4;
        case PixelFormat::Red: case PixelFormat::Green: case PixelFormat::Blue: break;
    }
    return 0;
}

}  // namespace

void GlTextures::fail(const trace::Call& call, const std::string& what) const {
    // The importer's one rule (refusal.h): "not supported" may be skipped, malformed input never.
    refuse(trace_ + ": call " + std::to_string(call.no) + " " + call.name() + ": " + what, what);
}

void GlTextures::charge(const trace::Call& call, uint64_t bytes) {
    if (bytes > maxHeldBytes_ - std::min(heldBytes_, maxHeldBytes_))
        fail(call, std::to_string(heldBytes_ + bytes) + " bytes of texels held, " + overBudget_);
}

// GL 1.4 section 3.8.8 (GL_GENERATE_MIPMAP): a change to the base level's texels recomputes every level below it,
// "derived from the base level array"; the filter is the implementation's. Mesa 22.3's st_generate_mipmap on
// llvmpipe blits each level from the one above with a linear filter (util_gen_mipmap), whose weights halving an
// even size are exactly 1/2: measured with glGetTexImage of every level (RGBA, RGB, ALPHA, LUMINANCE,
// LUMINANCE_ALPHA; 8x8 to 64x32, 1-texel rows and columns included), each texel is the rounded mean of the rounded
// means of its two horizontal pairs, ((a + b + 1) / 2 + (c + d + 1) / 2 + 1) / 2, in every channel — not lampa's
// box filter, (a + b + c + d + 2) / 4 (24 of 256 channels of an 8x8 level differ). An odd size above 1 is halved
// with other weights (5x3: 8 channels off by up to 78), which are not reproduced: refused by name.
void GlTextures::generateMipmaps(const trace::Call& call, Object& o) {
    o.unreproducedMipmaps.clear();
    o.built.reset();
    if (o.levels.count(0) == 0) return;
    // A level kept in 4 bits a component is derived exactly as above, then kept in 4 bits (RGBA4: every level of a
    // 32x16 image measured); in 5, 3, 2 or 1 bits the blit's levels differ (RGB5: 25 of 2,048 channels of level 1,
    // R3_G3_B2: 44; rounding the mean of the pairs, or the float mean, to those bits gives 24-47): not reproduced.
    const StoredBits& b = o.levels.at(0).bits;
    for (const uint8_t n : {b.r, b.g, b.b, b.a})
        if (n != 8 && n != 4) {
            o.unreproducedMipmaps = "GL_GENERATE_MIPMAP of a texture kept in " + std::to_string(n) +
                                    " bits a component (call " + std::to_string(call.no) +
                                    "): Mesa's blit rounds its levels otherwise: not supported";
            return;
        }
    for (int level = 1; level <= kMaxLevel; ++level) {
        const TexImage& src = o.levels.at(level - 1);
        if (src.width <= 1 && src.height <= 1) break;
        if ((src.width > 1 && src.width % 2 != 0) || (src.height > 1 && src.height % 2 != 0)) {
            // Refused when a mipmapped draw samples them (a texture drawn without a mipmap filter never reads them).
            o.unreproducedMipmaps = "GL_GENERATE_MIPMAP of a " + std::to_string(src.width) + "x" +
                                    std::to_string(src.height) + " level at call " + std::to_string(call.no) +
                                    ": Mesa's blit halves an odd size with weights lampa does not reproduce: not supported";
            return;
        }
        TexImage next;
        next.width = std::max(1u, src.width / 2);
        next.height = std::max(1u, src.height / 2);
        next.baseFormat = src.baseFormat;
        next.bits = src.bits;
        const TexImage* old = o.levels.count(level) ? &o.levels.at(level) : nullptr;
        const uint64_t bytes = uint64_t(next.width) * next.height * 4;
        charge(call, bytes);
        next.rgba.resize(size_t(bytes));
        auto at = [&](uint32_t x, uint32_t y, int c) -> unsigned {
            return src.rgba[(size_t(std::min(y, src.height - 1)) * src.width + std::min(x, src.width - 1)) * 4 + size_t(c)];
        };
        for (uint32_t y = 0; y < next.height; ++y)
            for (uint32_t x = 0; x < next.width; ++x)
                for (int c = 0; c < 4; ++c) {
                    const unsigned top = (at(2 * x, 2 * y, c) + at(2 * x + 1, 2 * y, c) + 1) / 2;
                    const unsigned bottom = (at(2 * x, 2 * y + 1, c) + at(2 * x + 1, 2 * y + 1, c) + 1) / 2;
                    next.rgba[(size_t(y) * next.width + x) * 4 + size_t(c)] = uint8_t((top + bottom + 1) / 2);
                }
        keepBits(next.rgba, next.bits);  // the blit writes into a level of the same format
        heldBytes_ += bytes;
        peakBytes_ = std::max(peakBytes_, heldBytes_);
        if (old) heldBytes_ -= old->rgba.size();
        o.levels[level] = std::move(next);
    }
}

// glGenerateMipmap (GL 3.0 section 3.8.8; EXT_framebuffer_object): the same derivation as GL_GENERATE_MIPMAP's,
// once, from level 0 as it is (Mesa's _mesa_generate_mipmap -> st_generate_mipmap, the same blit).
void GlTextures::generateMipmap(const trace::Call& call) {
    generateMipmaps(call, boundFor(call));
}

void GlTextures::bindTexture(const trace::Call& call) {
    // GL 2.1 section 3.8.12: binding an unused name creates a texture object with the default state.
    const uint64_t target = uintArg(call, 0);
    const bool oneD = isTarget(target, TexTarget::Texture1D);
    if (!oneD && !isTarget(target, TexTarget::Texture2D)) fail(call, enumName<TexTarget>(call.args[0], target) + ": not supported");
    (oneD ? unit().bound1D : unit().bound) = uintArg(call, 1);
    objects_[uintArg(call, 1)];
}

GlTextures::Object& GlTextures::boundFor(const trace::Call& call) {
    const uint64_t target = uintArg(call, 0);
    if (isTarget(target, TexTarget::Texture1D)) return objects_[unit().bound1D];
    if (!isTarget(target, TexTarget::Texture2D)) fail(call, enumName<TexTarget>(call.args[0], target) + ": not supported");
    return bound();
}

void GlTextures::deleteTextures(const trace::Call& call) {
    // glDeleteTextures(n, names): the objects go (0 is ignored); a bound one reverts the binding to 0.
    if (call.args.size() < 2) throw std::bad_variant_access();
    if (call.args[1].kind() != trace::ValueKind::Array) return;  // NULL names: nothing deleted
    for (const trace::Value& v : call.args[1].asArray()) {
        const uint64_t name = v.toUInt();
        if (name == 0) continue;
        if (const auto it = objects_.find(name); it != objects_.end())
            for (const auto& [level, img] : it->second.levels) heldBytes_ -= img.rgba.size();
        objects_.erase(name);
        for (Unit& u : units_) {  // every unit's binding of it reverts to 0
            if (u.bound == name) u.bound = 0;
            if (u.bound1D == name) u.bound1D = 0;
        }
    }
}

void GlTextures::pixelStore(const trace::Call& call, bool floatForm) {
    // GL 2.1 section 3.6.1, table 3.1: only the unpack state that reads a 2D image matters; the pack state,
    // byte swapping (unsigned bytes have no byte order) and 3D image state change nothing; LSB-first orders a
    // bitmap's bits (glBitmap).
    const uint64_t pname = uintArg(call, 0);
    const double v = scalarArg(call, 1);
    if (!(v >= 0)) fail(call, "a negative value (GL_INVALID_VALUE)");
    // The parameter is a GLint (glPixelStoref's is converted to one): a larger value names no unpack state, and
    // converting it would be undefined behaviour (found by the trace fuzzer).
    if (v > 2147483647.0) fail(call, "a value past GLint's range (GL_INVALID_VALUE)");
    const int64_t i = floatForm ? int64_t(v + 0.5) : int64_t(v);  // glPixelStoref rounds
    switch (pname) {
        case GL_UNPACK_ALIGNMENT:
            if (i != 1 && i != 2 && i != 4 && i != 8) fail(call, "an alignment other than 1, 2, 4 or 8 (GL_INVALID_VALUE)");
            unpack_.alignment = i;
            return;
        case GL_UNPACK_ROW_LENGTH: unpack_.rowLength = i; return;
        case GL_UNPACK_SKIP_ROWS: unpack_.skipRows = i; return;
        case GL_UNPACK_SKIP_PIXELS: unpack_.skipPixels = i; return;
        case GL_UNPACK_LSB_FIRST: unpack_.lsbFirst = i != 0; return;
        default: return;
    }
}

TexImage GlTextures::unpack(const trace::Call& call) {
    // glTexImage2D(target, level, internalformat, width, height, border, format, type, pixels); glTexImage1D the
    // same without height: a W x 1 image, unpacked as a 2-D image of one row (GL 2.1 section 3.8.2).
    const bool oneD = call.name() == "glTexImage1D";
    const size_t at = oneD ? 1 : 0;  // the arguments from height on sit one place earlier
    const uint64_t internal = uintArg(call, 2);
    const int64_t w = call.args.at(3).toSInt(), h = oneD ? 1 : call.args.at(4).toSInt(), border = call.args.at(5 - at).toSInt();
    if (w < 0 || h < 0 || w > kMaxTextureSize || h > kMaxTextureSize)
        fail(call, "a size outside [0, 16384] (GL_INVALID_VALUE)");
    if (border != 0) fail(call, "a texture border: not supported");
    TexImage img;
    const std::optional<InternalFormat> base = baseInternalFormat(internal);
    if (!base) fail(call, "internal format " + enumName<InternalFormat>(call.args[2], internal) + ": not supported");
    img.baseFormat = *base;
    img.width = uint32_t(w);
    img.height = uint32_t(h);
    img.bits = storedBits(internal);
    img.rgba = texels(call, uint32_t(w), uint32_t(h), 6 - at, *base, img.bits);
    return img;
}

std::vector<uint8_t> GlTextures::texels(const trace::Call& call, uint32_t w, uint32_t h, size_t formatArg, InternalFormat base,
                                        const StoredBits& kept) {
    const uint64_t format = uintArg(call, formatArg), type = uintArg(call, formatArg + 1);
    const std::optional<PixelFormat> pf = enumFromGl<PixelFormat>(format);
    const int n = pf ? formatComponents(*pf) : 0;
    if (!n) fail(call, "format " + enumName<PixelFormat>(call.args[formatArg], format) + ": not supported");
    // The group's bytes and its components as 8 bits (pixelGroup, decodeGroup above); a packed type needs a format
    // of its own component count (GL 2.1 table 3.8, else GL_INVALID_OPERATION).
    const std::optional<PixelGroup> group = pixelGroup(type, n);
    if (!group) fail(call, "type " + enumName<DataType>(call.args[formatArg + 1], type) + ": not supported");
    if (group->packedComponents != 0 && group->packedComponents != n)
        fail(call, "a packed type with a format of other than " + std::to_string(group->packedComponents) +
                       " components (GL_INVALID_OPERATION)");
    if (group->packedComponents == 3 && *pf != PixelFormat::Rgb)
        fail(call, "a 3-component packed type with " + enumName<PixelFormat>(call.args[formatArg], format) + ": not supported");
    // Kept in fewer bits (storedBits): measured from unsigned bytes only (another type's conversion may round once).
    const bool bytes = type == kUnsignedByte || type == 0x8035 || type == 0x8367;  // also 8_8_8_8 and its _REV
    if (!bytes && (kept.r < 8 || kept.g < 8 || kept.b < 8 || kept.a < 8))
        fail(call, "type " + enumName<DataType>(call.args[formatArg + 1], type) +
                       " into a texture kept in fewer than 8 bits a component: not supported");
    std::vector<uint8_t> out;
    if (w == 0 || h == 0) return out;
    const size_t pixelsArg = formatArg + 2;
    if (call.args.size() <= pixelsArg || call.args[pixelsArg].kind() != trace::ValueKind::Blob) {
        // glTexImage2D without pixels (a null pointer): GL leaves the texels undefined; llvmpipe's texture memory
        // is zeroed (measured with glGetTexImage after dirtied allocations, 8x8 and 256x256: every byte 0), so
        // each texel is (0, 0, 0, 0) in the base format's components (below). A glTexSubImage2D may fill it.
        if (call.name() != "glTexImage2D" && call.name() != "glTexImage1D") fail(call, "no pixels: not supported");
        charge(call, uint64_t(w) * uint64_t(h) * 4);
        out.resize(size_t(w) * size_t(h) * 4);
        for (size_t i = 0; i < out.size(); i += 4) expand(&out[i], base, 0, 0, 0, 0);
        return out;
    }
    const std::vector<uint8_t>& blob = call.args[pixelsArg].asBlob();
    // GL 2.1 section 3.6.4 "Unpacking": a row holds rowLength (or width) groups of n unsigned bytes, padded to
    // a multiple of the alignment; the image starts skipRows rows and skipPixels groups into the memory. The
    // bytes the declared size reads are checked against the blob before anything is allocated: a 16384x16384
    // image with a 16-byte blob is refused here, not after 1 GiB of texels.
    const uint64_t rowGroups = uint64_t(unpack_.rowLength > 0 ? unpack_.rowLength : w);
    const uint64_t a = uint64_t(unpack_.alignment);
    // Rows of elements of size s pad to the alignment when s < a; when s >= a a row of whole elements is already a
    // multiple of a (s and a are powers of two): one formula for both (GL 2.1 equation 3.13).
    const uint64_t g = group->bytes;
    const uint64_t stride = (rowGroups * g + a - 1) / a * a;
    const uint64_t start = uint64_t(unpack_.skipRows) * stride + uint64_t(unpack_.skipPixels) * g;
    const uint64_t end = start + uint64_t(h - 1) * stride + uint64_t(w) * g;
    if (unpack_.skipRows > kMaxTextureSize * 64 || unpack_.skipPixels > kMaxTextureSize * 64 ||
        unpack_.rowLength > kMaxTextureSize * 64 || end > blob.size())
        fail(call, "the pixels blob holds " + std::to_string(blob.size()) + " bytes, the unpack state reads " +
                       std::to_string(end));
    charge(call, uint64_t(w) * uint64_t(h) * 4);  // RGBA8
    out.resize(size_t(w) * size_t(h) * 4);
    for (uint64_t y = 0; y < uint64_t(h); ++y) {
        for (uint64_t x = 0; x < uint64_t(w); ++x) {
            uint8_t p[4];
            decodeGroup(type, blob.data() + start + y * stride + x * g, n, p);
            // "Conversion to RGB" and the group's RGBA (GL 2.1 sections 3.6.4-3.6.5, table 3.6): missing
            // colour components are 0 and a missing alpha 1; luminance L gives R = G = B = L.
            uint8_t r = 0, g = 0, b = 0, al = 255;
            switch (*pf) {
                case PixelFormat::Alpha: al = p[0]; break;
                case PixelFormat::Luminance: r = g = b = p[0]; break;
                case PixelFormat::LuminanceAlpha: r = g = b = p[0]; al = p[1]; break;
                case PixelFormat::Rgb: r = p[0]; g = p[1]; b = p[2]; break;
                case PixelFormat::Bgr: r = p[2]; g = p[1]; b = p[0]; break;
                case PixelFormat::Rgba: r = p[0]; g = p[1]; b = p[2]; al = p[3]; break;
                default: r = p[2]; g = p[1]; b = p[0]; al = p[3]; break;  // GL_BGRA
            }
            // The base internal format keeps some of them (table 3.15: L and I from R); GL_MODULATE (table 3.22)
            // then multiplies by the kept ones only. lampa modulates by RGBA, so a component the format lacks
            // is 255 (x * 1.0 is exact): ALPHA (1, 1, 1, A), LUMINANCE (L, L, L, 1), LUMINANCE_ALPHA (L, L, L,
            // A), INTENSITY (I, I, I, I), RGB (R, G, B, 1).
            expand(out.data() + (y * uint64_t(w) + x) * 4, base, r, g, b, al);
        }
    }
    keepBits(out, kept);  // (the zeroed texels above need none: 0 and 255 keep in any number of bits)
    return out;
}


// The base internal format keeps some of a group's components (GL 2.1 table 3.15: L and I from R); GL_MODULATE
// (table 3.22) then multiplies by the kept ones only. lampa modulates by RGBA, so a component the format lacks is
// 255 (x * 1.0 is exact): ALPHA (1, 1, 1, A), LUMINANCE (L, L, L, 1), LUMINANCE_ALPHA (L, L, L, A), INTENSITY
// (I, I, I, I), RGB (R, G, B, 1); the other environments read Texture::baseFormat for the missing ones.
std::vector<uint8_t> GlTextures::drawPixelsImage(const trace::Call& call, uint32_t w, uint32_t h) {
    if (call.args.size() < 5 || call.args[4].kind() != trace::ValueKind::Blob) fail(call, "no pixels: not supported");
    std::vector<uint8_t> rgba = texels(call, w, h, 2, InternalFormat::Rgba, StoredBits{});
    // texels() checked it against the texel budget (charge holds nothing); the frame's pixel rectangles are bounded apart.
    return rgba;
}

void GlTextures::expand(uint8_t* o, InternalFormat base, uint8_t r, uint8_t g, uint8_t b, uint8_t al) {
    switch (base) {
        case InternalFormat::Alpha: o[0] = o[1] = o[2] = 255; o[3] = al; break;
        case InternalFormat::Luminance: o[0] = o[1] = o[2] = r; o[3] = 255; break;
        case InternalFormat::LuminanceAlpha: o[0] = o[1] = o[2] = r; o[3] = al; break;
        case InternalFormat::Intensity: o[0] = o[1] = o[2] = o[3] = r; break;
        case InternalFormat::Rgb: o[0] = r; o[1] = g; o[2] = b; o[3] = 255; break;
        default: o[0] = r; o[1] = g; o[2] = b; o[3] = al; break;  // RGBA
    }
}

// glTexSubImage2D(target, level, xoffset, yoffset, width, height, format, type, pixels) (GL 2.1 section 3.8.2): the
// rectangle of an existing level replaced, its texels converted as glTexImage2D's to the level's base format.
void GlTextures::texSubImage(const trace::Call& call) {
    const uint64_t target = uintArg(call, 0);
    if (!isTarget(target, TexTarget::Texture2D)) fail(call, enumName<TexTarget>(call.args[0], target) + ": not supported");
    const int64_t level = call.args.at(1).toSInt();
    Object& o = bound();
    const auto it = o.levels.find(int(level));
    if (level < 0 || level > kMaxLevel || it == o.levels.end()) fail(call, "a level the texture does not have (GL_INVALID_OPERATION)");
    TexImage& l = it->second;
    const int64_t x0 = call.args.at(2).toSInt(), y0 = call.args.at(3).toSInt();
    const int64_t w = call.args.at(4).toSInt(), h = call.args.at(5).toSInt();
    if (w < 0 || h < 0 || x0 < 0 || y0 < 0 || x0 + w > int64_t(l.width) || y0 + h > int64_t(l.height))
        fail(call, "a rectangle outside the level (GL_INVALID_VALUE)");
    if (level == 0 && !o.copies.empty())
        fail(call, "glTexSubImage2D over texels copied from the framebuffer (call " + std::to_string(o.copies.front()->call) +
                       "): not supported");
    const std::vector<uint8_t> sub = texels(call, uint32_t(w), uint32_t(h), 6, l.baseFormat, l.bits);
    for (int64_t y = 0; y < h; ++y)
        std::copy_n(sub.data() + size_t(y * w) * 4, size_t(w) * 4, l.rgba.data() + (size_t(y0 + y) * l.width + size_t(x0)) * 4);
    o.built.reset();
    if (level == 0 && o.generateMipmap) generateMipmaps(call, o);
}

void GlTextures::compile(const trace::Call& call) {
    const uint64_t target = uintArg(call, 0);
    if (isProxy(target)) return;  // Mesa executes proxy uploads at once (they only query)
    TexImage img = unpack(call);
    heldBytes_ += img.rgba.size();
    peakBytes_ = std::max(peakBytes_, heldBytes_);
    compiled_[call.no] = std::move(img);
}

void GlTextures::forget(const std::vector<trace::Call>& calls) {
    for (const trace::Call& c : calls)
        if (const auto it = compiled_.find(c.no); it != compiled_.end()) {
            heldBytes_ -= it->second.rgba.size();
            compiled_.erase(it);
        }
}

void GlTextures::texImage(const trace::Call& call) {
    const uint64_t target = uintArg(call, 0);
    // GL 2.1 section 3.8.1: a proxy target only checks whether the image would fit; no texture changes.
    if (isProxy(target)) return;
    const bool oneD = call.name() == "glTexImage1D";
    if (!isTarget(target, oneD ? TexTarget::Texture1D : TexTarget::Texture2D))
        fail(call, enumName<TexTarget>(call.args[0], target) + ": not supported");
    const int64_t level = call.args.at(1).toSInt();
    if (level < 0 || level > kMaxLevel) fail(call, "a level outside [0, 14] (GL_INVALID_VALUE)");
    const auto it = compiled_.find(call.no);
    if (it != compiled_.end()) charge(call, it->second.rgba.size());  // a copy of the list's image
    TexImage img = it != compiled_.end() ? it->second : unpack(call);
    Object& o = oneD ? objects_[unit().bound1D] : bound();
    TexImage& slot = o.levels[int(level)];
    heldBytes_ += img.rgba.size();
    peakBytes_ = std::max(peakBytes_, heldBytes_);
    heldBytes_ -= slot.rgba.size();
    slot = std::move(img);
    o.built.reset();
    if (level == 0) {  // the copied texels are gone
        o.copies.clear();
        o.earlierCopy = 0;
    }
    if (level == 0 && o.generateMipmap) generateMipmaps(call, o);
}

// glCopyTexImage2D(target, level, internalformat, x, y, width, height, border) and glCopyTexSubImage2D(target,
// level, xoffset, yoffset, x, y, width, height) (GL 2.1 section 3.8.2): the colour buffer's pixels, converted
// to the base internal format as glTexImage2D converts RGBA (table 3.15: L and I take R; measured on Mesa 22.3
// with glGetTexImage: RGBA (51, 102, 153, 204) gives L 51, I 51, LA 51/204). glCopyTexImage2D defines level 0 (its
// texels zeros until the copy runs), glCopyTexSubImage2D writes into it. The copy itself runs in the scene,
// before the next draw (FramebufferCopy); the texels here stay zeros (or the image's) and only the renderers
// see the copied ones. Level 0 only, internal formats of 8 bits; the box's pixels outside the framebuffer are
// undefined in GL and both renderers leave those texels.
std::shared_ptr<FramebufferCopy> GlTextures::copyTexImage(const trace::Call& call, bool alphaKept) {
    const bool sub = call.name() == "glCopyTexSubImage2D";
    const uint64_t target = uintArg(call, 0);
    if (!isTarget(target, TexTarget::Texture2D)) fail(call, enumName<TexTarget>(call.args[0], target) + ": not supported");
    const int64_t level = call.args.at(1).toSInt();
    if (level != 0) fail(call, "a copy into level " + std::to_string(level) + ": not supported (level 0 only)");
    Object& o = bound();
    auto copy = std::make_shared<FramebufferCopy>();
    copy->call = call.no;
    const size_t box = sub ? 4 : 3;  // x, y, width, height
    copy->box = glm::ivec4(int(call.args.at(box).toSInt()), int(call.args.at(box + 1).toSInt()),
                           int(std::clamp<int64_t>(call.args.at(box + 2).toSInt(), -1, kMaxTextureSize + 1)),
                           int(std::clamp<int64_t>(call.args.at(box + 3).toSInt(), -1, kMaxTextureSize + 1)));
    if (copy->box.z < 0 || copy->box.w < 0 || copy->box.z > kMaxTextureSize || copy->box.w > kMaxTextureSize)
        fail(call, "a size outside [0, 16384] (GL_INVALID_VALUE)");
    if (copy->box.x < 0 || copy->box.y < 0 || copy->box.x > kMaxTextureSize || copy->box.y > kMaxTextureSize)
        fail(call, "a box outside the window (its pixels are undefined): not supported");
    if (!sub) {
        if (call.args.at(7).toSInt() != 0) fail(call, "a texture border: not supported");
        const uint64_t internal = uintArg(call, 2);
        const std::optional<InternalFormat> base = baseInternalFormat(internal);
        // glCopyTexImage2D takes no component count (1-4) for a format: GL_INVALID_ENUM.
        if (!base || internal <= 4) fail(call, "internal format " + enumName<InternalFormat>(call.args[2], internal) + ": not supported");
        const StoredBits bits = storedBits(internal);
        if (bits.r < 8 || bits.g < 8 || bits.b < 8 || bits.a < 8)
            fail(call, "internal format " + enumName<InternalFormat>(call.args[2], internal) + " (kept in fewer bits): not supported");
        TexImage img;
        img.baseFormat = *base;
        img.width = uint32_t(copy->box.z);
        img.height = uint32_t(copy->box.w);
        charge(call, uint64_t(img.width) * img.height * 4);
        img.rgba.resize(size_t(img.width) * img.height * 4);
        for (size_t i = 0; i < img.rgba.size(); i += 4) expand(&img.rgba[i], *base, 0, 0, 0, 0);
        TexImage& slot = o.levels[0];
        heldBytes_ += img.rgba.size();
        peakBytes_ = std::max(peakBytes_, heldBytes_);
        heldBytes_ -= slot.rgba.size();
        slot = std::move(img);
        o.copies.clear();
        o.earlierCopy = 0;
    } else {
        const auto it = o.levels.find(0);
        if (it == o.levels.end()) fail(call, "a level the texture does not have (GL_INVALID_OPERATION)");
        copy->offset = glm::ivec2(int(std::clamp<int64_t>(call.args.at(2).toSInt(), -1, kMaxTextureSize + 1)),
                                  int(std::clamp<int64_t>(call.args.at(3).toSInt(), -1, kMaxTextureSize + 1)));
        if (copy->offset.x < 0 || copy->offset.y < 0 || int64_t(copy->offset.x) + copy->box.z > int64_t(it->second.width) ||
            int64_t(copy->offset.y) + copy->box.w > int64_t(it->second.height))
            fail(call, "a rectangle outside the level (GL_INVALID_VALUE)");
        if (it->second.bits.r < 8 || it->second.bits.g < 8 || it->second.bits.b < 8 || it->second.bits.a < 8)
            fail(call, "a copy into a texture kept in fewer bits: not supported");
        // A copy of the whole level leaves nothing of an earlier frame's copy.
        if (copy->box.z == int(it->second.width) && copy->box.w == int(it->second.height)) o.earlierCopy = 0;
    }
    const TexImage& l = o.levels.at(0);
    if (hasAlpha(l.baseFormat) && !alphaKept)
        fail(call, "a copy of alpha from a colour buffer whose alpha bits the trace does not give (or which has none): "
                   "not supported");
    if (o.generateMipmap) o.unreproducedMipmaps = "mip levels GL_GENERATE_MIPMAP derived from texels copied from the framebuffer: not supported";
    o.built.reset();
    if (copy->box.z == 0 || copy->box.w == 0) return nullptr;
    o.copies.push_back(copy);
    return copy;
}

void GlTextures::endFrame() {
    for (auto& [name, o] : objects_) {
        if (!o.copies.empty() && o.earlierCopy == 0) o.earlierCopy = o.copies.front()->call;
        o.copies.clear();
    }
}

void GlTextures::texParameter(const trace::Call& call) {
    const uint64_t pname = uintArg(call, 1);
    Object& o = boundFor(call);  // GL_TEXTURE_2D or GL_TEXTURE_1D
    const double v = scalarArg(call, 2);
    const uint64_t e = enumOfNumber(v);
    // The draw's texture is built again only where a parameter changes (below): a program setting the same ones
    // before every draw (xscreensaver gibson: 1,408 glTexParameteri a run) built, and held, a copy each time.
    const auto sampler = [](const Object& x) {
        return std::tuple(x.minFilter, x.magFilter, x.wrapS, x.wrapT, x.lodBias, x.maxAnisotropy, x.levelRange, x.customBorder);
    };
    const auto before = sampler(o);
    switch (pname) {
        // GL 2.1 section 3.8.4: a value outside the parameter's table is GL_INVALID_ENUM.
        case GL_TEXTURE_MIN_FILTER: {
            const std::optional<TexMinFilter> f = enumFromGl<TexMinFilter>(e);
            if (!f) fail(call, "not a minification filter (GL_INVALID_ENUM)");
            o.minFilter = *f;
            break;
        }
        case GL_TEXTURE_MAG_FILTER: {
            const std::optional<TexFilter> f = enumFromGl<TexFilter>(e);
            if (!f) fail(call, "not a magnification filter (GL_INVALID_ENUM)");
            o.magFilter = *f;
            break;
        }
        case GL_TEXTURE_WRAP_S:
        case GL_TEXTURE_WRAP_T: {
            const std::optional<TexWrap> w = enumFromGl<TexWrap>(e);
            if (w == TexWrap::ClampToBorder) fail(call, "GL_CLAMP_TO_BORDER: not supported");
            if (!w) fail(call, "not a wrap mode (GL_INVALID_ENUM)");
            (pname == GL_TEXTURE_WRAP_S ? o.wrapS : o.wrapT) = *w;
            break;
        }
        case GL_TEXTURE_LOD_BIAS:  // the draw's sampler carries it (forDraw)
            if (!std::isfinite(v)) fail(call, "a GL_TEXTURE_LOD_BIAS that is not a finite number: not supported");
            o.lodBias = float(v);
            break;
        // GL 1.2 section 3.8.7 (table 3.19): a negative level is GL_INVALID_VALUE (no effect); forDraw draws the
        // range (the levels from the base one, the sampler's LOD clamp).
        case GL_TEXTURE_BASE_LEVEL:
        case GL_TEXTURE_MAX_LEVEL:
            if (!(v >= 0)) break;
            (pname == GL_TEXTURE_BASE_LEVEL ? o.levelRange.baseLevel : o.levelRange.maxLevel) = std::floor(v);
            break;
        case GL_TEXTURE_MIN_LOD:
        case GL_TEXTURE_MAX_LOD:
            if (std::isnan(v)) fail(call, "a LOD that is not a number: not supported");
            (pname == GL_TEXTURE_MIN_LOD ? o.levelRange.minLod : o.levelRange.maxLod) = v;
            break;
        // The border colour is sampled only by GL_CLAMP with a linear filter (drawn with GL's default border, so
        // forDraw refuses another) and GL_CLAMP_TO_BORDER (refused); priorities only steer residency.
        case GL_TEXTURE_BORDER_COLOR: {
            const trace::Value& a = call.args.at(2);
            if (a.kind() != trace::ValueKind::Array || a.asArray().size() < 4) break;  // no colour: GL_INVALID_ENUM
            bool custom = false;
            for (size_t i = 0; i < 4; ++i) custom = custom || a.asArray()[i].toDouble() != 0;
            o.customBorder = custom;
            break;
        }
        case GL_TEXTURE_PRIORITY: break;
        // EXT_texture_filter_anisotropic: below 1 is GL_INVALID_VALUE (no effect); kept for forDraw, which
        // refuses a drawn texture with more than 1 (xscreensaver's texfont sets it on the default texture
        // and draws its glyph textures without).
        case GL_TEXTURE_MAX_ANISOTROPY_EXT:
            if (!(v >= 1)) break;
            o.maxAnisotropy = float(v);
            break;
        case GL_GENERATE_MIPMAP:  // takes effect at the next change of level 0 (generateMipmaps)
            o.generateMipmap = v != 0;
            break;
        default: fail(call, argName(call.args[1], pname) + ": not supported");
    }
    if (sampler(o) != before) o.built.reset();
}

// GL 1.3 GL_COMBINE's parameters (GL 2.1 section 3.8.13, tables 3.24-3.25): the functions (DOT3 for RGB only), the
// sources (GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS; GL_TEXTUREn of ARB_texture_env_crossbar
// refused), the operands (SRC_ALPHA and ONE_MINUS_SRC_ALPHA only for alpha), the scales 1, 2 or 4. A value GL
// rejects (GL_INVALID_ENUM, GL_INVALID_VALUE) is refused by name. Whether `pname` is one of them.
bool GlTextures::combineParameter(const trace::Call& call, uint64_t pname) {
    CombineState& k = unit().env.combine;
    const double v = scalarArg(call, 2);
    if (pname == GL_RGB_SCALE || pname == GL_ALPHA_SCALE) {
        if (v != 1 && v != 2 && v != 4) fail(call, "a scale other than 1, 2 or 4 (GL_INVALID_VALUE)");
        (pname == GL_RGB_SCALE ? k.rgbScale : k.alphaScale) = float(v);
        return true;
    }
    const uint64_t value = enumOfNumber(v);
    const auto bad = [&](const char* what) {
        const char* name = glName(uint32_t(value));
        fail(call, (name ? std::string("GL_") + name : argName(call.args[2], value)) + ": not " + what + " (GL_INVALID_ENUM)");
    };
    if (pname == GL_COMBINE_RGB || pname == GL_COMBINE_ALPHA) {
        const std::optional<CombineFunc> f = value == UINT64_MAX ? std::nullopt : enumFromGl<CombineFunc>(value);
        const bool rgb = pname == GL_COMBINE_RGB;
        if (!f || (!rgb && (*f == CombineFunc::Dot3Rgb || *f == CombineFunc::Dot3Rgba))) bad(rgb ? "a GL_COMBINE_RGB function" : "a GL_COMBINE_ALPHA function");
        (rgb ? k.rgb : k.alpha) = *f;
        return true;
    }
    if (pname >= GL_SOURCE0_RGB && pname <= GL_SOURCE2_ALPHA && (pname <= GL_SOURCE2_RGB || pname >= GL_SOURCE0_ALPHA)) {
        const std::optional<CombineSource> src = value == UINT64_MAX ? std::nullopt : enumFromGl<CombineSource>(value);
        if (!src) {
            if (value >= 0x84C0 && value <= 0x84DF) fail(call, "GL_TEXTUREn as a combiner source (ARB_texture_env_crossbar): not supported");
            bad("a combiner source");
        }
        const bool rgb = pname <= GL_SOURCE2_RGB;
        (rgb ? k.rgbSource : k.alphaSource)[size_t(pname - (rgb ? GL_SOURCE0_RGB : GL_SOURCE0_ALPHA))] = *src;
        return true;
    }
    if (pname >= GL_OPERAND0_RGB && pname <= GL_OPERAND2_ALPHA && (pname <= GL_OPERAND2_RGB || pname >= GL_OPERAND0_ALPHA)) {
        const std::optional<CombineOperand> op = value == UINT64_MAX ? std::nullopt : enumFromGl<CombineOperand>(value);
        const bool rgb = pname <= GL_OPERAND2_RGB;
        if (!op || (!rgb && (*op == CombineOperand::SrcColor || *op == CombineOperand::OneMinusSrcColor)))
            bad(rgb ? "an RGB operand" : "an alpha operand");
        (rgb ? k.rgbOperand : k.alphaOperand)[size_t(pname - (rgb ? GL_OPERAND0_RGB : GL_OPERAND0_ALPHA))] = *op;
        return true;
    }
    return false;
}

void GlTextures::texEnv(const trace::Call& call) {
    const uint64_t target = uintArg(call, 0), pname = uintArg(call, 1);
    // GL 1.4 section 3.8.8: the unit's own bias, glTexEnv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, b), is
    // added to the texture object's (forDraw).
    if (target == GL_TEXTURE_FILTER_CONTROL && pname == GL_TEXTURE_LOD_BIAS) {
        const double v = scalarArg(call, 2);
        if (!std::isfinite(v)) fail(call, "a GL_TEXTURE_LOD_BIAS that is not a finite number: not supported");
        unit().lodBias = float(v);  // a texture built with another unit bias is built again (forDraw)
        return;
    }
    if (target == GL_TEXTURE_ENV && combineParameter(call, pname)) return;
    if (target != GL_TEXTURE_ENV || (pname != GL_TEXTURE_ENV_MODE && pname != GL_TEXTURE_ENV_COLOR))
        fail(call, argName(call.args[0], target) + " " + argName(call.args[1], pname) + ": not supported");
    if (pname == GL_TEXTURE_ENV_COLOR) {
        // glTexEnv{f,i}v: four components, clamped to [0, 1] (GL 2.1 section 3.8.13); GL_BLEND reads it.
        const trace::Value& a = call.args.at(2);
        if (a.kind() != trace::ValueKind::Array || a.asArray().size() < 4) fail(call, "GL_TEXTURE_ENV_COLOR without 4 values (GL_INVALID_ENUM)");
        const bool integer = a.asArray()[0].kind() != trace::ValueKind::Float && a.asArray()[0].kind() != trace::ValueKind::Double;
        if (integer) fail(call, "an integer GL_TEXTURE_ENV_COLOR: not supported");
        for (int i = 0; i < 4; ++i) unit().env.color[i] = std::clamp(float(a.asArray()[size_t(i)].toDouble()), 0.0f, 1.0f);
        return;
    }
    // The mode (table 3.22): every mode is kept; the draw refuses what lampa does not draw (texEnvProblem).
    const uint64_t mode = enumOfNumber(scalarArg(call, 2));
    const std::optional<TexEnvMode> m = mode == UINT64_MAX ? std::nullopt : enumFromGl<TexEnvMode>(mode);
    if (!m) fail(call, "not a texture environment mode (GL_INVALID_ENUM)");
    unit().env.mode = *m;
}

std::shared_ptr<const Texture> GlTextures::forDraw(const trace::Call& call, size_t u) {
    // GL 2.1 section 3.8.16: GL_TEXTURE_2D on samples the 2-D texture, else GL_TEXTURE_1D on the 1-D one.
    const Unit& unit = units_.at(u);
    if (!unit.enabled && !unit.enabled1D) return nullptr;
    const bool oneD = samplesOneD(u);
    const uint64_t name = oneD ? unit.bound1D : unit.bound;
    const float unitBias = unit.lodBias;
    const auto found = objects_.find(name);
    if (found == objects_.end()) return nullptr;
    Object& o = found->second;
    const std::string which = "texture " + std::to_string(name);
    // GL 2.1 section 3.8.10 "Texture Completeness" with GL 1.2's level range: the base level (GL_TEXTURE_BASE_LEVEL)
    // has texels; with a mipmap filter every level from it down to 1x1 or to GL_TEXTURE_MAX_LEVEL exists with halved
    // sizes and the same format. An incomplete texture disables texturing (3.8.16).
    const LevelRange& range = o.levelRange;
    if (range.baseLevel != std::floor(range.baseLevel) || range.maxLevel != std::floor(range.maxLevel))
        fail(call, which + ": a level range that is not whole numbers: not supported");
    const int baseLevel = int(std::clamp(range.baseLevel, 0.0, 1000.0));
    const auto base = o.levels.find(baseLevel);
    if (base == o.levels.end() || base->second.width == 0 || base->second.height == 0 || range.maxLevel < baseLevel) return nullptr;
    const TexImage& b = base->second;
    // The sampler the draw gets: GL's filters (table 3.20 splits the minification filter), the wraps below.
    TexSampler sampler;
    sampler.mag = o.magFilter;
    setMinFilter(sampler, o.minFilter);
    const bool mipmapped = sampler.mipmapped;
    if (mipmapped && !o.unreproducedMipmaps.empty()) fail(call, which + ": " + o.unreproducedMipmaps);
    if (o.earlierCopy != 0)
        fail(call, which + ": texels copied from the framebuffer in an earlier frame (call " + std::to_string(o.earlierCopy) +
                       "), which the scene does not have: not supported");
    if (mipmapped && !o.copies.empty())
        fail(call, which + ": mip levels of a texture copied from the framebuffer (call " + std::to_string(o.copies.front()->call) +
                       "): not supported");
    // The levels drawn: from the base level to the 1x1 one or GL_TEXTURE_MAX_LEVEL (GL 1.2 section 3.8.8): the
    // scene's texture holds them from its level 0 (lambda is computed from the base level's size, as llvmpipe's
    // sampler view starts there), its chain stopping at the maximum level (1.2 texture "maxLevel").
    const double q = std::floor(std::log2(double(std::max(b.width, b.height))));
    const int lastLevel = mipmapped ? int(std::min(range.maxLevel, baseLevel + q)) : baseLevel;
    {
        auto num = [](double v) {
            char t[32];
            std::snprintf(t, sizeof t, "%g", v);
            return std::string(t);
        };
        // GL_TEXTURE_MIN_LOD / MAX_LOD clamp lambda (the sampler's minLod / maxLod, handed to llvmpipe as
        // Mesa's state tracker does: vk/textures.cpp); values GL's sampler could not hold are refused.
        if (!std::isfinite(range.minLod) || !std::isfinite(range.maxLod) || std::abs(range.minLod) > 1000 ||
            std::abs(range.maxLod) > 1000)
            fail(call, which + ": GL_TEXTURE_MIN_LOD " + num(range.minLod) + ", MAX_LOD " + num(range.maxLod) +
                           " outside [-1000, 1000]: not supported");
        // A maximum below the minimum (GL leaves the result undefined; measured: Mesa's llvmpipe does not draw it as
        // lavapipe draws the two swapped, 1,548 pixels of trace_textures ranges off): refused.
        if (range.maxLod < std::max(range.minLod, 0.0))
            fail(call, which + ": GL_TEXTURE_MAX_LOD " + num(range.maxLod) + " below MIN_LOD " + num(range.minLod) +
                           " (undefined in GL): not supported");
        if (baseLevel != 0 && (o.generateMipmap || !o.copies.empty()))
            fail(call, which + ": GL_TEXTURE_BASE_LEVEL " + std::to_string(baseLevel) +
                           " with generated mip levels or framebuffer copies (into level 0): not supported");
    }
    if (mipmapped) {
        uint32_t w = b.width, h = b.height;
        for (int level = baseLevel + 1; level <= lastLevel; ++level) {
            w = std::max(1u, w / 2);
            h = std::max(1u, h / 2);
            const auto l = o.levels.find(level);
            if (l == o.levels.end() || l->second.width != w || l->second.height != h ||
                l->second.baseFormat != b.baseFormat)
                return nullptr;
        }
    }
    sampler.maxAnisotropy = o.maxAnisotropy;  // EXT_texture_filter_anisotropic (1.2 sampler maxAnisotropy)
    sampler.minLod = float(range.minLod);      // GL 1.2 (1.2 sampler minLod, maxLod)
    sampler.maxLod = float(range.maxLod);
    // GL_TEXTURE_LOD_BIAS shifts lambda (GL 2.1 section 3.8.8 with GL 1.4's bias): the texture object's plus the
    // unit's. Mesa keeps each quantized to 1/256 (util_quantize_lod_bias, clamped to [-16, 16]) and adds the two
    // (st_convert_sampler): measured, 0.6 + 0.35 draws as 154/256 + 90/256, not as 0.95 rounded (1,000 pixels off
    // by 1). The sampler carries the sum (LAMPA_fixed_function 1.2 sampler lodBias; both renderers' samplers apply
    // Mesa's clamp and 1/256 rounding, which leave such a sum as it is).
    // Without a unit bias the object's stays as the program gave it (the samplers quantize it the same way).
    sampler.lodBias = unitBias == 0 ? o.lodBias : quantizedLodBias(o.lodBias) + quantizedLodBias(unitBias);
    // GL_CLAMP (GL 2.1 section 3.8.7): under nearest filters the edge texel, as GL_CLAMP_TO_EDGE; with linear ones
    // GL blends the border colour in, which the scene carries as the sampler's GL_CLAMP where lampa draws it
    // (gl/texture.h clampProblem), else it is refused.
    const bool linear = sampler.mag == TexFilter::Linear || sampler.min == TexFilter::Linear;
    const bool clampS = o.wrapS == TexWrap::Clamp, clampT = !oneD && o.wrapT == TexWrap::Clamp;
    if (linear && (clampS || clampT)) {
        Texture probe;
        probe.sampler = sampler;
        probe.sampler.wrapS = TexWrap::Clamp;
        probe.baseFormat = b.baseFormat;
        if (const char* why = clampProblem(probe)) fail(call, which + ": " + why + " (GL blends the border colour in)");
        if (o.customBorder) fail(call, which + ": GL_CLAMP with a GL_TEXTURE_BORDER_COLOR other than (0, 0, 0, 0): not supported");
    }
    if (o.built && o.builtBias == unitBias) return o.built;

    // The texture the draw holds (level 0 and, mipmapped, the levels lampa builds from it): counted as held
    // for as long as the import runs (the frame's draws keep it).
    uint64_t bytes = 0;
    for (uint32_t w = b.width, h = b.height;; w = std::max(1u, w / 2), h = std::max(1u, h / 2)) {
        bytes += uint64_t(w) * h * 4;
        if (!mipmapped || (w == 1 && h == 1)) break;
    }
    charge(call, bytes);
    heldBytes_ += bytes;
    peakBytes_ = std::max(peakBytes_, heldBytes_);

    auto t = std::make_shared<Texture>();
    t->name = which;
    t->baseFormat = b.baseFormat;  // what the texture environment reads (every level has it: checked above)
    // GL_CLAMP under nearest filters: the edge texel, as GL_CLAMP_TO_EDGE; under linear ones GL_CLAMP itself.
    sampler.wrapS = clampS && !linear ? TexWrap::ClampToEdge : o.wrapS;
    // A 1-D texture ignores t (and its wrap): one row, sampled at t = 0.5 with the edge clamp reads that row alone.
    sampler.wrapT = oneD || (o.wrapT == TexWrap::Clamp && !linear) ? TexWrap::ClampToEdge : o.wrapT;
    t->sampler = sampler;
    // Every level drawn, from the base level, as the program uploaded it (the loop above checked the chain's sizes
    // and formats); the exporter writes them as LAMPA_fixed_function 1.2 texture "levels" where they are not
    // lampa's 2x2 box filter of the first, and "maxLevel" where the chain stops above 1x1.
    for (int i = baseLevel; i <= lastLevel; ++i) {
        const TexImage& l = o.levels.at(i);
        t->levels.push_back(TexLevel{l.width, l.height, l.rgba});
    }
    t->copyTarget = !o.copies.empty();
    for (const auto& c : o.copies) c->targets.push_back(t);  // each copy writes into this texture too
    o.built = t;
    o.builtBias = unitBias;
    return t;
}

namespace {
template <class O>
GlTextures::ObjectParams paramsOf(const O& o) {
    return {o.minFilter, o.magFilter, o.wrapS, o.wrapT, o.lodBias, o.levelRange, o.customBorder};
}
}  // namespace

GlTextures::Saved GlTextures::save() const {
    Saved s;
    s.units = units_;
    s.active = active_;
    s.unpack = unpack_;
    for (size_t u = 0; u < units_.size(); ++u)
        if (const auto it = objects_.find(units_[u].bound); it != objects_.end()) s.boundParams[u] = paramsOf(it->second);
    return s;
}

void GlTextures::restoreTextureBit(const Saved& s) {
    // GL 2.1 section 6.1.14: the texture group restores every unit's switches, binding and environment, the
    // parameters of the texture each unit had bound at the push (to that object, which is bound again), and the
    // active unit (GL 1.3).
    units_ = s.units;
    active_ = s.active;
    for (size_t u = 0; u < units_.size(); ++u) {
        Object& o = objects_[units_[u].bound];
        const ObjectParams& p = s.boundParams[u];
        if (paramsOf(o) == p) continue;
        o.minFilter = p.minFilter;
        o.magFilter = p.magFilter;
        o.wrapS = p.wrapS;
        o.wrapT = p.wrapT;
        o.lodBias = p.lodBias;
        o.levelRange = p.levelRange;
        o.customBorder = p.customBorder;
        o.built.reset();
    }
}

}  // namespace lampa::gl_import
