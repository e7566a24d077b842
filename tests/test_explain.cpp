// `lampa explain` (tools/explain, docs/explain.md): the value it explains is the pixel `lampa render` writes,
// bit for bit, on random pixels of every demo scene; the lecture's worked example prints its sum term by
// term; the GPU's per-vertex colours (flat captures) equal the CPU's lighting sum (scene/lighting_breakdown.h).
#include <algorithm>
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include <nlohmann/json.hpp>

#include "scene/explain_scenes.h"
#include "scene/frame_plan.h"
#include "scene/lighting_breakdown.h"
#include "image/image.h"
#include "explain/explain_report.h"
#include "explain/pixel_explainer.h"
#include "job/render_job.h"
#include "test_reference_support.h"
#include "test_support.h"
#include "vk/context.h"
#include "vk/headless_renderer.h"
#include "vk/renderer.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> demoScenes() {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(std::string(LAMPA_SOURCE_DIR) + "/scenes"))
        if (e.path().extension() == ".gltf") out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

// The job `lampa explain` prepares for a scene at w x h (its first camera).
job::Job sizedJob(const std::string& path, int w, int h) {
    job::JobRequest req;
    req.scenePath = path;
    req.size = glm::ivec2(w, h);
    req.frame.width = w;
    req.frame.height = h;
    return job::prepareJob(req);
}

}  // namespace

TEST(Explain, LectureWorkedExamplePrintsTheSum) {
    const Scene s = test::workedExampleScene();
    const vk::Context ctx(vk::ContextCreateInfo{.validation = true});
    vk::Renderer renderer(ctx, s);
    explain::PixelExplainer ex(ctx, s);
    const ViewSetup view = viewSetup(selectCamera(s, ""), 64, 64);
    const FrameSettings frame{.width = 64, .height = 64, .background = {0, 0, 0, 1}};
    const explain::PixelExplanation e = ex.explain(renderer, view, frame, 32, 32);
    EXPECT_EQ(e.written, glm::u8vec4(40, 30, 110, 255));
    ASSERT_TRUE(e.covered());
    const std::string text = explain::explainText(e, s);
    EXPECT_NE(text.find("(20,0,30) + (20,30,50) + (0,0,30) = (40,30,110)"), std::string::npos) << text;
    for (const explain::CornerExplanation& c : e.corners) {
        EXPECT_EQ(explain::lectureSum(c.lighting), "(20,0,30) + (20,30,50) + (0,0,30) = (40,30,110)");
        ASSERT_EQ(c.lighting.lights.size(), 1u);
        EXPECT_EQ(c.lighting.lights[0].nDotL, 1.0f);
        EXPECT_EQ(c.lighting.lights[0].specularFactor, 1.0f);  // N.H = 1: 1^10
        EXPECT_TRUE(c.agrees()) << "GPU vertex colour differs from the CPU's";
    }
    EXPECT_EQ(e.cpuWritten, e.written) << text;
    // The short form (explain's default, the viewer's panel; issue 23 item 4): each term labelled, the light by
    // its scene name and GL index, in a few lines; the full derivation stays for --verbose.
    const std::string brief = explain::explainShortText(e, s);
    const std::string light = s.lightNames.empty() || s.lightNames[0].empty() ? "GL_LIGHT0"
                                                                              : "\"" + s.lightNames[0] + "\" (GL_LIGHT0)";
    EXPECT_NE(brief.find("vertex 0: (40,30,110) = " + light + " [ambient (0,0,30) + diffuse (20,0,30) + specular (20,30,50)]"),
              std::string::npos) << brief;
    EXPECT_NE(brief.find("vertex 1: the same"), std::string::npos) << brief;
    EXPECT_NE(brief.find("(40,30,110,255) = the written value"), std::string::npos) << brief;
    const auto lines = [](const std::string& t) { return std::count(t.begin(), t.end(), '\n') + 1; };
    EXPECT_LE(lines(brief), 12) << brief;
    EXPECT_GE(lines(text), 3 * lines(brief)) << "the verbose form is the full derivation";
    EXPECT_EQ(ctx.validationMessages(), 0);
}

