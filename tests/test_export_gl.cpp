// lampa export-gl: every scene in scenes/, at each of its cameras (the auto-fit camera when it has none),
// exported at 256x192, compiled with the system C compiler (cc -std=c99 -Wall -Wextra -Werror, linked with
// -lOSMesa -lpng -lm) and run. Its PNG must equal `lampa reference --convention gl` (0 differing pixels, RGBA)
// and `lampa render` apart from tie-rule pixels (lampa differs from gl, equals the vulkan-convention
// reference, and the two references differ there: docs/exactness.md). The job is prepared as the CLI does
// (tools/job), so camera, size and background are the exporter's. Also: a bad scene is exit 2 naming it.
// And the loop with the trace importer: the program built for GLX (-DLAMPA_EXPORT_GLX), captured with apitrace
// under Xvfb and imported (frame 2) gives back the scene: its gl reference equals the program's OSMesa image
// and its lampa render equals the original's, both 0 differing pixels (RGB: a GLX window has no alpha).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "test_vulkan.h"
#include "io/error.h"
#include "image/image.h"
#include "image/image_compare.h"
#include "job/render_job.h"
#include "reference/reference_renderer.h"
#include "test_support.h"
#include "trace_test_support.h"
#include "vk/headless_renderer.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;
using test::runCommand;
using test::runLampa;

constexpr const char* kSize = "256x192";

std::vector<std::string> projectScenes() {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(fs::path(LAMPA_SOURCE_DIR) / "scenes"))
        if (e.path().extension() == ".gltf") out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
    std::string s = fs::path(info.param).stem().string();
    for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return s;
}

fs::path workDir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("lampa-export-gl-" + std::to_string(::getpid())) / name;
    fs::create_directories(dir);
    return dir;
}

// The linker's check of libOSMesa's own undefined symbols loads LLVM's symbol tables: 0.33 s of a 0.5 s build
// (measured on demo_diffuse's program); the program links the same without it.
const std::string kFastLink = " -Wl,--unresolved-symbols=ignore-in-shared-libs";

size_t rgbaDiffering(const Image& a, const Image& b) {
    size_t n = 0;
    for (size_t p = 0; p < size_t(a.width) * size_t(a.height); ++p)
        if (!std::equal(a.rgba.begin() + 4 * p, a.rgba.begin() + 4 * p + 4, b.rgba.begin() + 4 * p)) ++n;
    return n;
}

// Exports SCENE at camera `camera` ("" = lampa's default), compiles and runs the program; its PNG.
Image exportedImage(const std::string& scene, const std::string& camera, const fs::path& dir) {
    const std::string c = (dir / "scene.c").string(), exe = (dir / "scene").string(), png = (dir / "scene.png").string();
    const auto exp = runLampa("export-gl '" + scene + "' -o '" + c + "' --size " + kSize +
                              (camera.empty() ? "" : " --camera '" + camera + "'"));
    EXPECT_EQ(exp.status, 0) << exp.output;
    const auto cc = runCommand("cc -std=c99 -Wall -Wextra -Werror -O0 '" + c + "' -o '" + exe + "' -lOSMesa -lpng -lm" + kFastLink);
    EXPECT_EQ(cc.status, 0) << "the exported program does not compile cleanly:\n" << cc.output;
    const auto run = runCommand("'" + exe + "' '" + png + "'");
    EXPECT_EQ(run.status, 0) << run.output;
    if (!fs::exists(png)) return {};
    return readPng(png);
}

class ExportGl : public ::testing::TestWithParam<std::string> {};

