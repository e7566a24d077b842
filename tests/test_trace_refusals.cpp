// import-trace refusals, each from a synthetic trace (apitrace's binary format, trace_test_support.h): exit 2,
// the message naming the trace, the call number and the function, no output file left behind. Also the node
// blocks that replaced the refusal of state changed between draws.
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include <cstring>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gltf/gltf_loader.h"
#include "image/image.h"

#include "trace_test_support.h"

namespace lampa::test {
namespace {

namespace fs = std::filesystem;

class TraceRefusals : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lampa-refusals-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    // Imports frame 0 (or the given flag) and expects exit 2 with `want` in the message and no output.
    void expectRefused(const SyntheticTrace& t, const std::string& want, const std::string& flag = "--frame 0") {
        const std::string trace = t.write(dir_ / "t.trace"), out = (dir_ / "t.gltf").string();
        const auto r = runLampa("import-trace '" + trace + "' -o '" + out + "' " + flag);
        EXPECT_EQ(r.status, 2) << r.output;
        EXPECT_NE(r.output.find(trace + ": " + want), std::string::npos) << "wanted: " << want << "\ngot: " << r.output;
        EXPECT_FALSE(fs::exists(out));
        EXPECT_FALSE(fs::exists(dir_ / "t.bin"));
    }
    // Imports frame 0 and expects it to succeed: the scene's glTF text.
    std::string importedText(const SyntheticTrace& t, const std::string& name) {
        const std::string trace = t.write(dir_ / (name + ".trace")), out = (dir_ / (name + ".gltf")).string();
        const auto r = runLampa("import-trace '" + trace + "' -o '" + out + "' --frame 0");
        EXPECT_EQ(r.status, 0) << r.output;
        return fileText(out);
    }
    fs::path dir_;
};

constexpr uint64_t kTriangles = 4, kCompile = 0x1300;

TEST_F(TraceRefusals, UnsupportedCallNamesItsNumberAndFunction) {
    SyntheticTrace t;
    t.start();
    const uint64_t secondary = t.next();
    t.call("glSecondaryColor3f", {0.5, 0.5, 0.5}).call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(t, "call " + std::to_string(secondary) + " glSecondaryColor3f: not supported");
}

// A positional light whose x/w, y/w, z/w overflow the float range (a w of 1e-38: xscreensaver glsnake leaves its
// w uninitialised) is refused at the draw, naming the light, rather than written as a position of nulls.
TEST_F(TraceRefusals, LightPositionPastTheFloatRange) {
    constexpr uint64_t kLighting = 0x0B50, kLight1 = 0x4001, kPosition = 0x1203;
    SyntheticTrace t;
    t.start().call("glEnable", {kLighting}).call("glEnable", {kLight1});
    t.call("glLightfv", {kLight1, kPosition, std::vector<float>{0, 20, -1, 1e-38f}});
    t.call("glBegin", {kTriangles}).call("glVertex2f", {0.0, 0.0}).call("glVertex2f", {0.5, 0.0});
    const uint64_t end = t.next() + 1;
    t.call("glVertex2f", {0.0, 0.5}).call("glEnd").call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(t, "call " + std::to_string(end) + " glEnd: GL_LIGHT1: a position whose x/w, y/w, z/w are not finite: not supported");
}

TEST_F(TraceRefusals, UnbalancedBeginEnd) {
    SyntheticTrace a;
    a.start();
    const uint64_t end = a.next();
    a.call("glEnd").call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(a, "call " + std::to_string(end) + " glEnd: glEnd without glBegin");
    SyntheticTrace b;
    b.start().call("glBegin", {kTriangles});
    const uint64_t again = b.next();
    b.call("glBegin", {kTriangles});
    expectRefused(b, "call " + std::to_string(again) + " glBegin: inside glBegin/glEnd (GL_INVALID_OPERATION); glBegin was call " + std::to_string(again - 1));
    SyntheticTrace c;  // a matrix call between glBegin and glEnd
    c.start().call("glBegin", {kTriangles});
    const uint64_t inside = c.next();
    c.call("glLoadIdentity");
    expectRefused(c, "call " + std::to_string(inside) + " glLoadIdentity: inside glBegin/glEnd (GL_INVALID_OPERATION)");
}

TEST_F(TraceRefusals, MatrixStackOverflowAndUnderflow) {
    SyntheticTrace over;
    over.start();
    for (int i = 0; i < 31; ++i) over.call("glPushMatrix");  // depth 32: full
    const uint64_t push = over.next();
    over.call("glPushMatrix");
    expectRefused(over, "call " + std::to_string(push) + " glPushMatrix: matrix stack overflow (depth 32, GL_STACK_OVERFLOW)");
    SyntheticTrace under;
    under.start();
    const uint64_t pop = under.next();
    under.call("glPopMatrix");
    expectRefused(under, "call " + std::to_string(pop) + " glPopMatrix: matrix stack underflow (GL_STACK_UNDERFLOW)");
}

TEST_F(TraceRefusals, UndefinedListAndRecursion) {
    // GL 2.1 section 5.4: calling a list that is not defined does nothing (no error): the frame imports, with
    // one warning line per kind (its first call and how many calls gave it).
    const auto expectWarned = [&](SyntheticTrace t, const std::string& want) {
        t.call("glBegin", {kTriangles}).call("glVertex3f", {0.0, 0.0, 0.0}).call("glVertex3f", {1.0, 0.0, 0.0});
        t.call("glVertex3f", {0.0, 1.0, 0.0}).call("glEnd").call("glXSwapBuffers", {0ull, 0ull});
        const std::string trace = t.write(dir_ / "w.trace"), out = (dir_ / "w.gltf").string();
        const auto r = runLampa("import-trace '" + trace + "' -o '" + out + "' --frame 0");
        EXPECT_EQ(r.status, 0) << r.output;
        EXPECT_NE(r.output.find("warning: " + want), std::string::npos) << "wanted: " << want << "\ngot: " << r.output;
        EXPECT_NE(r.output.find("1 draws"), std::string::npos) << r.output;
    };
    SyntheticTrace undefined;
    undefined.start();
    const uint64_t call = undefined.next();
    undefined.call("glCallList", {7ull}).call("glCallList", {7ull});
    expectWarned(undefined, "call " + std::to_string(call) +
                                " glCallList: list 7 is not defined: GL runs nothing for it (GL 2.1 section 5.4) (2 calls)");
    SyntheticTrace lists;  // glCallLists with glListBase: base 10 + offset 2 = list 12, undefined
    lists.start().call("glListBase", {10ull});
    const uint64_t calls = lists.next();
    lists.call("glCallLists", {1ull, 0x1401ull, Blob{std::string("\x02", 1)}});
    expectWarned(lists, "call " + std::to_string(calls) + " glCallLists: list 12 is not defined");
    SyntheticTrace deleted;  // defined, then deleted
    deleted.start().call("glNewList", {3ull, kCompile}).call("glEndList").call("glDeleteLists", {3ull, 1ull});
    const uint64_t del = deleted.next();
    deleted.call("glCallList", {3ull});
    expectWarned(deleted, "call " + std::to_string(del) + " glCallList: list 3 is not defined");
    SyntheticTrace rec;  // list 1 calls list 2, which calls list 1
    rec.start().call("glNewList", {1ull, kCompile});
    const uint64_t inner = rec.next();
    rec.call("glCallList", {2ull}).call("glEndList").call("glNewList", {2ull, kCompile});
    const uint64_t back = rec.next();
    rec.call("glCallList", {1ull}).call("glEndList");
    const uint64_t top = rec.next();
    rec.call("glCallList", {1ull});
    expectRefused(rec, "call " + std::to_string(back) + " glCallList: list 1 calls itself (recursion) (in list 2, called by call " +
                           std::to_string(inner) + ") (in list 1, called by call " + std::to_string(top) + ")");
}

TEST_F(TraceRefusals, FrameAndCallPastTheEnd) {
    SyntheticTrace t;
    t.start().call("glXSwapBuffers", {0ull, 0ull}).call("glClear", {0x4100ull}).call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(t, "--frame 2: the trace has 2 frames (0..1)", "--frame 2");
    expectRefused(t, "--call 99: the trace has 7 calls (0..6)", "--call 99");
}

TEST_F(TraceRefusals, GlCallsWithoutContextCreation) {
    SyntheticTrace t;
    t.call("glClear", {0x4100ull}).call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(t, "call 0 glClear: no context-creation call before it: glretrace would replay nothing (no current context)");
}

// One lit triangle, as glBegin(GL_TRIANGLES) ... glEnd.
SyntheticTrace& triangle(SyntheticTrace& t) {
    t.call("glBegin", {kTriangles}).call("glNormal3f", {0.0, 0.0, 1.0});
    t.call("glVertex3f", {-0.5, -0.5, -2.0}).call("glVertex3f", {0.5, -0.5, -2.0}).call("glVertex3f", {0.0, 0.5, -2.0});
    return t.call("glEnd");
}

// State changed between draws is written as node blocks (LAMPA_fixed_function 1.1), only where it differs from
// the first draw's; a moved light is a second light; a draw in another viewport has a "viewport" block, and a
// viewport reaching past the window grows the scene's framebuffer as glretrace grows its drawable.
TEST_F(TraceRefusals, StateChangedBetweenDrawsBecomesNodeBlocks) {
    constexpr uint64_t kLighting = 0x0B50, kLight0 = 0x4000, kPosition = 0x1203, kProjection = 0x1701, kModelview = 0x1700;
    SyntheticTrace t;
    t.start().call("glEnable", {kLighting}).call("glEnable", {kLight0});
    triangle(t).call("glLightfv", {kLight0, kPosition, std::vector<float>{1, 2, 3, 1}});
    triangle(t).call("glDisable", {kLighting});
    triangle(t).call("glMatrixMode", {kProjection}).call("glOrtho", {-1.0, 1.0, -1.0, 1.0, 1.0, 3.0});
    t.call("glMatrixMode", {kModelview});
    triangle(t).call("glXSwapBuffers", {0ull, 0ull});
    const std::string trace = t.write(dir_ / "t.trace"), out = (dir_ / "t.gltf").string();
    const auto r = runLampa("import-trace '" + trace + "' -o '" + out + "' --frame 0");
    ASSERT_EQ(r.status, 0) << r.output;
    nlohmann::json doc;
    std::ifstream(out) >> doc;
    const nlohmann::json& nodes = doc["nodes"];
    ASSERT_GE(nodes.size(), 4u);
    EXPECT_FALSE(nodes[0].contains("extensions"));  // the first draw's state is the scene's
    const auto block = [&](size_t i) { return nodes[i]["extensions"]["LAMPA_fixed_function"]; };
    EXPECT_EQ(block(1), nlohmann::json({{"lights", {1}}}));
    EXPECT_EQ(block(2), nlohmann::json({{"lights", {1}}, {"lighting", false}}));
    EXPECT_EQ(block(3)["projectionMatrix"].size(), 16u);
    EXPECT_EQ(block(3)["projectionMatrix"][0], 1.0);
    EXPECT_EQ(doc["extensions"]["KHR_lights_punctual"]["lights"].size(), 2u);  // GL_LIGHT0 before and after
    EXPECT_EQ(doc["scenes"][0]["extensions"]["LAMPA_fixed_function"]["lights"], nlohmann::json::array({0}));
    EXPECT_EQ(runLampa("render '" + out + "' -o '" + (dir_ / "t.png").string() + "'").status, 0);
    fs::remove(out);
    fs::remove(dir_ / "t.bin");

    // Frame 0 grows the drawable at its second glViewport (refused there: glretrace resizes it mid-frame);
    // frame 1, the same calls, draws into the grown one.
    SyntheticTrace v;
    v.start();
    uint64_t grown = 0;
    for (int frame = 0; frame < 2; ++frame) {
        if (frame == 1) v.call("glClear", {0x4100ull});
        triangle(v).call("glViewport", {8ull, 4ull, 32ull, 24ull});
        triangle(v).call("glViewport", {40ull, 0ull, 32ull, 24ull});
        if (frame == 0) grown = v.next() + 5;  // the third triangle's glEnd
        triangle(v).call("glViewport", {0ull, 0ull, 64ull, 48ull});
        triangle(v).call("glXSwapBuffers", {0ull, 0ull});
    }
    const std::string vtrace = v.write(dir_ / "v.trace");
    const auto refusedGrowth = runLampa("import-trace '" + vtrace + "' -o '" + out + "' --frame 0");
    EXPECT_EQ(refusedGrowth.status, 2);
    EXPECT_NE(refusedGrowth.output.find("call " + std::to_string(grown) + " glEnd: glretrace's drawable grew within the frame"),
              std::string::npos) << refusedGrowth.output;
    const auto vr = runLampa("import-trace '" + vtrace + "' -o '" + out + "' --frame 1");
    ASSERT_EQ(vr.status, 0) << vr.output;
    nlohmann::json vdoc;
    std::ifstream(out) >> vdoc;
    EXPECT_EQ(vdoc["scenes"][0]["extensions"]["LAMPA_fixed_function"]["viewport"], nlohmann::json({72, 48}));
    std::vector<nlohmann::json> boxes;
    for (const nlohmann::json& node : vdoc["nodes"])
        if (node.contains("extensions")) boxes.push_back(node["extensions"]["LAMPA_fixed_function"].value("viewport", nlohmann::json()));
    EXPECT_EQ(boxes, (std::vector<nlohmann::json>{{0, 0, 64, 48}, {8, 4, 32, 24}, {40, 0, 32, 24}, {0, 0, 64, 48}}));
    EXPECT_EQ(runLampa("render '" + out + "' -o '" + (dir_ / "v.png").string() + "'").status, 0);
}

// Textures (docs/trace-import.md "Textures"): a draw with GL_TEXTURE_2D on and a complete 2x2 RGBA texture.
constexpr uint64_t kTexture2D = 0x0DE1, kRgba = 0x1908, kUbyte = 0x1401, kMinFilter = 0x2801, kNearest = 0x2600;
SyntheticTrace& texImage(SyntheticTrace& t, uint64_t level, uint64_t size, const std::string& texels,
                         uint64_t internal = kRgba, uint64_t type = kUbyte) {
    return t.call("glTexImage2D", {kTexture2D, level, internal, size, size, 0ull, kRgba, type, Blob{texels}});
}
SyntheticTrace& texturedTriangle(SyntheticTrace& t) {
    return t.call("glEnable", {kTexture2D})
        .call("glBegin", {kTriangles})
        .call("glTexCoord2f", {0.0, 0.0}).call("glVertex2f", {0.0, 0.0})
        .call("glTexCoord2f", {1.0, 0.0}).call("glVertex2f", {0.5, 0.0})
        .call("glTexCoord2f", {0.0, 1.0}).call("glVertex2f", {0.0, 0.5});
}
const std::string kTexels2x2(16, '\x40');

// Texture environments lampa does not draw, refused at the textured draw: GL_COMBINE; GL_DECAL of a texture other
// than RGB or RGBA (undefined in GL); GL_ADD and GL_BLEND of an INTENSITY texture. (The other pairs are drawn:
// trace_texenv.)
TEST_F(TraceRefusals, TextureEnvironmentsLampaDoesNotDraw) {
    constexpr uint64_t kLuminance = 0x1909, kIntensity = 0x8049;
    struct Case {
        uint64_t mode, internal;
        std::string why;
    };
    for (const Case& c : std::vector<Case>{{0x2101, kLuminance, "GL_DECAL of a texture other than RGB or RGBA (undefined in GL): not supported"},
                                           {0x0104, kIntensity, "GL_ADD or GL_BLEND of an INTENSITY texture: not supported"},
                                           {0x0BE2, kIntensity, "GL_ADD or GL_BLEND of an INTENSITY texture: not supported"}}) {
        SyntheticTrace t;
        t.start().call("glTexEnvi", {0x2300ull, 0x2200ull, c.mode});
        texImage(t, 0, 2, kTexels2x2, c.internal).call("glTexParameteri", {kTexture2D, kMinFilter, kNearest});
        texturedTriangle(t);
        const uint64_t end = t.next();  // texturedTriangle: 8 calls, then its glEnd
        t.call("glEnd");
        expectRefused(t, "call " + std::to_string(end) + " glEnd: " + c.why);
    }
}

// GL_CLAMP with a linear filter is drawn (trace_textures clamp-linear) where both filters are GL_LINEAR without mip
// levels and the texture is not ALPHA; the rest is refused at the draw (gl/texture.h clampProblem).
TEST_F(TraceRefusals, ClampWithLinearFiltersLampaDoesNotDraw) {
    constexpr uint64_t kAlpha = 0x1906, kLinear = 0x2601, kMagFilter = 0x2800, kWrapS = 0x2802, kClamp = 0x2900;
    struct Case {
        uint64_t internal, minFilter;
        std::string why;
    };
    constexpr uint64_t kBorderColor = 0x1004;
    for (const Case& c : std::vector<Case>{{kRgba, kNearest, "GL_CLAMP with other than GL_LINEAR for both filters (no mip levels): not supported"},
                                           {kAlpha, kLinear, "GL_CLAMP of an ALPHA texture: not supported"},
                                           {kRgba, kLinear, "GL_CLAMP with a GL_TEXTURE_BORDER_COLOR other than (0, 0, 0, 0): not supported"}}) {
        SyntheticTrace t;
        t.start();
        texImage(t, 0, 2, kTexels2x2, c.internal)
            .call("glTexParameteri", {kTexture2D, kMinFilter, c.minFilter})
            .call("glTexParameteri", {kTexture2D, kMagFilter, kLinear})
            .call("glTexParameteri", {kTexture2D, kWrapS, kClamp});
        if (c.why.find("BORDER") != std::string::npos)
            t.call("glTexParameterfv", {kTexture2D, kBorderColor, std::vector<float>{0, 0, 0.5f, 1}});
        texturedTriangle(t);
        const uint64_t end = t.next();
        t.call("glEnd");
        expectRefused(t, "call " + std::to_string(end) + " glEnd: texture 0: " + c.why);
    }
}

// GL_COMBINE's parameters GL rejects, and ARB_texture_env_crossbar's GL_TEXTUREn sources (multitexture), refused at
// the glTexEnv naming them. (The combiner itself is drawn: trace_texenv combine.)
TEST_F(TraceRefusals, CombinerParametersLampaDoesNotCarry) {
    struct Case {
        uint64_t pname, value;
        std::string why;
    };
    for (const Case& c : std::vector<Case>{{0x8580, 0x84C1, "GL_TEXTUREn as a combiner source (ARB_texture_env_crossbar): not supported"},
                                           {0x8572, 0x86AE, "GL_DOT3_RGB: not a GL_COMBINE_ALPHA function (GL_INVALID_ENUM)"},
                                           {0x8598, 0x0300, "GL_SRC_COLOR: not an alpha operand (GL_INVALID_ENUM)"},
                                           {0x8573, 3, "a scale other than 1, 2 or 4 (GL_INVALID_VALUE)"}}) {
        SyntheticTrace t;
        t.start();
        const uint64_t at = t.next();
        t.call("glTexEnvi", {0x2300ull, c.pname, c.value});
        expectRefused(t, "call " + std::to_string(at) + " glTexEnvi: " + c.why);
    }
}

// Texgen lampa does not carry: modes from the eye normal (SPHERE_MAP, REFLECTION_MAP, NORMAL_MAP) under a
// projective modelview, texgen of q with a 1-D texture. (Every mode of s, t, r and q is drawn: trace_texgen.)
TEST_F(TraceRefusals, TexgenLampaDoesNotCarry) {
    for (const auto& [mode, name] : std::vector<std::pair<uint64_t, std::string>>{{0x8511, "GL_NORMAL_MAP"},
                                                                                 {0x8512, "GL_REFLECTION_MAP"}}) {
        SyntheticTrace t;
        t.start().call("glTexGeni", {0x2002ull, 0x2500ull, mode}).call("glEnable", {0x0C62ull});
        t.call("glLoadMatrixf", {std::vector<float>{1, 0, 0, 0.25f, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}});
        texImage(t, 0, 2, kTexels2x2).call("glTexParameteri", {kTexture2D, kMinFilter, kNearest});
        texturedTriangle(t);
        const uint64_t end = t.next();  // texturedTriangle: 8 calls, then its glEnd
        t.call("glEnd");
        expectRefused(t, "call " + std::to_string(end) + " glEnd: a projective modelview with " + name + " texgen: not supported");
    }
    // glTexCoord3's r under a texture matrix that reads it: the scene's TEXCOORD has no r (texgen of r, or a
    // matrix with a zero third column, draws; trace_texgen maps).
    for (const bool rGenerated : {false, true}) {
        SyntheticTrace t;
        t.start().call("glMatrixMode", {0x1702ull}).call("glRotatef", {30.0, 1.0, 0.0, 0.0}).call("glMatrixMode", {0x1700ull});
        if (rGenerated) t.call("glTexGeni", {0x2002ull, 0x2500ull, 0x2401ull}).call("glEnable", {0x0C62ull});
        texImage(t, 0, 2, kTexels2x2).call("glTexParameteri", {kTexture2D, kMinFilter, kNearest});
        texturedTriangle(t).call("glTexCoord3f", {0.5, 0.5, 0.25}).call("glVertex2f", {0.5, 0.5}).call("glVertex2f", {0.6, 0.5});
        const uint64_t end = t.next();
        t.call("glEnd").call("glXSwapBuffers", {0ull, 0ull});
        if (rGenerated) EXPECT_NE(importedText(t, "rgen").find("\"OBJECT_LINEAR\""), std::string::npos);
        else expectRefused(t, "call " + std::to_string(end) + " glEnd: a texture coordinate r other than 0 under a texture matrix that reads it: not supported");
    }
}

// GL_TEXTURE_LOD_BIAS is the sampler's (LAMPA_fixed_function 1.2 sampler lodBias), under any filters;
// GL_TEXTURE_MAX_ANISOTROPY_EXT on a texture that is drawn is refused there, on one never drawn it changes
// nothing.
TEST_F(TraceRefusals, LodBiasAndAnisotropyAreTheSamplers) {
    constexpr uint64_t kMagFilter = 0x2800, kLodBias = 0x8501, kAnisotropy = 0x84FE;
    for (const bool sameFilters : {true, false}) {
        SyntheticTrace t;
        t.start();
        // The default texture's anisotropy (no image: never drawn) does not reach texture 1's sampler.
        t.call("glTexParameterf", {kTexture2D, kAnisotropy, 4.0}).call("glBindTexture", {kTexture2D, 1ull});
        texImage(t, 0, 2, kTexels2x2).call("glTexParameteri", {kTexture2D, kMinFilter, kNearest});
        if (sameFilters) t.call("glTexParameteri", {kTexture2D, kMagFilter, kNearest});
        t.call("glTexParameterf", {kTexture2D, kLodBias, 0.25});
        if (!sameFilters) t.call("glTexParameterf", {kTexture2D, kAnisotropy, 8.0});
        texturedTriangle(t);
        t.call("glEnd").call("glXSwapBuffers", {0ull, 0ull});
        const fs::path gltf = dir_ / "bias.gltf";
        const auto r = runLampa("import-trace '" + t.write(dir_ / "bias.trace") + "' -o '" + gltf.string() + "'");
        ASSERT_EQ(r.status, 0) << r.output;
        nlohmann::json doc;
        std::ifstream(gltf) >> doc;
        const nlohmann::json& ext = doc["samplers"][0]["extensions"]["LAMPA_fixed_function"];
        EXPECT_EQ(ext["lodBias"], 0.25) << doc["samplers"];
        if (sameFilters) EXPECT_FALSE(ext.contains("maxAnisotropy")) << doc["samplers"];
        else EXPECT_EQ(ext["maxAnisotropy"], 8.0) << doc["samplers"];
    }
}

// A textured draw with a texture coordinate that is not a finite number is refused at the draw (it reached the
// exported glTF before, which the loader then refused: xscreensaver splitflap).
TEST_F(TraceRefusals, NonFiniteTextureCoordinatesOfATexturedDraw) {
    SyntheticTrace t;
    t.start();
    texImage(t, 0, 2, kTexels2x2).call("glTexParameteri", {kTexture2D, kMinFilter, kNearest});
    t.call("glEnable", {kTexture2D}).call("glBegin", {kTriangles});
    t.call("glTexCoord2f", {std::numeric_limits<double>::infinity(), 0.0}).call("glVertex2f", {0.0, 0.0});
    t.call("glVertex2f", {0.5, 0.0}).call("glVertex2f", {0.0, 0.5});
    const uint64_t end = t.next();
    t.call("glEnd");
    expectRefused(t, "call " + std::to_string(end) + " glEnd: a texture coordinate that is not a finite number: not supported");
}

// Mip levels other than lampa's box filter of level 0 are the program's own: LAMPA_fixed_function 1.2 texture
// "levels", an image per level from 1.
TEST_F(TraceRefusals, MipLevelsOtherThanTheBoxFilterAreCarried) {
    SyntheticTrace t;
    t.start();
    texImage(t, 0, 2, kTexels2x2);
    texImage(t, 1, 1, std::string(4, '\x41'))  // the box filter of four 0x40 is 0x40
        .call("glTexParameteri", {kTexture2D, kMinFilter, 0x2700ull});  // GL_NEAREST_MIPMAP_NEAREST
    texturedTriangle(t);
    t.call("glEnd").call("glXSwapBuffers", {0ull, 0ull});
    const fs::path gltf = dir_ / "levels.gltf";
    const auto r = runLampa("import-trace '" + t.write(dir_ / "levels.trace") + "' -o '" + gltf.string() + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    nlohmann::json doc;
    std::ifstream(gltf) >> doc;
    EXPECT_EQ(doc["textures"][0]["extensions"]["LAMPA_fixed_function"]["levels"], nlohmann::json({1})) << doc["textures"];
    const Scene s = loadScene(gltf.string());
    ASSERT_EQ(s.textures.size(), 1u);
    ASSERT_EQ(s.textures[0].levels.size(), 2u);
    EXPECT_EQ(s.textures[0].levels[1].pixels, std::vector<uint8_t>(4, 0x41));
}

TEST_F(TraceRefusals, TextureImagesAndCoordinatesLampaDoesNotCarry) {
    struct Case { std::string want; uint64_t internal = kRgba, type = kUbyte; std::string texels = kTexels2x2; };
    for (const Case& c : {Case{"type GL_UNSIGNED_SHORT into a texture kept in fewer than 8 bits a component: not supported", 0x8056, 0x1403},
                          Case{"type 0x140b: not supported", kRgba, 0x140B},  // GL_HALF_FLOAT (GL 3.0)
                          Case{"internal format 0x805a: not supported", 0x805A},  // GL_RGBA12: more than 8 bits
                          Case{"the pixels blob holds 15 bytes, the unpack state reads 16", kRgba, kUbyte, std::string(15, 'x')}}) {
        SyntheticTrace t;
        t.start();
        const uint64_t image = t.next();
        texImage(t, 0, 2, c.texels, c.internal, c.type);
        expectRefused(t, "call " + std::to_string(image) + " glTexImage2D: " + c.want);
    }
    SyntheticTrace q;
    q.start();
    const uint64_t coord = q.next();
    q.call("glTexCoord4f", {0.0, 0.0, 0.0, 2.0});
    expectRefused(q, "call " + std::to_string(coord) + " glTexCoord4f: a texture coordinate q other than 1: not supported");
    SyntheticTrace one;
    one.start();
    const uint64_t bind = one.next();
    one.call("glBindTexture", {0x806Full, 1ull});  // GL_TEXTURE_3D (1-D textures are drawn: trace_textures)
    expectRefused(one, "call " + std::to_string(bind) + " glBindTexture: GL_TEXTURE_3D: not supported");
    SyntheticTrace border;
    border.start();
    const uint64_t wrap = border.next();
    border.call("glTexParameteri", {kTexture2D, 0x2803ull, 0x812Dull});
    expectRefused(border, "call " + std::to_string(wrap) + " glTexParameteri: GL_CLAMP_TO_BORDER: not supported");
    // An enum given as a float past GLenum's range names no enum (the trace fuzzer found its conversion was
    // undefined behaviour; the sanitized build checks it).
    SyntheticTrace huge;
    huge.start();
    const uint64_t filter = huge.next();
    huge.call("glTexParameterf", {kTexture2D, kMinFilter, 1e30});
    expectRefused(huge, "call " + std::to_string(filter) + " glTexParameterf: not a minification filter (GL_INVALID_ENUM)");
    SyntheticTrace negative;
    negative.start();
    const uint64_t env = negative.next();
    negative.call("glTexEnvf", {0x2300ull, 0x2200ull, -1e30});  // GL_TEXTURE_ENV GL_TEXTURE_ENV_MODE
    expectRefused(negative, "call " + std::to_string(env) + " glTexEnvf: not a texture environment mode (GL_INVALID_ENUM)");
}

// GL_GENERATE_MIPMAP derives the levels below 0 when level 0 changes (trace_textures draws them, 0 pixels); those of
// an odd size are not reproduced, refused by name where a mipmapped draw samples them, and not where none does.
TEST_F(TraceRefusals, GeneratedMipmapsOfAnOddSizeAreRefusedWhereSampled) {
    constexpr uint64_t kGenerateMipmap = 0x8191;
    for (const bool mipmapped : {true, false}) {
        SyntheticTrace t;
        t.start().call("glTexParameteri", {kTexture2D, kGenerateMipmap, 1ull});
        const uint64_t image = t.next();
        texImage(t, 0, 3, std::string(36, '\x50'));
        if (!mipmapped) t.call("glTexParameteri", {kTexture2D, kMinFilter, kNearest});
        const uint64_t end = t.next();  // texturedTriangle: 8 calls, then its glEnd
        texturedTriangle(t).call("glEnd");
        if (mipmapped) {
            expectRefused(t, "call " + std::to_string(end + 8) + " glEnd: texture 0: GL_GENERATE_MIPMAP of a 3x3 level at call " + std::to_string(image) +
                                 ": Mesa's blit halves an odd size with weights lampa does not reproduce: not supported");
        } else {
            t.call("glXSwapBuffers", {0ull, 0ull});
            const std::string trace = t.write(dir_ / "odd.trace"), out = (dir_ / "odd.gltf").string();
            const auto r = runLampa("import-trace '" + trace + "' -o '" + out + "' --frame 0");
            EXPECT_EQ(r.status, 0) << r.output;
        }
    }
    // Levels of an RGB5 texture (5 bits a component) are derived by Mesa's blit with other roundings: refused too.
    SyntheticTrace t;
    t.start().call("glTexParameteri", {kTexture2D, kGenerateMipmap, 1ull});
    const uint64_t image = t.next();
    texImage(t, 0, 2, kTexels2x2, 0x8050);  // GL_RGB5
    const uint64_t end = t.next();
    texturedTriangle(t).call("glEnd");
    expectRefused(t, "call " + std::to_string(end + 8) + " glEnd: texture 0: GL_GENERATE_MIPMAP of a texture kept in 5 bits "
                     "a component (call " + std::to_string(image) + "): Mesa's blit rounds its levels otherwise: not supported");
}

// GL 1.2's level and LOD range: drawn where it changes nothing (trace_textures), refused by name where it restricts
// the levels or the LOD of the texture drawn: a 2x2 texture (levels 0 and 1) with MAX_LEVEL 0, or MIN_LOD 0.5.
// Not a refusal: a level range set between two draws of one texture gives the second draw its own texture (the
// object's built texture is made again when any sampler or range parameter changes).
TEST_F(TraceRefusals, ABaseLevelSetBetweenDrawsGivesTheSecondItsOwnTexture) {
    constexpr uint64_t kNearestMipmapNearest = 0x2700, kBaseLevel = 0x813C;
    SyntheticTrace t;
    t.start();
    texImage(t, 0, 2, kTexels2x2);
    texImage(t, 1, 1, std::string(4, '\x20'));
    t.call("glTexParameteri", {kTexture2D, kMinFilter, kNearestMipmapNearest});
    texturedTriangle(t).call("glEnd");
    t.call("glTexParameteri", {kTexture2D, kBaseLevel, 1ull});
    texturedTriangle(t).call("glEnd").call("glXSwapBuffers", {0ull, 0ull});
    const nlohmann::json doc = nlohmann::json::parse(importedText(t, "base"));
    ASSERT_EQ(doc["textures"].size(), 2u) << doc.dump();
    EXPECT_EQ(doc["images"].size(), 3u);  // the 2x2 chain (its own 1x1 level: two images) and the 1x1 level alone
}

TEST_F(TraceRefusals, LodRangesGlLeavesUndefinedAreRefused) {
    // GL_TEXTURE_MIN_LOD / MAX_LOD are the sampler's (trace_textures ranges); a maximum below the minimum (undefined
    // in GL) and values past what GL's sampler holds are refused at the draw.
    constexpr uint64_t kMinLod = 0x813A, kMaxLod = 0x813B;
    for (const auto& [minLod, maxLod, want] : std::vector<std::tuple<double, double, std::string>>{
             {1.6, 0.4, "GL_TEXTURE_MAX_LOD 0.4 below MIN_LOD 1.6 (undefined in GL): not supported"},
             {0.0, 5000.0, "GL_TEXTURE_MIN_LOD 0, MAX_LOD 5000 outside [-1000, 1000]: not supported"}}) {
        SyntheticTrace t;
        t.start();
        texImage(t, 0, 2, kTexels2x2);
        texImage(t, 1, 1, std::string(4, '\x20'));
        t.call("glTexParameterf", {kTexture2D, kMinLod, minLod}).call("glTexParameterf", {kTexture2D, kMaxLod, maxLod});
        const uint64_t end = t.next();  // texturedTriangle: 8 calls, then its glEnd
        texturedTriangle(t).call("glEnd");
        expectRefused(t, "call " + std::to_string(end + 8) + " glEnd: texture 0: " + want);
    }
}

// Not a refusal: what a textured draw imports as. RGB rows padded to the default unpack alignment 4, GL's row 0
// first; GL_CLAMP under nearest filters as CLAMP_TO_EDGE; a 1x1 GL_ALPHA texture, complete under the default
// mipmap filter, as (1, 1, 1, A); a 2x2 texture with only level 0 under that filter is incomplete: untextured.
TEST_F(TraceRefusals, TexturedDrawsImportTheUnpackedTexels) {
    SyntheticTrace t;
    t.start().call("glBindTexture", {kTexture2D, 3ull});
    const std::string rows("\x01\x02\x03\x04\x05\x06\x00\x00\x07\x08\x09\x0a\x0b\x0c", 14);
    t.call("glTexImage2D", {kTexture2D, 0ull, 0x1907ull, 2ull, 2ull, 0ull, 0x1907ull, kUbyte, Blob{rows}})
        .call("glTexParameteri", {kTexture2D, kMinFilter, kNearest})
        .call("glTexParameteri", {kTexture2D, 0x2800ull, kNearest})    // GL_TEXTURE_MAG_FILTER
        .call("glTexParameteri", {kTexture2D, 0x2802ull, 0x2900ull});  // GL_TEXTURE_WRAP_S GL_CLAMP
    texturedTriangle(t).call("glEnd");
    t.call("glBindTexture", {kTexture2D, 4ull})
        .call("glTexImage2D", {kTexture2D, 0ull, 0x1906ull, 1ull, 1ull, 0ull, 0x1906ull, kUbyte, Blob{"\x80"}});
    texturedTriangle(t).call("glEnd");
    t.call("glBindTexture", {kTexture2D, 5ull});
    texImage(t, 0, 2, kTexels2x2);
    texturedTriangle(t).call("glEnd").call("glXSwapBuffers", {0ull, 0ull});
    const std::string trace = t.write(dir_ / "t.trace"), out = (dir_ / "t.gltf").string();
    const auto r = runLampa("import-trace '" + trace + "' -o '" + out + "' --frame 0");
    ASSERT_EQ(r.status, 0) << r.output;
    std::ifstream in(out), binIn(dir_ / "t.bin", std::ios::binary);
    const nlohmann::json doc = nlohmann::json::parse(in);
    const std::vector<unsigned char> bin((std::istreambuf_iterator<char>(binIn)), std::istreambuf_iterator<char>());
    ASSERT_EQ(doc["images"].size(), 2u);
    auto texels = [&](int image) {
        const nlohmann::json& v = doc["bufferViews"][doc["images"][image]["bufferView"].get<size_t>()];
        const size_t at = v["byteOffset"], n = v["byteLength"];
        const Image img = decodePng(std::vector<unsigned char>(bin.begin() + long(at), bin.begin() + long(at + n)), "png");
        return img.rgba;
    };
    EXPECT_EQ(texels(0), (std::vector<uint8_t>{1, 2, 3, 255, 4, 5, 6, 255, 7, 8, 9, 255, 10, 11, 12, 255}));
    EXPECT_EQ(texels(1), (std::vector<uint8_t>{255, 255, 255, 0x80}));
    EXPECT_EQ(doc["samplers"][0], (nlohmann::json{{"magFilter", 9728}, {"minFilter", 9728}, {"wrapS", 33071}, {"wrapT", 10497}}));
    EXPECT_EQ(doc["samplers"][1], (nlohmann::json{{"magFilter", 9729}, {"minFilter", 9986}, {"wrapS", 10497}, {"wrapT", 10497}}));
    ASSERT_EQ(doc["meshes"].size(), 3u);
    for (int m = 0; m < 3; ++m) {
        const nlohmann::json& prim = doc["meshes"][m]["primitives"][0];
        EXPECT_EQ(prim["attributes"].contains("TEXCOORD_0"), m < 2) << m;
        const nlohmann::json& mat = doc["materials"][prim["material"].get<size_t>()];
        EXPECT_EQ(mat.contains("pbrMetallicRoughness") && mat["pbrMetallicRoughness"].contains("baseColorTexture"), m < 2) << m;
        if (m < 2) {
            EXPECT_EQ(mat["pbrMetallicRoughness"]["baseColorTexture"]["index"], m);
        }
    }
}

// An earlier frame's clears and draws cannot change the imported frame (it clears colour and depth itself
// before drawing), so what lampa refuses in them does not stop a later frame. A frame may clear its colour
// buffer alone (xscreensaver's hacks do once at start) as long as no draw reads depth.
TEST_F(TraceRefusals, AnEarlierFramesClearsAndDrawsDoNotBlockALaterFrame) {
    constexpr uint64_t kDepthTest = 0x0B71, kColorBit = 0x4000;
    SyntheticTrace t;
    t.start();
    const uint64_t colourOnly = t.next();
    t.call("glClear", {kColorBit}).call("glDisable", {kDepthTest});
    t.call("glBegin", {kTriangles}).call("glVertex2f", {0.0, 0.0}).call("glVertex2f", {0.5, 0.0});
    t.call("glVertex2f", {0.0, 0.5}).call("glEnd").call("glEnable", {kDepthTest});
    t.call("glXSwapBuffers", {0ull, 0ull}).call("glClear", {0x4100ull});
    t.call("glBegin", {kTriangles}).call("glVertex2f", {0.0, 0.0}).call("glVertex2f", {0.5, 0.0});
    t.call("glVertex2f", {0.0, 0.5}).call("glEnd").call("glXSwapBuffers", {0ull, 0ull});
    const std::string trace = t.write(dir_ / "t.trace"), out = (dir_ / "t.gltf").string();
    const auto r = runLampa("import-trace '" + trace + "' -o '" + out + "' --frame 1");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("1 draws"), std::string::npos) << r.output;
    fs::remove(out);
    fs::remove(dir_ / "t.bin");
    // Frame 0 on its own: its colour-only clear is all a draw without the depth test needs.
    const auto first = runLampa("import-trace '" + trace + "' -o '" + out + "' --frame 0");
    EXPECT_EQ(first.status, 0) << first.output;
    fs::remove(out);
    fs::remove(dir_ / "t.bin");
    (void)colourOnly;
    // With the depth test on, a frame that did not clear its depth buffer is refused at the draw (the buffer
    // holds the previous frame's depths); one that did not clear its colour buffer at any draw.
    const auto begin = [](SyntheticTrace& t) {  // start() without its clear
        t.call("glXCreateContext", {0ull, 0ull, 0ull, 1ull}).call("glViewport", {0ull, 0ull, 64ull, 48ull});
    };
    SyntheticTrace d;
    begin(d);
    d.call("glClear", {kColorBit}).call("glEnable", {kDepthTest});
    d.call("glBegin", {kTriangles}).call("glVertex2f", {0.0, 0.0}).call("glVertex2f", {0.5, 0.0}).call("glVertex2f", {0.0, 0.5});
    const uint64_t end = d.next();
    d.call("glEnd");
    expectRefused(d, "call " + std::to_string(end) +
                         " glEnd: the depth test on, and the depth buffer not cleared in this frame: not supported");
    SyntheticTrace c;
    begin(c);
    c.call("glClear", {0x0100ull}).call("glBegin", {kTriangles}).call("glVertex2f", {0.0, 0.0});
    c.call("glVertex2f", {0.5, 0.0}).call("glVertex2f", {0.0, 0.5});
    const uint64_t endC = c.next();
    c.call("glEnd");
    expectRefused(c, "call " + std::to_string(endC) +
                         " glEnd: drawing before the first frame cleared its colour buffer (the window's first pixels): not supported");
    SyntheticTrace m;  // under glDepthMask(GL_FALSE) glClear leaves the depth buffer as it was
    begin(m);
    m.call("glDepthMask", {0ull}).call("glClear", {0x4100ull}).call("glEnable", {kDepthTest});
    m.call("glBegin", {kTriangles}).call("glVertex2f", {0.0, 0.0}).call("glVertex2f", {0.5, 0.0}).call("glVertex2f", {0.0, 0.5});
    const uint64_t endM = m.next();
    m.call("glEnd");
    expectRefused(m, "call " + std::to_string(endM) +
                         " glEnd: the depth test on, and the depth buffer not cleared in this frame: not supported");
}

// A clear under glColorMask or glStencilMask keeps part of its buffer: it needs the frame's whole clear of that
// buffer before it (else the kept part is the last frame's pixels) and a draw after it (lampa's scene runs a
// clear before a draw: node "clear"); one of no channel clears nothing.
TEST_F(TraceRefusals, MaskedClearsNeedAWholeClearBeforeAndADrawAfter) {
    constexpr uint64_t kColorBit = 0x4000;
    const auto triangle = [](SyntheticTrace& t) {
        t.call("glBegin", {kTriangles}).call("glVertex2f", {0.0, 0.0}).call("glVertex2f", {0.5, 0.0});
        t.call("glVertex2f", {0.0, 0.5}).call("glEnd");
    };
    SyntheticTrace after;
    after.start();
    triangle(after);
    const uint64_t clear = after.call("glColorMask", {1ull, 0ull, 1ull, 1ull}).next();
    after.call("glClear", {kColorBit});
    const uint64_t swap = after.next();
    after.call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(after, "call " + std::to_string(swap) + " glXSwapBuffers: the frame ends with the clear of call " +
                             std::to_string(clear) + " (within a scissor box or under a mask) after its last draw: not supported");
    SyntheticTrace before;  // the colour buffer not yet cleared whole in this frame
    before.call("glXCreateContext", {0ull, 0ull, 0ull, 1ull}).call("glViewport", {0ull, 0ull, 64ull, 48ull});
    const uint64_t masked = before.call("glColorMask", {0ull, 1ull, 1ull, 1ull}).next();
    before.call("glClear", {kColorBit});
    triangle(before);
    expectRefused(before, "call " + std::to_string(masked) +
                              " glClear: a clear under glColorMask or glStencilMask of a buffer this frame has not cleared whole: not supported");
    SyntheticTrace none;  // no channel: nothing cleared, nothing pending at the swap
    none.start();
    triangle(none);
    none.call("glColorMask", {0ull, 0ull, 0ull, 0ull}).call("glClear", {kColorBit}).call("glXSwapBuffers", {0ull, 0ull});
    const std::string trace = none.write(dir_ / "t.trace"), out = (dir_ / "t.gltf").string();
    const auto r = runLampa("import-trace '" + trace + "' -o '" + out + "' --frame 0");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("1 draws"), std::string::npos) << r.output;
}

