#include "vk/headless_renderer.h"

#include <optional>

#include "core/error.h"
#include "vk/context.h"
#include "vk/offscreen.h"
#include "vk/renderer.h"

namespace lampa::vk {

struct HeadlessRenderer::Impl {
    Context ctx;
    std::optional<Renderer> renderer;  // after ctx, so that it is destroyed before the device
    Offscreen offscreen;

    explicit Impl(const ContextOptions& o) : ctx(ContextCreateInfo{.validation = o.validation}), offscreen(ctx) {}
    Renderer& scene() {
        if (!renderer) throw DeviceError("internal: HeadlessRenderer::render before setScene");
        return *renderer;
    }
};

HeadlessRenderer::HeadlessRenderer(const Scene& scene, const ContextOptions& options)
    : impl_(std::make_unique<Impl>(options)) {
    setScene(scene);
}

HeadlessRenderer::HeadlessRenderer(const ContextOptions& options) : impl_(std::make_unique<Impl>(options)) {}

void HeadlessRenderer::setScene(const Scene& scene) {
    if (impl_->renderer) throw DeviceError("internal: HeadlessRenderer::setScene called twice");
    impl_->renderer.emplace(impl_->ctx, scene);
}

HeadlessRenderer::~HeadlessRenderer() = default;

Image HeadlessRenderer::render(const ViewSetup& view, const FrameSettings& s) {
    return impl_->offscreen.render(impl_->scene(), view, s.width, s.height, s.background);
}

ImageView HeadlessRenderer::renderInPlace(const ViewSetup& view, const FrameSettings& s) {
    return impl_->offscreen.renderInPlace(impl_->scene(), view, s.width, s.height, s.background);
}

ImageF HeadlessRenderer::renderFloat(const ViewSetup& view, const FrameSettings& s) {
    return impl_->offscreen.renderFloat(impl_->scene(), view, s.width, s.height, s.background);
}

DeviceInfo HeadlessRenderer::deviceInfo() const { return impl_->ctx.info(); }

int HeadlessRenderer::validationMessageCount() const { return impl_->ctx.validationMessages(); }

bool HeadlessRenderer::validating() const { return impl_->ctx.validating(); }

}  // namespace lampa::vk
