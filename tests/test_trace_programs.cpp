// lampa import-trace against small GL 1.x programs of our own (tests/trace_programs/, one per group of calls):
// each captured by apitrace under Xvfb at test time, its frame 2 snapshotted by glretrace (the program's own
// pixels on Mesa) and imported; `reference --convention gl` must equal the snapshot (0 pixels) and `render`
// must equal `reference --convention vulkan` (0 pixels). Also the polygon split rule.
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "image/image.h"
#include "gl_import/primitive_assembly.h"
#include "trace_test_support.h"

namespace lampa::test {
namespace {

namespace fs = std::filesystem;
using gl_import::PrimitiveMode;

size_t rgbDiffCount(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height) return size_t(-1);
    size_t n = 0;
    for (size_t i = 0; i < size_t(a.width) * size_t(a.height); ++i)
        for (int c = 0; c < 3; ++c)
            if (a.rgba[4 * i + size_t(c)] != b.rgba[4 * i + size_t(c)]) {
                ++n;
                break;
            }
    return n;
}

#ifdef LAMPA_TRACE_PROGRAM_DIR
struct Captured {
    fs::path dir;
    std::string trace;
};

// Captures PROGRAM ARGS (it draws 3 frames and exits); empty trace when the tools are missing. `snapshots`:
// then, on the same Xvfb (one server start fewer per test), glretrace writes the replayed frame at each frame's
// end into c.dir/snap/, named by the frame's last call (glretrace -S frame).
Captured capture(const std::string& program, const std::string& args = "", bool snapshots = false) {
    Captured c;
    c.dir = fs::temp_directory_path() / ("lampa-program-" + program + "-" + std::to_string(::getpid()));
    fs::create_directories(c.dir);
    c.trace = (c.dir / (program + ".trace")).string();
    const std::string api = program.find("egl") != std::string::npos ? "--api egl " : "";  // an EGL program
    std::string run = "apitrace trace " + api + "-o '" + c.trace + "' '" + (std::string(LAMPA_TRACE_PROGRAM_DIR) + "/") + program + "' " + args;
    if (snapshots) {
        fs::create_directories(c.dir / "snap");
        run = "sh -c \"" + run + " && glretrace -s '" + (c.dir / "snap").string() + "/' -S frame '" + c.trace + "'\"";
    }
    const auto r = runCommand(withXvfb("800x600x24") + run);
    EXPECT_TRUE(fs::exists(c.trace)) << r.output;
    return c;
}

// Called after the exactness checks with the capture folder, the imported scene and the snapshot.
using AfterExact = std::function<void(const fs::path& dir, const std::string& scene, const Image& snapshot)>;

// The Khronos glTF-Validator (tools/scenegen/validate.sh, as the scenes_gltf_validator test runs it) finds no
// error in an imported scene; skipped when the validator cannot be installed (outside CI).
void expectValidGltf(const std::string& scene) {
    const auto v = runCommand((std::string("bash '") + LAMPA_SOURCE_DIR + "/tools/scenegen/validate.sh' '") + scene + "'");
    if (v.status == 77 && !underCi()) return;
    EXPECT_EQ(v.status, 0) << v.output;
    EXPECT_NE(v.output.find("ok "), std::string::npos) << v.output;
}

// Frame 2 of the program (run with `args`): the differing pixels of reference (gl) vs snapshot and of render
// vs reference (vulkan); `validate`: the imported scene passes the glTF-Validator.
void expectExact(const std::string& program, const std::string& args = "", bool validate = false,
                 const AfterExact& after = {}) {
    SCOPED_TRACE(program + " " + args);
    const Captured c = capture(program, args, true);
    ASSERT_TRUE(fs::exists(c.trace));
    const std::string scene = (c.dir / "f2.gltf").string();
    const auto imp = runLampa("import-trace '" + c.trace + "' -o '" + scene + "' --frame 2");
    ASSERT_EQ(imp.status, 0) << imp.output;
    if (validate) expectValidGltf(scene);
    const size_t at = imp.output.find("calls up to ");
    ASSERT_NE(at, std::string::npos) << imp.output;
    const std::string swap = std::to_string(std::stoull(imp.output.substr(at + 12)));
    // glretrace's snapshot at frame 2's last call (the capture's -S frame).
    const fs::path png = c.dir / "snap" / (std::string(10 - swap.size(), '0') + swap + ".png");
    ASSERT_TRUE(fs::exists(png)) << "no snapshot " << png;
    const std::string gl = (c.dir / "gl.png").string(), glvk = (c.dir / "glvk.png").string(),
                      vk = (c.dir / "vk.png").string();
    const auto rg = runLampa("reference '" + scene + "' -o '" + gl + "' --convention gl");
    ASSERT_EQ(rg.status, 0) << rg.output;
    ASSERT_EQ(runLampa("reference '" + scene + "' -o '" + glvk + "' --convention vulkan").status, 0);
    const auto r = runLampa("render '" + scene + "' -o '" + vk + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    // An imported scene carries no glTF value that contradicts its LAMPA_fixed_function one (one truth per value).
    EXPECT_EQ(r.output.find("one truth per value"), std::string::npos) << r.output;
    const Image snapshot = readPng(png.string()), ref = readPng(gl), refVk = readPng(glvk), lampa = readPng(vk);
    ASSERT_EQ(snapshot.width, 320);
    ASSERT_EQ(snapshot.height, 240);
    EXPECT_EQ(rgbDiffCount(snapshot, ref), 0u) << "reference (gl) vs the program's snapshot " << png << " " << gl;
    EXPECT_EQ(lampa.rgba, refVk.rgba) << "render vs reference (vulkan): " << vk << " " << glvk;
    if (after) after(c.dir, scene, snapshot);
    if (!::testing::Test::HasFailure()) fs::remove_all(c.dir);
}

// export-gl of an imported scene (docs/export-gl.md): the program compiles cleanly and draws the program's own
// pixels (the calls of 1.2 state export-gl writes: copies, combiners, level and LOD ranges).
void expectExportedProgramDrawsTheSnapshot(const fs::path& dir, const std::string& scene, const Image& snapshot) {
    const std::string c = (dir / "exported.c").string(), exe = (dir / "exported").string(), png = (dir / "exported.png").string();
    const auto exp = runLampa("export-gl '" + scene + "' -o '" + c + "' --size 320x240");
    ASSERT_EQ(exp.status, 0) << exp.output;
    const auto cc = runCommand("cc -std=c99 -Wall -Wextra -Werror -O0 '" + c + "' -o '" + exe +
                               "' -lOSMesa -lpng -lm -Wl,--unresolved-symbols=ignore-in-shared-libs");
    ASSERT_EQ(cc.status, 0) << "the exported program does not compile cleanly:\n" << cc.output;
    const auto run = runCommand("'" + exe + "' '" + png + "'");
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_EQ(rgbDiffCount(readPng(png), snapshot), 0u) << "exported program vs the program's snapshot: " << png;
}

// Node state blocks in an imported scene (LAMPA_fixed_function 1.1), counted.
size_t nodeBlocks(const nlohmann::json& doc) {
    size_t n = 0;
    for (const nlohmann::json& node : doc["nodes"])
        if (node.contains("extensions") && node["extensions"].contains("LAMPA_fixed_function")) ++n;
    return n;
}

// A frame whose state never changes between draws is written as before node blocks existed: no block (but
// for "modelview", the calls a draw's modelview was built by where Mesa's inverse of it depends on them), and no
// scene `lights` (every light is the scene's).
void expectNoBlocks(const fs::path&, const std::string& scene, const Image&) {
    nlohmann::json doc;
    std::ifstream(scene) >> doc;
    size_t stateBlocks = 0;
    for (const nlohmann::json& node : doc["nodes"])
        if (node.contains("extensions") && node["extensions"].contains("LAMPA_fixed_function"))
            for (const auto& [key, value] : node["extensions"]["LAMPA_fixed_function"].items())
                if (key != "modelview") {
                    ++stateBlocks;
                    break;
                }
    EXPECT_EQ(stateBlocks, 0u) << scene;
    EXPECT_FALSE(doc["scenes"][0]["extensions"]["LAMPA_fixed_function"].contains("lights")) << scene;
}


// Triangles, strips, fans, quads, quad strips, polygons; smooth and flat; immediate and in display lists.
TEST(TracePrograms, EveryTrianglePrimitiveSmoothAndFlat) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_primitives", "", false, expectNoBlocks); }
TEST(TracePrograms, NestedDisplayLists) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_lists", "", false, expectNoBlocks); }
TEST(TracePrograms, MatrixStacks) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_matrices", "", false, expectNoBlocks); }
// Mirrored modelviews (negative determinant) with two-sided lighting and culling under either glFrontFace:
// 0 pixels (refused before; written without reversing glFrontFace the culled row is wrong). Then unlit planar
// shadows under projective modelviews (node modelview.matrix), culled and not, from a list: 0 pixels (refused
// before: xscreensaver antinspect, endgame exact since).
TEST(TracePrograms, MirroredModelviews) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_matrices", "mirrored"); }

// Immediate GL_QUADS under GL_SMOOTH, lit, normalised, specular: grids across the window's left and right edges
// (the last one glBegin per quad), one inside, two tilted through the near and far planes. Mesa splits quads
// (a, b, c), (a, c, d) except in a run of 4,096 vertices that needs clipping, where its draw module's pipeline
// splits them (a, b, d), (b, c, d) (primitive_assembly.cpp), and it merges consecutive glBegin(GL_QUADS) pairs
// into one primitive first (GlMachine::mergeQuads): 0 pixels in frame 2; with one split for all, 1,510 pixels
// off; with the runs counted per glBegin, 763. Frame 1 is 184
// pixels off: Mesa's immediate-mode vertex buffer wraps inside a primitive where earlier frames left it, and
// the runs restart there, which lampa does not model (docs/trace-import.md).
TEST(TracePrograms, QuadsSplitWhereClippingReaches) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_matrices", "clipped"); }
TEST(TracePrograms, ColourMaterialAndMaterialInsideBegin) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_materials", "", false, expectNoBlocks); }

// glMaterial between the vertices of one primitive (a per-vertex material) as GL_COLOR_MATERIAL of the channel
// that varies: each channel alone on the front, both faces seen from behind, smooth and flat, strips, a fan, a
// line strip; lighting off. 0 pixels (refused before; xscreensaver's hextrail and chompytower exact since). With
// every channel's colour taken from the diffuse, 5,759 pixels off.
TEST(TracePrograms, PerVertexMaterialIsColourMaterial) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_materials", "per-vertex"); }
TEST(TracePrograms, EveryVertexNormalAndColourForm) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_vertex_forms", "", false, expectNoBlocks); }
// glRect in every form (Mesa: a GL_QUADS glBegin), reversed corners, lit, immediate and in a list: 0 pixels.
TEST(TracePrograms, Rectangles) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_vertex_forms", "rect"); }
// Colours outside [0, 1] (glColor and a client array; smooth, flat, a line, a point; lit without colour
// material): each vertex clamped before interpolation as GL does. Refused before (xscreensaver crackberg,
// cubetwist, surfaces, flurry). Lit under GL_COLOR_MATERIAL the colour is the material as given: written as
// _LAMPA_COLOR beside a clamped COLOR_0 (refused before; with COLOR_0 read instead, 2,475 pixels off). Then one
// unlit colour on .5 of 255, in perspective, where Mesa keeps it out of the vertices or stores it per vertex
// (gl_import/vbo_format.h; GlMachineVertexFormat has the cases): with COLOR_0 written for every draw (each colour
// interpolated), 2,210 pixels off by 1.
TEST(TracePrograms, ColoursOutsideTheUnitRangeAreClampedPerVertex) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_vertex_forms", "colours");
}

// GL state changed between draws (LAMPA_fixed_function 1.1 node blocks): a moved light, a light off, lighting off,
// glCullFace, two-side, no light enabled (refused before: the loader took `lights: []` for an empty glTF array)
// and a second projection in one frame. The blocks must matter: the same scene with them
// dropped differs from the program's pixels.
TEST(TracePrograms, StateChangedBetweenDraws) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_lights_between", "", true, [](const fs::path& dir, const std::string& scene, const Image& snapshot) {
        nlohmann::json doc;
        std::ifstream(scene) >> doc;
        // 8 patches of 6 strips: 6 drawn with another state than the first (one with no light: `lights` []), the
        // overlay with another projection.
        EXPECT_EQ(nodeBlocks(doc), 42u) << scene;
        EXPECT_EQ(doc["extensions"]["KHR_lights_punctual"]["lights"].size(), 3u) << "GL_LIGHT0 twice, GL_LIGHT1";
        EXPECT_EQ(doc["scenes"][0]["extensions"]["LAMPA_fixed_function"]["lights"], nlohmann::json({0, 1}));
        for (nlohmann::json& n : doc["nodes"])
            if (n.contains("extensions")) n["extensions"].erase("LAMPA_fixed_function");
        const std::string stripped = (dir / "no_blocks.gltf").string(), png = (dir / "no_blocks.png").string();
        std::ofstream(stripped) << doc.dump(1);
        const auto r = runLampa("reference '" + stripped + "' -o '" + png + "' --convention gl");
        ASSERT_EQ(r.status, 0) << r.output;
        EXPECT_GT(rgbDiffCount(snapshot, readPng(png)), 1000u) << "the node blocks made no difference";
    });
}