// Line and point state changes no pixel of the triangles lampa draws (it acts on line and point draws, and
// GL_POINT_SMOOTH only refuses those), and glPolygonMode(GL_FILL) is the default; faces in different modes are refused.
TEST_F(TraceRefusals, LineAndPointStateAndFilledPolygonModeChangeNothing) {
    constexpr uint64_t kFrontAndBack = 0x0408, kFill = 0x1B02, kLine = 0x1B01, kPointSmooth = 0x0B10;
    SyntheticTrace t;
    t.start().call("glLineWidth", {2.0}).call("glPointSize", {3.0}).call("glEnable", {kPointSmooth});
    t.call("glPolygonMode", {kFrontAndBack, kFill});
    t.call("glBegin", {kTriangles}).call("glVertex2f", {0.0, 0.0}).call("glVertex2f", {0.5, 0.0});
    t.call("glVertex2f", {0.0, 0.5}).call("glEnd").call("glXSwapBuffers", {0ull, 0ull});
    const std::string trace = t.write(dir_ / "t.trace"), out = (dir_ / "t.gltf").string();
    const auto r = runLampa("import-trace '" + trace + "' -o '" + out + "' --frame 0");
    ASSERT_EQ(r.status, 0) << r.output;
    fs::remove(out);
    fs::remove(dir_ / "t.bin");
    // Faces in two modes import (1.2 "polygonMode" {"front", "back"}); under a polygon offset they are refused
    // (Mesa decides the offset of the whole batch from its first triangle's mode).
    for (const bool offset : {false, true}) {
        SyntheticTrace lines;
        lines.start().call("glPolygonMode", {kFrontAndBack, kLine}).call("glPolygonMode", {kFrontAndBack, kFill});
        lines.call("glPolygonMode", {0x0405ull, kLine});  // GL_BACK
        if (offset) lines.call("glEnable", {0x8037ull});  // GL_POLYGON_OFFSET_FILL
        const uint64_t end = lines.next() + 4;
        lines.call("glBegin", {kTriangles}).call("glVertex2f", {0.0, 0.0}).call("glVertex2f", {0.5, 0.0});
        lines.call("glVertex2f", {0.0, 0.5}).call("glEnd").call("glXSwapBuffers", {0ull, 0ull});
        if (offset) {
            expectRefused(lines, "call " + std::to_string(end) +
                                     " glEnd: glPolygonMode GL_FILL for front faces and GL_LINE for back faces under a polygon offset: not supported");
            continue;
        }
        const std::string text = importedText(lines, "faces");
        EXPECT_NE(text.find("\"back\": \"LINE\""), std::string::npos) << text.substr(0, 3000);
    }
    // Quads drawn as lines: under GL_FLAT, with GL_LINE_STIPPLE, GL_POLYGON_OFFSET_LINE or a vertex outside the
    // view volume refused (lampa's lines are not GL's there); a plain one imports.
    const struct {
        const char* on;  // the call before glBegin
        uint64_t arg;
        double x;  // the quad's right edge (identity matrices: 1.5 is past the window's)
        const char* refusal;
    } quads[] = {{"glShadeModel", 0x1D00, 0.5, "under glShadeModel(GL_FLAT)"},
                 {"glEnable", 0x0B24, 0.5, "with GL_LINE_STIPPLE"},
                 {"glEnable", 0x2A02, 0.5, "with GL_POLYGON_OFFSET_LINE"},
                 {"glShadeModel", 0x1D01, 1.5, "that clipping cuts"},
                 {"glShadeModel", 0x1D01, 0.5, nullptr}};
    for (const auto& q : quads) {
        SyntheticTrace quad;
        quad.start().call("glPolygonMode", {kFrontAndBack, kLine}).call(q.on, {q.arg});
        const uint64_t quadEnd = quad.next() + 5;
        quad.call("glBegin", {0x0007ull}).call("glVertex2f", {0.0, 0.0}).call("glVertex2f", {q.x, 0.0});
        quad.call("glVertex2f", {q.x, 0.5}).call("glVertex2f", {0.0, 0.5}).call("glEnd").call("glXSwapBuffers", {0ull, 0ull});
        if (q.refusal) {
            expectRefused(quad, "call " + std::to_string(quadEnd) + " glEnd: drawing with glPolygonMode GL_LINE of quads or polygons " +
                                    q.refusal);
            continue;
        }
        const std::string text = importedText(quad, "quad");
        EXPECT_NE(text.find("\"primitiveMode\": \"QUADS\""), std::string::npos) << text.substr(0, 2000);
    }
    // A stippled line that leaves the view volume (identity matrices: x = 1.5 is past the right edge) is
    // refused at its draw; inside it, it imports.
    for (const double x : {0.5, 1.5}) {
        SyntheticTrace stippled;
        stippled.start().call("glEnable", {0x0B24ull}).call("glLineStipple", {2ull, 0xF0F0ull});  // GL_LINE_STIPPLE
        const uint64_t lineEnd = stippled.next() + 3;
        stippled.call("glBegin", {1ull}).call("glVertex2f", {-0.5, 0.0}).call("glVertex2f", {x, 0.2});
        stippled.call("glEnd").call("glXSwapBuffers", {0ull, 0ull});
        if (x > 1) {
            expectRefused(stippled, "call " + std::to_string(lineEnd) +
                                        " glEnd: a stippled line cut by the view volume's edge (GL_LINE_STIPPLE;");
            continue;
        }
        const std::string trace = stippled.write(dir_ / "s.trace");
        EXPECT_EQ(runLampa("import-trace '" + trace + "' -o '" + (dir_ / "s.gltf").string() + "' --frame 0").status, 0);
    }
}

