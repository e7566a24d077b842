// lampa trace-info TRACE --coverage and --state-at CALL (issue 21 items 1-2): the porting user's first
// question answered before any work, and the GL state at a call, from synthetic traces (trace_test_support.h).
#include <gtest/gtest.h>

#include <GL/gl.h>
#include <unistd.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "gl_import/trace_coverage.h"
#include "trace_test_support.h"

namespace lampa::test {
namespace {

namespace fs = std::filesystem;

class TraceCoverage : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lampa-coverage-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    static SyntheticTrace& triangle(SyntheticTrace& t, uint64_t mode = GL_TRIANGLES) {
        return t.call("glBegin", {mode})
            .call("glVertex3f", {0.0, 0.0, -1.0})
            .call("glVertex3f", {0.5, 0.0, -1.0})
            .call("glVertex3f", {0.0, 0.5, -1.0})
            .call("glEnd");
    }
    static SyntheticTrace& swap(SyntheticTrace& t) { return t.call("glXSwapBuffers", {0ull, 0ull}); }
    // Frame 0 clean (one triangle); frame 1 turns polygon stipple on twice (two glEnable calls) and draws a triangle as antialiased points from a list.
    SyntheticTrace program() {
        SyntheticTrace t;
        t.start();
        triangle(t);
        swap(t);
        t.call("glClear", {0x4100ull}).call("glEnable", {uint64_t(GL_POLYGON_STIPPLE)});
        stippleCall_ = t.next() - 1;
        triangle(t).call("glDisable", {uint64_t(GL_POLYGON_STIPPLE)}).call("glEnable", {uint64_t(GL_POLYGON_STIPPLE)});
        t.call("glNewList", {1ull, uint64_t(GL_COMPILE_AND_EXECUTE)}).call("glEnable", {uint64_t(GL_POINT_SMOOTH)});
        t.call("glPolygonMode", {uint64_t(GL_FRONT_AND_BACK), uint64_t(GL_POINT)});
        linesCall_ = t.next() + 4;  // the glEnd: a triangle drawn as smooth points is refused there
        triangle(t).call("glPolygonMode", {uint64_t(GL_FRONT_AND_BACK), uint64_t(GL_FILL)});
        t.call("glDisable", {uint64_t(GL_POINT_SMOOTH)}).call("glEndList").call("glCallList", {1ull});
        listCall_ = t.next() - 1;
        triangle(t);  // drawn: the glEnd of the list's skipped glBegin does not take this one's glEnd
        swap(t);
        return t;
    }
    fs::path dir_;
    uint64_t stippleCall_ = 0, linesCall_ = 0, listCall_ = 0;
};

TEST_F(TraceCoverage, GroupsEachFramesRefusalsByFunctionAndReason) {
    const std::string trace = program().write(dir_ / "t.trace");
    const gl_import::Coverage c = gl_import::traceCoverage(trace);
    ASSERT_EQ(c.frames.size(), 2u);
    EXPECT_TRUE(c.frames[0].refusals.empty());
    EXPECT_EQ(c.frames[0].draws, 1u);
    const auto& r = c.frames[1].refusals;
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[0].function, "glEnable");
    EXPECT_EQ(r[0].reason, "GL_POLYGON_STIPPLE: not supported");
    EXPECT_EQ(r[0].count, 2u);
    EXPECT_EQ(r[0].firstCall, stippleCall_);
    // The glEnd of the triangle drawn as antialiased points, met while the list is compiled and executed and again when it is
    // called: the second counted at the glCallList that ran it.
    EXPECT_EQ(r[1].function, "glEnd");
    EXPECT_EQ(r[1].reason, "drawing with glPolygonMode GL_POINT and GL_POINT_SMOOTH: not supported");
    EXPECT_EQ(r[1].firstCall, linesCall_);
    EXPECT_EQ(r[1].count, 2u);
    // The blended triangle (drawn opaque: its glEnable was skipped) and the last one.
    EXPECT_EQ(c.frames[1].draws, 2u);
    const std::string s = gl_import::coverageSummary(c);
    EXPECT_NE(s.find("frames 0-1: "), std::string::npos) << s;
    EXPECT_NE(s.find("glEnable: GL_POLYGON_STIPPLE: not supported \u00d72 first at " + std::to_string(stippleCall_)), std::string::npos) << s;
    EXPECT_FALSE(c.stop);
}

TEST_F(TraceCoverage, ARefusalThatCannotBeSkippedStopsTheRunAndIsTheStop) {
    SyntheticTrace t;
    t.start();
    triangle(t);
    swap(t);
    t.call("glUseProgram", {3ull});
    const uint64_t shader = t.next() - 1;
    triangle(t);
    swap(t);
    const gl_import::Coverage c = gl_import::traceCoverage(t.write(dir_ / "t.trace"));
    ASSERT_EQ(c.frames.size(), 2u);
    ASSERT_TRUE(c.stop);
    EXPECT_EQ(*c.stopFrame, 1u);
    EXPECT_NE(c.stop->find("call " + std::to_string(shader) + " glUseProgram: shaders (GL 2.0): not supported"), std::string::npos);
    EXPECT_NE(gl_import::coverageSummary(c).find("frames 0-1: 0 refusals; stopped in frame 1, not skippable: "),
              std::string::npos);
}