#ifdef LAMPA_TRACE_TEXTURES_PROGRAM
// GL_MODULATE textures: RGB, RGBA, luminance, luminance-alpha and alpha images with unpack alignment, row length
// and skips; nearest and linear filters; repeat, clamp, clamp-to-edge, mirrored repeat; gluBuild2DMipmaps
// minified; an image compiled into a display list; a deleted name bound again; every glTexCoord form; mip
// levels of the program's own with GL_TEXTURE_LOD_BIAS 0.6 and -0.8 (1.2 texture levels, sampler lodBias: with
// the bias ignored by lampa's sampler, or the levels replaced by lampa's box filter, 5,318 pixels off each);
// GL_GENERATE_MIPMAP's levels derived as Mesa's blit does (with lampa's box filter instead: 2,903 pixels off).
// Unlit (vertex colours modulated) and lit; the imported scene passes the glTF validator.
// GL_LIGHT0 at positions with w = 0.1 and 2.5 (homogeneous: x/w, y/w, z/w), 0 pixels; refused before.
TEST(TracePrograms, LightPositionsWithAnyW) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_lights_between", "light-w"); }

// (trace_textures also has anisotropic filtering, 8, on its trilinear texture: 0 px; left out, 1,957. And flat
// quads in perspective: one unlit colour, which Mesa splits as smooth quads, 8 pixels off split around the
// provoking vertex; and a colour per corner, split around it.)
TEST(TracePrograms, TexturesUnlit) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_textures", "", true); }
TEST(TracePrograms, TexturesLit) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_textures", "lit"); }
// Sized internal formats (docs/trace-import.md "Sized internal formats"): the texels kept in the bits Mesa keeps
// (RGBA4, RGBA2, RGB4, RGB5 and a sub-image of it, RGB5_A1, R3_G3_B2, LUMINANCE4_ALPHA4; 8 for ALPHA4, LUMINANCE4,
// LUMINANCE6_ALPHA2, INTENSITY4), nearest and linear, an RGBA4 texture's derived levels trilinear.
TEST(TracePrograms, TexturesOfSizedInternalFormats) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_textures", "formats"); }
// Every pixel type of GL 1.x (docs/trace-import.md "Pixel types"), random texels, drawn GL_REPLACE.
TEST(TracePrograms, TexturesOfEveryPixelType) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_textures", "types"); }

