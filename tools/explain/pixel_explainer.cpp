#include "explain/pixel_explainer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "scene/draw_rules.h"
#include "io/error.h"
#include "scene/frame_plan.h"
#include "vk/offscreen.h"

namespace lampa::explain {
namespace {

// A clear colour no clamped fragment colour can have: a capture pixel still holding it was not covered.
const glm::vec4 kMissed{2.0f, 2.0f, 2.0f, 2.0f};

bool has(int bits, int bit) { return (bits & bit) != 0; }

// The planned draw (and its GpuDraw block) of a Scene::draws entry: planFrame leaves out draws without indices.
// Where the plan put `draw`'s constants: its place in the frame's draw order (scene/draw_rules.h drawOrder,
// which leaves out draws without indices and puts glTF BLEND draws last, back to front).
size_t plannedIndex(const Scene& scene, const ViewSetup& view, int draw) {
    const std::vector<size_t> order = drawOrder(scene, view.view);
    for (size_t k = 0; k < order.size(); ++k)
        if (order[k] == size_t(draw)) return k;
    throw std::logic_error("explain: draw " + std::to_string(draw) + " is not in the frame's draw order");
}

glm::vec4 floatPixel(const ImageF& img, int x, int y) {
    const float* p = img.rgba.data() + (size_t(y) * size_t(img.width) + size_t(x)) * 4;
    return {p[0], p[1], p[2], p[3]};
}

// Conversion of a [0,1] colour to an 8-bit fixed-point value: round to nearest (GL 2.1 section 2.19.9,
// "Final Conversion"; Vulkan's UNORM rule is the same).
uint8_t toByte(float c) { return uint8_t(std::floor(double(c) * 255.0 + 0.5)); }

// Some draw of the scene changes the pixel by more than "the nearest fragment replaces it": the alpha test,
// the stencil test, blending, a colour mask or a logic op (as resolved, glTF's BLEND and MASK rules included).
bool combinesFragments(const Scene& scene) {
    for (const DrawItem& d : scene.draws) {
        const ResolvedDraw r = resolveDraw(scene, d, drawGlState(scene, d));
        if (r.alphaTest.enabled || r.stencil.test || r.blend.enabled || r.colorMask != kAllChannels || r.logicOp.enabled)
            return true;
    }
    return false;
}

// Draws [first, last) of `full` as a plan of their own (their constants copied, in order).
void subPlan(FramePlan& out, const FramePlan& full, size_t first, size_t last) {
    out.draws.assign(full.draws.begin() + std::ptrdiff_t(first), full.draws.begin() + std::ptrdiff_t(last));
    out.storage.clear();
    for (size_t i = first; i < last; ++i) out.storage.push_back(full.constants[i]);
    out.constants = ConstantBlocks{out.storage.data(), sizeof(gpu::GpuDraw), out.storage.size(), out.storage.size()};
    out.stencil = full.stencil;
    out.shader = full.shader;
}

}  // namespace

struct PixelExplainer::Impl {
    const vk::Context& ctx;
    const Scene& scene;
    std::unique_ptr<vk::FixedFunctionPipeline> ownPipelines;  // unless the caller shares theirs
    vk::FixedFunctionPipeline& pipelines;
    IdScene ids;
    vk::Renderer idRenderer;
    vk::Offscreen bytes, floats;  // one target format each, so neither reallocates between passes
    // The last triangle's capture scenes (stable addresses: their renderers refer to them).
    TriangleRef captured;
    // Corners 0..2, then the texel captures of unit 0, 1, ... (GL 1.3 multitexture: one per unit).
    std::array<std::unique_ptr<Scene>, 3 + kMaxTextureUnits> captureScenes;
    std::array<std::unique_ptr<vk::Renderer>, 3 + kMaxTextureUnits> captureRenderers;
    FramePlan plan;       // the derived scenes' frames
    FramePlan scenePlan;  // the explained scene's frame: its GpuDraw blocks are the ones explained
    FramePlan part;       // some of its draws (the fragment list)

