// GL 1.x texturing for lampa import-trace: texture objects (glGenTextures, glBindTexture, glDeleteTextures),
// glTexImage2D of every GL 1.x pixel type read with the glPixelStore unpack state, glTexSubImage2D, copies from the
// framebuffer, glTexParameter, glTexEnv (every environment, GL_COMBINE), glEnable(GL_TEXTURE_2D), and what a draw
// samples: a lampa Texture (RGBA8 levels + the sampler) equal to the program's texture, or none. Each block names the GL rule it follows
// (OpenGL 2.1 sections 3.6 and 3.8). No global state.
#pragma once

#include <cstdint>
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gl/mesa_math.h"
#include "gl/texture.h"
#include "trace/trace_value.h"

namespace lampa::gl_import {

// GL's pixel unpack state (glPixelStorei GL_UNPACK_*; GL 2.1 table 3.1).
struct PixelUnpack {
    int64_t alignment = 4, rowLength = 0, skipRows = 0, skipPixels = 0;
    bool lsbFirst = false;  // GL_UNPACK_LSB_FIRST: a bitmap's bits from the least significant one (glBitmap)
};

// The bits Mesa keeps of each component of a texel (textures.cpp storedBits): R, G, B (L and I too) and A.
struct StoredBits {
    uint8_t r = 8, g = 8, b = 8, a = 8;
};

// GL 1.2's level and LOD range of a texture object (table 6.20 defaults): BASE_LEVEL, MAX_LEVEL, MIN_LOD, MAX_LOD.
struct LevelRange {
    double baseLevel = 0, maxLevel = 1000, minLod = -1000, maxLod = 1000;
    bool operator==(const LevelRange&) const = default;
};

// One glTexImage2D level as the texture holds it: width x height texels converted to RGBA8 such that
// GL_MODULATE with them equals GL_MODULATE with the program's base internal format (see convertImage), rows in
// GL's order (row 0 is t = 0, which is glTF's v = 0: the first row of the PNG).
struct TexImage {
    uint32_t width = 0, height = 0;
    InternalFormat baseFormat = InternalFormat::Rgba;  // a base format: Alpha, Luminance, LuminanceAlpha, Intensity, Rgb, Rgba
    StoredBits bits;  // the sized internal format's (every texel of the level, sub-images and derived levels too)
    std::vector<uint8_t> rgba;
};

// A glCopyTexImage2D / glCopyTexSubImage2D of the imported frame (GL 2.1 section 3.8.2): the colour buffer's box
// (window pixels from the lower left) copied into level 0 of a texture at the offset, once the draws before it
// have drawn. Each texture a draw samples while these texels are part of the object is a target (forDraw adds
// it): the scene copies the box into every one (gltf_export: node "copies").
struct FramebufferCopy {
    uint64_t call = 0;
    glm::ivec2 offset{0};
    glm::ivec4 box{0};
    std::vector<std::shared_ptr<const Texture>> targets;
};

class GlTextures {
public:
    // maxHeldBytes: the texel budget (ImportLimits::maxTexelBytes); overBudget ends the message of a hit one.
    GlTextures(std::string traceName, uint64_t maxHeldBytes, std::string overBudget)
        : trace_(std::move(traceName)), maxHeldBytes_(maxHeldBytes), overBudget_(std::move(overBudget)) {}

    // The calls this class executes, each from its entry in GlMachine's call table (gl_calls.cpp). Each
    // throws InputError (or UnsupportedCall, refusal.h) naming the call for what is refused.
    void bindTexture(const trace::Call& call);     // glBindTexture
    void deleteTextures(const trace::Call& call);  // glDeleteTextures
    void texImage(const trace::Call& call);        // glTexImage2D, glTexImage1D
    void texSubImage(const trace::Call& call);     // glTexSubImage2D (outside display lists)
    void generateMipmap(const trace::Call& call);  // glGenerateMipmap(EXT): the levels below 0 derived now
    // glCopyTexImage2D, glCopyTexSubImage2D into the bound 2-D texture; `alphaKept`: the colour buffer keeps the
    // alpha lampa's does (the program's visual has alpha bits: framebuffer_config.h). The copy to make before the
    // frame's next draw.
    std::shared_ptr<FramebufferCopy> copyTexImage(const trace::Call& call, bool alphaKept);
    // A swap: the copies of the frame that ends are an earlier frame's pixels from now on, which no scene has.
    void endFrame();
    void texParameter(const trace::Call& call);    // glTexParameter{i,f}[v]
    void texEnv(const trace::Call& call);          // glTexEnv{i,f}[v]
    void pixelStore(const trace::Call& call, bool floatForm);  // glPixelStore{i,f}: the f form rounds
    // glTexImage2D compiled into a display list: GL unpacks the image when the list is compiled (GL 2.1
    // section 5.4), with the unpack state of that moment; the list's later executions use this image.
    void compile(const trace::Call& call);
    // The list holding these calls is deleted or defined again: their compiled images go.
    void forget(const std::vector<trace::Call>& calls);
    // GL 1.3 glActiveTexture(GL_TEXTURE0 + unit): the unit the texture calls below act on (unit < kMaxTextureUnits,
    // the caller checks).
    void setActive(size_t unit) { active_ = unit; }
    size_t active() const { return active_; }
    // glEnable/glDisable(GL_TEXTURE_2D), (GL_TEXTURE_1D) of the active unit.
    void enable(bool on) { unit().enabled = on; }
    void enable1D(bool on) { unit().enabled1D = on; }
    // Whether a draw samples unit `u`'s GL_TEXTURE_1D texture (GL_TEXTURE_2D off, GL_TEXTURE_1D on: section 3.8.16): a
    // W x 1 texture whose t the draw must hold at 0.5 (GL 2.1 section 3.8: a 1-D texture reads s alone).
    bool samplesOneD(size_t u = 0) const { return !units_[u].enabled && units_[u].enabled1D; }