// A trace stopped inside its last swap (entered, never left): that swap still ends its frame, as apitrace and
// trace-info count frames; any other unfinished call ends the import before it.
TEST_F(TraceRefusals, AnUnfinishedLastSwapEndsItsFrame) {
    SyntheticTrace t;
    t.start();
    t.call("glBegin", {kTriangles}).call("glVertex2f", {0.0, 0.0}).call("glVertex2f", {0.5, 0.0});
    t.call("glVertex2f", {0.0, 0.5}).call("glEnd").enteredOnly("glXSwapBuffers");
    const std::string trace = t.write(dir_ / "t.trace"), out = (dir_ / "t.gltf").string();
    const auto info = runLampa("trace-info '" + trace + "'");
    EXPECT_NE(info.output.find("(1 incomplete)"), std::string::npos) << info.output;
    EXPECT_NE(info.output.find("frames: 1 "), std::string::npos) << info.output;
    const auto r = runLampa("import-trace '" + trace + "' -o '" + out + "' --frame 0");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("1 draws"), std::string::npos) << r.output;
}

// glPushAttrib/glPopAttrib around texture state (attrib_stack.cpp): GL_ENABLE_BIT brings GL_TEXTURE_2D back,
// GL_TEXTURE_BIT the binding and the bound object's parameters.
TEST_F(TraceRefusals, AttributeStacksRestoreTextureState) {
    constexpr uint64_t kEnableBit = 0x2000, kTextureBit = 0x40000, kMagFilter = 0x2800, kLinear = 0x2601;
    SyntheticTrace t;
    t.start().call("glBindTexture", {kTexture2D, 3ull});
    texImage(t, 0, 2, kTexels2x2).call("glTexParameteri", {kTexture2D, kMinFilter, kNearest});
    t.call("glPushAttrib", {kEnableBit});
    texturedTriangle(t).call("glEnd");  // textured (the enable inside texturedTriangle)
    t.call("glPopAttrib");
    t.call("glBegin", {kTriangles}).call("glVertex2f", {0.0, 0.0}).call("glVertex2f", {0.5, 0.0});
    t.call("glVertex2f", {0.0, 0.5}).call("glEnd");  // GL_TEXTURE_2D off again: untextured
    t.call("glPushAttrib", {kTextureBit}).call("glBindTexture", {kTexture2D, 4ull});
    texImage(t, 0, 2, std::string(16, '\x10')).call("glTexParameteri", {kTexture2D, kMinFilter, kNearest});
    t.call("glBindTexture", {kTexture2D, 3ull}).call("glTexParameteri", {kTexture2D, kMagFilter, kNearest});
    t.call("glPopAttrib");  // texture 3 bound, its GL_LINEAR magnification back, GL_TEXTURE_2D off
    t.call("glEnable", {kTexture2D}).call("glBegin", {kTriangles});
    t.call("glTexCoord2f", {0.0, 0.0}).call("glVertex2f", {0.0, 0.0}).call("glVertex2f", {0.5, 0.0});
    t.call("glVertex2f", {0.0, 0.5}).call("glEnd").call("glXSwapBuffers", {0ull, 0ull});
    const std::string trace = t.write(dir_ / "t.trace"), out = (dir_ / "t.gltf").string();
    const auto r = runLampa("import-trace '" + trace + "' -o '" + out + "' --frame 0");
    ASSERT_EQ(r.status, 0) << r.output;
    std::ifstream in(out);
    const nlohmann::json doc = nlohmann::json::parse(in);
    ASSERT_EQ(doc["meshes"].size(), 3u);
    const auto textureOf = [&](int m) -> nlohmann::json {
        const nlohmann::json& mat = doc["materials"][doc["meshes"][m]["primitives"][0]["material"].get<size_t>()];
        if (!mat.contains("pbrMetallicRoughness") || !mat["pbrMetallicRoughness"].contains("baseColorTexture")) return nullptr;
        return doc["textures"][mat["pbrMetallicRoughness"]["baseColorTexture"]["index"].get<size_t>()];
    };
    EXPECT_FALSE(textureOf(0).is_null());
    EXPECT_TRUE(textureOf(1).is_null()) << "GL_ENABLE_BIT did not restore GL_TEXTURE_2D";
    ASSERT_FALSE(textureOf(2).is_null());
    EXPECT_EQ(textureOf(2)["source"], textureOf(0)["source"]) << "GL_TEXTURE_BIT did not restore the binding";
    EXPECT_EQ(doc["samplers"][textureOf(2)["sampler"].get<size_t>()]["magFilter"], kLinear);
}

