// Helpers for the trace tests: a tiny encoder of apitrace's binary format (FORMAT.markdown) to build
// synthetic and hostile traces in memory, the snappy container around it, GL call sequences written as
// apitrace writes them (SyntheticTrace), and capture of a program with apitrace.
#pragma once

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include <gtest/gtest.h>
#include <snappy.h>

#include "test_support.h"
#include "trace/trace_frames.h"
#include "trace/trace_reader.h"

namespace lampa::test {

// The uncompressed stream of a trace.
struct TraceBytes {
    std::string s;
    TraceBytes& byte(int b) { s += char(uint8_t(b)); return *this; }
    TraceBytes& uint(uint64_t v) {  // 7 bits a byte, low first, high bit = more
        do {
            uint8_t b = v & 0x7f;
            v >>= 7;
            if (v) b |= 0x80;
            s += char(b);
        } while (v);
        return *this;
    }
    TraceBytes& str(const std::string& t) { uint(t.size()); s += t; return *this; }
    TraceBytes& f32(float f) {
        const uint32_t b = std::bit_cast<uint32_t>(f);
        for (int i = 0; i < 4; ++i) byte(int(b >> (8 * i)) & 0xff);
        return *this;
    }
    TraceBytes& f64(double d) {
        const uint64_t b = std::bit_cast<uint64_t>(d);
        for (int i = 0; i < 8; ++i) byte(int(b >> (8 * i)) & 0xff);
        return *this;
    }
    // Version 6 header with one property.
    TraceBytes& header6() { return uint(6).uint(6).str("process.name").str("synthetic").str(""); }
    // An enter event (version >= 4) of a function seen for the first time, args follow, then byte(0).
    TraceBytes& enterNew(uint64_t thread, uint64_t sigId, const std::string& name, std::vector<std::string> args) {
        byte(0).uint(thread).uint(sigId).str(name).uint(args.size());
        for (auto& a : args) str(a);
        return *this;
    }
    TraceBytes& enterKnown(uint64_t thread, uint64_t sigId) { return byte(0).uint(thread).uint(sigId); }
    TraceBytes& leave(uint64_t callNo) { return byte(1).uint(callNo); }
};

// The container: 'a' 't', then chunks of at most chunkSize uncompressed bytes, each its 4-byte LE length
// and snappy data.
inline std::string snappyContainer(const std::string& raw, size_t chunkSize = 1 << 20,
                                   std::vector<size_t>* boundaries = nullptr) {
    std::string out = "at";
    for (size_t pos = 0; pos < raw.size(); pos += chunkSize) {
        std::string c;
        snappy::Compress(raw.data() + pos, std::min(chunkSize, raw.size() - pos), &c);
        const uint32_t n = uint32_t(c.size());
        for (int i = 0; i < 4; ++i) out += char(uint8_t(n >> (8 * i)));
        out += c;
        if (boundaries) boundaries->push_back(out.size());
    }
    return out;
}

inline std::vector<uint8_t> bytesOf(const std::string& s) { return {s.begin(), s.end()}; }

// A call argument of a synthetic trace: an unsigned integer (also enums), a double, a float array, a blob.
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
    // The last call entered and never left (the program was stopped inside it): its enter event alone.
    SyntheticTrace& enteredOnly(const std::string& name) {
        call(name);
        const std::string leave = TraceBytes().leave(no_ - 1).byte(0).s;  // the enter's own end (0) stays
        t_.s.resize(t_.s.size() - leave.size());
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
    std::string write(const std::filesystem::path& p) const {
        std::ofstream(p, std::ios::binary) << snappyContainer(t_.s);
        return p.string();
    }

private:
    TraceBytes t_;
    std::map<std::string, uint64_t> sigs_;
    uint64_t no_ = 0;
};

// apitrace and Xvfb present? Without them the capture tests skip, except under CI=true, where they fail.
inline bool captureToolsPresent(std::string* why) {
    for (const char* tool : {"apitrace", "Xvfb"}) {
        if (runCommand(std::string("command -v ") + tool + " >/dev/null").status != 0) {
            *why = std::string(tool) + " not installed (Debian: apt-get install apitrace apitrace-tracers xvfb)";
            return false;
        }
    }
    return true;
}
#define LAMPA_REQUIRE_CAPTURE_TOOLS()                                            \
    do {                                                                         \
        std::string why_;                                                        \
        if (!::lampa::test::captureToolsPresent(&why_)) {                        \
            if (::lampa::test::underCi()) FAIL() << why_ << " (CI=true)";        \
            GTEST_SKIP() << "skipped: " << why_;                                 \
        }                                                                        \
    } while (0)

// The capture tools and glretrace (the snapshots): skipped without them, a failure under CI=true.
#define LAMPA_REQUIRE_RETRACE()                                                                  \
    LAMPA_REQUIRE_CAPTURE_TOOLS();                                                               \
    if (::lampa::test::runCommand("command -v glretrace >/dev/null").status != 0) {                             \
        if (::lampa::test::underCi()) FAIL() << "glretrace (apitrace) not installed (CI=true)";                 \
        GTEST_SKIP() << "skipped: glretrace (apitrace) not installed";                           \
    }

// Captures glxgears (320x240, stopped with SIGINT after `seconds`, so the trace ends on whole calls) into
// `tracePath` under Xvfb, as docs/trace-import.md says a user captures a GLX program.
// A busy machine (ctest -j2 beside builds) can start glxgears so slowly that `seconds` end before apitrace
// wrote its first chunk (a trace of its header alone was seen in CI): the capture is retried with twice the
// time, up to three times, until the trace holds at least `minFrames` frames.
inline void captureGlxgears(const std::string& tracePath, int seconds, uint64_t minFrames = 12) {
    for (int attempt = 0; attempt < 3; ++attempt, seconds *= 2) {
        runCommand(withXvfb("800x600x24") + "timeout -s INT " + std::to_string(seconds) +
                   " apitrace trace -o '" + tracePath + "' glxgears -geometry 320x240");
        uint64_t frames = 0;
        try {
            auto reader = ::lampa::trace::TraceReader::openFile(tracePath);
            frames = ::lampa::trace::indexFrames(reader).frames.size();
        } catch (const std::exception&) {
        }
        if (frames >= minFrames) return;
    }
}

}  // namespace lampa::test
