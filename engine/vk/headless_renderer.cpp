#include "vk/headless_renderer.h"

#include "vk/context.h"
#include "vk/offscreen.h"
#include "vk/renderer.h"

namespace lampa::vk {

struct HeadlessRenderer::Impl {
    Context ctx;
    Renderer renderer;
    Offscreen offscreen;

    Impl(const Scene& scene, const ContextOptions& o)
        : ctx(ContextCreateInfo{.validation = o.validation}), renderer(ctx, scene), offscreen(ctx) {}
};

HeadlessRenderer::HeadlessRenderer(const Scene& scene, const ContextOptions& options)
    : impl_(std::make_unique<Impl>(scene, options)) {}

HeadlessRenderer::~HeadlessRenderer() = default;

Image HeadlessRenderer::render(const ViewSetup& view, const RenderSettings& s) {
    return impl_->offscreen.render(impl_->renderer, view, s.width, s.height, s.background);
}

ImageF HeadlessRenderer::renderFloat(const ViewSetup& view, const RenderSettings& s) {
    return impl_->offscreen.renderFloat(impl_->renderer, view, s.width, s.height, s.background);
}

DeviceInfo HeadlessRenderer::deviceInfo() const { return impl_->ctx.info(); }

int HeadlessRenderer::validationMessageCount() const { return impl_->ctx.validationMessages(); }

}  // namespace lampa::vk