// glPolygonMode GL_POINT (1.2): the lecture square drawn as its vertices' points of size 5; the pixel under a
// point is that vertex's colour, which explain names (interpolating across the triangle instead extrapolates
// the weights, and the CPU's value then differs from the render's).
TEST(Explain, APointOfAPolygonDrawnAsPoints) {
    Scene s = test::workedExampleScene();
    s.gl.polygonMode = PolygonMode::Point;
    s.gl.point.size = 5;
    s.primitives[0].vertices[1].color = {0.2f, 0.9f, 0.4f, 1};  // unlit, so that the vertices differ
    s.gl.lighting = false;
    const vk::Context ctx(vk::ContextCreateInfo{.validation = true});
    vk::Renderer renderer(ctx, s);
    explain::PixelExplainer ex(ctx, s);
    const ViewSetup view = viewSetup(selectCamera(s, ""), 64, 64);
    const FrameSettings frame{.width = 64, .height = 64, .background = {0, 0, 0, 1}};
    int explained = 0;
    for (int y = 0; y < 64 && explained < 3; ++y)
        for (int x = 0; x < 64 && explained < 3; ++x) {
            const explain::PixelExplanation e = ex.explain(renderer, view, frame, x, y);
            if (!e.covered()) continue;
            ++explained;
            EXPECT_GE(e.pointCorner, 0) << x << "," << y;
            EXPECT_EQ(e.cpuWritten, e.written) << explain::explainText(e, s);
            EXPECT_NE(explain::explainText(e, s).find("glPolygonMode GL_POINT"), std::string::npos);
        }
    EXPECT_EQ(explained, 3) << "no point covered the scan's pixels";
    EXPECT_EQ(ctx.validationMessages(), 0);
}

// GL_MODULATE: a 2x2 NEAREST texture on the lit lecture square; the texel explain shows (the GPU's, from a
// texel capture) is the texture's texel at the pixel, and primary x texel gives the written value.
TEST(Explain, TextureModulation) {
    Scene s = test::workedExampleScene();
    const uint8_t texels[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 200, 100, 50, 128};
    Texture t;
    t.name = "probe";
    t.sampler.mag = t.sampler.min = TexFilter::Nearest;
    t.levels.push_back(TexLevel{2, 2, std::vector<uint8_t>(texels, texels + 16)});
    s.textures.push_back(t);
    s.materials[0].texture = 0;
    for (Vertex& v : s.primitives[0].vertices) v.uv = {(v.position.x + 1) / 2, (1 - v.position.y) / 2};
    const vk::Context ctx(vk::ContextCreateInfo{.validation = true});
    vk::Renderer renderer(ctx, s);
    explain::PixelExplainer ex(ctx, s);
    const ViewSetup view = viewSetup(selectCamera(s, ""), 64, 64);
    const FrameSettings frame{.width = 64, .height = 64, .background = {0, 0, 0, 1}};
    vk::HeadlessRenderer render(s, {.validation = true});
    const Image img = render.render(view, frame);
    // The square spans about pixels 9..54: one pixel inside each quarter (texel) of it.
    const glm::ivec2 picks[4] = {{20, 20}, {44, 20}, {20, 44}, {44, 44}};
    for (int i = 0; i < 4; ++i) {
        const explain::PixelExplanation e = ex.explain(renderer, view, frame, picks[i].x, picks[i].y);
        SCOPED_TRACE(explain::explainText(e, s));
        ASSERT_TRUE(e.covered());
        ASSERT_EQ(e.texture, 0);
        ASSERT_TRUE(e.texel.has_value());
        // The texel as the sampler returns it: the UNORM value k as a float (llvmpipe's k/255 may be 1 ULP
        // from the correctly rounded one), 8-bit k exactly.
        for (int c = 0; c < 4; ++c) {
            EXPECT_NEAR((*e.texel)[c], texels[4 * i + c] / 255.0f, 1e-6f);
            EXPECT_EQ(test::toByte((*e.texel)[c]), texels[4 * i + c]);
        }
        const uint8_t* p = img.pixel(picks[i].x, picks[i].y);
        EXPECT_EQ(e.written, glm::u8vec4(p[0], p[1], p[2], p[3]));
        EXPECT_EQ(e.cpuWritten, e.written);
        EXPECT_NE(explain::explainText(e, s).find("GL_MODULATE"), std::string::npos);
    }
    EXPECT_EQ(ctx.validationMessages(), 0);
}