    // The fragment list (PixelExplanation::fragments): for each planned draw, its colour alone at the pixel
    // (the per-fragment operations off; the missed colour where it does not cover it), and for those that
    // cover it the frame rendered up to the draw before it and up to it.
    void fragments(PixelExplanation& e, vk::Renderer& sceneRenderer, const ViewSetup& view, const FrameSettings& frame) {
        const std::vector<size_t> order = drawOrder(scene, view.view);
        const auto pixelAfter = [&](size_t drawn) {  // the frame's first `drawn` planned draws
            subPlan(part, scenePlan, 0, drawn);
            const Image img = bytes.render(sceneRenderer, part, frame.width, frame.height, frame.background);
            const uint8_t* p = img.pixel(e.x, e.y);
            return glm::u8vec4(p[0], p[1], p[2], p[3]);
        };
        for (size_t k = 0; k < scenePlan.draws.size() && k < order.size(); ++k) {
            subPlan(part, scenePlan, k, k + 1);
            PlannedDraw& alone = part.draws[0];
            alone.depth.test = false;
            alone.blend.enabled = false;
            alone.colorMask = kAllChannels;
            alone.alphaFunc = CompareFunc::Always;
            alone.stencil = StencilState{};
            alone.logicOp = LogicOpState{};
            alone.clear.reset();
            const glm::vec4 source = floatPixel(floats.renderFloat(sceneRenderer, part, frame.width, frame.height, kMissed), e.x, e.y);
            if (source == kMissed) continue;
            if (e.fragments.size() == PixelExplanation::kMaxFragments) {
                ++e.fragmentsLeftOut;
                continue;
            }
            const DrawItem& item = scene.draws.at(order[k]);
            const ResolvedDraw rd = resolveDraw(scene, item, drawGlState(scene, item));
            FragmentStep f;
            f.draw = int(order[k]);
            f.nodeName = item.nodeName;
            f.materialName = rd.material ? rd.material->name : "";
            f.source = source;
            f.before = pixelAfter(k);
            f.after = pixelAfter(k + 1);
            f.clearBefore = scenePlan.draws[k].clear.has_value();
            f.alphaTest = rd.alphaTest;
            f.stencil = rd.stencil;
            f.depth = rd.depth;
            f.blend = rd.blend;
            f.logicOp = rd.logicOp;
            f.colorMask = rd.colorMask;
            e.fragments.push_back(std::move(f));
        }
    }

    Impl(const vk::Context& c, vk::FixedFunctionPipeline* shared, const Scene& s)
        : ctx(c), scene(s), ownPipelines(shared ? nullptr : std::make_unique<vk::FixedFunctionPipeline>(c)),
          pipelines(shared ? *shared : *ownPipelines), ids(makeIdScene(s)), idRenderer(c, pipelines, ids.scene), bytes(c),
          floats(c) {}

