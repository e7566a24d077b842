#include "vk/headless_renderer.h"

#include <optional>

#include "io/error.h"
#include "scene/frame_plan.h"
#include "scene/frame_timing.h"
#include "vk/check.h"
#include "vk/context.h"
#include "vk/offscreen.h"
#include "vk/renderer.h"

namespace lampa::vk {

// One frame: the plan is built first (engine/scene), then drawn (engine/vk); nothing flows back.
struct HeadlessRenderer::Impl {
    Context ctx;
    FixedFunctionPipeline pipelines;   // one set for every scene this renderer draws (batches)
    std::optional<Renderer> renderer;  // after ctx, so that it is destroyed before the device
    Offscreen offscreen;
    const Scene* scene = nullptr;
    FramePlan plan;
    FrameTiming timing;
    double uploadUs = 0;
    FrameTimes last;

    explicit Impl(const ContextOptions& o)
        : ctx(ContextCreateInfo{.validation = o.validation, .pipelineStatistics = o.pipelineStatistics, .dynamicOutput = o.dynamicOutput}),
          pipelines(ctx), offscreen(ctx, o.readInPlace),
          timing("render", FrameTiming::Report::EachFrame, o.timing) {}

    // Plans the frame, lets `draw(renderer, plan)` record and submit it, and counts its CPU time.
    template <typename Draw>
    auto frame(const ViewSetup& view, Draw&& draw) {
        if (!renderer) throw DeviceError("internal: HeadlessRenderer::render before setScene");
        const Stopwatch clock;
        planFrame(plan, *scene, view, renderer->constantBlocks());  // the previous render has been waited for
        const double planUs = clock.elapsedUs();
        auto result = draw(*renderer, plan);
        last = {planUs, renderer->lastRecordUs(), renderer->lastPipelineUs(), offscreen.lastSubmitWaitUs()};
        timing.add(planUs, renderer->lastRecordUs());
        return result;
    }
};

HeadlessRenderer::HeadlessRenderer(const Scene& scene, const ContextOptions& options)
    : impl_(std::make_unique<Impl>(options)) {
    setScene(scene);
}

HeadlessRenderer::HeadlessRenderer(const ContextOptions& options) : impl_(std::make_unique<Impl>(options)) {}

void HeadlessRenderer::setScene(const Scene& scene) {
    const Stopwatch clock;
    if (impl_->renderer) {
        impl_->offscreen.wait();  // the previous scene's buffers may still be read by the device
        impl_->renderer.reset();  // its memory goes before the next scene's is allocated
    }
    impl_->renderer.emplace(impl_->ctx, impl_->pipelines, scene);
    impl_->scene = &scene;
    impl_->uploadUs = clock.elapsedUs();
}

HeadlessRenderer::~HeadlessRenderer() = default;

Image HeadlessRenderer::render(const ViewSetup& view, const FrameSettings& s) {
    return impl_->frame(view, [&](Renderer& r, const FramePlan& p) {
        return impl_->offscreen.render(r, p, s.width, s.height, s.background);
    });
}

ImageView HeadlessRenderer::renderInPlace(const ViewSetup& view, const FrameSettings& s) {
    return impl_->frame(view, [&](Renderer& r, const FramePlan& p) {
        return impl_->offscreen.renderInPlace(r, p, s.width, s.height, s.background);
    });
}

ImageF HeadlessRenderer::renderFloat(const ViewSetup& view, const FrameSettings& s) {
    return impl_->frame(view, [&](Renderer& r, const FramePlan& p) {
        return impl_->offscreen.renderFloat(r, p, s.width, s.height, s.background);
    });
}

std::optional<uint64_t> HeadlessRenderer::vertexInvocations(const ViewSetup& view, const FrameSettings& s) {
    if (!impl_->ctx.pipelineStatistics() || !impl_->renderer) return std::nullopt;
    const VkQueryPoolCreateInfo qi{.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO,
                                   .queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS,
                                   .queryCount = 1,
                                   .pipelineStatistics = VK_QUERY_PIPELINE_STATISTIC_VERTEX_SHADER_INVOCATIONS_BIT};
    const UniqueQueryPool pool =
        createUnique<UniqueQueryPool>(impl_->ctx.device(), vkCreateQueryPool, qi, "vkCreateQueryPool");
    impl_->renderer->setStatisticsQuery(pool);
    try {
        (void)render(view, s);  // submitted and waited for
    } catch (...) {
        impl_->renderer->setStatisticsQuery(VK_NULL_HANDLE);
        throw;
    }
    impl_->renderer->setStatisticsQuery(VK_NULL_HANDLE);
    uint64_t count = 0;
    check(vkGetQueryPoolResults(impl_->ctx.device(), pool, 0, 1, sizeof count, &count, sizeof count,
                                VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
          "vkGetQueryPoolResults");
    return count;
}

StartupTimes HeadlessRenderer::startupTimes() const {
    const Context::StartupTimes& c = impl_->ctx.startupTimes();
    return {c.instanceUs, c.deviceUs, impl_->uploadUs};
}

FrameTimes HeadlessRenderer::lastFrameTimes() const { return impl_->last; }

double HeadlessRenderer::timeReadbackUs() { return impl_->offscreen.timeReadbackUs(); }

DeviceInfo HeadlessRenderer::deviceInfo() const { return impl_->ctx.info(); }

int HeadlessRenderer::validationMessageCount() const { return impl_->ctx.validationMessages(); }

bool HeadlessRenderer::validating() const { return impl_->ctx.validating(); }

}  // namespace lampa::vk
