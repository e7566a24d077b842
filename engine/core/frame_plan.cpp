#include "core/frame_plan.h"

#include "core/draw_rules.h"
#include "core/fixed_function_constants.h"

namespace lampa {

void planFrame(FramePlan& plan, const Scene& scene, const ViewSetup& view) {
    plan.draws.clear();
    // Sized up front and cut to the draws made afterwards: fillDraw writes every byte of a block, so the
    // blocks of earlier frames are reused without zeroing them again.
    if (plan.constants.size() < scene.draws.size()) plan.constants.resize(scene.draws.size());
    plan.shader = emptyVariant(scene.gl);
    const FrameConstants frame = prepareFrame(scene.gl, view);
    for (const DrawItem& d : scene.draws) {
        if (scene.primitives.at(size_t(d.primitive)).indices.empty()) continue;  // nothing to rasterise
        const ResolvedDraw rd = resolveDraw(scene, d);
        const mesa::Matrix mv = drawModelview(frame, d.world);
        const StateKey key = makeStateKey(scene.gl, frame.lights, rd, mv);
        key.addTo(plan.shader);
        plan.draws.push_back(PlannedDraw{d.primitive, rd.cull, rd.frontFace, rd.texture});
        fillDraw(plan.constants[plan.draws.size() - 1], scene.gl, rd.material->gl, mv, frame, key);
    }
    plan.constants.resize(plan.draws.size());
}

}  // namespace lampa