// Textures copied from the frame's own pixels (docs/trace-import.md "Copies from the framebuffer"):
// glCopyTexImage2D in seven internal formats, glCopyTexSubImage2D into an uploaded image and twice into one texture
// with a draw between, the picture drawn after a clear of both buffers (the draws before it stay for the copies).
// GL_TEXTURE_BASE_LEVEL and GL_TEXTURE_MAX_LEVEL (docs/trace-import.md "Level ranges"): the scene's texture starts
// at the base level and stops at the maximum one (1.2 texture maxLevel).
TEST(TracePrograms, TextureLevelRanges) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_textures", "ranges", false, expectExportedProgramDrawsTheSnapshot);
}

TEST(TracePrograms, TexturesCopiedFromTheFramebuffer) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_textures", "copies", false, expectExportedProgramDrawsTheSnapshot);
}

// GL_CLAMP with GL_LINEAR blends the border colour in (docs/trace-import.md "GL_CLAMP with linear filters"): carried
// as the sampler's GL_CLAMP, the coordinate clamped by the fragment stage and sampled with Vulkan's border. Carried as
// GL_CLAMP_TO_EDGE it was 2,347 pixels off (max 111).
TEST(TracePrograms, TextureClampWithLinearFilters) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_textures", "clamp-linear"); }
#endif

// Client arrays (glDrawArrays, glDrawElements, glDrawRangeElements, glArrayElement; every position, colour and
// normal type; packed, strided, interleaved, glInterleavedArrays) and glPushAttrib/glPopAttrib.
// Blending (every factor, the destination-alpha ones in a window with alpha bits over a backdrop of alpha 0.3:
// with them replaced as for a window without, 1,904 pixels off; separate factors, the five equations, the blend
// colour), depth state (test off, all eight functions, glDepthMask) and glColorMask, per draw, as node blocks
// (LAMPA_fixed_function 1.2).
TEST(TracePrograms, BlendFactorsEquationsDepthFunctionsAndColorMask) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_fragment", "", true, [](const fs::path&, const std::string& scene, const Image&) {
        nlohmann::json doc;
        std::ifstream(scene) >> doc;
        EXPECT_GT(nodeBlocks(doc), 100u) << scene;  // the draws' blend and depth states differ
    });
}

// GL_ALPHA_TEST: the eight functions against five references (one a tie of the 8-bit rounding, one clamped),
// lit and unlit: 0 pixels (render vs reference only at tie-rule edges). With every function taken as GL_GEQUAL
// (glTF MASK's) the frame is off in 31,836 pixels.
TEST(TracePrograms, AlphaTestEveryFunction) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_fragment", "alpha"); }

