// The docs' command blocks run as written (issue 21 item 7, issue 23 item 1): tools/ci_contract/run_doc_blocks.py
// runs every ```sh block of a page in order, in a scratch folder that looks like the repository root after the
// README's build (build/, tools/, scenes/, docs/ linked), without DISPLAY, each with bash -e -o pipefail;
// ```sh-long blocks (setup, the whole suite, the interactive viewer, measurements of many minutes) are checked
// for syntax. DocBlocks.EveryPageIsCovered: every page with a sh block has its test here.
#include <filesystem>
#include <set>
#include <vector>
#include <string>

#include <gtest/gtest.h>

#include "trace_test_support.h"

namespace lampa::test {
namespace {

namespace fs = std::filesystem;

CommandResult runDocBlocks(const std::string& page, const fs::path& scratch) {
    const std::string build = fs::path(LAMPA_BINARY).parent_path().string();
    return runCommand((std::string("python3 '") + LAMPA_SOURCE_DIR + "/tools/ci_contract/run_doc_blocks.py' '" + LAMPA_SOURCE_DIR + "' '") +
                      build + (std::string("' '") + LAMPA_SOURCE_DIR + "/") + page + "' '" + scratch.string() + "'");
}

// A page whose blocks need only the build (and, for capture and the viewer's headless run, Xvfb and apitrace).
void expectPageRuns(const std::string& page, bool needsCapture) {
    SCOPED_TRACE(page);
    if (needsCapture)
        for (const char* tool : {"apitrace", "Xvfb", "glxgears", "glretrace", "jq", "cc"})
            if (runCommand(std::string("command -v ") + tool + " >/dev/null").status != 0) {
                if (underCi()) FAIL() << tool << " not installed (CI=true; tools/setup.sh installs it)";
                GTEST_SKIP() << "skipped: " << tool << " not installed";
            }
    std::string name = page;
    for (char& c : name) c = (c == '/' || c == '.') ? '-' : c;
    const fs::path scratch = fs::temp_directory_path() / ("lampa-doc-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(scratch);
    const CommandResult r = runDocBlocks(page, scratch);
    EXPECT_EQ(r.status, 0) << r.output;
    if (!::testing::Test::HasFailure()) fs::remove_all(scratch);
}

TEST(DocBlocks, Readme) { expectPageRuns("README.md", true); }
TEST(DocBlocks, Ci) { expectPageRuns("docs/ci.md", false); }
TEST(DocBlocks, Explain) { expectPageRuns("docs/explain.md", true); }
TEST(DocBlocks, ExportGl) { expectPageRuns("docs/export-gl.md", true); }
TEST(DocBlocks, Viewer) { expectPageRuns("docs/viewer.md", true); }
TEST(DocBlocks, Room) { expectPageRuns("docs/room.md", false); }
// Measurements of many minutes (sh-long): their syntax.
TEST(DocBlocks, PerformanceAndReliability) {
    expectPageRuns("docs/performance.md", false);
    expectPageRuns("docs/reliability.md", false);
}

// docs/trace-import.md, the porting walkthrough: capture glxgears and trace_partial, coverage, compare (default
// frames, --program, refused and approximate frames), goldens, import-trace by hand with glretrace.
TEST(DocBlocks, TraceImportWalkthrough) {
    LAMPA_REQUIRE_CAPTURE_TOOLS();
    for (const char* tool : {"glxgears", "glretrace"})
        if (runCommand(std::string("command -v ") + tool + " >/dev/null").status != 0) {
            if (underCi()) FAIL() << tool << " not installed (CI=true)";
            GTEST_SKIP() << "skipped: " << tool << " not installed";
        }
    const fs::path scratch = fs::temp_directory_path() / ("lampa-doc-trace-import-" + std::to_string(::getpid()));
    fs::remove_all(scratch);
    const CommandResult r = runDocBlocks("docs/trace-import.md", scratch);
    EXPECT_EQ(r.status, 0) << r.output;
    // What the walkthrough says it leaves: the captures, the reports, the kept capture of --program.
    for (const char* f : {"gears.trace", "partial.trace", "gears-compare/report.html", "gears-program/glxgears.trace",
                          "partial-approximate/results.json", "gears-goldens/gears-s0-program-f1.png"})
        EXPECT_TRUE(fs::is_regular_file(scratch / f)) << f << "\n" << r.output;
    if (!::testing::Test::HasFailure()) fs::remove_all(scratch);
}

// Every page of README.md and docs/*.md with a sh or sh-long block is one of the pages above.
TEST(DocBlocks, EveryPageIsCovered) {
    const std::set<std::string> covered = {"README.md", "docs/ci.md", "docs/explain.md", "docs/export-gl.md",
                                           "docs/viewer.md", "docs/performance.md", "docs/reliability.md",
                                           "docs/trace-import.md", "docs/room.md"};
    std::vector<fs::path> pages = {fs::path(LAMPA_SOURCE_DIR) / "README.md"};
    for (const auto& e : fs::directory_iterator(fs::path(LAMPA_SOURCE_DIR) / "docs"))
        if (e.path().extension() == ".md") pages.push_back(e.path());
    for (const fs::path& p : pages) {
        const std::string text = fileText(p);
        const std::string rel = fs::path(p).lexically_relative(LAMPA_SOURCE_DIR).generic_string();
        const bool hasBlocks = text.find("```sh\n") != std::string::npos || text.find("```sh-long\n") != std::string::npos;
        EXPECT_TRUE(!hasBlocks || covered.count(rel)) << rel << " has command blocks no DocBlocks test runs";
        // A shell block must say which kind it is: an unmarked or bash/console fence is neither run nor checked.
        for (const char* fence : {"```bash\n", "```console\n", "```shell\n"})
            EXPECT_EQ(text.find(fence), std::string::npos) << rel << ": a " << fence << "block (use sh or sh-long)";
    }
}

}  // namespace
}  // namespace lampa::test
