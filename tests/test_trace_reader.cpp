// The trace reader on synthetic traces built byte by byte (trace_test_support.h): every value type, signatures
// by id, backtraces, flags, threads, old versions, calls left out of order and calls never left.
#include <bit>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "trace/trace_frames.h"
#include "trace/trace_print.h"
#include "trace/trace_reader.h"
#include "trace_test_support.h"

namespace lampa::test {
namespace {

using trace::ValueKind;

std::vector<trace::Call> readMemory(const std::string& container) {
    const std::vector<uint8_t> bytes = bytesOf(container);
    auto r = trace::TraceReader::fromMemory(bytes, "synthetic.trace");
    std::vector<trace::Call> calls;
    while (auto c = r.next()) calls.push_back(std::move(*c));
    return calls;
}

TEST(TraceReader, EveryValueType) {
    TraceBytes t;
    t.header6().enterNew(7, 3, "f", {"a", "b", "c", "d", "e", "g", "h", "i", "j", "k", "l", "m", "n", "o", "p"});
    t.byte(1).uint(0).byte(0x00);                                   // null
    t.byte(1).uint(1).byte(0x02);                                   // true
    t.byte(1).uint(2).byte(0x03).uint(5);                           // sint -5
    t.byte(1).uint(3).byte(0x04).uint(uint64_t(1) << 63);           // uint 2^63
    t.byte(1).uint(4).byte(0x05).f32(0.49999997f);                  // float
    t.byte(1).uint(5).byte(0x06).f64(0.1);                          // double
    t.byte(1).uint(6).byte(0x07).str(std::string("a\0b", 3));       // string with a zero byte
    t.byte(1).uint(7).byte(0x08).str("\x01\x02\xff");               // blob
    t.byte(1).uint(8).byte(0x09).uint(11).uint(2).str("GL_A").byte(4).uint(1).str("GL_M").byte(3).uint(2)
        .byte(3).uint(2);                                           // enum value -2 = GL_M
    t.byte(1).uint(9).byte(0x0a).uint(12).uint(2).str("B0").uint(1).str("B2").uint(4).uint(5);  // bitmask 5
    t.byte(1).uint(10).byte(0x0b).uint(2).byte(0x05).f32(-0.0f).byte(0x0b).uint(0);  // {-0.f, {}}
    t.byte(1).uint(11).byte(0x0c).uint(13).str("S").uint(2).str("x").str("y").byte(0x04).uint(1).byte(0x01);
    t.byte(1).uint(12).byte(0x0d).uint(0xdeadbeef);                 // opaque
    t.byte(1).uint(13).byte(0x0e).byte(0x07).str("GL_ONE").byte(0x04).uint(1);  // repr
    t.byte(1).uint(14).byte(0x0f).uint(2).uint(0x263a).uint(0x1f600);  // wstring
    t.byte(5).uint(1);                                              // flags: fake
    t.byte(0);
    t.leave(0).byte(2).byte(0x09).uint(11).byte(4).uint(1).byte(0);  // ret: follow-on enum id 11 = GL_A
    const auto calls = readMemory(snappyContainer(t.s));
    ASSERT_EQ(calls.size(), 1u);
    const trace::Call& c = calls[0];
    EXPECT_EQ(c.name(), "f");
    EXPECT_EQ(c.thread, 7u);
    EXPECT_EQ(c.flags, trace::call_flag::kFake);
    ASSERT_EQ(c.args.size(), 15u);
    EXPECT_TRUE(c.arg(0).isNull());
    EXPECT_TRUE(c.arg(1).asBool());
    EXPECT_EQ(c.arg(2).toSInt(), -5);
    EXPECT_EQ(c.arg(3).toUInt(), uint64_t(1) << 63);
    EXPECT_EQ(std::bit_cast<uint32_t>(c.arg(4).asFloat()), 0x3effffffu);
    EXPECT_EQ(std::bit_cast<uint64_t>(c.arg(5).asDouble()), std::bit_cast<uint64_t>(0.1));
    EXPECT_EQ(c.arg(6).asString(), std::string("a\0b", 3));
    EXPECT_EQ(c.arg(7).asBlob(), (std::vector<uint8_t>{1, 2, 0xff}));
    EXPECT_EQ(c.arg(8).asEnum().value, -2);
    EXPECT_EQ(c.arg(8).asEnum().sig->nameOf(-2), "GL_M");
    EXPECT_EQ(c.arg(9).asBitmask().value, 5u);
    EXPECT_EQ(trace::formatValue(c.arg(9)), "B0 | B2");  // B0 = 1, B2 = 4
    EXPECT_EQ(c.arg(10).asArray().size(), 2u);
    EXPECT_EQ(std::bit_cast<uint32_t>(c.arg(10).asArray()[0].asFloat()), 0x80000000u);
    EXPECT_EQ(c.arg(11).asStruct().sig->memberNames, (std::vector<std::string>{"x", "y"}));
    EXPECT_FALSE(c.arg(11).asStruct().members[1].asBool());
    EXPECT_EQ(c.arg(12).asOpaque(), 0xdeadbeefu);
    EXPECT_EQ(c.arg(13).reprHuman().asString(), "GL_ONE");
    EXPECT_EQ(c.arg(13).toSInt(), 1);
    EXPECT_EQ(c.arg(14).asWString(), std::u32string(U"\u263a\U0001F600"));
    ASSERT_TRUE(c.hasRet);
    EXPECT_EQ(c.ret.asEnum().sig->nameOf(c.ret.asEnum().value), "GL_A");
}

TEST(TraceReader, SignaturesByIdBacktracesAndLeaveOrder) {
    TraceBytes t;
    t.header6();
    t.enterNew(1, 40, "glXSwapBuffers", {"dpy"}).byte(4).uint(1).uint(9).byte(1).str("libfoo.so").byte(4).uint(12)
        .byte(0).byte(0);                                          // call 0 on thread 1, backtrace frame 9
    t.enterNew(2, 41, "glFinish", {}).byte(0);                       // call 1 on thread 2
    t.leave(1).byte(0);                                             // call 1 leaves first
    t.leave(0).byte(4).uint(1).uint(9).byte(0);                     // follow-on frame 9
    t.enterKnown(1, 41).byte(0);                                    // call 2, never left
    const auto calls = readMemory(snappyContainer(t.s));
    ASSERT_EQ(calls.size(), 3u);
    EXPECT_EQ(calls[0].no, 1u);
    EXPECT_EQ(calls[0].thread, 2u);
    EXPECT_EQ(calls[1].no, 0u);
    EXPECT_EQ(calls[1].name(), "glXSwapBuffers");
    ASSERT_EQ(calls[1].backtrace.size(), 1u);
    EXPECT_EQ(calls[1].backtrace[0]->module, "libfoo.so");
    EXPECT_EQ(calls[1].backtrace[0]->lineNumber, 12u);
    EXPECT_EQ(calls[2].name(), "glFinish");
    EXPECT_TRUE(calls[2].flags & trace::call_flag::kIncomplete);
    EXPECT_EQ(calls[0].sig.get(), calls[2].sig.get());  // one signature object per id
}

TEST(TraceReader, OldVersionsThreadDetailAndOldEnums) {
    // Version 2: no semantic version or properties, no thread in the enter event (detail 0x03 instead), and
    // enum signatures of one name and value (apitrace's parse_old_enum_sig).
    TraceBytes t;
    t.uint(2).byte(0).uint(0).str("glEnable").uint(1).str("cap");
    t.byte(3).uint(4).byte(1).uint(0).byte(0x09).uint(5).str("GL_LIGHTING").byte(4).uint(0x0b50).byte(0);
    t.leave(0).byte(0);
    const auto bytes = bytesOf(snappyContainer(t.s));
    auto r = trace::TraceReader::fromMemory(bytes);
    EXPECT_EQ(r.version(), 2u);
    EXPECT_EQ(r.semanticVersion(), 2u);
    EXPECT_TRUE(r.properties().empty());
    auto c = r.next();
    ASSERT_TRUE(c);
    EXPECT_EQ(c->thread, 4u);
    EXPECT_EQ(c->arg(0).toUInt(), 0x0b50u);
    EXPECT_EQ(trace::formatValue(c->arg(0)), "GL_LIGHTING");
    EXPECT_FALSE(r.next());
}

TEST(TraceReader, EventsSplitAcrossManyChunksAndFrames) {
    TraceBytes t;
    t.header6().enterNew(0, 1, "glColor3f", {"r", "g", "b"}).byte(1).uint(0).byte(5).f32(0.49999997f).byte(0).leave(0).byte(0);
    t.enterNew(0, 2, "glXSwapBuffers", {}).byte(0).leave(1).byte(0);
    for (int i = 0; i < 5; ++i) t.enterKnown(0, 1).byte(1).uint(0).byte(5).f32(float(i)).byte(0).leave(2 + 2 * uint64_t(i)).byte(0)
        .enterKnown(0, 2).byte(0).leave(3 + 2 * uint64_t(i)).byte(0);
    t.enterKnown(0, 1).byte(0).leave(12).byte(0);
    const auto bytes = bytesOf(snappyContainer(t.s, 3));  // 3-byte chunks: every value crosses chunk boundaries
    auto r = trace::TraceReader::fromMemory(bytes);
    const auto idx = trace::indexFrames(r);
    EXPECT_GT(r.chunkCount(), 20u);
    ASSERT_EQ(idx.frames.size(), 6u);
    EXPECT_EQ(idx.frames[0].firstCall, 0u);
    EXPECT_EQ(idx.frames[0].lastCall, 1u);
    EXPECT_EQ(idx.frames[5].lastCall, 11u);
    EXPECT_EQ(idx.trailingCalls, 1u);
    EXPECT_EQ(idx.totalCalls, 13u);
}

TEST(TraceReader, FrameEndsByName) {
    for (const char* n : {"glXSwapBuffers", "eglSwapBuffers", "eglSwapBuffersWithDamageKHR", "wglSwapBuffers",
                          "glFrameTerminatorGREMEDY", "glXSwapBuffersMscOML"})
        EXPECT_TRUE(trace::endsFrame(n)) << n;
    for (const char* n : {"glFinish", "glFlush", "glXMakeCurrent", "glXSwapIntervalEXT", ""})
        EXPECT_FALSE(trace::endsFrame(n)) << n;
}

TEST(TraceReader, PrintRoundTrips) {
    EXPECT_EQ(trace::formatFloat(0.49999997f), "0.49999997");
    EXPECT_EQ(std::stof(trace::formatFloat(0.1f)), 0.1f);
    EXPECT_EQ(trace::formatDouble(0.1), "0.10000000000000001");
    EXPECT_EQ(std::stod(trace::formatDouble(1.0 / 3.0)), 1.0 / 3.0);
}

}  // namespace
}  // namespace lampa::test