// glClear between draws (LAMPA_fixed_function 1.2 node "clear"): colour and depth (the draws before are dropped),
// depth only, colour only (the depths stay and hide part of the next draw), depth under glDepthMask(GL_FALSE)
// (nothing), a first depth clear to glClearDepth(0.45), and clears under glColorMask (some channels; none:
// nothing; with depth in a scissor box: node clear "colorMask", the masked clear's quad in lampa's renderer).
// Refused before; with the clears between draws ignored, 76,800 pixels off; with the masks ignored by lampa's
// renderer (Vulkan's clear in place of the quad), 68,000. The scene has one node per draw
// that survives the full clear, five with a clear.
TEST(TracePrograms, ClearsBetweenDrawsAndAClearDepth) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_fragment", "clears", true, [](const fs::path&, const std::string& scene, const Image& snap) {
        nlohmann::json doc;
        std::ifstream(scene) >> doc;
        std::vector<nlohmann::json> clears;
        size_t meshNodes = 0;
        for (const nlohmann::json& node : doc["nodes"]) {
            if (!node.contains("mesh")) continue;
            ++meshNodes;
            const nlohmann::json* ext = node.contains("extensions") ? &node["extensions"] : nullptr;
            if (ext && ext->contains("LAMPA_fixed_function") && (*ext)["LAMPA_fixed_function"].contains("clear"))
                clears.push_back((*ext)["LAMPA_fixed_function"]["clear"]);
        }
        EXPECT_EQ(meshNodes, 7u) << scene;  // the white quad before the full clear is gone
        ASSERT_EQ(clears.size(), 5u) << scene;
        EXPECT_EQ(clears[0], nlohmann::json({{"depth", 0.44999998807907104}})) << scene;  // as a float
        EXPECT_EQ(clears[1], nlohmann::json({{"depth", 1.0}})) << scene;
        EXPECT_FALSE(clears[2].contains("depth")) << scene;
        // Under glColorMask: red and blue; the clear of no channel is not there; without red, with depth, in a box.
        EXPECT_EQ(clears[3]["colorMask"], nlohmann::json({true, false, true, false})) << scene;
        EXPECT_EQ(clears[4]["colorMask"], nlohmann::json({false, true, true, true})) << scene;
        EXPECT_TRUE(clears[4].contains("depth") && clears[4].contains("scissor")) << scene;
        // The colour-only clear shows where the blue quad's depth hides the grey one (GL's pixels: the snapshot).
        // GL's y up; green, which the clear under glColorMask(1, 0, 1, 0) keeps.
        const auto green = [&](int x, int y) { return int(snap.pixel(x, snap.height - 1 - y)[1]); };
        const auto red = [&](int x, int y) { return int(snap.pixel(x, snap.height - 1 - y)[0]); };
        EXPECT_NEAR(green(130, 130), 76.5, 1) << "the clear colour 0.3 under the blue quad";
        EXPECT_EQ(green(300, 220), 204) << "the grey quad elsewhere";
        EXPECT_EQ(green(230, 50), 204) << "the quad behind the grey one, after a clear under glDepthMask(GL_FALSE)";
        EXPECT_NEAR(red(230, 50), 25.5, 1) << "red cleared to 0.1 under glColorMask(1, 0, 1, 0)";
    });
}

// GL_SCISSOR_TEST per draw (LAMPA_fixed_function 1.2 "scissor"): boxes inside the window, across its edges, of
// zero width and of one pixel, glScissor's GL_INVALID_VALUE ignored, lines and points in a box, clears within a
// box between draws (node "clear" with "scissor"). Refused before; with the boxes ignored by the importer, or by
// the renderer alone, 68,721 pixels off.
TEST(TracePrograms, ScissorBoxesPerDrawAndClear) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_fragment", "scissor", true, [](const fs::path&, const std::string& scene, const Image& snap) {
        nlohmann::json doc;
        std::ifstream(scene) >> doc;
        size_t boxes = 0, boxedClears = 0;
        for (const nlohmann::json& node : doc["nodes"]) {
            if (!node.contains("extensions") || !node["extensions"].contains("LAMPA_fixed_function")) continue;
            const nlohmann::json& b = node["extensions"]["LAMPA_fixed_function"];
            boxes += b.contains("scissor") && b["scissor"]["enabled"] == true;
            boxedClears += b.contains("clear") && b["clear"].contains("scissor");
        }
        EXPECT_GE(boxes, 6u) << scene;
        EXPECT_EQ(boxedClears, 2u) << scene;
        const auto green = [&](int x, int y) { return int(snap.pixel(x, snap.height - 1 - y)[1]); };  // GL's y up
        EXPECT_EQ(green(60, 60), 76) << "the red quad inside its box";
        EXPECT_EQ(green(10, 10), 102) << "the backdrop outside it";
    });
}

// GL_POLYGON_OFFSET_FILL with glPolygonOffset (LAMPA_fixed_function 1.2 "polygonOffset"): factors and units
// pulling a quad set ~10 depth steps behind a tilted one (slopes 0 to 6) in front or not, z-fighting stripes,
// a coplanar quad pushed back, a line not offset: 0 pixels (Vulkan's depth bias is llvmpipe's offset); with
// the depth bias off, 20,306 pixels off. Refused before.
// GL_SELECT and GL_FEEDBACK passes before the frame's draws (name stack, glPassThrough, a glClear, a light turned
// on): no pixel, no clear, the state kept; the scene holds the render-mode draws only. Refused before.
TEST(TracePrograms, SelectionAndFeedbackDrawNothing) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_fragment", "picking", false, [](const fs::path&, const std::string& scene, const Image&) {
        nlohmann::json doc;
        std::ifstream(scene) >> doc;
        EXPECT_EQ(doc["meshes"].size(), 3u) << scene;
    });
}

// GL_STENCIL_TEST (LAMPA_fixed_function 1.2 "stencil", node clear "stencil"): every operation (wrapping and
// clamping), every function, value and write masks, a ref GL clamps to 255, the depth-fail operation, a first
// stencil clear to 3, a clear within a scissor box between draws and one under glStencilMask(0xF0) (node clear
// "stencilMask", the masked clear's quad; with the mask ignored, 250 pixels off): 0 pixels against the program (lavapipe's
// stencil test is llvmpipe's); with the test off in lampa's pipelines, 56,960 pixels off. Refused before.
TEST(TracePrograms, StencilEveryFunctionOperationAndMask) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_fragment", "stencil", true);
}

// glDepthRange (LAMPA_fixed_function 1.2 "depthRange"): halves, a reversed range with GL_GREATER, a range of one
// value, tilted quads crossing, values GL clamps: 0 pixels (Vulkan's viewport depth range); with lampa's
// renderer keeping [0, 1], 25,570 pixels off. Refused before.
TEST(TracePrograms, DepthRanges) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_fragment", "ranges"); }

