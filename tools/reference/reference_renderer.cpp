#include "reference/reference_renderer.h"

#include <algorithm>
#include <cstring>

#include "io/error.h"
#include "scene/draw_rules.h"

namespace lampa::reference {
namespace {

// glReadPixels of the bound target, top row first: GL returns the bottom row first, except that an FBO drawn
// with the flipped clip origin (GlDrawSettings::framebufferObject) already holds the picture top row first.
template <typename T>
std::vector<T> readTopFirst(const GlApi& gl, int width, int height, GLenum type, bool alreadyTopFirst) {
    const size_t row = size_t(width) * 4;
    std::vector<T> bottomFirst(row * size_t(height));
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width, height, GL_RGBA, type, bottomFirst.data());
    checkGl(gl, "glReadPixels");
    if (alreadyTopFirst) return bottomFirst;
    std::vector<T> topFirst(bottomFirst.size());
    for (int y = 0; y < height; ++y)
        std::memcpy(topFirst.data() + size_t(y) * row, bottomFirst.data() + size_t(height - 1 - y) * row,
                    row * sizeof(T));
    return topFirst;
}

void checkSize(const FrameSettings& s) {
    if (s.width <= 0 || s.height <= 0 || s.width > 16384 || s.height > 16384)
        throw UsageError("reference: image size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                         " is out of range (1..16384)");
}

GlDrawSettings drawSettings(const FrameSettings& s, ClipConvention convention, const GlContext& context) {
    return GlDrawSettings{.width = s.width,
                          .height = s.height,
                          .background = s.background,
                          .convention = convention,
                          .framebufferObject = context.framebufferObject()};
}

std::string glString(const GlApi& gl, GLenum name) {
    const GLubyte* s = gl.GetString(name);
    return s ? reinterpret_cast<const char*>(s) : "";
}

}  // namespace

ReferenceRenderer::ReferenceRenderer(GlBackend backend) : context_(createGlContext(backend)) {
    // The new context is current.
    const GlApi& gl = context_->api();
    info_ = {toString(backend), glString(gl, GL_RENDERER), glString(gl, GL_VERSION)};
}
ReferenceRenderer::~ReferenceRenderer() = default;

Image ReferenceRenderer::render(const Scene& scene, const ViewSetup& view, const FrameSettings& settings,
                                ClipConvention convention) {
    checkSize(settings);
    context_->bindTarget(settings.width, settings.height, TargetFormat::Rgba8, usesStencil(scene));
    drawScene(context_->api(), scene, view, drawSettings(settings, convention, *context_));
    Image image;
    image.width = settings.width;
    image.height = settings.height;
    image.rgba = readTopFirst<uint8_t>(context_->api(), settings.width, settings.height, GL_UNSIGNED_BYTE,
                                       context_->framebufferObject());
    return image;
}

uint64_t ReferenceRenderer::vertexInvocations(const Scene& scene, const ViewSetup& view, const FrameSettings& settings) {
    constexpr GLenum kVertexShaderInvocations = 0x82F0;  // GL_VERTEX_SHADER_INVOCATIONS_ARB
    checkSize(settings);
    context_->bindTarget(settings.width, settings.height, TargetFormat::Rgba8, usesStencil(scene));
    const GlApi& gl = context_->api();
    GLuint query = 0;
    gl.GenQueries(1, &query);
    gl.BeginQuery(kVertexShaderInvocations, query);
    drawScene(gl, scene, view, drawSettings(settings, ClipConvention::Gl, *context_));
    gl.EndQuery(kVertexShaderInvocations);
    GLuint64 count = 0;
    gl.GetQueryObjectui64v(query, GL_QUERY_RESULT, &count);
    gl.DeleteQueries(1, &query);
    checkGl(gl, "GL_VERTEX_SHADER_INVOCATIONS_ARB query");
    return uint64_t(count);
}

ImageF ReferenceRenderer::renderFloat(const Scene& scene, const ViewSetup& view, const FrameSettings& settings,
                                      ClipConvention convention) {
    checkSize(settings);
    context_->bindTarget(settings.width, settings.height, TargetFormat::Rgba32F, usesStencil(scene));
    drawScene(context_->api(), scene, view, drawSettings(settings, convention, *context_));
    ImageF image;
    image.width = settings.width;
    image.height = settings.height;
    image.rgba = readTopFirst<float>(context_->api(), settings.width, settings.height, GL_FLOAT,
                                     context_->framebufferObject());
    return image;
}

std::vector<VertexColor> ReferenceRenderer::vertexColors(const Scene& scene, const ViewSetup& view) {
    const size_t n = vertexCount(scene);
    constexpr int kWidth = 256;
    const int height = int(std::max<size_t>(1, (n + kWidth - 1) / kWidth));
    if (height > 16384) throw UsageError("reference: too many vertices for a vertex dump (" + std::to_string(n) + ")");
    context_->bindTarget(kWidth, height, TargetFormat::Rgba32F);
    const GlApi& gl = context_->api();
    drawVertexPoints(gl, scene, view, kWidth, height);
    // Pixel k = y * width + x in GL window coordinates: read bottom row first, as drawn.
    std::vector<float> pixels(size_t(kWidth) * size_t(height) * 4);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, kWidth, height, GL_RGBA, GL_FLOAT, pixels.data());
    checkGl(gl, "glReadPixels (vertex dump)");
    std::vector<VertexColor> out;
    out.reserve(n);
    size_t k = 0;
    for (size_t d = 0; d < scene.draws.size(); ++d) {
        const size_t count = scene.primitives[size_t(scene.draws[d].primitive)].vertices.size();
        for (size_t v = 0; v < count; ++v, ++k)
            out.push_back({d, v, glm::vec4(pixels[k * 4], pixels[k * 4 + 1], pixels[k * 4 + 2], pixels[k * 4 + 3])});
    }
    return out;
}

ReferenceInfo ReferenceRenderer::info() const { return info_; }

std::string ReferenceRenderer::rendererText(ClipConvention convention) const {
    return std::string("lampa reference (") + toString(context_->backend()) + ", convention " + toString(convention) +
           ")";
}

}  // namespace lampa::reference