    // What a draw at `call` samples on unit `u`: null when GL_TEXTURE_2D is off or the bound texture is not complete
    // (GL 2.1 section 3.8.16: then texturing is as if disabled). Refuses (naming `call`) what lampa cannot
    // reproduce (GL_CLAMP that gl/texture.h clampProblem names or with another border, LOD ranges GL leaves
    // undefined, mip levels Mesa derived that lampa does not reproduce, texels copied in an earlier frame).
    std::shared_ptr<const Texture> forDraw(const trace::Call& call, size_t u = 0);

    // One texture unit's state (GL 2.1 table 6.20, per unit): GL_TEXTURE_2D and GL_TEXTURE_1D, their bindings,
    // glTexEnv and the unit's GL_TEXTURE_LOD_BIAS (GL_TEXTURE_FILTER_CONTROL).
    struct Unit {
        bool enabled = false, enabled1D = false;
        uint64_t bound = 0, bound1D = 0;  // GL_TEXTURE_BINDING_2D / _1D; 0 is the default texture
        TexEnvState env;
        float lodBias = 0;  // added to every texture's (forDraw)
        bool operator==(const Unit&) const = default;
    };
    // The parameters of a texture object that glPushAttrib(GL_TEXTURE_BIT) saves for the one bound.
    struct ObjectParams {
        TexMinFilter minFilter = TexMinFilter::NearestMipmapLinear;
        TexFilter magFilter = TexFilter::Linear;
        TexWrap wrapS = TexWrap::Repeat, wrapT = TexWrap::Repeat;
        float lodBias = 0;
        LevelRange levelRange;
        bool customBorder = false;
        bool operator==(const ObjectParams&) const = default;
    };
    // What the attribute stacks save of texturing (GL 2.1 tables 6.20-6.22, 6.17): every unit's switches (groups
    // enable and texture), bindings and environment, the parameters of each unit's bound 2-D object and the active
    // unit (texture), the unpack state (glPushClientAttrib's pixel-store group).
    struct Saved {
        std::array<Unit, kMaxTextureUnits> units;
        std::array<ObjectParams, kMaxTextureUnits> boundParams;
        size_t active = 0;
        PixelUnpack unpack;
    };
    Saved save() const;
    // The units and the active one alone (no object lookups): what GlMachine compares around each call for Mesa's
    // flush (gl_machine.cpp runTrackingFormat).
    struct Bindings {
        std::array<Unit, kMaxTextureUnits> units;
        size_t active = 0;
        bool operator==(const Bindings&) const = default;
    };
    Bindings bindings() const { return {units_, active_}; }
    void restoreEnable(const Saved& s) {  // GL_ENABLE_BIT
        for (size_t u = 0; u < units_.size(); ++u) {
            units_[u].enabled = s.units[u].enabled;
            units_[u].enabled1D = s.units[u].enabled1D;
        }
    }
    void restoreTextureBit(const Saved& s);                        // GL_TEXTURE_BIT
    void restoreUnpack(const Saved& s) { unpack_ = s.unpack; }     // GL_CLIENT_PIXEL_STORE_BIT
    const PixelUnpack& unpackState() const { return unpack_; }  // what glBitmap reads
    void setUnpackState(const PixelUnpack& p) { unpack_ = p; }   // a display list's call unpacks as compiled
    // glDrawPixels(width, height, format, type, pixels)'s image as RGBA8 (GL 2.1 section 3.6.4-3.6.5: every GL 1.x
    // type, missing colour components 0, a missing alpha 1, luminance as R = G = B), rows from the bottom; not
    // held (the caller bounds it), refused naming the call as glTexImage2D's pixels are.
    std::vector<uint8_t> drawPixelsImage(const trace::Call& call, uint32_t w, uint32_t h);