// GL_COLOR_LOGIC_OP with the sixteen glLogicOp operations over colour bars, blending on for half of them (the
// logic op wins): 0 pixels (Vulkan's logic op; lavapipe and llvmpipe share the code); with the logic op off in
// lampa's pipelines, 54,720 pixels off. Refused before. `compare` of the capture draws the reference twice in
// one context: the last draw's logic op must not reach the next frame's clear (it did: 62,208 pixels).
TEST(TracePrograms, LogicOpEveryOperation) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_fragment", "logic", false, [](const fs::path& dir, const std::string&, const Image&) {
        const auto r = runLampa("compare '" + (dir / "trace_fragment.trace").string() + "' --frames 2 --out '" +
                                (dir / "cmp").string() + "'");
        EXPECT_EQ(r.status, 0) << r.output;
        EXPECT_NE(r.output.find("differing 0, max 0, vs the program: 0 tie-rule + 0 other"), std::string::npos) << r.output;
    });
}

// glPolygonMode GL_LINE (LAMPA_fixed_function 1.2 "polygonMode"): fans, strips and triangles as their edges,
// widths 1 to 3, stippled, smooth and blended, lit and flat, front faces as lines with the back faces culled,
// depth-tested behind a quad: 0 pixels (lavapipe's VK_POLYGON_MODE_LINE is llvmpipe's draw-module edges);
// filled instead, 26,763 pixels off. GL_POINT: a strip and fans as their vertices, sizes 1 to 4 (2.5 rounded),
// lit, flat, culled, depth-tested: 0 pixels (VK_POLYGON_MODE_POINT, each vertex placed as GL's point); filled
// instead, 2,753 pixels off. Both refused before.
TEST(TracePrograms, PolygonModeLineAndPoint) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_fragment", "wire"); }

// GL_POLYGON_OFFSET_LINE and _POINT (1.2 "polygonOffset" "line", "point"): fans drawn as lines and as points
// pulled in front of a coplanar quad, flat (units) and tilted (factor), GL_POLYGON_OFFSET_FILL beside them not
// acting on lines; two-sided lighting of triangles drawn as lines and points, front and back faces each in its
// material: 0 pixels (lavapipe's depth bias acts on polygons in every mode through llvmpipe's draw-module
// offset stage, and its unfilled stage passes each triangle's facing on to the lines and points). Measured on
// frame 1 with the scene edited: without the line and point switches 551 pixels off, one-sided 376. Quads, a
// twisted quad strip and polygons as lines and points, lit two-sided, 2 wide, back faces culled (1.2 node
// "primitiveMode", scene/polygon_split.h unfilledIndices): 0 pixels; without "primitiveMode" (every triangle
// edge) 625 off, one-sided 1,095.
TEST(TracePrograms, PolygonOffsetAndTwoSidedEdges) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_fragment", "edges"); }

// Front and back faces in different polygon modes without culling (1.2 "polygonMode" {"front", "back"}):
// twisted triangle and quad strips FILL / LINE (1 and 2 wide), LINE / POINT lit two-sided, POINT / FILL:
// 0 pixels (each run of consecutive faces of one mode drawn in its mode, in GL's order); every face in the
// front mode instead, 12,930 pixels off.
TEST(TracePrograms, PolygonModesPerFace) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_fragment", "faces"); }

// Frames that draw before they clear (a fade over the previous frame's pixels, quads added to them), in a GLX
// and in an EGL window: frame 2 is imported with frames 1 and 2's draws, frame 1 starting black, as glretrace's
// window holds nothing of frame 0 after the first swap and keeps its pixels from then on: 0 pixels (refused
// before; frame 2 alone from black: 4,000 pixels off in the EGL program). xscreensaver flurry exact since.
TEST(TracePrograms, FramesDrawnOverThePreviousOnes) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_fragment", "trails");
#ifdef LAMPA_TRACE_EGL_PROGRAM
    expectExact("trace_egl_trails");
#endif
}

// A binary PPM as trace_glx_dump writes it (P6, 320x240, 255), as an opaque Image; empty when unreadable.
Image readTracePpm(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::string magic;
    int w = 0, h = 0, max = 0;
    in >> magic >> w >> h >> max;
    in.get();
    Image img;
    if (!in || magic != "P6" || w != 320 || h != 240 || max != 255) return img;
    std::vector<char> rgb(size_t(w) * size_t(h) * 3);
    if (!in.read(rgb.data(), std::streamsize(rgb.size()))) return img;
    img.width = w;
    img.height = h;
    img.rgba.resize(size_t(w) * size_t(h) * 4);
    for (size_t p = 0; p < size_t(w) * size_t(h); ++p) {
        for (int c = 0; c < 3; ++c) img.rgba[4 * p + size_t(c)] = uint8_t(rgb[3 * p + size_t(c)]);
        img.rgba[4 * p + 3] = 255;
    }
    return img;
}

