#include "core/frame_plan.h"

#include "core/draw_rules.h"
#include "core/fixed_function_constants.h"

namespace lampa {

void planFrame(FramePlan& plan, const Scene& scene, const ViewSetup& view) {
    plan.draws.clear();
    plan.constants.clear();
    plan.shader = emptyVariant(scene.gl);
    const FrameConstants frame = prepareFrame(scene.gl, view);
    for (const DrawItem& d : scene.draws) {
        if (scene.primitives.at(size_t(d.primitive)).indices.empty()) continue;  // nothing to rasterise
        const ResolvedDraw rd = resolveDraw(scene, d);
        const mesa::Matrix mv = drawModelview(frame, d.world);
        const StateKey key = makeStateKey(scene.gl, frame.lights, rd, mv);
        key.addTo(plan.shader);
        plan.draws.push_back(PlannedDraw{d.primitive, rd.cull, rd.frontFace, rd.texture});
        fillDraw(plan.constants.emplace_back(), scene.gl, rd.material->gl, mv, frame, key);
    }
}

}  // namespace lampa