// Client arrays: the bytes a draw reads must be in the trace (apitrace's fake gl*Pointer blobs).
constexpr uint64_t kVertexArray = 0x8074, kFloat = 0x1406, kUnsignedShort = 0x1403;

Blob floats(std::vector<float> v) { return Blob{std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float))}; }
Blob ushorts(std::vector<uint16_t> v) { return Blob{std::string(reinterpret_cast<const char*>(v.data()), v.size() * 2)}; }
const Blob kTriangle = floats({-1, -1, 0, 1, -1, 0, 0, 1, 0});  // 3 vertices, 36 bytes

// A frame that draws kTriangle's 3 vertices with `draw` after glVertexPointer(3, GL_FLOAT, stride, kTriangle).
SyntheticTrace arrayFrame(uint64_t stride, const std::string& draw, const std::vector<Arg>& args, uint64_t* pointer,
                          uint64_t* drawCall) {
    SyntheticTrace t;
    t.start().call("glEnableClientState", {kVertexArray});
    *pointer = t.next();
    t.call("glVertexPointer", {3ull, kFloat, stride, kTriangle});
    *drawCall = t.next();
    t.call(draw, args).call("glXSwapBuffers", {0ull, 0ull});
    return t;
}

TEST_F(TraceRefusals, ArrayDrawsReadingPastTheTraceData) {
    uint64_t ptr = 0, draw = 0;
    // The control: the same draw within the data imports.
    const SyntheticTrace ok = arrayFrame(0, "glDrawArrays", {kTriangles, 0ull, 3ull}, &ptr, &draw);
    const std::string okTrace = ok.write(dir_ / "ok.trace");
    const auto r = runLampa("import-trace '" + okTrace + "' -o '" + (dir_ / "ok.gltf").string() + "'");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("1 draws"), std::string::npos) << r.output;
    const std::string past = [&] { return "(pointer call " + std::to_string(ptr) + ")"; }();
    expectRefused(arrayFrame(0, "glDrawArrays", {kTriangles, 0ull, 4ull}, &ptr, &draw),
                  "call " + std::to_string(draw) + " glDrawArrays: vertex element 3 (bytes 36..48) is past the 36 bytes "
                  "the trace holds for it " + past);
    // A stride that does not match the data: element 2 at 32..44.
    expectRefused(arrayFrame(16, "glDrawArrays", {kTriangles, 0ull, 3ull}, &ptr, &draw),
                  "call " + std::to_string(draw) + " glDrawArrays: vertex element 2 (bytes 32..44) is past the 36 bytes");
    expectRefused(arrayFrame(0, "glDrawElements", {kTriangles, 3ull, kUnsignedShort, ushorts({0, 1, 5})}, &ptr, &draw),
                  "call " + std::to_string(draw) + " glDrawElements: vertex element 5 (bytes 60..72) is past the 36 bytes");
    expectRefused(arrayFrame(0, "glDrawElements", {kTriangles, 6ull, kUnsignedShort, ushorts({0, 1, 2})}, &ptr, &draw),
                  "call " + std::to_string(draw) + " glDrawElements: reads 6 indices (12 bytes) but the trace holds 6 bytes of them");
    expectRefused(arrayFrame(0, "glDrawArrays", {kTriangles, 0ull, uint64_t(1) << 40}, &ptr, &draw),
                  "call " + std::to_string(draw) + " glDrawArrays: 1099511627776 vertices in one draw, over the budget of "
                  "16777216 (LAMPA_MAX_TRACE_FRAME_VERTICES=N raises it)");
    // Compiled into a display list, a draw reads the arrays as they were then (GL 2.1 section 5.4): pointed at
    // other bytes (too few for 3 vertices) before glCallList, the list still draws kTriangle.
    SyntheticTrace list;
    list.start().call("glEnableClientState", {kVertexArray}).call("glVertexPointer", {3ull, kFloat, 0ull, kTriangle});
    list.call("glNewList", {1ull, kCompile}).call("glDrawArrays", {kTriangles, 0ull, 3ull}).call("glEndList");
    list.call("glVertexPointer", {3ull, kFloat, 0ull, floats({5, 5, 0})}).call("glCallList", {1ull});
    list.call("glXSwapBuffers", {0ull, 0ull});
    const std::string listScene = (dir_ / "list.gltf").string();
    const auto listed = runLampa("import-trace '" + list.write(dir_ / "list.trace") + "' -o '" + listScene + "'");
    ASSERT_EQ(listed.status, 0) << listed.output;
    EXPECT_NE(listed.output.find("1 draws"), std::string::npos) << listed.output;
    const nlohmann::json doc = nlohmann::json::parse(std::ifstream(listScene));
    const size_t position = doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<size_t>();
    EXPECT_EQ(doc["accessors"][position]["max"], nlohmann::json::parse("[1.0, 1.0, 0.0]")) << doc["accessors"][position];
}