// glMaterial between the vertices of one lit triangle, changing more than one colour-material channel (here the
// diffuse and the specular), is "not supported" (skippable, counted), and a skipped draw leaves no part of itself
// behind (its first triangle, before the change, is not drawn either).
TEST_F(TraceCoverage, AMaterialChangeInsideATriangleIsSkippableAndSkipsTheWholeDraw) {
    SyntheticTrace t;
    t.start().call("glEnable", {uint64_t(GL_LIGHTING)}).call("glEnable", {uint64_t(GL_LIGHT0)});
    t.call("glBegin", {uint64_t(GL_TRIANGLES)});
    for (int i = 0; i < 4; ++i) t.call("glVertex3f", {0.1 * i, 0.0, -1.0});
    t.call("glMaterialfv", {uint64_t(GL_FRONT), uint64_t(GL_DIFFUSE), std::vector<float>{1, 0, 0, 1}});
    t.call("glMaterialfv", {uint64_t(GL_FRONT), uint64_t(GL_SPECULAR), std::vector<float>{1, 0, 0, 1}});
    t.call("glVertex3f", {0.0, 0.5, -1.0}).call("glVertex3f", {0.5, 0.5, -1.0}).call("glEnd");
    const uint64_t end = t.next() - 1;
    swap(t);
    const gl_import::Coverage c = gl_import::traceCoverage(t.write(dir_ / "t.trace"));
    ASSERT_FALSE(c.stop) << *c.stop;
    ASSERT_EQ(c.frames.size(), 1u);
    ASSERT_EQ(c.frames[0].refusals.size(), 1u);
    EXPECT_EQ(c.frames[0].refusals[0].reason, "glMaterial between the vertices of one primitive (glBegin was call " +
                                                  std::to_string(end - 9) + "), other than one colour-material channel: not supported");
    EXPECT_EQ(c.frames[0].refusals[0].firstCall, end);
    EXPECT_EQ(c.frames[0].draws, 0u);
}

// Texture refusals follow the importer's one skip rule (gl_import/refusal.h): "not supported" is counted and
// skipped, a GL error is the stop.
TEST_F(TraceCoverage, TextureRefusalsAreSkippableLikeTheOthers) {
    SyntheticTrace t;
    t.start().call("glBindTexture", {uint64_t(GL_TEXTURE_2D), 1ull});
    t.call("glTexParameteri", {uint64_t(GL_TEXTURE_2D), uint64_t(GL_TEXTURE_WRAP_S), uint64_t(GL_CLAMP_TO_BORDER)});
    triangle(t);
    swap(t);
    const gl_import::Coverage c = gl_import::traceCoverage(t.write(dir_ / "t.trace"));
    ASSERT_FALSE(c.stop) << *c.stop;
    ASSERT_EQ(c.frames[0].refusals.size(), 1u);
    EXPECT_EQ(c.frames[0].refusals[0].function, "glTexParameteri");
    EXPECT_EQ(c.frames[0].refusals[0].reason, "GL_CLAMP_TO_BORDER: not supported");
    EXPECT_EQ(c.frames[0].draws, 1u);
}

TEST_F(TraceCoverage, TheCommandPrintsFramesAndTheSummaryAndJson) {
    const std::string trace = program().write(dir_ / "t.trace");
    const CommandResult text = runCommand(std::string(LAMPA_BINARY) + " trace-info '" + trace + "' --coverage");
    EXPECT_EQ(text.status, 0) << text.output;
    EXPECT_NE(text.output.find("frame 0: "), std::string::npos) << text.output;
    EXPECT_NE(text.output.find("0 refusals"), std::string::npos) << text.output;
    EXPECT_NE(text.output.find("  glEnable: GL_POLYGON_STIPPLE: not supported \u00d72, first at call " + std::to_string(stippleCall_)),
              std::string::npos) << text.output;
    EXPECT_NE(text.output.find("coverage: frames 0-1: 2 kinds of call refused in 1 frame ("), std::string::npos) << text.output;
    const CommandResult json = runCommand(std::string(LAMPA_BINARY) + " trace-info '" + trace + "' --coverage --json 2>/dev/null");
    ASSERT_EQ(json.status, 0) << json.output;
    const nlohmann::json j = nlohmann::json::parse(json.output);
    EXPECT_EQ(j["frames"].size(), 2u);
    EXPECT_EQ(j["frames"][1]["refusals"][0]["reason"], "GL_POLYGON_STIPPLE: not supported");
    EXPECT_EQ(j["frames"][1]["refusals"][0]["count"], 2);
    EXPECT_TRUE(j["stop"].is_null());
}

