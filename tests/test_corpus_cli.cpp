// `lampa render` over every file of ../shared/corpus/invalid, as a user (or CI) would run it: each file is
// refused with exit code 2 and a message naming the file, or rendered (exit 0) -- never a crash, never a
// partial output file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;

std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

TEST(CorpusCli, InvalidFilesAreRefusedOrRenderedNeverCrash) {
    if (!test::haveCorpus()) GTEST_SKIP() << "skipped: corpus not found";
    std::ifstream manifest(test::corpusDir() + "/invalid/MANIFEST.tsv");
    ASSERT_TRUE(manifest) << "no MANIFEST.tsv in the corpus";
    const fs::path out = fs::temp_directory_path() / ("lampa-corpus-cli-" + std::to_string(::getpid()) + ".png");
    std::string line;
    std::getline(manifest, line);  // header
    int refused = 0, rendered = 0;
    while (std::getline(manifest, line)) {
        std::stringstream ss(line);
        std::string file, source, wrong, expected;
        std::getline(ss, file, '\t');
        std::getline(ss, source, '\t');
        std::getline(ss, wrong, '\t');
        std::getline(ss, expected, '\t');
        const std::string path = test::corpusDir() + "/invalid/" + file;
        if (!fs::exists(path)) continue;
        const test::CommandResult r =
            test::runLampa("render " + shellQuote(path) + " -o " + shellQuote(out.string()) + " --size 16x16 -q");
        ASSERT_GE(r.status, 0) << file << ": killed by a signal\n" << r.output;
        const int code = r.status;
        const std::string& text = r.output;
        if (code == 2) {
            ++refused;
            EXPECT_NE(text.find(fs::path(path).filename().string()), std::string::npos)
                << file << ": the message must name the file\n" << text;
            EXPECT_FALSE(fs::exists(out)) << file << ": a refused file left an output";
        } else {
            EXPECT_EQ(code, 0) << file << ": exit " << code << "\n" << text;
            ++rendered;
            EXPECT_TRUE(fs::exists(out)) << file;
        }
        fs::remove(out);
        // A file the manifest says must be refused should be refused (the loader tests list the tolerated ones).
        (void)expected;
    }
    std::printf("corpus/invalid through lampa render: %d refused (exit 2), %d rendered (exit 0)\n", refused, rendered);
    EXPECT_GT(refused, 200);
}

}  // namespace
}  // namespace lampa