TEST_P(ExportGl, ProgramDrawsTheReferenceImage) {
    const std::string path = GetParam();
    job::JobRequest probe;
    probe.scenePath = path;
    probe.size = glm::ivec2(256, 192);
    const size_t cameras = std::max<size_t>(1, job::prepareJob(probe).scene.cameras.size());
    reference::ReferenceRenderer ref(reference::GlBackend::OSMesa);
    for (size_t i = 0; i < cameras; ++i) {
        job::JobRequest request = probe;
        request.camera = std::to_string(i);
        const job::Job job = job::prepareJob(request);
        SCOPED_TRACE(path + " camera " + job.camera.name);
        const fs::path dir = workDir(testName({path, 0}) + "-" + request.camera);
        const Image exported = exportedImage(path, request.camera, dir);
        ASSERT_EQ(exported.width, 256);
        ASSERT_EQ(exported.height, 192);
        const Image refGl = ref.render(job.scene, job.view, job.frame, reference::ClipConvention::Gl);
        const Image refVk = ref.render(job.scene, job.view, job.frame, reference::ClipConvention::Vulkan);
        vk::HeadlessRenderer lampaRenderer(job.scene, test::contextOptions());
        const Image lampaImg = lampaRenderer.render(job.view, job.frame);
        // The program is the reference's calls: bit for bit the gl-convention reference.
        const ImageDiff vsRef = compareImages(refGl, exported);
        EXPECT_EQ(rgbaDiffering(exported, refGl), 0u)
            << "vs lampa reference --convention gl: first at (" << vsRef.any.x << "," << vsRef.any.y << ") max "
            << vsRef.any.delta;
        // lampa render: only edge ties, which GL and Vulkan break differently.
        const TieRuleCounts tie = classifyTieRule(lampaImg, exported, refVk);
        EXPECT_EQ(tie.lighting, 0u) << "pixels where lampa render differs from the program and from the vulkan reference";
        EXPECT_EQ(rgbaDiffering(lampaImg, exported), tie.tieRule) << "every other difference is a tie-rule pixel";
        std::printf("| %-34s | %-10s | vs reference gl %zu | vs render %zu (%zu tie-rule) |\n",
                    fs::path(path).stem().c_str(), job.camera.name.c_str(), rgbaDiffering(exported, refGl),
                    rgbaDiffering(lampaImg, exported), tie.tieRule);
        EXPECT_EQ(lampaRenderer.validationMessageCount(), 0);
        if (!::testing::Test::HasFailure()) fs::remove_all(dir);
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, ExportGl, ::testing::ValuesIn(projectScenes()), testName);

// No scene in scenes/ has a texture: the corpus models with images (MANIFEST `images` > 0, `main` column) check
// the texture calls (every mip level as glTexImage2D, filters, wraps), at their default camera. Every one is
// compiled: the texels are base64 text (the largest, AlphaBlendModeTest, 41 MB of C, builds in about 1.5 s); a
// program over 64 MB would fail the test rather than be skipped.
std::vector<std::string> texturedCorpusModels() {
    std::vector<std::string> out;
    std::ifstream in(test::corpusDir() + "/valid/MANIFEST.tsv");
    std::string line;
    int mainColumn = -1, imagesColumn = -1;
    while (std::getline(in, line)) {
        std::vector<std::string> cols;
        for (size_t a = 0, b; a <= line.size(); a = b + 1) {
            b = std::min(line.find('\t', a), line.size());
            cols.push_back(line.substr(a, b - a));
        }
        if (mainColumn < 0) {
            for (size_t i = 0; i < cols.size(); ++i) {
                if (cols[i] == "main") mainColumn = int(i);
                if (cols[i] == "images") imagesColumn = int(i);
            }
            if (mainColumn < 0 || imagesColumn < 0) break;
            continue;
        }
        if (size_t(std::max(mainColumn, imagesColumn)) < cols.size() && cols[size_t(imagesColumn)] != "0" &&
            !cols[size_t(imagesColumn)].empty())
            out.push_back(test::corpusDir() + "/" + cols[size_t(mainColumn)]);
    }
    return out;
}

class ExportGlCorpus : public ::testing::TestWithParam<std::string> {};
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ExportGlCorpus);

TEST(ExportGlCorpusSet, CorpusPresent) {
    if (!test::haveCorpus()) GTEST_SKIP() << "skipped: corpus not found (" << test::corpusDir() << ")";
    EXPECT_FALSE(texturedCorpusModels().empty());
}

