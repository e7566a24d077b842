// The docs' command blocks run as written (issue 21 item 7, issue 23 item 1): tools/ci_contract/run_doc_blocks.py
// runs every ```sh block of a page in order, in a scratch folder that looks like the repository root after the
// README's build (build/, tools/, scenes/, docs/ linked), without DISPLAY, each with bash -e -o pipefail.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "trace_test_support.h"

namespace lampa::test {
namespace {

namespace fs = std::filesystem;

CommandResult runDocBlocks(const std::string& page, const fs::path& scratch) {
    const std::string build = fs::path(LAMPA_BINARY).parent_path().string();
    return runCommand("python3 '" LAMPA_SOURCE_DIR "/tools/ci_contract/run_doc_blocks.py' '" LAMPA_SOURCE_DIR "' '" +
                      build + "' '" LAMPA_SOURCE_DIR "/" + page + "' '" + scratch.string() + "'");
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

}  // namespace
}  // namespace lampa::test