// import-trace says what to try next at a refusal, groups what --skip-unsupported skipped, and names the
// skipped calls when a refusal it cannot skip stops the run (issue 21 item 3).
TEST_F(TraceCoverage, ImportTraceSaysWhatToTryNextAndGroupsWhatItSkipped) {
    const std::string trace = program().write(dir_ / "t.trace");
    const std::string out = (dir_ / "s.gltf").string();
    const std::string cmd = std::string(LAMPA_BINARY) + " import-trace '" + trace + "' -o '" + out + "' --frame 1";
    const CommandResult refused = runCommand(cmd);
    EXPECT_EQ(refused.status, 2) << refused.output;
    EXPECT_NE(refused.output.find("glEnable: GL_POLYGON_STIPPLE: not supported (lampa import-trace --skip-unsupported skips such "
                                  "calls, the scene marked approximate; lampa trace-info TRACE --coverage lists"),
              std::string::npos) << refused.output;
    const CommandResult skipped = runCommand(cmd + " --skip-unsupported");
    EXPECT_EQ(skipped.status, 0) << skipped.output;
    EXPECT_NE(skipped.output.find("skipped, by kind: glEnable: GL_POLYGON_STIPPLE: not supported \u00d72, first at call " +
                                  std::to_string(stippleCall_)), std::string::npos) << skipped.output;
    EXPECT_NE(skipped.output.find("skipped, by kind: glEnd: drawing with glPolygonMode GL_POINT and GL_POINT_SMOOTH: not supported \u00d72"), std::string::npos)
        << skipped.output;

    SyntheticTrace t;
    t.start().call("glEnable", {uint64_t(GL_POLYGON_STIPPLE)});
    const uint64_t blend = t.next() - 1;
    t.call("glUseProgram", {3ull});
    const std::string stopTrace = t.write(dir_ / "stop.trace");
    const CommandResult stopped = runCommand(std::string(LAMPA_BINARY) + " import-trace '" + stopTrace + "' -o '" + out +
                                             "' --skip-unsupported");
    EXPECT_EQ(stopped.status, 2) << stopped.output;
    EXPECT_NE(stopped.output.find("shaders (GL 2.0): not supported; before it 1 calls were skipped: glEnable: GL_POLYGON_STIPPLE: "
                                  "not supported \u00d71 first at " + std::to_string(blend)),
              std::string::npos) << stopped.output;
}

TEST_F(TraceCoverage, StateAtACallShowsEveryGroupAsGlHoldsIt) {
    SyntheticTrace t;
    t.start()
        .call("glPushAttrib", {uint64_t(GL_LINE_BIT)})
        .call("glLineWidth", {3.0})
        .call("glShadeModel", {uint64_t(GL_FLAT)})
        .call("glEnable", {uint64_t(GL_POLYGON_STIPPLE)});  // refused, skipped: the state shows it off
    const uint64_t at = t.next() - 1;
    t.call("glPopAttrib");
    const uint64_t popped = t.next() - 1;
    const std::string trace = t.write(dir_ / "t.trace");
    const auto state = [&](uint64_t call) {
        const CommandResult r = runCommand(std::string(LAMPA_BINARY) + " trace-info '" + trace + "' --state-at " +
                                           std::to_string(call) + " 2>/dev/null");
        EXPECT_EQ(r.status, 0) << r.output;
        return nlohmann::json::parse(r.output);
    };
    const nlohmann::json a = state(at);
    EXPECT_EQ(a["function"], "glEnable");
    EXPECT_EQ(a["skippedCalls"], 1);
    EXPECT_EQ(a["groups"]["GL_LINE_BIT"]["lineWidth"], 3.0);
    EXPECT_EQ(a["groups"]["GL_LIGHTING_BIT"]["shadeModel"], "GL_FLAT");
    EXPECT_EQ(a["groups"]["GL_POLYGON_BIT"]["polygonStipple"], false);
    EXPECT_EQ(a["groups"]["GL_DEPTH_BUFFER_BIT"]["depthTest"], true);
    EXPECT_EQ(a["groups"]["GL_VIEWPORT_BIT"]["viewport"], nlohmann::json({0, 0, 64, 48}));
    EXPECT_EQ(a["matrices"]["modelview"]["depth"], 1);
    const nlohmann::json b = state(popped);
    EXPECT_EQ(b["groups"]["GL_LINE_BIT"]["lineWidth"], 1.0);          // GL_LINE_BIT popped
    EXPECT_EQ(b["groups"]["GL_LIGHTING_BIT"]["shadeModel"], "GL_FLAT");  // not in the mask
    const CommandResult past = runCommand(std::string(LAMPA_BINARY) + " trace-info '" + trace + "' --state-at 999");
    EXPECT_EQ(past.status, 2) << past.output;
    EXPECT_NE(past.output.find("--state-at 999: the trace has "), std::string::npos) << past.output;
}

}  // namespace
}  // namespace lampa::test
