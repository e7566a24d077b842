// Malformed, truncated and hostile traces: each is an InputError naming the file and where, never a crash or
// a hang, with memory bounded by ReadLimits.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/error.h"
#include "trace/trace_reader.h"
#include "trace_test_support.h"

namespace lampa::test {
namespace {

namespace fs = std::filesystem;

// Reads the whole trace; returns the number of calls, or throws.
size_t drain(const std::string& container, const trace::ReadLimits& limits = {}) {
    const std::vector<uint8_t> bytes = bytesOf(container);
    auto r = trace::TraceReader::fromMemory(bytes, "hostile.trace", limits);
    size_t n = 0;
    while (r.next()) ++n;
    return n;
}

// The InputError message of reading `container`, or "" when it read cleanly.
std::string errorOf(const std::string& container, const trace::ReadLimits& limits = {}) {
    try {
        drain(container, limits);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// The truncatedTail() message of reading `container` (which must read without an error), or "".
std::string tailOf(const std::string& container) {
    const std::vector<uint8_t> bytes = bytesOf(container);
    auto r = trace::TraceReader::fromMemory(bytes, "hostile.trace");
    while (r.next()) {
    }
    return r.truncatedTail().value_or("");
}

// A small valid trace of several calls with every common value kind.
TraceBytes sampleStream() {
    TraceBytes t;
    t.header6();
    t.enterNew(0, 1, "glLightfv", {"light", "pname", "params"});
    t.byte(1).uint(0).byte(0x09).uint(1).uint(1).str("GL_LIGHT0").byte(4).uint(0x4000).byte(4).uint(0x4000);
    t.byte(1).uint(2).byte(0x0b).uint(4).byte(5).f32(5).byte(5).f32(5).byte(5).f32(10).byte(5).f32(0).byte(0);
    t.leave(0).byte(0);
    t.enterNew(0, 2, "glXGetProcAddressARB", {"procName"}).byte(1).uint(0).byte(7).str("glMultMatrixd").byte(0);
    t.leave(1).byte(2).byte(0x0d).uint(0x7f0000).byte(0);
    t.enterNew(0, 3, "glMultMatrixd", {"m"}).byte(1).uint(0).byte(0x0b).uint(2).byte(6).f64(0.1).byte(6).f64(-0.0);
    t.byte(0).leave(2).byte(0);
    t.enterNew(0, 4, "glXSwapBuffers", {"dpy", "drawable"}).byte(1).uint(0).byte(0x0d).uint(1).byte(0).leave(3).byte(0);
    return t;
}

TEST(TraceHostile, TruncatedAtEveryOffset) {
    const std::string raw = sampleStream().s;
    std::vector<size_t> boundaries;
    const std::string full = snappyContainer(raw, 16, &boundaries);  // chunk boundaries inside events
    ASSERT_EQ(drain(full), 4u);
    for (size_t cut = 0; cut < full.size(); ++cut) {
        const std::string msg = errorOf(full.substr(0, cut));
        const bool chunkBoundary = std::find(boundaries.begin(), boundaries.end(), cut) != boundaries.end();
        if (!chunkBoundary) {
            EXPECT_NE(msg, "") << "cut at " << cut << " read cleanly";
        }
        if (!msg.empty()) {
            EXPECT_EQ(msg.rfind("hostile.trace: ", 0), 0u) << msg;
        }
    }
    // A cut at a chunk boundary is how a program killed before apitrace's last flush ends (the writer writes
    // whole chunks): it reads cleanly up to the cut, the call cut inside its events is dropped or comes out
    // incomplete, and truncatedTail() names the truncation and where it happened. The CI capture of glxgears
    // ended this way (a float across the 1 MiB boundary).
    size_t tails = 0;
    for (size_t i = 1; i < boundaries.size(); ++i) {
        const std::vector<uint8_t> bytes = bytesOf(full.substr(0, boundaries[i]));
        if (!errorOf(full.substr(0, boundaries[i])).empty()) continue;  // cut inside the header: an error
        auto r = trace::TraceReader::fromMemory(bytes, "hostile.trace");
        size_t complete = 0, incomplete = 0;
        while (auto c = r.next()) (c->flags & trace::call_flag::kIncomplete ? incomplete : complete)++;
        EXPECT_LE(complete, 4u);
        if (r.truncatedTail()) {
            ++tails;
            const std::string& msg = *r.truncatedTail();
            EXPECT_EQ(msg.rfind("hostile.trace: ", 0), 0u) << msg;
            EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
            EXPECT_NE(msg.find("uncompressed offset"), std::string::npos) << msg;
            EXPECT_LT(complete, 4u) << "a cut inside an event lost no call";
        }
    }
    EXPECT_GT(tails, boundaries.size() / 2) << "16-byte chunks cut most events";
}

TEST(TraceHostile, FlippedBytesNeverCrash) {
    const std::string raw = sampleStream().s;
    const auto t0 = std::chrono::steady_clock::now();
    size_t errors = 0;
    for (size_t i = 0; i < raw.size(); ++i) {
        for (uint8_t x : {0xffu, 0x80u, 0x01u}) {
            std::string bad = raw;
            bad[i] = char(uint8_t(bad[i]) ^ x);
            if (!errorOf(snappyContainer(bad, 16)).empty()) ++errors;  // in the uncompressed stream
            std::string badFile = snappyContainer(raw, 16);
            badFile[2 + i % (badFile.size() - 2)] ^= char(x);          // in the container
            if (!errorOf(badFile).empty()) ++errors;
        }
    }
    EXPECT_GT(errors, raw.size());  // most flips are detected; none crashed (ASan builds check memory)
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(20));
}

std::string withChunkHeader(uint32_t compressedLength, const std::string& data) {
    std::string out = "at";
    for (int i = 0; i < 4; ++i) out += char(uint8_t(compressedLength >> (8 * i)));
    return out + data;
}

TEST(TraceHostile, ChunkClaiming4GiB) {
    // A compressed length of 4 GiB - 1: refused before anything is allocated or read.
    std::string msg = errorOf(withChunkHeader(0xffffffffu, "xxxx"));
    EXPECT_NE(msg.find("over the limit"), std::string::npos) << msg;
    // A snappy block whose own header claims 4 GiB - 1 uncompressed (the most a snappy varint may say):
    // refused by the chunk cap, before the buffer is allocated.
    const std::string block = std::string("\xff\xff\xff\xff\x0f", 5) + std::string(32, '\0');
    msg = errorOf(withChunkHeader(uint32_t(block.size()), block));
    EXPECT_NE(msg.find("uncompressed bytes, over the limit"), std::string::npos) << msg;
    // A length longer than the file.
    msg = errorOf(withChunkHeader(1000, "abc"));
    EXPECT_NE(msg.find("truncated chunk"), std::string::npos) << msg;
    // Corrupt snappy data.
    msg = errorOf(withChunkHeader(4, std::string("\x0a\xff\xff\xff", 4)));
    EXPECT_NE(msg.find("corrupt snappy"), std::string::npos) << msg;
    EXPECT_NE(errorOf(withChunkHeader(0, "")), "");
    EXPECT_NE(errorOf(std::string("at\x05\x00", 4)).find("truncated chunk length"), std::string::npos);
}

TEST(TraceHostile, AbsurdLengthsAndCounts) {
    auto callWith = [](const std::function<void(TraceBytes&)>& value) {
        TraceBytes t;
        t.header6().enterNew(0, 1, "glFoo", {"a"}).byte(1).uint(0);
        value(t);
        return snappyContainer(t.byte(0).leave(0).byte(0).s);
    };
    std::string msg = errorOf(callWith([](TraceBytes& t) { t.byte(0x0b).uint(uint64_t(1) << 60); }));
    EXPECT_NE(msg.find("array length 1152921504606846976 exceeds the limit"), std::string::npos) << msg;
    EXPECT_NE(msg.find("call 0 glFoo"), std::string::npos) << msg;
    // Under the cap but with no data: read element by element, so it stops at the end (a whole last chunk:
    // a cut tail, not an error), fast.
    msg = tailOf(callWith([](TraceBytes& t) { t.byte(0x0b).uint(1u << 20); }));
    EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
    EXPECT_NE(msg.find("call 0 glFoo"), std::string::npos) << msg;
    msg = errorOf(callWith([](TraceBytes& t) { t.byte(0x08).uint(uint64_t(1) << 40); }));
    EXPECT_NE(msg.find("blob length"), std::string::npos) << msg;
    msg = errorOf(callWith([](TraceBytes& t) { t.byte(0x07).uint(uint64_t(1) << 40); }));
    EXPECT_NE(msg.find("string length"), std::string::npos) << msg;
    msg = errorOf(callWith([](TraceBytes& t) { t.byte(0x0f).uint(uint64_t(1) << 40); }));
    EXPECT_NE(msg.find("wstring length"), std::string::npos) << msg;
    msg = errorOf(callWith([](TraceBytes& t) { t.byte(0x04).s += std::string(11, '\xff'); }));
    EXPECT_NE(msg.find("over 64 bits"), std::string::npos) << msg;
    msg = errorOf(callWith([](TraceBytes& t) { t.byte(0x42); }));
    EXPECT_NE(msg.find("unknown value type tag 66"), std::string::npos) << msg;
    msg = errorOf(callWith([](TraceBytes& t) { t.byte(0x09).uint(9).uint(uint64_t(1) << 30); }));
    EXPECT_NE(msg.find("enum value count"), std::string::npos) << msg;
    // Many small strings: the per-call memory cap (lowered here) stops them.
    trace::ReadLimits small;
    small.maxCallBytes = 1 << 16;
    msg = errorOf(callWith([](TraceBytes& t) {
        t.byte(0x0b).uint(1000);
        for (int i = 0; i < 1000; ++i) t.byte(0x07).str(std::string(100, 'x'));
    }), small);
    EXPECT_NE(msg.find("maxCallBytes"), std::string::npos) << msg;
}

// A blob declaring the most ReadLimits allows (512 MiB) in a trace that ends right after the length: the
// reader allocated all of it before finding the end (567 MB RSS for 500 MiB); it now reads a blob in pieces as
// its bytes arrive. `lampa trace-info` under an address-space limit of 600 MB (it starts at under 250 MB):
// out of memory (exit 70) before, the cut reported now.
TEST(TraceHostile, ABlobLongerThanTheFileIsNotAllocatedAhead) {
    TraceBytes t;
    t.header6().enterNew(0, 1, "glTexImage2D", {"pixels"}).byte(1).uint(0).byte(0x08).uint(uint64_t(512) << 20);
    const fs::path path = fs::temp_directory_path() / ("lampa-blob-" + std::to_string(::getpid()) + ".trace");
    std::ofstream(path, std::ios::binary) << snappyContainer(t.s);
    // ASan reserves terabytes of address space for its shadow: no address limit under tools/check_sanitize.sh.
    const std::string limit = std::getenv("LAMPA_SANITIZED") ? "" : "ulimit -v 600000; ";
    const CommandResult r = runCommand(limit + std::string(LAMPA_BINARY) + " trace-info '" + path.string() + "'");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("call 0 glTexImage2D: truncated blob"), std::string::npos) << r.output;
    fs::remove(path);
}

TEST(TraceHostile, DeepNesting) {
    TraceBytes t;
    t.header6().enterNew(0, 1, "glFoo", {"a"}).byte(1).uint(0);
    for (int i = 0; i < 100000; ++i) t.byte(0x0b).uint(1);
    const std::string msg = errorOf(snappyContainer(t.s));
    EXPECT_NE(msg.find("nested deeper than 32"), std::string::npos) << msg;
}

TEST(TraceHostile, SignatureCountsAndEvents) {
    trace::ReadLimits lim;
    lim.maxSignatures = 100;
    TraceBytes t;
    t.header6();
    for (uint64_t i = 0; i < 200; ++i) t.enterNew(0, i, std::string(1, 'f').append(std::to_string(i)), {}).byte(0).leave(i).byte(0);
    EXPECT_NE(errorOf(snappyContainer(t.s), lim).find("more than 100 function signatures"), std::string::npos);

    TraceBytes leaveUnknown;
    leaveUnknown.header6().leave(5).byte(0);
    EXPECT_NE(errorOf(snappyContainer(leaveUnknown.s)).find("not open"), std::string::npos);
    TraceBytes badEvent;
    badEvent.header6().byte(7);
    EXPECT_NE(errorOf(snappyContainer(badEvent.s)).find("unknown event tag 7"), std::string::npos);
    TraceBytes badDetail;
    badDetail.header6().enterNew(0, 1, "glFoo", {}).byte(9);
    EXPECT_NE(errorOf(snappyContainer(badDetail.s)).find("call 0 glFoo: unknown call detail tag 9"), std::string::npos);
    TraceBytes future;
    future.uint(7).uint(7).str("");
    EXPECT_NE(errorOf(snappyContainer(future.s)).find("unsupported trace format version 7"), std::string::npos);
    TraceBytes neverLeft;  // calls entered and never left pile up only to the cap
    neverLeft.header6().enterNew(0, 1, "glFoo", {}).byte(0);
    for (int i = 0; i < 5000; ++i) neverLeft.enterKnown(0, 1).byte(0);
    EXPECT_NE(errorOf(snappyContainer(neverLeft.s)).find("calls entered and not left"), std::string::npos);
    EXPECT_NE(errorOf(snappyContainer("")).find("truncated trace version"), std::string::npos);
}

TEST(TraceHostile, FilesThatAreNotTraces) {
    const fs::path dir = fs::temp_directory_path() / ("lampa-trace-hostile-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    auto openError = [](const std::string& path) -> std::string {
        try {
            auto r = trace::TraceReader::openFile(path);
            while (r.next()) {
            }
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    };
    const std::string readme = std::string(LAMPA_SOURCE_DIR) + "/README.md";
    EXPECT_NE(openError(readme).find("not an apitrace trace"), std::string::npos);
    EXPECT_NE(openError(dir.string()).find("not a regular file (a directory)"), std::string::npos);
    const std::string fifo = (dir / "fifo").string();
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_NE(openError(fifo).find("not a regular file"), std::string::npos);  // no writer: must not block
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(2));
    EXPECT_NE(openError((dir / "missing.trace").string()).find("cannot open"), std::string::npos);
    EXPECT_NE(openError("/dev/null").find("not a regular file"), std::string::npos);
    {
        std::ofstream(dir / "gzip.trace") << "\x1f\x8b\x08";
    }
    EXPECT_NE(openError((dir / "gzip.trace").string()).find("gzip"), std::string::npos);
    {
        std::ofstream f(dir / "big.trace", std::ios::binary);
        f << snappyContainer(sampleStream().s);
    }
    trace::ReadLimits lim;
    lim.maxFileBytes = 10;
    try {
        trace::TraceReader::openFile((dir / "big.trace").string(), lim);
        ADD_FAILURE() << "a file over maxFileBytes was opened";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("over the limit"), std::string::npos) << e.what();
    }
    EXPECT_EQ(openError((dir / "big.trace").string()), "");
    fs::remove_all(dir);
}

}  // namespace
}  // namespace lampa::test