// A pixel no triangle covers is the background, and says so.
TEST(Explain, BackgroundPixel) {
    const Scene s = test::workedExampleScene();
    const vk::Context ctx(vk::ContextCreateInfo{.validation = true});
    vk::Renderer renderer(ctx, s);
    explain::PixelExplainer ex(ctx, s);
    const FrameSettings frame{.width = 64, .height = 64, .background = {0.25f, 0.5f, 0.75f, 1}};
    const explain::PixelExplanation e = ex.explain(renderer, viewSetup(selectCamera(s, ""), 64, 64), frame, 0, 0);
    EXPECT_FALSE(e.covered());
    EXPECT_EQ(e.written, glm::u8vec4(64, 128, 191, 255));
    EXPECT_EQ(e.cpuWritten, e.written);
    EXPECT_NE(explain::explainText(e, s).find("no triangle covers it"), std::string::npos);
}

// LAMPA_fixed_function 1.2 blending and colour masks: the ID render stays opaque and writes every channel, so
// explain still names the draw (here one that writes no colour at all) and says what it does not model.
TEST(Explain, BlendedAndMaskedDrawsAreStillNamedAndNoted) {
    Scene s = test::workedExampleScene();
    s.gl.blend = BlendState{true, BlendFactor::One, BlendFactor::One, BlendFactor::One, BlendFactor::One,
                            BlendEquation::Add, BlendEquation::Add, glm::vec4(0)};
    s.gl.colorMask = ColorMask{false, false, false, false};
    const vk::Context ctx(vk::ContextCreateInfo{.validation = true});
    vk::Renderer renderer(ctx, s);
    explain::PixelExplainer ex(ctx, s);
    const FrameSettings frame{.width = 64, .height = 64, .background = {0.25f, 0.5f, 0.75f, 1}};
    const explain::PixelExplanation e = ex.explain(renderer, viewSetup(selectCamera(s, ""), 64, 64), frame, 32, 32);
    EXPECT_TRUE(e.covered());
    EXPECT_EQ(e.written, glm::u8vec4(64, 128, 191, 255));  // nothing written over the background
    EXPECT_NE(e.alphaNote.find("blended or colour-masked"), std::string::npos) << e.alphaNote;
    EXPECT_EQ(ctx.validationMessages(), 0);
}