TEST_P(ExportGlCorpus, TexturedProgramDrawsTheReferenceImage) {
    const std::string path = GetParam();
    job::JobRequest request;
    request.scenePath = path;
    request.size = glm::ivec2(256, 192);
    std::optional<job::Job> job;
    try {
        job = job::prepareJob(request);
    } catch (const InputError& e) {
        GTEST_SKIP() << "refused by the loader: " << e.what();
    }
    const fs::path dir = workDir("corpus-" + testName({path, 0}));
    const std::string c = (dir / "scene.c").string();
    const auto exp = runLampa("export-gl '" + path + "' -o '" + c + "' --size " + kSize);
    ASSERT_EQ(exp.status, 0) << exp.output;
    ASSERT_LE(fs::file_size(c), 64u << 20) << path << ": the program is over 64 MB of C";
    const Image exported = exportedImage(path, "", dir);
    ASSERT_EQ(exported.width, 256);
    reference::ReferenceRenderer ref(reference::GlBackend::OSMesa);
    const Image refGl = ref.render(job->scene, job->view, job->frame, reference::ClipConvention::Gl);
    const Image refVk = ref.render(job->scene, job->view, job->frame, reference::ClipConvention::Vulkan);
    vk::HeadlessRenderer lampaRenderer(job->scene, test::contextOptions());
    const Image lampaImg = lampaRenderer.render(job->view, job->frame);
    EXPECT_EQ(rgbaDiffering(exported, refGl), 0u) << "vs lampa reference --convention gl";
    const TieRuleCounts tie = classifyTieRule(lampaImg, exported, refVk);
    EXPECT_EQ(tie.lighting, 0u);
    EXPECT_EQ(rgbaDiffering(lampaImg, exported), tie.tieRule);
    std::printf("| %-34s | %zu textures | vs reference gl %zu | vs render %zu (%zu tie-rule) |\n",
                fs::path(path).stem().c_str(), job->scene.textures.size(), rgbaDiffering(exported, refGl),
                rgbaDiffering(lampaImg, exported), tie.tieRule);
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Corpus, ExportGlCorpus, ::testing::ValuesIn(texturedCorpusModels()), testName);

size_t rgbDiffering(const Image& a, const Image& b) {
    size_t n = 0;
    for (size_t p = 0; p < size_t(a.width) * size_t(a.height); ++p)
        if (!std::equal(a.rgba.begin() + 4 * p, a.rgba.begin() + 4 * p + 3, b.rgba.begin() + 4 * p)) ++n;
    return n;
}

// Scenes for the loop (each capture costs a few seconds): node state blocks, textures and mip levels (the
// room, its first camera), colour material, two-sided lighting, flat shading, lighting off, eight lights, a
// spotlight. Measured on all of scenes/ (docs/export-gl.md): 26 of 28 close the loop at 0 pixels; the importer
// refused demo_front_face_cw (a mirrored modelview; imported since, not measured in this loop) and
// demo_spot_directional (a spotlight at infinity).
const std::vector<std::string> kLoopScenes = {"demo_state_blocks", "room",           "demo_color_material",
                                              "demo_two_side_on",  "demo_shade_flat", "demo_lighting_off",
                                              "demo_eight_lights", "demo_spot_exponent", "demo_blend_lines_stencil"};

class ExportGlTraceLoop : public ::testing::TestWithParam<std::string> {};

