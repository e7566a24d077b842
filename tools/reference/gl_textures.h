// The scene's textures as GL texture objects (GL 1.1): every CPU-built level given with glTexImage2D
// (GL never generates mip levels here), GL_TEXTURE_MAX_LEVEL = levels - 1, the glTF sampler's filters and
// wraps, GL_MODULATE. Deleted with the object. Textures are RGBA8 (GL_RGBA8), never sRGB.
#pragma once

#include <vector>

#include "core/scene.h"
#include "reference/gl_api.h"

namespace lampa::reference {

class GlTextures {
public:
    GlTextures(const GlApi& gl, const std::vector<Texture>& textures);
    ~GlTextures();
    GlTextures(const GlTextures&) = delete;
    GlTextures& operator=(const GlTextures&) = delete;

    // Binds Scene::textures[index] and enables GL_TEXTURE_2D with the TEXCOORD_0 array; -1 disables both.
    void use(int index) const;

private:
    const GlApi& gl_;
    std::vector<GLuint> names_;
};

}  // namespace lampa::reference