// The fragment list of a blended pixel and of a stencilled one (scenes/demo_blend_lines_stencil.gltf, 160x90):
// each draw that covers the pixel, in draw order, its own colour there and the pixel before and after it; the
// last step's after is the written value; the glass step is GL's blend equation of its colour over the
// floor's (GL 2.1 section 4.1.8: C = Cs As + Cd (1 - As), A = As As + Ad (1 - As)) within 8-bit rounding; the
// stencil-only window changes nothing and the sphere behind it replaces the background.
TEST(Explain, FragmentsOfABlendedAndAStencilledPixel) {
    const job::Job job = sizedJob(std::string(LAMPA_SOURCE_DIR) + "/scenes/demo_blend_lines_stencil.gltf", 160, 90);
    const vk::Context ctx(vk::ContextCreateInfo{.validation = true});
    vk::Renderer renderer(ctx, job.scene);
    explain::PixelExplainer ex(ctx, job.scene);
    const auto nodes = [](const explain::PixelExplanation& e) {
        std::vector<std::string> n;
        for (const explain::FragmentStep& f : e.fragments) n.push_back(f.nodeName);
        return n;
    };
    const explain::PixelExplanation glass = ex.explain(renderer, job.view, job.frame, 105, 60);
    ASSERT_EQ(nodes(glass), (std::vector<std::string>{"floor", "glass_blend_over"}));
    const explain::FragmentStep& floor = glass.fragments[0];
    const explain::FragmentStep& over = glass.fragments[1];
    EXPECT_TRUE(floor.changed());
    EXPECT_EQ(over.before, floor.after);
    EXPECT_EQ(over.after, glass.written);
    EXPECT_TRUE(over.blend.enabled);
    const float a = over.source.a;
    for (int c = 0; c < 4; ++c) {
        const float src = c < 3 ? over.source[c] * a : a * a;
        const float expected = (src + float(over.before[c]) / 255.0f * (1.0f - a)) * 255.0f;
        EXPECT_NEAR(float(over.after[c]), expected, 1.0f) << "channel " << c;
    }
    const std::string text = explainText(glass, job.scene);
    EXPECT_NE(text.find("blend SRC_ALPHA, ONE_MINUS_SRC_ALPHA: " + std::string("(142,147,162,255) -> (102,128,175,192)")),
              std::string::npos) << text;
    const nlohmann::json j = explainJson(glass, job.scene);
    EXPECT_EQ(j.at("fragments").size(), 2u);
    const explain::PixelExplanation red = ex.explain(renderer, job.view, job.frame, 54, 37);
    ASSERT_EQ(nodes(red), (std::vector<std::string>{"window_stencil", "behind_red"}));
    EXPECT_FALSE(red.fragments[0].changed());
    EXPECT_TRUE(red.fragments[0].stencil.test);
    EXPECT_EQ(red.fragments[0].colorMask, (ColorMask{false, false, false, false}));
    EXPECT_EQ(red.fragments[1].before, red.fragments[0].after);
    EXPECT_EQ(red.fragments[1].after, red.written);
    EXPECT_EQ(red.fragments[1].stencil.func, CompareFunc::Equal);
    EXPECT_EQ(ctx.validationMessages(), 0);
}

// An opaque scene lists no fragments (the nearest one is the written one) and renders nothing more for them.
TEST(Explain, OpaqueScenesListNoFragments) {
    const job::Job job = sizedJob(std::string(LAMPA_SOURCE_DIR) + "/scenes/demo_diffuse.gltf", 64, 36);
    const vk::Context ctx(vk::ContextCreateInfo{.validation = true});
    vk::Renderer renderer(ctx, job.scene);
    explain::PixelExplainer ex(ctx, job.scene);
    const explain::PixelExplanation e = ex.explain(renderer, job.view, job.frame, 32, 18);
    EXPECT_TRUE(e.fragments.empty());
    EXPECT_EQ(explainJson(e, job.scene).at("fragments").size(), 0u);
}

// The acceptance check: on random pixels of every scene in scenes/, the written value explain reports is
// the pixel lampa render's own path (HeadlessRenderer, the same job preparation) writes, and every covering
// vertex's CPU lighting sum equals the colour the GPU computed for it. Prints how often the CPU's own
// interpolation reproduces the 8-bit value too (docs/explain.md says why it need not).
// The viewer gives a draw a node block when its per-fragment state is edited (panels.cpp nodeBlock): the
// ID scene explain renders follows the draw to its new block, so the nearest fragment is the edited render's.
TEST(Explain, IdSceneFollowsANodeBlockAddedLive) {
    job::JobRequest req;
    req.scenePath = std::string(LAMPA_SOURCE_DIR) + "/scenes/demo_blend_lines_stencil.gltf";
    Scene live = job::prepareJob(req).scene;
    IdScene ids = makeIdScene(live);
    size_t d = 0;
    while (d < live.draws.size() && live.draws[d].state >= 0) ++d;
    ASSERT_LT(d, live.draws.size()) << "a draw without a node block";
    NodeState edited;
    edited.depth = DepthState{false, CompareFunc::Always, false};
    live.nodeStates.push_back(edited);
    live.draws[d].state = int(live.nodeStates.size()) - 1;
    syncIdScene(ids, live);
    EXPECT_EQ(ids.scene.draws[d].state, live.draws[d].state);
    ASSERT_EQ(ids.scene.nodeStates.size(), live.nodeStates.size());
    EXPECT_EQ(ids.scene.nodeStates.back().depth, edited.depth);
}

