// The trace reader against real captures: tests/trace_programs/trace_values.c and glxgears, traced by apitrace
// under Xvfb at test time. The values read back must be the bits the program passed.
#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <snappy.h>

#include "trace/trace_frames.h"
#include "trace/trace_reader.h"
#include "trace_programs/trace_values_data.h"
#include "trace_test_support.h"

namespace lampa::test {
namespace {

namespace fs = std::filesystem;
using trace::Call;
using trace::ValueKind;

fs::path scratchDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("lampa-trace-" + name + "-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

std::vector<Call> readAll(const std::string& path) {
    auto r = trace::TraceReader::openFile(path);
    std::vector<Call> calls;
    while (auto c = r.next()) calls.push_back(std::move(*c));
    return calls;
}

const Call& only(const std::vector<Call>& calls, const std::string& name, size_t nth = 0) {
    for (const Call& c : calls)
        if (c.name() == name && nth-- == 0) return c;
    throw std::runtime_error("no call " + name);
}

void expectFloats(const trace::Value& v, const float* expected, size_t n, const char* what) {
    ASSERT_EQ(v.kind(), ValueKind::Array) << what;
    ASSERT_EQ(v.asArray().size(), n) << what;
    for (size_t i = 0; i < n; ++i) {
        ASSERT_EQ(v.asArray()[i].kind(), ValueKind::Float) << what << "[" << i << "]";
        EXPECT_EQ(std::bit_cast<uint32_t>(v.asArray()[i].asFloat()), std::bit_cast<uint32_t>(expected[i]))
            << what << "[" << i << "]";
    }
}

TEST(TraceCapture, ValuesProgramExactBitsNamesAndFrames) {
#ifndef LAMPA_TRACE_VALUES_PROGRAM
    if (underCi()) FAIL() << "tests/trace_programs not built (libGL/GLX/X11 -dev missing) (CI=true)";
    GTEST_SKIP() << "skipped: tests/trace_programs not built (libgl-dev, libx11-dev missing)";
#else
    LAMPA_REQUIRE_CAPTURE_TOOLS();
    const fs::path dir = scratchDir("values");
    const std::string tracePath = (dir / "T.trace").string();
    const auto cap = runCommand(withXvfb("1280x1024x24") + "apitrace trace -o '" + tracePath + (std::string("' '") + LAMPA_TRACE_VALUES_PROGRAM + "'"));
    ASSERT_EQ(cap.status, 0) << cap.output;

    auto reader = trace::TraceReader::openFile(tracePath);
    EXPECT_EQ(reader.version(), 6u);  // Debian 12's apitrace 11.1 writes version 6
    ASSERT_FALSE(reader.properties().empty());
    EXPECT_EQ(reader.properties()[0].first, "process.name");
    const std::vector<Call> calls = readAll(tracePath);
    for (size_t i = 0; i < calls.size(); ++i) EXPECT_EQ(calls[i].no, i) << "single thread: leave order = call order";

    // Frames: three glXSwapBuffers.
    auto r2 = trace::TraceReader::openFile(tracePath);
    const trace::FrameIndex idx = trace::indexFrames(r2);
    ASSERT_EQ(idx.frames.size(), size_t(kFrames));
    EXPECT_EQ(idx.totalCalls, calls.size());
    EXPECT_EQ(idx.incompleteCalls, 0u);
    for (const auto& f : idx.frames) EXPECT_EQ(calls[f.lastCall].name(), "glXSwapBuffers");
    EXPECT_EQ(idx.frames[1].firstCall, idx.frames[0].lastCall + 1);

    for (int frame = 0; frame < kFrames; ++frame) {
        const Call& light = only(calls, "glLightfv", size_t(frame));
        EXPECT_EQ(light.sig->argNames, (std::vector<std::string>{"light", "pname", "params"}));
        ASSERT_EQ(light.arg(0).kind(), ValueKind::Enum);
        EXPECT_EQ(light.arg(0).asEnum().sig->nameOf(light.arg(0).asEnum().value), "GL_LIGHT0");
        EXPECT_EQ(light.arg(0).toUInt(), 0x4000u);
        EXPECT_EQ(light.arg(1).asEnum().sig->nameOf(light.arg(1).asEnum().value), "GL_POSITION");
        expectFloats(light.arg(2), kLightPosition, 4, "glLightfv params");

        expectFloats(only(calls, "glMaterialfv", size_t(frame)).arg(2), kMaterialDiffuse, 4, "glMaterialfv params");

        const Call& color = only(calls, "glColor3f", size_t(frame));
        for (int i = 0; i < 3; ++i) {
            ASSERT_EQ(color.arg(size_t(i)).kind(), ValueKind::Float);
            EXPECT_EQ(std::bit_cast<uint32_t>(color.arg(size_t(i)).asFloat()), std::bit_cast<uint32_t>(kColor[i]));
        }
        EXPECT_EQ(std::bit_cast<uint32_t>(color.arg(0).asFloat()), 0x3effffffu);  // 0.49999997f

        const Call& spot = only(calls, "glLightf", size_t(frame));
        EXPECT_EQ(spot.arg(1).asEnum().sig->nameOf(spot.arg(1).asEnum().value), "GL_SPOT_EXPONENT");
        EXPECT_EQ(std::bit_cast<uint32_t>(spot.arg(2).asFloat()), std::bit_cast<uint32_t>(kSpotExponent));

        const Call& mult = only(calls, "glMultMatrixd", size_t(frame));
        ASSERT_EQ(mult.arg(0).asArray().size(), 16u);
        for (int i = 0; i < 16; ++i) {
            ASSERT_EQ(mult.arg(0).asArray()[size_t(i)].kind(), ValueKind::Double);
            EXPECT_EQ(std::bit_cast<uint64_t>(mult.arg(0).asArray()[size_t(i)].asDouble()),
                      std::bit_cast<uint64_t>(kMatrix[i]))
                << "m[" << i << "]";
        }

        const Call& clear = only(calls, "glClear", size_t(frame));
        ASSERT_EQ(clear.arg(0).kind(), ValueKind::Bitmask);
        EXPECT_EQ(clear.arg(0).asBitmask().value, 0x4100u);  // GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT
        const Call& enable = only(calls, "glEnable", size_t(frame));
        EXPECT_EQ(enable.arg(0).asEnum().sig->nameOf(enable.arg(0).asEnum().value), "GL_LIGHTING");
        const Call& begin = only(calls, "glBegin", size_t(frame));
        EXPECT_EQ(begin.arg(0).asEnum().sig->nameOf(begin.arg(0).asEnum().value), "GL_TRIANGLES");
    }

    // Strings: the glXGetProcAddressARB name; glXChooseVisual's attribute list as apitrace types it (an array
    // of GLX enums and ints ending in 0).
    EXPECT_EQ(only(calls, "glXGetProcAddressARB").arg(0).asString(), kProcName);
    const auto& attribs = only(calls, "glXChooseVisual").arg(2).asArray();
    ASSERT_GE(attribs.size(), 2u);
    EXPECT_EQ(attribs[0].asEnum().sig->nameOf(attribs[0].asEnum().value), "GLX_RGBA");
    EXPECT_EQ(attribs[1].asEnum().sig->nameOf(attribs[1].asEnum().value), "GLX_DOUBLEBUFFER");
    EXPECT_TRUE(only(calls, "glXChooseVisual").hasRet);
    // The tracer's fake glViewport after glXMakeCurrent carries the fake flag.
    EXPECT_TRUE(only(calls, "glViewport").flags & trace::call_flag::kFake);
    EXPECT_EQ(only(calls, "glViewport").arg(2).toSInt(), 64);
    fs::remove_all(dir);
#endif
}

// glxgears: as many calls, with the same names, and as many frames as apitrace itself counts.
// "NUMBER NAME" per call, as apitrace dump prints them (`--verbose` keeps glGetError and the like).
std::string apitraceCallNames(const std::string& trace) {
    const auto dump = runCommand("apitrace dump --verbose --color=never '" + trace + "' 2>/dev/null | grep -E '^[0-9]+ ' "
                                 "| sed -E 's/^([0-9]+) ([A-Za-z0-9_]+).*/\\1 \\2/'");
    EXPECT_EQ(dump.status, 0);
    return dump.output;
}

// The same from lampa's reader; `swaps` counts frames, `cut` says whether the file ended inside an event.
std::string lampaCallNames(const std::string& trace, uint64_t* swaps, bool* cut) {
    std::string ours;
    auto r = trace::TraceReader::openFile(trace);
    *swaps = 0;
    while (auto c = r.next()) {
        ours += std::to_string(c->no) + " " + c->name() + "\n";
        *swaps += trace::endsFrame(c->name());
    }
    *cut = r.truncatedTail().has_value();
    return ours;
}

TEST(TraceCapture, GlxgearsMatchesApitraceDump) {
    LAMPA_REQUIRE_CAPTURE_TOOLS();
    if (runCommand("command -v glxgears >/dev/null").status != 0) {
        if (underCi()) FAIL() << "glxgears (mesa-utils) not installed (CI=true)";
        GTEST_SKIP() << "skipped: glxgears (mesa-utils) not installed";
    }
    const fs::path dir = scratchDir("gears");
    const std::string t = (dir / "gears.trace").string();
    captureGlxgears(t, 2);
    ASSERT_TRUE(fs::exists(t));
    uint64_t swaps = 0;
    bool cut = false;
    EXPECT_EQ(lampaCallNames(t, &swaps, &cut), apitraceCallNames(t));
    const auto info = runCommand("apitrace info '" + t + "' 2>/dev/null | grep FramesCount");
    EXPECT_NE(info.output.find("\"FramesCount\": " + std::to_string(swaps) + ","), std::string::npos) << info.output;
    EXPECT_GT(swaps, 3u);

    // The same file cut after its first chunk, as a program killed before apitrace's next flush leaves it
    // (a CI capture once ended so: a float across the 1 MiB boundary). Both readers keep the calls before the
    // cut; lampa says where it was cut.
    std::ifstream in(t, std::ios::binary);
    const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    ASSERT_GT(bytes.size(), 6u);
    const size_t first = 6 + (size_t(bytes[2]) | size_t(bytes[3]) << 8 | size_t(bytes[4]) << 16 | size_t(bytes[5]) << 24);
    if (first < bytes.size()) {
        const std::string tc = (dir / "cut.trace").string();
        std::ofstream(tc, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(first));
        EXPECT_EQ(lampaCallNames(tc, &swaps, &cut), apitraceCallNames(tc));
        size_t firstChunkBytes = 0;  // a full chunk (1 MiB) ends inside an event; a flushed one may not
        ASSERT_TRUE(snappy::GetUncompressedLength(reinterpret_cast<const char*>(bytes.data()) + 6, first - 6,
                                                  &firstChunkBytes));
        if (firstChunkBytes == size_t(1) << 20) {
            EXPECT_TRUE(cut);
        }
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace lampa::test