TEST_P(ExportGlTraceLoop, ImportedCaptureIsTheSameScene) {
    LAMPA_REQUIRE_CAPTURE_TOOLS();
    const std::string scene = std::string(LAMPA_SOURCE_DIR) + "/scenes/" + GetParam() + ".gltf";
    const fs::path dir = workDir("loop-" + GetParam());
    const Image program = exportedImage(scene, "", dir);  // also writes dir/scene.c
    ASSERT_EQ(program.width, 256);
    const std::string exe = (dir / "scene-glx").string(), trace = (dir / "scene.trace").string(),
                      imported = (dir / "f2.gltf").string();
    const auto cc = runCommand("cc -std=c99 -Wall -Wextra -Werror -O0 -DLAMPA_EXPORT_GLX '" + (dir / "scene.c").string() +
                               "' -o '" + exe + "' -lGL -lX11 -lpng -lm" + kFastLink);
    ASSERT_EQ(cc.status, 0) << cc.output;
    const auto cap = runCommand(test::withXvfb("800x600x24") + "apitrace trace -o '" + trace + "' '" + exe +
                                "' '" + (dir / "glx.png").string() + "'");
    ASSERT_TRUE(fs::exists(trace)) << cap.output;
    EXPECT_EQ(rgbDiffering(readPng((dir / "glx.png").string()), program), 0u) << "GLX window vs OSMesa buffer";
    const auto imp = runLampa("import-trace '" + trace + "' -o '" + imported + "' --frame 2");
    ASSERT_EQ(imp.status, 0) << imp.output;
    const std::string refPng = (dir / "f2-reference.png").string(), renderPng = (dir / "f2-render.png").string(),
                      originalPng = (dir / "render.png").string();
    ASSERT_EQ(runLampa("reference '" + imported + "' -o '" + refPng + "' --convention gl").status, 0);
    ASSERT_EQ(runLampa("render '" + imported + "' -o '" + renderPng + "'").status, 0);
    ASSERT_EQ(runLampa("render '" + scene + "' -o '" + originalPng + "' --size " + kSize).status, 0);
    const Image ref = readPng(refPng), render = readPng(renderPng), original = readPng(originalPng);
    ASSERT_EQ(ref.width, 256) << "the imported scene's size is the program's viewport";
    ASSERT_EQ(ref.height, 192);
    EXPECT_EQ(rgbDiffering(ref, program), 0u) << "reference (gl) of the imported scene vs the exported program";
    EXPECT_EQ(rgbDiffering(render, original), 0u) << "render of the imported scene vs render of the scene";
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ExportGlTraceLoop, ::testing::ValuesIn(kLoopScenes),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(ExportGlCli, ABadSceneIsExitTwoNamingIt) {
    const fs::path dir = workDir("bad");
    const std::string bad = (dir / "bad.gltf").string();
    std::ofstream(bad) << R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":7}]})";
    const std::string out = (dir / "bad.c").string();
    const auto r = runLampa("export-gl '" + bad + "' -o '" + out + "'");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("bad.gltf"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << "no output for a refused scene";
}

// Names are untrusted: a node and a material named to end the comment and inject code stay inside comments
// and identifiers (c_text.h), the program still compiles with -Werror and draws the reference's image.
TEST(ExportGlCli, HostileNamesStayInComments) {
    const fs::path dir = workDir("names");
    const std::string scene = (dir / "names.gltf").string();
    std::ofstream(scene) << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
 "nodes":[{"mesh":0,"name":"a */ #error injected\n/* \"q\" ??= \u00e9"}],
 "meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0}]}],
 "materials":[{"name":"*/}; int x = 1; /*"}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]}],
 "bufferViews":[{"buffer":0,"byteLength":36}],
 "buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AACAvwAAgL8AAAAAAACAPwAAgL8AAAAAAAAAAAAAgD8AAAAA"}]})";
    const Image exported = exportedImage(scene, "", dir);
    ASSERT_EQ(exported.width, 256);
    // It compiled with -Werror, so no #error escaped; the injected declaration is on comment lines only.
    std::ifstream in(dir / "scene.c");
    size_t names = 0;
    for (std::string line; std::getline(in, line);) {
        if (line.find("#error") != std::string::npos || line.find("int x = 1;") != std::string::npos) {
            ++names;
            EXPECT_EQ(line.rfind("/* ", 0), 0u) << line;
            EXPECT_EQ(line.find("*/", 3), line.size() > 2 && line.ends_with("*/") ? line.size() - 2 : std::string::npos) << line;
        }
        EXPECT_EQ(line.find("??"), std::string::npos) << "a trigraph: " << line;
    }
    EXPECT_GE(names, 2u);
    const std::string ref = (dir / "ref.png").string();
    ASSERT_EQ(runLampa("reference '" + scene + "' -o '" + ref + "' --size " + kSize).status, 0);
    EXPECT_EQ(rgbaDiffering(exported, readPng(ref)), 0u);
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// At the largest --size, 16384x16384, the program still links: its image buffers (1 GiB each) are allocated
// at run time; three static arrays of WIDTH * HEIGHT * 4 bytes did not link (x86-64's default code model
// reaches 2 GiB of data). No array of the program is sized by --size. Built, not run (it would draw 2^28
// pixels).
TEST(ExportGlCli, TheLargestSizeWritesAProgramThatLinks) {
    const fs::path dir = workDir("largest");
    const std::string scene = std::string(LAMPA_SOURCE_DIR) + "/scenes/demo_lecture_example.gltf";
    const std::string c = (dir / "scene.c").string(), exe = (dir / "scene").string();
    const auto exp = runLampa("export-gl '" + scene + "' -o '" + c + "' --size 16384x16384");
    ASSERT_EQ(exp.status, 0) << exp.output;
    std::ifstream in(c);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("#define WIDTH 16384\n#define HEIGHT 16384\n"), std::string::npos);
    for (const char* sized : {"[WIDTH", "[HEIGHT", "WIDTH * HEIGHT * 4]", "16384 * 4", "16384]"})
        EXPECT_EQ(text.find(sized), std::string::npos) << "an array sized by --size: " << sized;
    const auto cc = runCommand("cc -std=c99 -Wall -Wextra -Werror -O0 '" + c + "' -o '" + exe + "' -lOSMesa -lpng -lm" + kFastLink);
    EXPECT_EQ(cc.status, 0) << "the program does not build:\n" << cc.output;
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// The size budget: estimated from the scene (an upper bound of the program's text) before anything is written;
// over it, exit 2 naming the scene, the estimate and the budget, and no output. A budget one byte under the
// program's actual size refuses it (the estimate is never below the text).
TEST(ExportGlCli, AProgramOverTheSizeBudgetIsRefused) {
    const fs::path dir = workDir("budget");
    const std::string scene = std::string(LAMPA_SOURCE_DIR) + "/scenes/demo_cull.gltf";
    const std::string c = (dir / "scene.c").string();
    const auto ok = runLampa("export-gl '" + scene + "' -o '" + c + "' --size 64x48");
    ASSERT_EQ(ok.status, 0) << ok.output;
    const uint64_t actual = fs::file_size(c);
    fs::remove(c);
    const auto r = runCommand("LAMPA_MAX_EXPORT_BYTES=" + std::to_string(actual - 1) + " " + LAMPA_BINARY +
                              " export-gl '" + scene + "' -o '" + c + "' --size 64x48");
    EXPECT_EQ(r.status, 2) << r.output;
    const std::string want = "lampa: " + scene + ": export-gl: the program would be up to ";
    const size_t at = r.output.find(want);
    ASSERT_NE(at, std::string::npos) << r.output;
    const uint64_t estimate = std::stoull(r.output.substr(at + want.size()));
    EXPECT_GE(estimate, actual);
    EXPECT_LE(estimate, 3 * actual) << "an estimate far over the text";
    EXPECT_NE(r.output.find(" bytes of C (1818 vertices, 9936 indices, 0 texel bytes), over the budget of " +
                            std::to_string(actual - 1) + " bytes (LAMPA_MAX_EXPORT_BYTES=BYTES raises it)"),
              std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(c)) << "nothing written";
    for (const char* bad : {"0", "1e9", "1073741825", "x"}) {
        const auto u = runCommand(std::string("LAMPA_MAX_EXPORT_BYTES=") + bad + " " + LAMPA_BINARY + " export-gl '" +
                                  scene + "' -o '" + c + "'");
        EXPECT_EQ(u.status, 2) << u.output;
        EXPECT_NE(u.output.find(std::string("LAMPA_MAX_EXPORT_BYTES=") + bad + ": expected a whole number from 1 to "
                                "1073741824"), std::string::npos) << u.output;
    }
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(ExportGlCli, AnOutputThatIsTheSceneIsRefused) {
    const std::string scene = std::string(LAMPA_SOURCE_DIR) + "/scenes/demo_diffuse.gltf";
    const auto r = runLampa("export-gl '" + scene + "' -o '" + scene + "'");
    EXPECT_EQ(r.status, 2) << r.output;  // a clash of roles (docs/reliability.md): exit 2 naming both
    EXPECT_NE(r.output.find("the scene"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace lampa