TEST(Explain, WrittenValueIsTheRenderedPixelOnEveryDemoScene) {
    const int w = 96, h = 54, perScene = 5;
    std::mt19937 rng(20261216);
    int pixels = 0, covered = 0, cpuEqual = 0, cpuOffByOne = 0, alphaNoted = 0, cornersEqual = 0, cornersPow = 0, corners = 0;
    // One device for `render`'s pixels and one for the explainer, each scene handed over in turn (as lampa
    // render --views does): the scenes share the devices and the pipelines, not their start-up.
    vk::HeadlessRenderer render(vk::ContextOptions{.validation = true});
    const vk::Context ctx(vk::ContextCreateInfo{.validation = true});
    vk::FixedFunctionPipeline pipelines(ctx);  // the explain side's renderers share one pipeline set too
    for (const std::string& path : demoScenes()) {
        SCOPED_TRACE(path);
        job::Job job = sizedJob(path, w, h);
        render.setScene(job.scene);
        const Image rendered = render.render(job.view, job.frame);
        vk::Renderer renderer(ctx, pipelines, job.scene);
        explain::PixelExplainer ex(ctx, pipelines, job.scene);
        // Random pixels, and the pixel under the middle triangle of each of (up to 8) draws, so that every
        // material of a demo is explained, not only those the random pixels hit.
        std::vector<glm::ivec2> picks;
        for (int i = 0; i < perScene; ++i) picks.emplace_back(int(rng() % unsigned(w)), int(rng() % unsigned(h)));
        FramePlan plan;
        planFrame(plan, job.scene, job.view);
        for (size_t d = 0, k = 0; d < job.scene.draws.size() && picks.size() < size_t(perScene) + 8; ++d) {
            const Primitive& prim = job.scene.primitives[size_t(job.scene.draws[d].primitive)];
            if (prim.indices.empty()) continue;
            const gpu::GpuDraw& block = plan.constants[k++];
            glm::dvec2 c(0);
            const size_t t = prim.indices.size() / 6;
            for (int j = 0; j < 3; ++j) {
                const glm::vec4 clip = clipPosition(block, prim.vertices[prim.indices[3 * t + size_t(j)]]);
                c += glm::dvec2((clip.x / clip.w + 1) * 0.5 * w, h - (clip.y / clip.w + 1) * 0.5 * h) / 3.0;
            }
            if (c.x >= 0 && c.y >= 0 && c.x < w && c.y < h) picks.emplace_back(int(c.x), int(c.y));
        }
        for (const glm::ivec2 pick : picks) {
            const int x = pick.x, y = pick.y;
            const explain::PixelExplanation e = ex.explain(renderer, job.view, job.frame, x, y);
            const uint8_t* p = rendered.pixel(x, y);
            ASSERT_EQ(e.written, glm::u8vec4(p[0], p[1], p[2], p[3])) << "pixel " << x << "," << y;
            ++pixels;
            if (!e.covered()) continue;
            ++covered;
            for (const explain::CornerExplanation& c : e.corners) {
                ++corners;
                ASSERT_TRUE(c.gpuColour) << "capture missed pixel " << x << "," << y;
                bool inexact = false;
                for (const LightTerm& t : c.lighting.lights) inexact = inexact || t.inexactPow;
                const glm::vec4 diff = glm::abs(*c.gpuColour - c.cpuColour);
                const float worst = std::max(std::max(diff.x, diff.y), std::max(diff.z, diff.w));
                if (c.agrees()) ++cornersEqual;
                else if (inexact) ++cornersPow;
                // Bit-identical unless a pow of llvmpipe's own was taken; then within its approximation.
                if (!inexact || worst > 1e-5f) {
                    EXPECT_TRUE(c.agrees()) << "pixel " << x << "," << y << " vertex " << c.index << ": CPU "
                                            << c.cpuColour.x << "," << c.cpuColour.y << "," << c.cpuColour.z << " GPU "
                                            << c.gpuColour->x << "," << c.gpuColour->y << "," << c.gpuColour->z
                                            << (inexact ? " (inexact pow, over 1e-5)" : "");
                }
            }
            const glm::ivec4 d = glm::abs(glm::ivec4(e.cpuWritten) - glm::ivec4(e.written));
            const int worst = std::max(std::max(d.x, d.y), std::max(d.z, d.w));
            if (worst == 0) ++cpuEqual;
            else if (worst == 1) ++cpuOffByOne;
            else if (!e.alphaNote.empty()) ++alphaNoted;  // MASK / BLEND: not modelled, and said so
            else ADD_FAILURE() << "pixel " << x << "," << y << ": CPU recomputation off by " << worst << "\n"
                               << explain::explainText(e, job.scene);
        }
        EXPECT_EQ(ctx.validationMessages(), 0);
        EXPECT_EQ(render.validationMessageCount(), 0);
    }
    std::printf("explain: %d pixels, %d covered; GPU vertex colour == CPU sum for %d/%d vertices (%d within 1e-5 "
                "after an inexact pow); CPU 8-bit value == written for %d, off by one for %d, differing under a "
                "MASK/BLEND note for %d\n",
                pixels, covered, cornersEqual, corners, cornersPow, cpuEqual, cpuOffByOne, alphaNoted);
    EXPECT_LT(alphaNoted, covered / 10) << "only the alpha demo's pixels may be noted";
    EXPECT_GT(covered, pixels / 2);
}