// A trace and an output whose names are not UTF-8 nor URI-safe (any bytes are a Linux file name): the
// .gltf is still written (the trace's path in asset.extras with U+FFFD, said on stderr, io/json_text.h),
// its buffer URI is the .bin's name percent-encoded (io/uri_text.h), and lampa reads the scene back with
// that .bin.
TEST_F(TraceRefusals, NamesThatAreNotUtf8ImportAndReadBack) {
    uint64_t ptr = 0, draw = 0;
    const std::string trace = arrayFrame(0, "glDrawArrays", {kTriangles, 0ull, 3ull}, &ptr, &draw)
                                  .write(dir_ / "\xFF t.trace");
    const std::string out = (dir_ / "\xFF o#1.gltf").string();
    const auto r = runLampa("import-trace '" + trace + "' -o '" + out + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("lampa: note: " + out + ": 1 string(s) held invalid UTF-8, replaced by U+FFFD"),
              std::string::npos) << r.output;
    std::ifstream in(out);
    const nlohmann::json doc = nlohmann::json::parse(in);
    EXPECT_EQ(doc["buffers"][0]["uri"], "%FF%20o%231.bin");
    EXPECT_EQ(doc["asset"]["extras"]["trace"], (dir_ / "\xEF\xBF\xBD t.trace").string());
    ASSERT_TRUE(fs::is_regular_file(dir_ / "\xFF o#1.bin"));
    const auto back = runLampa("render '" + out + "' -o '" + (dir_ / "back.png").string() + "' --size 8x8 -q");
    EXPECT_EQ(back.status, 0) << back.output;
}

