// The environment's switches reach the engine only as values: tools/lampa reads LAMPA_VALIDATION and
// LAMPA_TIMING (tools/lampa/env_switches.cpp) and the test harness reads LAMPA_VALIDATION (test_vulkan.h);
// engine/ and the tools' libraries read neither. These tests prove that the switches still work: validation
// is on in the tests and a message from the layer is counted (so every test that checks the count fails on
// one), and the CLI still turns the layer and the timings on from the environment.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "test_support.h"
#include "test_vulkan.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;

std::string room() { return std::string(LAMPA_SOURCE_DIR) + "/scenes/room.gltf"; }

TEST(EnvSwitches, TheHarnessTurnsValidationOn) {
    ASSERT_TRUE(test::validationFromEnvironment()) << "tests/CMakeLists.txt runs the tests with LAMPA_VALIDATION=1";
    const vk::Context ctx(vk::ContextCreateInfo{.validation = test::validationFromEnvironment()});
    EXPECT_TRUE(ctx.validating());
    EXPECT_EQ(ctx.validationMessages(), 0);
}

// A real message from the Khronos layer (a buffer with no usage bits: VUID-VkBufferCreateInfo-usage-
// requiredbitmask, harmless to lavapipe) is counted, so a test's validationMessages() == 0 check fails.
TEST(EnvSwitches, AValidationMessageIsCounted) {
    const vk::Context ctx(vk::ContextCreateInfo{.validation = test::validationFromEnvironment()});
    ASSERT_TRUE(ctx.validating());
    const VkBufferCreateInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO, .size = 16, .usage = 0,
                                  .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
    VkBuffer buffer = VK_NULL_HANDLE;
    vkCreateBuffer(ctx.device(), &info, nullptr, &buffer);
    if (buffer != VK_NULL_HANDLE) vkDestroyBuffer(ctx.device(), buffer, nullptr);
    EXPECT_GT(ctx.validationMessages(), 0) << "the layer reported nothing: validation is not on";
}

// Without validation asked for, the library turns nothing on by itself, whatever the environment says.
TEST(EnvSwitches, TheLibraryReadsNoEnvironment) {
    ASSERT_TRUE(test::validationFromEnvironment());
    const vk::Context ctx(vk::ContextCreateInfo{});
    EXPECT_FALSE(ctx.validating());
}

// The CLI reads LAMPA_VALIDATION: with the layer hidden (VK_LAYER_PATH names no folder of layers) it is
// asked for and missing (exit 3); with LAMPA_VALIDATION=0 the same render succeeds.
TEST(EnvSwitches, TheCliTurnsValidationOnFromTheEnvironment) {
    const fs::path out = fs::path(testing::TempDir()) / "lampa_env_validation.png";
    const std::string args = " render " + room() + " --size 32x24 -q -o " + out.string();
    const test::CommandResult on = test::runCommand((std::string("LAMPA_VALIDATION=1 VK_LAYER_PATH=/nonexistent ") + LAMPA_BINARY) + args);
    EXPECT_EQ(on.status, 3) << on.output;
    EXPECT_NE(on.output.find("validation requested"), std::string::npos) << on.output;
    const test::CommandResult off = test::runCommand((std::string("LAMPA_VALIDATION=0 VK_LAYER_PATH=/nonexistent ") + LAMPA_BINARY) + args);
    EXPECT_EQ(off.status, 0) << off.output;
    fs::remove(out);
}

// LAMPA_TIMING=1 lampa render: the phases and the frame's plan+record, in order, on stderr.
TEST(EnvSwitches, TheCliPrintsTimingsFromTheEnvironment) {
    const fs::path out = fs::path(testing::TempDir()) / "lampa_env_timing.png";
    const std::string args = " render " + room() + " --size 32x24 -q -o " + out.string();
    const test::CommandResult r = test::runCommand((std::string("LAMPA_TIMING=1 ") + LAMPA_BINARY) + args);
    ASSERT_EQ(r.status, 0) << r.output;
    size_t at = 0;
    for (const char* line : {"lampa: timing: load+device ", "lampa: timing: upload ", "lampa: timing: render plan+record ",
                             "lampa: timing: render ", "lampa: timing: png "}) {
        const size_t found = r.output.find(line, at);
        EXPECT_NE(found, std::string::npos) << line << " missing or out of order in:\n" << r.output;
        if (found != std::string::npos) at = found;
    }
    const test::CommandResult quiet = test::runCommand((std::string("env -u LAMPA_TIMING ") + LAMPA_BINARY) + args);
    EXPECT_EQ(quiet.output.find("timing:"), std::string::npos) << quiet.output;
    fs::remove(out);
}

}  // namespace
}  // namespace lampa