// The command line: `lampa explain --json -` reports the pixel `lampa render` wrote to its PNG.
TEST(Explain, CommandLineMatchesLampaRender) {
    const fs::path dir = fs::temp_directory_path() / ("lampa-explain-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string scene = std::string(LAMPA_SOURCE_DIR) + "/scenes/demo_specular_shininess.gltf";
    const std::string png = (dir / "r.png").string();
    const test::CommandResult rr = test::runLampa("render " + scene + " -q --size 160x90 -o " + png);
    ASSERT_EQ(rr.status, 0) << rr.output;
    const Image img = readPng(png);
    for (const glm::ivec2 xy : {glm::ivec2(80, 45), glm::ivec2(30, 60), glm::ivec2(1, 1)}) {
        const test::CommandResult e = test::runCommand("{ " + std::string(LAMPA_BINARY) + " explain " + scene +
                                                       " --size 160x90 --pixel " + std::to_string(xy.x) + "," +
                                                       std::to_string(xy.y) + " --json - 2>/dev/null; }");
        ASSERT_EQ(e.status, 0) << e.output;
        const nlohmann::json j = nlohmann::json::parse(e.output);
        const uint8_t* p = img.pixel(xy.x, xy.y);
        EXPECT_EQ(j.at("written"), nlohmann::json({p[0], p[1], p[2], p[3]})) << xy.x << "," << xy.y;
    }
    const test::CommandResult bad = test::runLampa("explain " + scene + " --size 160x90 --pixel 160,10");
    EXPECT_EQ(bad.status, 2) << bad.output;
    EXPECT_NE(bad.output.find("outside"), std::string::npos) << bad.output;
    const test::CommandResult bad2 = test::runLampa("explain " + scene + " --pixel 3");
    EXPECT_EQ(bad2.status, 2) << bad2.output;
    fs::remove_all(dir);
}

}  // namespace lampa
