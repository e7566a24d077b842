// Every subcommand parses its arguments through one helper (tools/lampa/cli_common.h, parseArguments):
// `lampa <command> --help` prints the command's help with its exit-code footer on stdout (nothing on stderr)
// and exits 0; an unknown option is exit 2 with a message naming the subcommand.
#include <gtest/gtest.h>

#include <string>

#include "test_support.h"

namespace lampa {
namespace {

using test::runCommand;

const char* const kCommands[] = {"render",  "reference", "compare", "view",  "trace-info",
                                 "export-gl", "explain", "bench",   "capture", "import-trace"};

// stdout only / stderr only of `lampa ARGS` (runCommand merges the other stream into its output).
test::CommandResult stdoutOf(const std::string& args) {
    return runCommand("{ " + std::string(LAMPA_BINARY) + " " + args + " 2>/dev/null; }");
}
test::CommandResult stderrOf(const std::string& args) {
    return runCommand("{ " + std::string(LAMPA_BINARY) + " " + args + " 2>&1 >/dev/null; }");
}

TEST(CliHelp, EveryCommandPrintsHelpOnStdoutAndExitsZero) {
    for (const char* cmd : kCommands) {
        SCOPED_TRACE(cmd);
        const test::CommandResult out = stdoutOf(std::string(cmd) + " --help");
        EXPECT_EQ(out.status, 0) << out.output;
        EXPECT_NE(out.output.find(std::string("lampa ") + cmd), std::string::npos) << out.output;  // usage line
        EXPECT_NE(out.output.find("--help"), std::string::npos) << out.output;
        EXPECT_NE(out.output.find("Exit codes: 0 ok"), std::string::npos) << "no exit-code footer:\n" << out.output;
        EXPECT_NE(out.output.find("\n  lampa " + std::string(cmd) + " "), std::string::npos)
            << "no example in the help (issue 23: each --help with an example):\n" << out.output;
        const test::CommandResult err = stderrOf(std::string(cmd) + " --help");
        EXPECT_EQ(err.status, 0);
        EXPECT_EQ(err.output, "") << "help wrote to stderr";
        // -h is the same help.
        EXPECT_EQ(stdoutOf(std::string(cmd) + " -h").output, out.output);
    }
}

// -q means the same wherever a command has a summary or progress line to leave out: it is accepted by each.
TEST(CliHelp, QuietIsTheSameOptionInEveryCommandWithASummary) {
    for (const char* cmd : {"render", "reference", "compare", "explain", "export-gl", "import-trace", "capture"}) {
        SCOPED_TRACE(cmd);
        const test::CommandResult out = stdoutOf(std::string(cmd) + " --help");
        EXPECT_NE(out.output.find("-q,--quiet"), std::string::npos) << out.output;
        EXPECT_NE(out.output.find("no summary line"), std::string::npos) << out.output;
    }
}

// --version names the commit, the Vulkan driver and the GL reference (issue 23 item 3).
TEST(CliHelp, VersionNamesTheCommitTheVulkanDriverAndTheReference) {
    const test::CommandResult v = stdoutOf("--version");
    EXPECT_EQ(v.status, 0) << v.output;
    EXPECT_NE(v.output.find("(commit "), std::string::npos) << v.output;
    EXPECT_EQ(v.output.find("(commit unknown)"), std::string::npos) << "built from a git checkout: " << v.output;
    EXPECT_NE(v.output.find("Vulkan: llvmpipe"), std::string::npos) << v.output;
    EXPECT_NE(v.output.find("Mesa"), std::string::npos) << v.output;
    EXPECT_NE(v.output.find("GL reference (OSMesa): "), std::string::npos) << v.output;
}

TEST(CliHelp, UnknownOptionIsExitTwoNamingTheCommand) {
    for (const char* cmd : kCommands) {
        SCOPED_TRACE(cmd);
        const test::CommandResult err = stderrOf(std::string(cmd) + " --no-such-option");
        EXPECT_EQ(err.status, 2) << err.output;
        EXPECT_EQ(err.output.rfind(std::string("lampa: ") + cmd + ": ", 0), 0u) << err.output;
        EXPECT_NE(err.output.find(std::string("(see lampa ") + cmd + " --help)"), std::string::npos) << err.output;
        EXPECT_EQ(stdoutOf(std::string(cmd) + " --no-such-option").output, "") << "a parse error printed on stdout";
    }
}

}  // namespace
}  // namespace lampa