// A window without depth and stencil buffers (its glXChooseVisual asks for neither): both tests on pass every
// fragment and write nothing, depth and stencil clears change nothing, a colour clear alone wipes what was
// drawn (GL 2.1 sections 4.1.5, 4.1.6, 4.2.3). glretrace replays every trace with both buffers, so the proof is
// against the program's own pixels, read back by the program. In such a window llvmpipe draws simple draws
// with its 8-bit linear rasterizer, which rounds 0.9 to 229 where its other paths (and lavapipe) give 230: the
// capture runs with it off (LP_PERF=no_rast_linear) and lampa's reference and render are 0 pixels from the
// program; with it on every differing pixel is 1 off in a channel (33,000 here), and the import warns of it.
// glretrace's snapshot differs by whole surfaces. With the framebuffer rule off (the tests kept as the program
// set them), lampa is 25,200 pixels off the program. Without alpha bits the destination alpha reads 1: Mesa
// replaces GL_DST_ALPHA by GL_ONE, GL_ONE_MINUS_DST_ALPHA and GL_SRC_ALPHA_SATURATE by GL_ZERO, and so does the
// importer; without that, over a backdrop of alpha 0.3 (which lampa's buffer stores), 4,080 pixels off. The
// linear rasterizer blends those quads otherwise (up to 153 off).
TEST(TracePrograms, NoDepthOrStencilBuffer) {
    LAMPA_REQUIRE_RETRACE();
    const std::string pid = std::to_string(::getpid());
    const fs::path own = fs::temp_directory_path() / ("lampa-nodepth-" + pid + ".ppm"),
                   linear = fs::temp_directory_path() / ("lampa-nodepth-linear-" + pid + ".ppm");
    const Captured c = capture("trace_fragment", "nodepth '" + own.string() + "' no-linear");
    ASSERT_TRUE(fs::exists(c.trace));
    runCommand(withXvfb("800x600x24") + (std::string("'") + LAMPA_TRACE_PROGRAM_DIR + "/trace_fragment' nodepth '") + linear.string() + "'");
    const Image program = readTracePpm(own), programLinear = readTracePpm(linear);
    fs::remove(own);
    fs::remove(linear);
    ASSERT_EQ(program.width, 320) << "the program wrote no readable " << own;
    ASSERT_EQ(programLinear.width, 320) << "the program wrote no readable " << linear;
    const std::string scene = (c.dir / "f2.gltf").string(), gl = (c.dir / "gl.png").string(),
                      glvk = (c.dir / "glvk.png").string(), vk = (c.dir / "vk.png").string();
    const auto imp = runLampa("import-trace '" + c.trace + "' -o '" + scene + "' --frame 2");
    ASSERT_EQ(imp.status, 0) << imp.output;
    for (const char* warning : {"the depth test on in a context without a depth buffer (call 0 glXChooseVisual)",
                                "the stencil test on in a context without a stencil buffer",
                                "its 8-bit linear rasterizer",
                                "blending with GL_DST_ALPHA in a context without alpha bits (call 0 glXChooseVisual)"})
        EXPECT_NE(imp.output.find(warning), std::string::npos) << warning << "\n" << imp.output;
    ASSERT_EQ(runLampa("reference '" + scene + "' -o '" + gl + "' --convention gl").status, 0);
    ASSERT_EQ(runLampa("reference '" + scene + "' -o '" + glvk + "' --convention vulkan").status, 0);
    ASSERT_EQ(runLampa("render '" + scene + "' -o '" + vk + "'").status, 0);
    const Image ref = readPng(gl);
    EXPECT_EQ(rgbDiffCount(program, ref), 0u) << "reference (gl) vs the program's own pixels: " << gl;
    EXPECT_EQ(readPng(vk).rgba, readPng(glvk).rgba) << "render vs reference (vulkan): " << vk << " " << glvk;
    // The linear rasterizer's rounding: 1 off at most, in some pixels, below the blended quads (GL y 195 up);
    // those it blends otherwise (measured: up to 153 off; the destination alpha is not read as 1 there).
    int worst = 0, worstBlended = 0;
    for (size_t i = 0; i < ref.rgba.size(); ++i) {
        const int d = std::abs(int(ref.rgba[i]) - int(programLinear.rgba[i]));
        const int glY = 239 - int(i / 4 / size_t(ref.width));  // top row first
        int& w = glY >= 190 ? worstBlended : worst;
        w = std::max(w, d);
    }
    EXPECT_EQ(worst, 1) << "reference vs the program with llvmpipe's linear rasterizer";
    EXPECT_GT(worstBlended, 1) << "the linear rasterizer now blends the destination alpha as 1?";
    const fs::path snapDir = c.dir / "snap";
    fs::create_directories(snapDir);
    const size_t at = imp.output.find("calls up to ");
    ASSERT_NE(at, std::string::npos) << imp.output;
    const std::string swap = std::to_string(std::stoull(imp.output.substr(at + 12)));
    const auto snap = runCommand(withXvfb("800x600x24") + "glretrace -s '" + snapDir.string() + "/' -S " + swap +
                                 " '" + c.trace + "'");
    const fs::path png = snapDir / (std::string(10 - swap.size(), '0') + swap + ".png");
    ASSERT_TRUE(fs::exists(png)) << snap.output;
    EXPECT_GT(rgbDiffCount(program, readPng(png.string())), 1000u) << "glretrace replayed without the buffers?";
    if (!::testing::Test::HasFailure()) fs::remove_all(c.dir);
}

// The imported scene with every `key` of its extension objects left out (their state off, GL's defaults) renders
// more than `minPixels` pixels off the program's snapshot: the feature the key carries is what makes the 0 pixels.
// At least `minFound` such keys are in the scene.
void expectWithoutKeyDiffers(const fs::path& dir, const std::string& scene, const Image& snapshot, const std::string& key,
                             size_t minFound, size_t minPixels) {
    nlohmann::json doc;
    std::ifstream(scene) >> doc;
    size_t found = 0;
    const std::function<void(nlohmann::json&)> strip = [&](nlohmann::json& j) {
        if (j.is_object()) {
            found += j.erase(key);
            for (auto& [k, v] : j.items()) strip(v);
        } else if (j.is_array()) {
            for (auto& v : j) strip(v);
        }
    };
    strip(doc);
    EXPECT_GE(found, minFound) << key << " in " << scene;
    const std::string plain = (dir / ("no-" + key + ".gltf")).string(), png = (dir / ("no-" + key + ".png")).string();
    std::ofstream(plain) << doc.dump();
    const auto r = runLampa("render '" + plain + "' -o '" + png + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_GT(rgbDiffCount(readPng(png), snapshot), minPixels) << key << " changes the picture";
}

// GL_FOG (LAMPA_fixed_function 1.2 "fog"): LINEAR, EXP and EXP2 over receding grids, unlit, lit by a
// directional light, a positional one and a local viewer, separate specular, a GL_MODULATE texture with blending,
// flat shading, lines and points from a display list that sets the fog, start == end, a fog colour outside
// [0, 1], a negative density, a grid through the near plane, one draw cut by a user clip plane (so that every
// other draw of the frame, the near-plane grid included, writes clip distances that clip nothing): 0 pixels
// (Mesa's fog program, ST_DEBUG=nir:
// |z_eye| per vertex, STATE_FOG_PARAMS_OPTIMIZED, exp2, the blend on the colour sum). The same scene with its
// fog left out: 32,854 pixels off the program's. Refused before.
TEST(TracePrograms, FogEveryModeLitAndUnlit) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_fog", "", true, [](const fs::path& dir, const std::string& scene, const Image& snapshot) {
        expectWithoutKeyDiffers(dir, scene, snapshot, "fog", 6, 20000);
    });
}

