// `lampa render` over every file of ../shared/corpus/invalid, as a user (or CI) would run it: each file is
// refused with exit code 2 and a message naming the file, or rendered (exit 0) -- never a crash, never a
// partial output file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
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
    std::vector<std::string> files;
    std::string line;
    std::getline(manifest, line);  // header
    while (std::getline(manifest, line)) {
        std::stringstream ss(line);
        std::string file;
        std::getline(ss, file, '\t');
        if (fs::exists(test::corpusDir() + "/invalid/" + file)) files.push_back(file);
    }
    // Two renders at a time, each with an output of its own: most of a refused file's time is the process's
    // start, and the suite's other slot keeps the second core busy only part of the time.
    struct Run {
        test::CommandResult result;
        bool leftOutput = false;
    };
    std::vector<Run> runs(files.size());
    constexpr size_t kWorkers = 2;
    std::vector<std::thread> workers;
    for (size_t w = 0; w < kWorkers; ++w)
        workers.emplace_back([&, w] {
            const fs::path out = fs::temp_directory_path() /
                                 ("lampa-corpus-cli-" + std::to_string(::getpid()) + "-" + std::to_string(w) + ".png");
            for (size_t i = w; i < files.size(); i += kWorkers) {
                const std::string path = test::corpusDir() + "/invalid/" + files[i];
                runs[i].result = test::runLampa("render " + shellQuote(path) + " -o " + shellQuote(out.string()) +
                                                " --size 16x16 -q");
                runs[i].leftOutput = fs::exists(out);
                fs::remove(out);
            }
        });
    for (std::thread& t : workers) t.join();
    int refused = 0, rendered = 0;
    for (size_t i = 0; i < files.size(); ++i) {
        const std::string& file = files[i];
        const test::CommandResult& r = runs[i].result;
        ASSERT_GE(r.status, 0) << file << ": killed by a signal\n" << r.output;
        if (r.status == 2) {
            ++refused;
            EXPECT_NE(r.output.find(fs::path(file).filename().string()), std::string::npos)
                << file << ": the message must name the file\n" << r.output;
            EXPECT_FALSE(runs[i].leftOutput) << file << ": a refused file left an output";
        } else {
            EXPECT_EQ(r.status, 0) << file << ": exit " << r.status << "\n" << r.output;
            ++rendered;
            EXPECT_TRUE(runs[i].leftOutput) << file;
        }
        // A file the manifest says must be refused should be refused (the loader tests list the tolerated ones).
    }
    std::printf("corpus/invalid through lampa render: %d refused (exit 2), %d rendered (exit 0)\n", refused, rendered);
    EXPECT_GT(refused, 200);
}

}  // namespace
}  // namespace lampa
