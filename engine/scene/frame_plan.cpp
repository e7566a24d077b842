#include "scene/frame_plan.h"

#include "scene/draw_rules.h"
#include "io/error.h"
#include "scene/fixed_function_constants.h"

namespace lampa {
namespace {

// A texture's GL_CLAMP axes (bit 0 s, bit 1 t) and its components (bit 0 colour, bit 1 alpha).
uint8_t clampAxes(const Texture& tex) {
    return uint8_t((tex.sampler.wrapS == TexWrap::Clamp ? 1 : 0) | (tex.sampler.wrapT == TexWrap::Clamp ? 2 : 0));
}
uint8_t components(const Texture& tex) {
    return uint8_t((hasColour(tex.baseFormat) ? 1 : 0) | (hasAlpha(tex.baseFormat) ? 2 : 0));
}

// Texture units past 0: their functions and textures, as unit 0's below (GL_MODULATE with 3 components: it
// multiplies the texels as stored, a missing component being 1).
void planUnits(PlannedDraw& planned, const Scene& scene, const ResolvedDraw& rd) {
    for (size_t i = 0; i < rd.units.size() && i < planned.units.size(); ++i) {
        const TextureUnit& u = rd.units[i];
        if (u.texture < 0) continue;
        const Texture& tex = scene.textures.at(size_t(u.texture));
        UnitFunction& f = planned.units[i];
        f.on = true;
        f.clamp = clampAxes(tex);
        f.env = u.env.mode;
        if (u.env.mode == TexEnvMode::Combine) f.combine = u.env.combine;
        if (u.env.mode != TexEnvMode::Modulate) f.format = components(tex);
        planned.unitTextures[i] = u.texture;
    }
}

}  // namespace

void planFrame(FramePlan& plan, const Scene& scene, const ViewSetup& view, ConstantBlocks destination) {
    plan.draws.clear();
    plan.stencil = false;
    plan.copies = false;
    plan.draws.reserve(scene.draws.size());  // one allocation on the first frame, none after
    if (!destination.base) {
        // fillDraw writes every byte of a block, so the blocks of earlier frames are reused as they are.
        if (plan.storage.size() < scene.draws.size()) plan.storage.resize(scene.draws.size());
        destination = ConstantBlocks{plan.storage.data(), sizeof(gpu::GpuDraw), plan.storage.size()};
    }
    if (destination.capacity < scene.draws.size())
        throw DeviceError("internal: planFrame's destination holds fewer blocks than the scene has draws");
    plan.constants = destination;
    plan.constants.count = 0;
    plan.shader = emptyVariant(scene.gl);
    const FrameConstants sceneFrame = prepareFrame(scene.gl, view);
    // Node state blocks: each one's GL state, lights and projection, as glLight / glLoadMatrix would store
    // them when a program changes its state between draws (the view is the modelview at glLight time).
    plan.nodeGl.resize(scene.nodeStates.size());
    plan.nodeFrames.resize(scene.nodeStates.size());
    for (size_t i = 0; i < scene.nodeStates.size(); ++i) {
        const NodeState& b = scene.nodeStates[i];
        plan.nodeGl[i] = drawGlState(scene, b);
        plan.nodeFrames[i] = prepareFrame(plan.nodeGl[i], view, b.projection ? *b.projection : view.projection);
    }
    for (const size_t index : drawOrder(scene, view.view)) {  // primitives without indices are left out
        const DrawItem& d = scene.draws[index];
        const bool own = d.state >= 0;
        const GlState& gl = own ? plan.nodeGl.at(size_t(d.state)) : scene.gl;
        const FrameConstants& frame = own ? plan.nodeFrames.at(size_t(d.state)) : sceneFrame;
        const ResolvedDraw rd = resolveDraw(scene, d, gl);
        // A node block's "modelview" calls replace view x world (its flags pick Mesa's inverse: mesa_matrix_ops.h).
        const NodeState* block = own ? &scene.nodeStates.at(size_t(d.state)) : nullptr;
        const mesa::Matrix mv = block && block->modelview ? mesa::replay(*block->modelview) : drawModelview(frame, d.world);
        const StateKey key = makeStateKey(gl, frame.lights, rd, mv);
        key.addTo(plan.shader);
        // Without an alpha test the function stays GL_GEQUAL, the one glTF MASK uses: such draws do not rebind
        // the pipeline (their reference, -1, turns the test off: fixed_function_constants.cpp).
        const CompareFunc alphaFunc = rd.alphaTest.enabled ? rd.alphaTest.func : CompareFunc::GreaterEqual;
        // Line state only for lines, so that triangle and point draws never differ in it.
        const bool lines = rd.drawsLines();  // a polygon's edges are lines
        plan.draws.push_back(PlannedDraw{d.primitive, rd.cull, rd.frontFace, rd.texture, key.flat, rd.depth, rd.blend,
                                         rd.colorMask, alphaFunc, key.vertexKey(), rd.topology,
                                         lines ? rd.line : LineState{}, d.clear, rd.scissor, rd.polygonOffset, rd.stencil, rd.depthRange, rd.logicOp, rd.polygonMode,
                                         rd.fog.enabled ? std::optional<FogMode>(rd.fog.mode) : std::nullopt});
        PlannedDraw& planned = plan.draws.back();
        planned.smoothPoints = rd.topology == Topology::Points && rd.point.smooth;  // POINTS primitives only
        planned.viewport = rd.viewport;
        planned.backPolygonMode = rd.backPolygonMode;
        planned.copies = d.copies;
        plan.copies = plan.copies || !d.copies.empty();
        if (rd.polygonMode != PolygonMode::Fill || rd.backPolygonMode != PolygonMode::Fill) planned.primitiveMode = d.primitiveMode;
        if (rd.texture >= 0) {
            const Texture& tex = scene.textures.at(size_t(rd.texture));
            planned.texClamp = clampAxes(tex);
            if (rd.texEnv.mode != TexEnvMode::Modulate) {
                planned.texEnv = rd.texEnv.mode;
                if (rd.texEnv.mode == TexEnvMode::Combine) planned.combine = rd.texEnv.combine;
                planned.texFormat = components(tex);
            }
        }
        planUnits(planned, scene, rd);
        plan.stencil = plan.stencil || rd.stencil.test || (d.clear && d.clear->stencil);
        fillDraw(plan.constants[plan.constants.count++], gl, rd, mv, frame, key);
    }
}

}  // namespace lampa