// GL 1.4's fog coordinate (LAMPA_fixed_function 1.2 fog "coordSource" FOG_COORD, attribute _LAMPA_FOG_COORD):
// glFogCoordf per vertex (negative values too), one current coordinate for a draw, glFogCoordd / fv in a display
// list, a GL_FOG_COORD_ARRAY under glDrawArrays and glDrawElements lit by a positional light, LINEAR, EXP, EXP2,
// GL_FRAGMENT_DEPTH again inside glPushAttrib(GL_FOG_BIT), which Mesa's pop keeps (attrib.c restores every glFog
// value but GL_FOG_COORD_SRC; restored as GL says, 1,865 pixels off): 0 pixels (build_fog's FDM_FROM_ARRAY: ABS
// of the attribute). Refused before.
TEST(TracePrograms, FogFromTheFogCoordinate) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_fog", "coord", true, [](const fs::path& dir, const std::string& scene, const Image& snapshot) {
        expectWithoutKeyDiffers(dir, scene, snapshot, "coordSource", 3, 2000);
        expectExportedProgramDrawsTheSnapshot(dir, scene, snapshot);
    });
}

// glTexGen and the texture matrix (LAMPA_fixed_function 1.2 node "texGen", "textureMatrix"): SPHERE_MAP unlit
// with GL_NORMALIZE and lit with GL_RESCALE_NORMAL, s sphere-mapped with t OBJECT_LINEAR, OBJECT_LINEAR under a
// rotated and scaled texture matrix, a projective texture matrix, EYE_LINEAR planes given under another
// modelview in a display list inside glPushAttrib(GL_TEXTURE_BIT), linear filters: 0 pixels (Mesa's
// build_texture_transform and build_sphere_texgen, ST_DEBUG=nir). The same scene without its texgen: 18,949
// pixels off the program's; without its texture matrices: 6,068; with the eye planes transformed by a modelview
// inverse not analysed first, 3,188. Beside them, texels packed as GL_UNSIGNED_INT_8_8_8_8_REV (BGRA) and
// _8_8_8_8 (RGBA): 0 pixels; the latter read as bytes, 1,376. Refused before.
TEST(TracePrograms, TexgenTextureMatrixAndPackedTexels) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_texgen", "", true, [](const fs::path& dir, const std::string& scene, const Image& snapshot) {
        for (const char* key : {"texGen", "textureMatrix"}) expectWithoutKeyDiffers(dir, scene, snapshot, key, 3, 3000);
    });
}

// glTexGen of r and q and GL 1.3's REFLECTION_MAP and NORMAL_MAP (1.2 "texGen" r, q): reflection-mapped s and t
// unlit with GL_NORMALIZE, s t r normal-mapped and reflection-mapped (local viewer) under a texture matrix that turns
// r into s and t, a projector (s, t, q EYE_LINEAR), r OBJECT_LINEAR moved into s, s t q of three modes in one draw
// inside glPushAttrib: 0 pixels (Mesa's build_reflect_texgen). Refused before.
TEST(TracePrograms, TexgenOfRAndQReflectionAndNormalMaps) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_texgen", "maps", true, [](const fs::path& dir, const std::string& scene, const Image& snapshot) {
        // r and q are keys of texGen alone in this scene: each left out, the picture differs.
        for (const char* key : {"r", "q"}) expectWithoutKeyDiffers(dir, scene, snapshot, key, 2, 1000);
        expectExportedProgramDrawsTheSnapshot(dir, scene, snapshot);
    });
}

// GL 1.3 GL_COMBINE (docs/trace-import.md "GL_COMBINE"): 24 combiner states (every function, source, operand and
// scale) over textures of every base format, one set and restored by glPopAttrib; the node blocks' combine state
// left out, the picture differs.
TEST(TracePrograms, TextureCombinerFunctionsSourcesOperandsAndScales) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_texenv", "combine", true, [](const fs::path& dir, const std::string& scene, const Image& snapshot) {
        expectWithoutKeyDiffers(dir, scene, snapshot, "combine", 20, 1000);
        expectExportedProgramDrawsTheSnapshot(dir, scene, snapshot);
    });
}

// Pixel rectangles (docs/trace-import.md "Bitmaps"): glBitmap text at glRasterPos2i advanced by xmove, glyphs in
// display lists called by glCallLists, 13-pixel rows at alignments 1 and 4, GL_UNPACK_LSB_FIRST, row length and skips,
// xorig / yorig with fractional raster positions, glWindowPos2i, a raster position under a perspective projection and
// one outside the view volume, blending, a scissor box and a colour mask over bitmaps; glDrawPixels of RGBA, RGB,
// LUMINANCE and 5_6_5 pixels at alignments 1, 2, 4 and 8, blended, zoomed by 2 and 1.5 at a fractional raster
// position (Mesa rounds it; without, 72 pixels differ), under the program's alpha test, from a display list: 0 pixels
// against the program, the exported program too. Without the alpha test that keeps a bitmap's 1 bits, the picture
// differs.
TEST(TracePrograms, BitmapsAndDrawPixelsAtRasterPositions) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_pixels", "", true, [](const fs::path& dir, const std::string& scene, const Image& snapshot) {
        expectWithoutKeyDiffers(dir, scene, snapshot, "alphaTest", 1, 1000);
        expectExportedProgramDrawsTheSnapshot(dir, scene, snapshot);
    });
}

// GL 1.3 multitexture (LAMPA_fixed_function 1.2 "textureUnits"; docs/trace-import.md "Multitexture"): two units
// MODULATE over RGB, LUMINANCE and LUMINANCE_ALPHA textures; unit 1 REPLACE, DECAL, BLEND with its own
// GL_TEXTURE_ENV_COLOR, ADD; GL_COMBINE on unit 1 (INTERPOLATE, ADD_SIGNED scaled, MODULATE of CONSTANT) reading
// PREVIOUS and PRIMARY_COLOR; three and four units in one draw; unit 0 off under unit 1; unit 1's OBJECT_LINEAR and
// SPHERE_MAP texgen and its texture matrix; a texture coordinate array per unit (glClientActiveTexture);
// glPushAttrib(GL_TEXTURE_BIT) restoring unit 1 and the active unit; glActiveTexture and glMultiTexCoord in a display
// list; lit rows with colour material: 0 pixels against the program, the exported program too. The units left out:
// the picture differs.
TEST(TracePrograms, MultitextureUnitsEnvironmentsTexgenAndArrays) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_texenv", "units", true, [](const fs::path& dir, const std::string& scene, const Image& snapshot) {
        expectWithoutKeyDiffers(dir, scene, snapshot, "textureUnits", 15, 10000);
        expectExportedProgramDrawsTheSnapshot(dir, scene, snapshot);
    });
}