    // Builds (once per triangle) and re-syncs the capture scene `slot`, draws it, reads the pixel.
    std::optional<glm::vec4> capture(size_t slot, TriangleRef t, const ViewSetup& view, const FrameSettings& frame,
                                     int x, int y) {
        // Slots 0 .. 2 a corner's colour, 3 unit 0's texel, 4 + i unit i + 1's texel.
        const CaptureKind kind = slot >= 3 ? CaptureKind::Texel : CaptureKind::Vertex;
        const int unitOrCorner = slot >= 3 ? int(slot) - 3 : int(slot);
        if (!captureScenes[slot]) {
            captureScenes[slot] = std::make_unique<Scene>(makeCaptureScene(scene, t, kind, unitOrCorner));
            captureRenderers[slot] = std::make_unique<vk::Renderer>(ctx, pipelines, *captureScenes[slot]);
        } else {
            syncCaptureScene(*captureScenes[slot], scene, t, kind, unitOrCorner);
        }
        planFrame(plan, *captureScenes[slot], view);
        const ImageF img = floats.renderFloat(*captureRenderers[slot], plan, frame.width, frame.height, kMissed);
        const glm::vec4 v = floatPixel(img, x, y);
        if (v == kMissed) return std::nullopt;
        return v;
    }
};

PixelExplainer::PixelExplainer(const vk::Context& ctx, const Scene& scene)
    : impl_(std::make_unique<Impl>(ctx, nullptr, scene)) {}

PixelExplainer::PixelExplainer(const vk::Context& ctx, vk::FixedFunctionPipeline& pipelines, const Scene& scene)
    : impl_(std::make_unique<Impl>(ctx, &pipelines, scene)) {}

PixelExplainer::~PixelExplainer() = default;

PixelExplanation PixelExplainer::explain(vk::Renderer& sceneRenderer, const ViewSetup& view,
                                         const FrameSettings& frame, int x, int y) {
    Impl& m = *impl_;
    const Scene& scene = m.scene;
    if (x < 0 || y < 0 || x >= frame.width || y >= frame.height)
        throw UsageError("--pixel " + std::to_string(x) + "," + std::to_string(y) + " is outside the " +
                         std::to_string(frame.width) + "x" + std::to_string(frame.height) + " frame");
    PixelExplanation e;
    e.x = x;
    e.y = y;
    e.width = frame.width;
    e.height = frame.height;
    e.background = frame.background;

    // 1. The render itself: what `lampa render` writes, and the same pixel before the 8-bit conversion.
    planFrame(m.scenePlan, scene, view);
    const Image image = m.bytes.render(sceneRenderer, m.scenePlan, frame.width, frame.height, frame.background);
    const uint8_t* px = image.pixel(x, y);
    e.written = glm::u8vec4(px[0], px[1], px[2], px[3]);
    {
        const ImageF f = m.floats.renderFloat(sceneRenderer, m.scenePlan, frame.width, frame.height, frame.background);
        e.writtenFloat = floatPixel(f, x, y);
    }

    // 2. Which triangle: the ID render (same rasterisation, culling and depth test).
    syncIdScene(m.ids, scene);
    planFrame(m.plan, m.ids.scene, view);
    const Image idImage = m.bytes.render(m.idRenderer, m.plan, frame.width, frame.height, glm::vec4(0.0f));
    e.triangle = decodeId(m.ids, idImage.pixel(x, y));
    if (combinesFragments(scene)) m.fragments(e, sceneRenderer, view, frame);
    if (!e.covered()) {
        e.clamped = e.sum = e.background;
        e.cpuWritten = glm::u8vec4(toByte(e.background.r), toByte(e.background.g), toByte(e.background.b),
                                   toByte(e.background.a));
        return e;
    }
    const TriangleRef t = e.triangle;
    const DrawItem& item = scene.draws.at(size_t(t.draw));
    const GlState gl = drawGlState(scene, item);
    const ResolvedDraw rd = resolveDraw(scene, item, gl);
    const gpu::GpuDraw& d = m.scenePlan.constants[plannedIndex(scene, view, t.draw)];
    e.nodeName = item.nodeName;
    e.primitive = item.primitive;
    e.material = scene.primitives.at(size_t(item.primitive)).material;
    e.materialName = rd.material->name;
    e.lighting = has(d.flags.x, LAMPA_LIGHTING);
    e.twoSide = has(d.flags.x, LAMPA_TWO_SIDE);
    e.separateSpecular = e.lighting && has(d.flags.x, LAMPA_SEPARATE_SPECULAR);
    e.flat = rd.shadeModel == ShadeModel::Flat;
    e.cull = rd.cull;
    e.frontFace = rd.frontFace;
    e.texture = rd.texture;
    e.texGen = rd.texGen.any();
    if (rd.alphaMode == AlphaMode::Blend && rd.blend == sceneBlend(true))
        e.alphaNote = "this draw is blended (alphaMode BLEND: glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA), "
                      "rule A3) over what lies behind it; the breakdown is of its own colour, before blending";
    else if (rd.blend.enabled || rd.colorMask != kAllChannels)
        e.alphaNote = "this draw is blended or colour-masked (LAMPA_fixed_function 1.2 blend / colorMask) over what lies "
                      "behind it; the breakdown is of its own colour, before blending and masking";
    else if (rd.alphaTest.enabled)
        e.alphaNote = "this draw is alpha-tested (alphaMode MASK, rule A2, or LAMPA_fixed_function 1.2 alphaTest); "
                      "explain names it as covering even where the alpha test discards it";
    for (const DrawItem& other : scene.draws) {
        if (!e.alphaNote.empty()) break;
        const ResolvedDraw o = resolveDraw(scene, other, drawGlState(scene, other));
        if (o.alphaMode == AlphaMode::Blend)
            e.alphaNote = "blended draws (alphaMode BLEND, rule A3) may lie in front of this one, so the written value "
                          "can differ from this breakdown (the fragments above show each draw's part)";
        else if (o.blend.enabled || o.colorMask != kAllChannels)
            e.alphaNote = "blended or colour-masked draws (LAMPA_fixed_function 1.2) may lie in front of this one, so "
                          "the written value can differ from this breakdown (the fragments above show each draw's part)";
        else if (o.alphaTest.enabled)
            e.alphaNote = "alpha-tested draws (alphaMode MASK, rule A2, or a 1.2 alphaTest) may lie in front of this "
                          "one: the ID render treats them as opaque (the fragments above show which passed)";
    }

    // 3. The corners: window positions, facing (GL 2.1 3.5.1: the sign of the window-space area).
    const Primitive& prim = scene.primitives.at(size_t(item.primitive));
    const std::array<Vertex, 3> v = triangleVertices(scene, t);
    double area = 0;
    for (int k = 0; k < 3; ++k) {
        CornerExplanation& c = e.corners[size_t(k)];
        c.index = prim.indices.at(3 * size_t(t.triangle) + size_t(k));
        c.vertex = v[size_t(k)];
        c.clip = clipPosition(d, c.vertex);
        const double w = c.clip.w;
        c.window = glm::dvec2((double(c.clip.x) / w + 1.0) * 0.5 * frame.width,
                              frame.height - (double(c.clip.y) / w + 1.0) * 0.5 * frame.height);
    }
    for (int k = 0; k < 3; ++k) {
        const glm::dvec2 a = e.corners[size_t(k)].window, b = e.corners[size_t((k + 1) % 3)].window;
        area += a.x * (frame.height - b.y) - b.x * (frame.height - a.y);  // in GL's y-up window
    }
    e.frontFacing = (area > 0) == (rd.frontFace == FrontFace::CCW);
    const int face = (!e.frontFacing && e.twoSide) ? 1 : 0;
    for (int k = 0; k < 3; ++k) {
        CornerExplanation& c = e.corners[size_t(k)];
        c.lighting = lightVertex(d, c.vertex, face);
        const glm::vec4 p = c.lighting.primary, s = c.lighting.secondary;
        c.cpuColour = glm::clamp(e.separateSpecular ? glm::vec4(glm::vec3(p) + glm::vec3(s), p.a) : p, 0.0f, 1.0f);
    }
    // 4. The GPU's corner colours and texel (captures of the same triangle).
    if (!(m.captured.draw == t.draw && m.captured.triangle == t.triangle)) {
        for (auto& s : m.captureRenderers) s.reset();
        for (auto& s : m.captureScenes) s.reset();
        m.captured = t;
    }
    for (size_t k = 0; k < 3; ++k) e.corners[k].gpuColour = m.capture(k, t, view, frame, x, y);
    // A texture copied from the framebuffer between draws (1.2 node "copies") holds the render's own pixels, which a
    // capture drawn alone does not have: its texel is not captured.
    if (e.texture >= 0 && !scene.textures.at(size_t(e.texture)).copyTarget) e.texel = m.capture(3, t, view, frame, x, y);

    // 5. Interpolation at the pixel centre: window-space weights, then perspective-correct (GL 2.1 eq. 3.6).
    const glm::dvec2 p(x + 0.5, y + 0.5);
    auto edge = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 q) { return (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x); };
    const glm::dvec2 w0 = e.corners[0].window, w1 = e.corners[1].window, w2 = e.corners[2].window;
    const double full = edge(w0, w1, w2);
    e.screenWeights = glm::dvec3(edge(w1, w2, p), edge(w2, w0, p), edge(w0, w1, p)) / full;
    glm::dvec3 pw(e.screenWeights.x / e.corners[0].clip.w, e.screenWeights.y / e.corners[1].clip.w,
                  e.screenWeights.z / e.corners[2].clip.w);
    pw /= (pw.x + pw.y + pw.z);
    e.weights = e.flat ? glm::vec3(0, 0, 1) : glm::vec3(pw);
    if (rd.polygonMode == PolygonMode::Point) {
        // GL 2.1 section 3.5.4: each vertex a point of its own colour; the one covering the pixel is the nearest.
        double best = 1e300;
        for (int k = 0; k < 3; ++k) {
            const glm::dvec2 d = e.corners[size_t(k)].window - p;
            if (glm::dot(d, d) < best) {
                best = glm::dot(d, d);
                e.pointCorner = k;
            }
        }
        e.weights = glm::vec3(0);
        e.weights[e.pointCorner] = 1;
        pw = glm::dvec3(e.weights);
    }
    e.uv = glm::vec2(pw.x) * v[0].uv + glm::vec2(pw.y) * v[1].uv + glm::vec2(pw.z) * v[2].uv;
    glm::vec4 pc[3], sc[3];
    for (int k = 0; k < 3; ++k) {
        const CornerExplanation& c = e.corners[size_t(k)];
        // The GPU's colour when it is the primary alone; with a separate secondary colour the capture shows
        // their sum, so the CPU's two are interpolated.
        pc[k] = (!e.separateSpecular && c.gpuColour) ? *c.gpuColour : c.lighting.primary;
        sc[k] = c.lighting.secondary;
    }
    const glm::vec3 wt = e.weights;
    e.primary = pc[0] * wt.x + pc[1] * wt.y + pc[2] * wt.z;
    e.secondary = sc[0] * wt.x + sc[1] * wt.y + sc[2] * wt.z;
    // GL_MODULATE (GL 2.1 3.8.13, table 3.22), then the colour sum (3.9) and the clamp.
    // The texture environment (tables 3.22-3.23), as fixed_function.frag computes it.
    e.texEnv = rd.texEnv.mode;
    e.modulated = e.primary;
    if (e.texel) e.modulated = environmentColour(rd.texEnv, scene.textures.at(size_t(rd.texture)).baseFormat, *e.texel,
                                                 e.primary, e.primary);
    e.firstUnit = e.modulated;
    // GL 1.3 multitexture: units 1 .. in order, each environment on the unit before's result (PREVIOUS), with the
    // primary colour as PRIMARY_COLOR, each unit's texel captured as unit 0's.
    for (size_t u = 0; u < rd.units.size(); ++u) {
        const TextureUnit& unit = rd.units[u];
        if (unit.texture < 0) continue;
        PixelExplanation::UnitTerm term;
        term.unit = int(u + 1);
        term.texture = unit.texture;
        term.env = unit.env.mode;
        if (!scene.textures.at(size_t(unit.texture)).copyTarget) term.texel = m.capture(4 + u, t, view, frame, x, y);
        if (term.texel)
            e.modulated = environmentColour(unit.env, scene.textures.at(size_t(unit.texture)).baseFormat, *term.texel,
                                            e.modulated, e.primary);
        term.result = e.modulated;
        e.units.push_back(term);
    }
    e.sum = e.separateSpecular ? glm::vec4(glm::vec3(e.modulated) + glm::vec3(e.secondary), e.modulated.a) : e.modulated;
    e.fogged = e.sum;
    if (rd.fog.enabled) {
        // The fog (GL 2.1 section 3.10) as the fragment stage computes it from the draw's constants: the
        // corners' |z_eye| (the modelview's third row), or their |fog coordinate| under GL_FOG_COORD_SRC
        // GL_FOG_COORD, perspective-correct weights even under GL_FLAT.
        e.fog = rd.fog;
        double z = 0;
        for (int k = 0; k < 3; ++k) {
            const glm::vec4 eye = d.modelview * glm::vec4(v[size_t(k)].position, 1.0f);
            z += pw[k] * std::fabs(double(rd.fog.fromCoord ? v[size_t(k)].fogCoord : eye.z));
        }
        e.fogDistance = float(z);
        const glm::vec4 q = d.fogParams;
        const double f = rd.fog.mode == FogMode::Linear ? z * q.x + q.y
                         : rd.fog.mode == FogMode::Exp  ? std::exp2(-z * q.z)
                                                        : std::exp2(-(z * q.w) * (z * q.w));
        e.fogFactor = float(std::clamp(f, 0.0, 1.0));
        const glm::vec3 rgb = glm::vec3(d.fogColor) * (1.0f - e.fogFactor) + glm::vec3(e.sum) * e.fogFactor;
        e.fogged = glm::vec4(rgb, e.sum.a);
    }
    e.clamped = glm::clamp(e.fogged, 0.0f, 1.0f);
    e.cpuWritten = glm::u8vec4(toByte(e.clamped.r), toByte(e.clamped.g), toByte(e.clamped.b), toByte(e.clamped.a));
    return e;
}

}  // namespace lampa::explain
