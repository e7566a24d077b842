// import-trace refusals, each from a synthetic trace (apitrace's binary format, trace_test_support.h): exit 2,
// the message naming the trace, the call number and the function, no output file left behind. Also the node
// blocks that replaced the refusal of state changed between draws.
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "trace_test_support.h"

namespace lampa::test {
namespace {

namespace fs = std::filesystem;

struct Blob { std::string bytes; };
using Arg = std::variant<uint64_t, double, std::vector<float>, Blob>;

// A GL call sequence as apitrace writes it: one thread, each function's signature sent the first time.
class SyntheticTrace {
public:
    SyntheticTrace() { t_.header6(); }
    SyntheticTrace& call(const std::string& name, const std::vector<Arg>& args = {}) {
        const auto it = sigs_.find(name);
        if (it == sigs_.end()) {
            std::vector<std::string> names;
            for (size_t i = 0; i < args.size(); ++i) names.push_back("a" + std::to_string(i));
            sigs_[name] = sigs_.size();
            t_.enterNew(0, sigs_[name], name, names);
        } else {
            t_.enterKnown(0, it->second);
        }
        for (size_t i = 0; i < args.size(); ++i) {
            t_.byte(1).uint(i);
            if (auto* u = std::get_if<uint64_t>(&args[i])) t_.byte(0x04).uint(*u);
            else if (auto* d = std::get_if<double>(&args[i])) t_.byte(0x06).f64(*d);
            else if (auto* b = std::get_if<Blob>(&args[i])) t_.byte(0x08).str(b->bytes);
            else {
                const auto& v = std::get<std::vector<float>>(args[i]);
                t_.byte(0x0b).uint(v.size());
                for (float f : v) t_.byte(0x05).f32(f);
            }
        }
        t_.byte(0).leave(no_++).byte(0);
        return *this;
    }
    // Context creation and a cleared, depth-tested frame start, as a GLX program begins.
    SyntheticTrace& start() {
        return call("glXCreateContext", {0ull, 0ull, 0ull, 1ull})
            .call("glEnable", {0x0B71ull})       // GL_DEPTH_TEST
            .call("glViewport", {0ull, 0ull, 64ull, 48ull})
            .call("glClear", {0x4100ull});        // colour + depth
    }
    uint64_t next() const { return no_; }
    std::string write(const fs::path& p) const {
        std::ofstream(p, std::ios::binary) << snappyContainer(t_.s);
        return p.string();
    }

private:
    TraceBytes t_;
    std::map<std::string, uint64_t> sigs_;
    uint64_t no_ = 0;
};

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
    fs::path dir_;
};

constexpr uint64_t kTriangles = 4, kCompile = 0x1300;

TEST_F(TraceRefusals, UnsupportedCallNamesItsNumberAndFunction) {
    SyntheticTrace t;
    t.start();
    const uint64_t fog = t.next();
    t.call("glFogfv", {0x0B66ull, std::vector<float>{1, 0, 0, 1}}).call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(t, "call " + std::to_string(fog) + " glFogfv: not supported");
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
    SyntheticTrace undefined;
    undefined.start();
    const uint64_t call = undefined.next();
    undefined.call("glCallList", {7ull});
    expectRefused(undefined, "call " + std::to_string(call) + " glCallList: list 7 is not defined");
    SyntheticTrace lists;  // glCallLists with glListBase: base 10 + offset 2 = list 12, undefined
    lists.start().call("glListBase", {10ull});
    const uint64_t calls = lists.next();
    lists.call("glCallLists", {1ull, 0x1401ull, Blob{std::string("\x02", 1)}});
    expectRefused(lists, "call " + std::to_string(calls) + " glCallLists: list 12 is not defined");
    SyntheticTrace deleted;  // defined, then deleted
    deleted.start().call("glNewList", {3ull, kCompile}).call("glEndList").call("glDeleteLists", {3ull, 1ull});
    const uint64_t del = deleted.next();
    deleted.call("glCallList", {3ull});
    expectRefused(deleted, "call " + std::to_string(del) + " glCallList: list 3 is not defined");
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
// the first draw's; a moved light is a second light; the viewport changing is still refused.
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
    EXPECT_EQ(doc["scenes"][0]["extensions"]["LAMPA_fixed_function"]["lights"], nlohmann::json({0}));
    EXPECT_EQ(runLampa("render '" + out + "' -o '" + (dir_ / "t.png").string() + "'").status, 0);
    fs::remove(out);
    fs::remove(dir_ / "t.bin");

    SyntheticTrace v;
    v.start();
    triangle(v).call("glViewport", {0ull, 0ull, 32ull, 24ull});
    const uint64_t end = v.next() + 5;  // the second triangle's glEnd
    triangle(v).call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(v, "call " + std::to_string(end) + " glEnd: the viewport changed between draws of one frame: not supported yet");
}

}  // namespace
}  // namespace lampa::test