// Texture environments (LAMPA_fixed_function 1.2 node "texEnv", texture "baseFormat"): REPLACE, MODULATE, DECAL,
// ADD and BLEND with GL_TEXTURE_ENV_COLOR over ALPHA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY, RGB and RGBA textures
// (DECAL of RGB and RGBA; ADD and BLEND but INTENSITY), blended over the backdrop, BLEND from a display list
// inside glPushAttrib(GL_TEXTURE_BIT), ADD and REPLACE lit with separate specular: 0 pixels (Mesa's program,
// ST_DEBUG=nir). The same scene with every environment MODULATE: 25,600 pixels off the program's; every texture
// RGBA: 8,196. Beside them, glTexImage2D without pixels (llvmpipe zeroes the texels) filled in part by
// glTexSubImage2D with a row length: 0 pixels. Refused before.
TEST(TracePrograms, TextureEnvironmentsOfEveryBaseFormat) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_texenv", "", true, [](const fs::path& dir, const std::string& scene, const Image& snapshot) {
        for (const char* key : {"texEnv", "baseFormat"}) expectWithoutKeyDiffers(dir, scene, snapshot, key, 4, 4000);
    });
}

// User clip planes (LAMPA_fixed_function 1.2 "clipPlanes"): glClipPlane under a rotated modelview, one, two and
// three planes at once on lit grids under a perspective projection, a plane set in a display list, a plane kept
// across a projection change, lines and points clipped, glPushAttrib(GL_TRANSFORM_BIT | GL_ENABLE_BIT): 0 pixels
// (gl_ClipDistance as llvmpipe's draw module sums dot4(clip position, _ClipUserPlane)). The same scene without its
// planes: 8,477 pixels off the program's. Refused before.
TEST(TracePrograms, UserClipPlanes) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_clip", "", true, [](const fs::path& dir, const std::string& scene, const Image& snapshot) {
        expectWithoutKeyDiffers(dir, scene, snapshot, "clipPlanes", 4, 4000);
    });
}

TEST(TracePrograms, PolygonOffsetFactorsAndUnits) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_fragment", "offset"); }

// GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP at every angle with widths 0.5 (clamped to 1) to 7, stipple factors and
// patterns, flat and lit lines, array draws, a display list, perspective lines through a depth-tested quad; the
// imported scene passes the glTF-Validator. 0 pixels (docs/trace-import.md "Lines and points": with lavapipe's
// rectangular lines instead of Bresenham, 5,937 pixels off; refused before).
TEST(TracePrograms, LinesEveryModeWidthAndStipple) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_lines", "", true); }

// GL_POINTS of sizes 0.25 (clamped to 1) to 6, 4.5 rounded as llvmpipe rounds it, fractional positions, lit with
// two-sided lighting, from an array, wide points whose vertex lies just outside the view volume (GL clips a point
// by its vertex; lavapipe by its square): 0 pixels (without fixed_function.vert's move to GL's square, 1,276;
// without its clip of the vertex, 60).
TEST(TracePrograms, PointsEverySize) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_lines", "points"); }

// GL_LINE_SMOOTH with blending: widths 0.5 (clamped to 1) to 4 at every angle, strips stippled and lit, a line
// depth-tested through a quad: 0 pixels with lavapipe's smooth lines (llvmpipe's antialiased GL lines); with
// Bresenham lines instead, 10,507 pixels off. Then GL_POINT_SMOOTH, blended: sizes 0.5 to 12, opaque and
// translucent, lit, in perspective: 0 pixels with the aapoint stage rebuilt (fixed_function.frag smoothPoint).
// Without "smooth" (lines and points aliased) the frame is far off the program's. Refused before.
TEST(TracePrograms, SmoothLinesAndPointsAreLlvmpipesAntialiasedOnes) {
    LAMPA_REQUIRE_RETRACE();
    expectExact("trace_lines", "smooth", false, [](const fs::path& dir, const std::string& scene, const Image& snapshot) {
        nlohmann::json doc;
        std::ifstream(scene) >> doc;
        size_t lines = 0, points = 0;
        for (const nlohmann::json& node : doc["nodes"]) {
            if (!node.contains("extensions") || !node["extensions"].contains("LAMPA_fixed_function")) continue;
            const nlohmann::json& block = node["extensions"]["LAMPA_fixed_function"];
            if (block.contains("line")) lines += block["line"].value("smooth", false);
            if (block.contains("point")) points += block["point"].value("smooth", false);
        }
        EXPECT_GE(lines, 8u) << scene;
        EXPECT_GE(points, 10u) << scene;
        expectWithoutKeyDiffers(dir, scene, snapshot, "smooth", lines + points, 1000);
    });
}

TEST(TracePrograms, ClientArraysAndAttributeStacks) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_arrays"); }

// Array draws and glArrayElement compiled into display lists (GL_COMPILE in frame 0, called in frame 2 with the
// pointers elsewhere; GL_COMPILE_AND_EXECUTE): 0 pixels. Before lampa modelled it the frame was refused; with
// the arrays read as the vertex fetch reads them, the list split for compile-and-execute quads and the current
// colour restored after them, it was off in 2,254 pixels.
TEST(TracePrograms, ClientArrayDrawsInDisplayLists) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_arrays", "lists"); }

// GL 1.5 buffer objects as the source of vertex arrays and indices (docs/trace-import.md "Buffer objects"):
// interleaved vertices at offsets, glBufferSubData between draws, an element buffer at an offset, a buffer
// defined without data, client memory again, a deleted and recreated buffer.
TEST(TracePrograms, VertexArraysFromBufferObjects) { LAMPA_REQUIRE_RETRACE(); expectExact("trace_arrays", "vbo"); }

#endif

TEST(TracePrograms, PolygonSplitIsMesas) {
    // Polygon (v0..v4): triangles (v1, v2, v0), (v2, v3, v0), (v3, v4, v0); v0, GL's provoking vertex, last.
    EXPECT_EQ(gl_import::triangleIndices(PrimitiveMode::Polygon, 5), (std::vector<uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
    EXPECT_TRUE(gl_import::triangleIndices(PrimitiveMode::Polygon, 2).empty());
    // Quads drawn immediately under GL_SMOOTH: (a, b, c), (a, c, d); in lists or flat: (a, b, d), (b, c, d).
    EXPECT_EQ(gl_import::triangleIndices(PrimitiveMode::Quads, 4, true), (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    EXPECT_EQ(gl_import::triangleIndices(PrimitiveMode::Quads, 4, false), (std::vector<uint32_t>{0, 1, 3, 1, 2, 3}));
}

}  // namespace
}  // namespace lampa::test