    // glTexEnv of unit `u` (GL_TEXTURE_BIT).
    const TexEnvState& env(size_t u = 0) const { return units_[u].env; }
    // The most texel bytes held at once so far (ImportUsage::texelBytes).
    uint64_t peakBytes() const { return peakBytes_; }

private:
    struct Object {
        std::map<int, TexImage> levels;
        // GL's defaults (table 6.20); GL_CLAMP is kept as set (forDraw resolves it or refuses).
        TexMinFilter minFilter = TexMinFilter::NearestMipmapLinear;
        TexFilter magFilter = TexFilter::Linear;
        TexWrap wrapS = TexWrap::Repeat, wrapT = TexWrap::Repeat;
        float lodBias = 0;  // GL 1.4 GL_TEXTURE_LOD_BIAS (the draw's sampler carries it)
        float maxAnisotropy = 1;  // GL_TEXTURE_MAX_ANISOTROPY_EXT (forDraw refuses more than 1)
        bool generateMipmap = false;  // GL 1.4 GL_GENERATE_MIPMAP: a change to level 0 rebuilds the levels below it
        LevelRange levelRange;  // GL 1.2's level and LOD range (forDraw: the levels drawn, the sampler's LOD clamp)
        // GL_TEXTURE_BORDER_COLOR other than GL's (0, 0, 0, 0): forDraw refuses it where GL_CLAMP samples it.
        bool customBorder = false;
        std::string unreproducedMipmaps;  // why the levels Mesa generated are not known (forDraw refuses them)
        std::shared_ptr<const Texture> built;  // forDraw's result until the object changes
        float builtBias = 0;                   // the unit's GL_TEXTURE_LOD_BIAS `built` was built with
        // The copies of this frame whose texels level 0 holds (forDraw makes its textures their targets), and the
        // call of a copy of an earlier frame whose texels it holds (0: none; forDraw refuses those).
        std::vector<std::shared_ptr<FramebufferCopy>> copies;
        uint64_t earlierCopy = 0;
    };
    [[noreturn]] void fail(const trace::Call& call, const std::string& what) const;
    bool combineParameter(const trace::Call& call, uint64_t pname);  // glTexEnv of a GL_COMBINE parameter
    TexImage unpack(const trace::Call& call);
    // The w x h texels of the call's format (argument formatArg), type and pixels (the next two), unpacked and
    // expanded to RGBA for a level of base format `base` and kept in `kept` bits; no pixels: glTexImage2D's zeroed
    // texels.
    std::vector<uint8_t> texels(const trace::Call& call, uint32_t w, uint32_t h, size_t formatArg, InternalFormat base,
                                const StoredBits& kept);
    static void expand(uint8_t* rgba, InternalFormat base, uint8_t r, uint8_t g, uint8_t b, uint8_t a);
    // `bytes` more texels are about to be held: refused over the budget, before they are allocated.
    void charge(const trace::Call& call, uint64_t bytes);
    // GL_GENERATE_MIPMAP after `call` changed level 0 of `o`: every level below it rebuilt as Mesa does.
    void generateMipmaps(const trace::Call& call, Object& o);
    Object& bound() { return objects_[unit().bound]; }
    Unit& unit() { return units_[active_]; }
    const Unit& unit() const { return units_[active_]; }
    // The object bound to the call's target (argument 0): GL_TEXTURE_2D or GL_TEXTURE_1D; refuses another.
    Object& boundFor(const trace::Call& call);

    std::string trace_;
    // The texture units (GL 1.3): unit 0 first; the active one (glActiveTexture) takes the unit calls. A 1-D image
    // is lampa's W x 1 texture (glTexImage1D), sampled at t = 0.5; GL_TEXTURE_2D wins where both are on (section
    // 3.8.16).
    std::array<Unit, kMaxTextureUnits> units_;
    size_t active_ = 0;
    std::map<uint64_t, Object> objects_;      // by name, 0 included
    PixelUnpack unpack_;
    std::map<uint64_t, TexImage> compiled_;  // glTexImage2D in display lists, by call number
    uint64_t maxHeldBytes_;
    std::string overBudget_;
    // Texels held in objects_ and compiled_, plus every texture built for a draw (forDraw: only the imported
    // frame's draws build them, and they live as long as the frame), RGBA8.
    uint64_t heldBytes_ = 0, peakBytes_ = 0;
};

}  // namespace lampa::gl_import
