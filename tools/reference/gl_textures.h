// The scene's textures as GL texture objects (GL 1.1): every CPU-built level given with glTexImage2D
// (GL never generates mip levels here), GL_TEXTURE_MAX_LEVEL = levels - 1, the glTF sampler's filters and
// wraps, GL_MODULATE. Deleted with the object. Textures are RGBA8 (GL_RGBA8), never sRGB.
//
// A template over the GL entry points (`Gl`): GlApi draws, export_gl's CProgramWriter writes the same calls
// as C text (docs/export-gl.md), so the exported program and the reference make one sequence of calls.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "reference/gl_api.h"
#include "reference/gl_marks.h"

namespace lampa::reference {

template <class Gl>
class GlTextureSet {
public:
    GlTextureSet(Gl& gl, const std::vector<Texture>& textures) : gl_(gl) {
        if (textures.empty()) return;
        beginBlock(gl, Block::Textures, -1, std::string());
        names_.assign(textures.size(), 0);
        gl.GenTextures(GLsizei(names_.size()), names_.data());
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
        for (size_t i = 0; i < textures.size(); ++i) {
            const Texture& t = textures[i];
            beginBlock(gl, Block::Texture, int(i), t.name);
            gl.BindTexture(GL_TEXTURE_2D, names_[i]);
            for (size_t level = 0; level < t.levels.size(); ++level) {
                const TexLevel& l = t.levels[level];
                gl.TexImage2D(GL_TEXTURE_2D, GLint(level), internalFormat(t.baseFormat), GLsizei(l.width),
                              GLsizei(l.height), 0, GL_RGBA, GL_UNSIGNED_BYTE, l.pixels.data());
            }
            gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
            gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(t.levels.size()) - 1);
            // The sampler's GL values from gl_enums' tables (GL 2.1 section 3.8.4).
            gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(toGl(t.sampler.mag)));
            gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(toGl(minFilterOf(t.sampler))));
            gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(toGl(t.sampler.wrapS)));
            gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(toGl(t.sampler.wrapT)));
            // GL 1.4 GL_TEXTURE_LOD_BIAS (LAMPA_fixed_function 1.2 sampler lodBias), where the scene gives one.
            if (t.sampler.lodBias != 0) gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, t.sampler.lodBias);
            if (t.sampler.minLod != -1000) gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, t.sampler.minLod);
            if (t.sampler.maxLod != 1000) gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, t.sampler.maxLod);
            if (t.sampler.maxAnisotropy > 1)
                gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, t.sampler.maxAnisotropy);
            endBlock(gl);
        }
        gl.BindTexture(GL_TEXTURE_2D, 0);
        gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        checkGl(gl, "creating the textures");
        endBlock(gl);
    }
    ~GlTextureSet() {
        if (!names_.empty()) gl_.DeleteTextures(GLsizei(names_.size()), names_.data());
    }
    GlTextureSet(const GlTextureSet&) = delete;
    GlTextureSet& operator=(const GlTextureSet&) = delete;

    // Binds Scene::textures[index] and enables GL_TEXTURE_2D with the TEXCOORD_0 array, the texture environment
    // `env` (GL 2.1 section 3.8.13); -1 disables both.
    void use(int index, const TexEnvState& env = {}) const {
        if (index < 0 || size_t(index) >= names_.size()) {
            gl_.Disable(GL_TEXTURE_2D);
            gl_.DisableClientState(GL_TEXTURE_COORD_ARRAY);
            gl_.BindTexture(GL_TEXTURE_2D, 0);
            return;
        }
        gl_.BindTexture(GL_TEXTURE_2D, names_[size_t(index)]);
        gl_.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(toGl(env.mode)));
        if (env.mode == TexEnvMode::Blend || env.mode == TexEnvMode::Combine)
            gl_.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, &env.color[0]);
        if (env.mode == TexEnvMode::Combine) {
            // GL 1.3 GL_COMBINE (GL 2.1 tables 3.24-3.25): the functions, the three sources and operands of each, the scales.
            const CombineState& k = env.combine;
            gl_.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GLint(toGl(k.rgb)));
            gl_.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GLint(toGl(k.alpha)));
            for (int i = 0; i < 3; ++i) {
                gl_.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB + i, GLint(toGl(k.rgbSource[size_t(i)])));
                gl_.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + i, GLint(toGl(k.alphaSource[size_t(i)])));
                gl_.TexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + i, GLint(toGl(k.rgbOperand[size_t(i)])));
                gl_.TexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + i, GLint(toGl(k.alphaOperand[size_t(i)])));
            }
            gl_.TexEnvi(GL_TEXTURE_ENV, GL_RGB_SCALE, GLint(k.rgbScale));
            gl_.TexEnvi(GL_TEXTURE_ENV, GL_ALPHA_SCALE, GLint(k.alphaScale));
        }
        gl_.Enable(GL_TEXTURE_2D);
        gl_.EnableClientState(GL_TEXTURE_COORD_ARRAY);
    }

    // GL 2.1 section 3.8.2 (1.2 node "copies"): glCopyTexSubImage2D of the copy's box, the part inside the
    // `width` x `height` framebuffer (as the Vulkan renderer copies it). Its window coordinates are the scissor
    // box's, which both conventions take as they are (setScissor).
    void copy(const TextureCopy& c, GLint width, GLint height) const {
        if (c.texture < 0 || size_t(c.texture) >= names_.size()) return;
        const GLint x0 = std::max(c.box.x, 0), y0 = std::max(c.box.y, 0);
        const GLint x1 = GLint(std::min<int64_t>(int64_t(c.box.x) + c.box.z, width));
        const GLint y1 = GLint(std::min<int64_t>(int64_t(c.box.y) + c.box.w, height));
        if (x1 <= x0 || y1 <= y0) return;
        gl_.BindTexture(GL_TEXTURE_2D, names_[size_t(c.texture)]);
        gl_.CopyTexSubImage2D(GL_TEXTURE_2D, 0, c.offset.x + (x0 - c.box.x), c.offset.y + (y0 - c.box.y), x0, y0, x1 - x0, y1 - y0);
        gl_.BindTexture(GL_TEXTURE_2D, 0);
    }

private:
    // The texels are RGBA (a missing component 255); the internal format keeps the base format's components
    // (GL 2.1 table 3.15: L and I from R), so that a texture environment reads what the program's texture has.
    static GLint internalFormat(InternalFormat base) {
        switch (base) {
            case InternalFormat::Alpha: return GL_ALPHA8;
            case InternalFormat::Luminance: return GL_LUMINANCE8;
            case InternalFormat::LuminanceAlpha: return GL_LUMINANCE8_ALPHA8;
            case InternalFormat::Intensity: return GL_INTENSITY8;
            case InternalFormat::Rgb: return GL_RGB8;
            default: return GL_RGBA8;
        }
    }
    Gl& gl_;
    std::vector<GLuint> names_;
};

using GlTextures = GlTextureSet<const GlApi>;

}  // namespace lampa::reference