// Texture-coordinate arrays feed TEXCOORD_0 as glTexCoord would (not normalised); past its data: refused.
TEST_F(TraceRefusals, TextureCoordinateArraysFeedTexcoord0) {
    constexpr uint64_t kTexCoordArray = 0x8078, kShort = 0x1402;
    const auto frame = [&](const Blob& coords, uint64_t* draw) {
        SyntheticTrace t;
        t.start().call("glBindTexture", {kTexture2D, 3ull});
        texImage(t, 0, 2, kTexels2x2).call("glTexParameteri", {kTexture2D, kMinFilter, kNearest});
        t.call("glEnable", {kTexture2D}).call("glEnableClientState", {kVertexArray});
        t.call("glEnableClientState", {kTexCoordArray});
        t.call("glVertexPointer", {3ull, kFloat, 0ull, kTriangle}).call("glTexCoordPointer", {2ull, kShort, 0ull, coords});
        *draw = t.next();
        t.call("glDrawArrays", {kTriangles, 0ull, 3ull}).call("glXSwapBuffers", {0ull, 0ull});
        return t;
    };
    const std::vector<int16_t> st = {0, 0, 2, 0, 0, 3};
    uint64_t draw = 0;
    const SyntheticTrace ok = frame(Blob{std::string(reinterpret_cast<const char*>(st.data()), 12)}, &draw);
    const std::string trace = ok.write(dir_ / "ok.trace"), out = (dir_ / "ok.gltf").string();
    const auto r = runLampa("import-trace '" + trace + "' -o '" + out + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    std::ifstream in(out), binIn(dir_ / "ok.bin", std::ios::binary);
    const nlohmann::json doc = nlohmann::json::parse(in);
    const std::vector<unsigned char> bin((std::istreambuf_iterator<char>(binIn)), std::istreambuf_iterator<char>());
    const nlohmann::json& prim = doc["meshes"][0]["primitives"][0];
    ASSERT_TRUE(prim["attributes"].contains("TEXCOORD_0"));
    const nlohmann::json& acc = doc["accessors"][prim["attributes"]["TEXCOORD_0"].get<size_t>()];
    const nlohmann::json& view = doc["bufferViews"][acc["bufferView"].get<size_t>()];
    std::vector<float> uv(6);
    std::memcpy(uv.data(), bin.data() + view.value("byteOffset", 0) + acc.value("byteOffset", 0), 24);
    EXPECT_EQ(uv, (std::vector<float>{0, 0, 2, 0, 0, 3}));  // shorts as they are, not normalised
    expectRefused(frame(Blob{std::string(reinterpret_cast<const char*>(st.data()), 8)}, &draw),
                  "call " + std::to_string(draw) + " glDrawArrays: texture coordinate element 2");
}

TEST_F(TraceRefusals, BufferObjectsAndShadersEvenWithSkipUnsupported) {
    for (const char* flag : {"--frame 0", "--frame 0 --skip-unsupported"}) {
        SyntheticTrace vbo;
        vbo.start();
        const uint64_t bind = vbo.next();
        vbo.call("glBindVertexArray", {1ull}).call("glVertexPointer", {3ull, kFloat, 0ull, 0ull});
        expectRefused(vbo, "call " + std::to_string(bind) + " glBindVertexArray: vertex array objects (GL 3.0): not supported", flag);
        SyntheticTrace shader;
        shader.start();
        const uint64_t use = shader.next();
        shader.call("glUseProgram", {3ull});
        expectRefused(shader, "call " + std::to_string(use) + " glUseProgram: shaders (GL 2.0): not supported", flag);
    }
}

TEST_F(TraceRefusals, AttributeStackOverflowAndUnderflow) {
    SyntheticTrace over;
    over.start();
    for (int i = 0; i < 16; ++i) over.call("glPushAttrib", {0x2000ull});  // depth 16: full
    const uint64_t push = over.next();
    over.call("glPushAttrib", {0x2000ull});
    expectRefused(over, "call " + std::to_string(push) + " glPushAttrib: attribute stack overflow (depth 16, GL_STACK_OVERFLOW)");
    expectRefused(over, "call " + std::to_string(push) + " glPushAttrib: attribute stack overflow", "--frame 0 --skip-unsupported");
    // Mesa 22.3 does not always restore the current colour and normal: a pop that would is refused; one that
    // changes nothing is not.
    SyntheticTrace current;
    current.start().call("glPushAttrib", {0x1ull}).call("glColor3f", {1.0, 0.0, 0.0}).call("glColor3f", {1.0, 1.0, 1.0});
    current.call("glPopAttrib").call("glPushAttrib", {0x1ull}).call("glNormal3f", {1.0, 0.0, 0.0});
    const uint64_t popCurrent = current.next();
    current.call("glPopAttrib");
    expectRefused(current, "call " + std::to_string(popCurrent) + " glPopAttrib: GL_CURRENT_BIT with the current colour or "
                           "normal changed since glPushAttrib (Mesa 22.3 does not always restore them): not supported");
    SyntheticTrace under;
    under.start();
    const uint64_t pop = under.next();
    under.call("glPopClientAttrib");
    expectRefused(under, "call " + std::to_string(pop) + " glPopClientAttrib: client attribute stack underflow (GL_STACK_UNDERFLOW)");
}

// --skip-unsupported: every skipped call listed on stderr and in the glTF, which says it is approximate, and so
// does the provenance of its render; malformed input is still refused.
TEST_F(TraceRefusals, SkipUnsupportedListsEverySkippedCall) {
    SyntheticTrace t;
    t.start().call("glPushAttrib", {0x2000ull}).call("glDisable", {0x0B71ull}).call("glPopAttrib");  // depth test back on
    const uint64_t secondary = t.next();
    t.call("glSecondaryColor3f", {0.5, 0.5, 0.5});
    t.call("glEnable", {0x0B10ull});  // GL_POINT_SMOOTH: polygons drawn as antialiased points are refused at their draw
    t.call("glPolygonMode", {0x0408ull, 0x1B00ull});  // GL_FRONT_AND_BACK, GL_POINT
    t.call("glBegin", {kTriangles}).call("glVertex3f", {0.0, 0.0, 0.0}).call("glVertex3f", {1.0, 1.0, 0.0});
    t.call("glVertex3f", {0.0, 1.0, 0.0});
    const uint64_t linesEnd = t.next();
    t.call("glEnd").call("glPolygonMode", {0x0408ull, 0x1B02ull}).call("glDisable", {0x0B10ull}).call("glBegin", {kTriangles});
    for (double x : {-1.0, 1.0, 0.0}) t.call("glVertex3f", {x, x == 0.0 ? 1.0 : -1.0, 0.0});
    t.call("glEnd").call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(t, "call " + std::to_string(secondary) + " glSecondaryColor3f: not supported");
    const std::string trace = t.write(dir_ / "t.trace"), out = (dir_ / "t.gltf").string();
    const auto r = runLampa("import-trace '" + trace + "' -o '" + out + "' --skip-unsupported");
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string secondaryLine = "call " + std::to_string(secondary) + " glSecondaryColor3f: not supported";
    const std::string linesLine = "call " + std::to_string(linesEnd) + " glEnd: drawing with glPolygonMode GL_POINT and GL_POINT_SMOOTH: not supported";
    for (const std::string& l : {secondaryLine, linesLine})
        EXPECT_NE(r.output.find("skipped: " + l + "\n"), std::string::npos) << l << "\n" << r.output;
    EXPECT_NE(r.output.find("1 draws"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("approximate: 2 unsupported calls skipped"), std::string::npos) << r.output;
    std::ifstream in(out);
    const nlohmann::json doc = nlohmann::json::parse(in);
    const nlohmann::json& lampa = doc.at("asset").at("extras").at("lampa");
    EXPECT_EQ(lampa.at("approximate"), true);
    EXPECT_EQ(lampa.at("skippedCount"), 2);
    EXPECT_EQ(lampa.at("skipped"), (nlohmann::json{secondaryLine, linesLine}));
    // The PNG provenance of a render of the scene says it is approximate (tEXt chunks are stored uncompressed).
    const std::string png = (dir_ / "t.png").string();
    const auto rr = runLampa("render '" + out + "' -o '" + png + "'");
    ASSERT_EQ(rr.status, 0) << rr.output;
    std::ifstream pin(png, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(pin)), std::istreambuf_iterator<char>());
    EXPECT_NE(bytes.find(std::string("Approximate") + '\0' + "yes: lampa import-trace --skip-unsupported skipped 2 calls"),
              std::string::npos);
    // A scene imported without skipping says nothing of the kind.
    // A frame that draws nothing is refused unless asked for (--allow-empty), naming the frame.
    const auto refused = runLampa("import-trace '" + trace + "' -o '" + out + "' --call " + std::to_string(secondary - 1));
    EXPECT_EQ(refused.status, 2) << refused.output;
    EXPECT_NE(refused.output.find("draws nothing; --allow-empty writes it anyway"), std::string::npos) << refused.output;
    const auto plain = runLampa("import-trace '" + trace + "' -o '" + out + "' --allow-empty --call " + std::to_string(secondary - 1));
    ASSERT_EQ(plain.status, 0) << plain.output;
    std::ifstream in2(out);
    EXPECT_FALSE(nlohmann::json::parse(in2).at("asset").at("extras").contains("lampa"));
    // That frame drew nothing; its scene still renders (the state at its last call: the program's size).
    const auto empty = runLampa("render '" + out + "' -o '" + png + "'");
    EXPECT_EQ(empty.status, 0) << empty.output;
    EXPECT_NE(empty.output.find("64x48"), std::string::npos) << empty.output;
    // Malformed input is never skipped.
    fs::remove(out);
    fs::remove(dir_ / "t.bin");
    SyntheticTrace bad;
    bad.start();
    const uint64_t end = bad.next();
    bad.call("glEnd").call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(bad, "call " + std::to_string(end) + " glEnd: glEnd without glBegin", "--frame 0 --skip-unsupported");
}

}  // namespace
}  // namespace lampa::test
