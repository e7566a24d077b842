// The trace fuzz target's structure-aware mutator (tests/fuzz/trace_mutator.h) and its model
// (tests/fuzz/trace_model.h), on the committed seeds (captures of tests/trace_programs): a trace read and
// written back is the same calls with the same values (also with its enum signatures cut to the values in
// use); mutations are deterministic per seed, stay within libFuzzer's size, mostly remain traces that read
// to the end, and change calls, not only bytes; a cross-over joins calls of both traces.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "test_paths.h"
#include "fuzz/fuzz_targets.h"
#include "fuzz/trace_model.h"
#include "fuzz/trace_mutator.h"
#include "trace/trace_print.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;

std::vector<uint8_t> bytesOf(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

std::vector<fs::path> seeds() {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(fs::path(LAMPA_SOURCE_DIR) / "tests" / "fuzz" / "seeds" / "trace"))
        if (e.path().extension() == ".trace") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

// Each call's text without its number (writing numbers the calls again from 0).
std::vector<std::string> callTexts(const fuzz::TraceModel& m) {
    std::vector<std::string> out;
    for (trace::Call c : m.calls) {
        c.no = 0;
        out.push_back(trace::formatCall(c));
    }
    return out;
}

// A stand-in for LLVMFuzzerMutate: flips one byte (deterministic, within maxSize).
size_t flipOne(uint8_t* data, size_t size, size_t maxSize) {
    if (size == 0 || maxSize == 0) return 0;
    data[size / 2] ^= 0x5a;
    return std::min(size, maxSize);
}

TEST(TraceMutator, SeedsReadWholeAndWriteBackToTheSameCalls) {
    const std::vector<fs::path> all = seeds();
    ASSERT_GE(all.size(), 10u) << "the captures of tests/trace_programs are the seeds";
    for (const fs::path& p : all) {
        SCOPED_TRACE(p.string());
        const std::vector<uint8_t> b = bytesOf(p);
        EXPECT_LT(b.size(), 64u << 10) << "seeds stay small";
        const auto model = fuzz::parseTrace(b);
        ASSERT_TRUE(model.has_value());
        ASSERT_GT(model->calls.size(), 20u);
        const std::string written = fuzz::writeTrace(*model);
        const auto again = fuzz::parseTrace(std::vector<uint8_t>(written.begin(), written.end()));
        ASSERT_TRUE(again.has_value());
        EXPECT_EQ(callTexts(*again), callTexts(*model));
        EXPECT_EQ(again->properties, model->properties);
        // Small chunks too: chunk boundaries inside events read the same.
        const std::string chunked = fuzz::writeTrace(*model, 7);
        const auto third = fuzz::parseTrace(std::vector<uint8_t>(chunked.begin(), chunked.end()));
        ASSERT_TRUE(third.has_value());
        EXPECT_EQ(callTexts(*third), callTexts(*model));
        // The enum signatures cut to the values in use: the same calls, names included, in far fewer bytes.
        fuzz::TraceModel cut = *model;
        fuzz::cutEnumSignatures(cut);
        const std::string small = fuzz::writeTrace(cut);
        const auto fourth = fuzz::parseTrace(std::vector<uint8_t>(small.begin(), small.end()));
        ASSERT_TRUE(fourth.has_value());
        EXPECT_EQ(callTexts(*fourth), callTexts(*model));
        EXPECT_LT(small.size(), written.size() / 2);
    }
}

TEST(TraceMutator, MutationsAreDeterministicBoundedAndChangeCalls) {
    const std::vector<uint8_t> seed = bytesOf(fs::path(LAMPA_SOURCE_DIR) / "tests/fuzz/seeds/trace/lists.trace");
    const auto original = fuzz::parseTrace(seed);
    ASSERT_TRUE(original.has_value());
    const std::vector<std::string> before = callTexts(*original);
    const size_t maxSize = 1 << 20;
    size_t traces = 0, changedCalls = 0, smaller = 0;
    const unsigned kRuns = 120;
    for (unsigned s = 0; s < kRuns; ++s) {
        std::vector<uint8_t> a(seed), b(seed);
        a.resize(maxSize);
        b.resize(maxSize);
        const size_t na = fuzz::mutateTrace(a.data(), seed.size(), maxSize, s, flipOne);
        const size_t nb = fuzz::mutateTrace(b.data(), seed.size(), maxSize, s, flipOne);
        ASSERT_EQ(na, nb) << "seed " << s;
        ASSERT_TRUE(std::equal(a.begin(), a.begin() + long(na), b.begin())) << "seed " << s;
        ASSERT_LE(na, maxSize);
        a.resize(na);
        if (na < seed.size() / 2) ++smaller;
        const auto m = fuzz::parseTrace(a);
        if (!m || m->calls.empty()) continue;
        ++traces;
        changedCalls += callTexts(*m) != before;
        // Whatever came out, the target takes it.
        EXPECT_NO_THROW(fuzz::findTarget("trace")->run(a.data(), a.size())) << "seed " << s;
    }
    // Most mutations are of the structure (13 in 16), and they keep a readable trace that differs in its calls.
    EXPECT_GT(traces, kRuns / 2);
    EXPECT_GT(changedCalls, kRuns / 2);
    // The structured ones come out with the ~100 KB GLenum signature cut to the names the trace uses.
    EXPECT_GT(smaller, kRuns / 2);
}

TEST(TraceMutator, CrossOverJoinsCallsOfBothTraces) {
    const std::vector<uint8_t> a = bytesOf(fs::path(LAMPA_SOURCE_DIR) / "tests/fuzz/seeds/trace/matrices.trace");
    const std::vector<uint8_t> b = bytesOf(fs::path(LAMPA_SOURCE_DIR) / "tests/fuzz/seeds/trace/textures.trace");
    const auto ma = fuzz::parseTrace(a), mb = fuzz::parseTrace(b);
    ASSERT_TRUE(ma && mb);
    size_t joined = 0;
    for (unsigned s = 0; s < 20; ++s) {
        std::vector<uint8_t> out(1 << 20);
        const size_t n = fuzz::crossOverTraces(a.data(), a.size(), b.data(), b.size(), out.data(), out.size(), s);
        ASSERT_GT(n, 0u);
        out.resize(n);
        const auto m = fuzz::parseTrace(out);
        ASSERT_TRUE(m.has_value());
        bool fromB = false;
        for (const trace::Call& c : m->calls) fromB = fromB || c.name() == "glTexImage2D";
        joined += fromB;
    }
    EXPECT_GT(joined, 0u) << "textures.trace's glTexImage2D calls reach matrices.trace";
    std::vector<uint8_t> out(16);
    EXPECT_EQ(fuzz::crossOverTraces(a.data(), 1, b.data(), b.size(), out.data(), out.size(), 1), 0u);
}

}  // namespace
}  // namespace lampa
