// Issue 11's "wrong answers" and "hangs" at the command line: argument edges, special files where a file
// is read, PNGs that lie about their size, names that PNG text cannot hold.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "image/image.h"
#include "test_support.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;
using test::runCommand;
using test::runLampa;

class CliEdges : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lampa-cli-edges-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    std::string room() const { return std::string(LAMPA_SOURCE_DIR) + "/scenes/room.gltf"; }
    fs::path dir_;
};

TEST_F(CliEdges, SizesOutsideTheRangeOrNotDecimalAreRefused) {
    for (const char* s : {"4294967297x16", "16x4294967297", "0x16", "-16x16", "+16x16", " 16x16", "16x16x", "16 x16",
                          "16x", "x16", "0x10x10", "1e3x16", "16385x16"}) {
        const auto r = runLampa("render " + room() + " -o " + path("a.png") + " --size '" + s + "'");
        EXPECT_EQ(r.status, 2) << s << ": " << r.output;
        EXPECT_NE(r.output.find("--size"), std::string::npos) << r.output;
    }
    EXPECT_FALSE(fs::exists(path("a.png")));
}

TEST_F(CliEdges, ASizeOverTheMemoryBudgetIsRefusedWithTheNumbers) {
    auto r = runLampa("render " + room() + " -o " + path("a.png") + " --size 16384x16384");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("MiB"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("LAMPA_MAX_IMAGE_MEMORY"), std::string::npos) << r.output;
    r = runLampa("reference " + room() + " -o " + path("a.png") + " --size 16384x16384");
    EXPECT_EQ(r.status, 2) << r.output;
    // The budget is the user's to set: a small one refuses a small image.
    r = runCommand("LAMPA_MAX_IMAGE_MEMORY=1000 " + std::string(LAMPA_BINARY) + " render " + room() + " -o " +
                   path("a.png") + " --size 16x16");
    EXPECT_EQ(r.status, 2) << r.output;
    r = runCommand("LAMPA_MAX_IMAGE_MEMORY=-5 " + std::string(LAMPA_BINARY) + " render " + room() + " -o " +
                   path("a.png") + " --size 16x16");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_FALSE(fs::exists(path("a.png")));
}

TEST_F(CliEdges, BackgroundsThatAreNotColoursAreRefused) {
    for (const char* b : {"#-1-1-1", "#+f+f+f", "# 1 1 1", "#12345", "#1234567", "#gg0000", " 0.5,0,0", "nan,0,0",
                          "inf,0,0", "0x1,0,0", "1.5,0,0", "-0.1,0,0", "0,0", "0,0,0,0,0", "0,,0", "+0.5,0,0"}) {
        const auto r = runLampa("render " + room() + " -o " + path("a.png") + " --size 8x8 --background '" + b + "'");
        EXPECT_EQ(r.status, 2) << b << ": " << r.output;
    }
    const auto ok = runLampa("render " + room() + " -o " + path("a.png") + " --size 8x8 -q --background '#FF8000'");
    ASSERT_EQ(ok.status, 0) << ok.output;
}

TEST_F(CliEdges, MaxFractionIsAFiniteFractionOrAPercentage) {
    ASSERT_EQ(runLampa("render " + room() + " -o " + path("a.png") + " --size 8x8 -q").status, 0);
    const std::string a = path("a.png");
    for (const char* f : {"nan", "inf", "-0.1", "1.5", "101%", "abc", "", "0.5%%"}) {
        const auto r = runLampa("compare " + a + " " + a + " --max-fraction '" + f + "'");
        EXPECT_EQ(r.status, 2) << f << ": " << r.output;
    }
    for (const char* f : {"0", "1", "0.5", "50%", "0.1%"}) {
        const auto r = runLampa("compare " + a + " " + a + " --max-fraction '" + f + "'");
        EXPECT_EQ(r.status, 0) << f << ": " << r.output;
    }
}

TEST_F(CliEdges, StateFilesThatAreNotRegularFilesAreRefusedWithoutBlocking) {
    ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0666), 0);
    fs::create_directories(path("dir"));
    for (const std::string cmd : {"render", "reference"})
        for (const std::string& state : {path("fifo"), path("dir"), std::string("/dev/zero")}) {
            const auto t0 = std::chrono::steady_clock::now();
            // timeout: a regression (blocking on the FIFO) fails instead of hanging the suite.
            const auto r = runCommand("timeout 30 " + std::string(LAMPA_BINARY) + " " + cmd + " " + room() + " -o " +
                                      path("a.png") + " --size 8x8 --state " + state);
            EXPECT_EQ(r.status, 2) << cmd << " " << state << ": " << r.output;
            EXPECT_NE(r.output.find("not a regular file"), std::string::npos) << r.output;
            EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(20));
        }
}

TEST_F(CliEdges, DeeplyNestedStateFileIsRefused) {
    std::ofstream(path("deep.json")) << std::string(200000, '[') << std::string(200000, ']');
    const auto r = runLampa("render " + room() + " -o " + path("a.png") + " --size 8x8 --state " + path("deep.json"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("deeper"), std::string::npos) << r.output;
}

void put32(std::vector<uint8_t>& out, uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) out.push_back(uint8_t(v >> s));
}
void chunk(std::vector<uint8_t>& out, const char* type, const std::vector<uint8_t>& data) {
    put32(out, uint32_t(data.size()));
    const size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data.begin(), data.end());
    put32(out, uint32_t(crc32(0, out.data() + start, uInt(out.size() - start))));
}

TEST_F(CliEdges, APngWhoseHeaderClaimsMoreThanItsDataIsRefusedBeforeAllocating) {
    // 30000x30000 (issue 11's example) is over the pixel limit; 16000x16000 is within it, and 100-odd bytes
    // claiming it must not make the reader allocate 1 GB. Under a 1 GB address space limit an allocation
    // from the header would fail as "out of memory" (exit 70) instead.
    std::vector<uint8_t> f = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::vector<uint8_t> ihdr;
    put32(ihdr, 16000);
    put32(ihdr, 16000);
    ihdr.insert(ihdr.end(), {8, 6, 0, 0, 0});
    chunk(f, "IHDR", ihdr);
    chunk(f, "IDAT", {0x78, 0x01, 0x01, 0x00, 0x00, 0xff, 0xff});
    chunk(f, "IEND", {});
    std::ofstream(path("huge.png"), std::ios::binary).write(reinterpret_cast<const char*>(f.data()), f.size());
    // ASan reserves terabytes of address space for its shadow: no address limit under tools/check_sanitize.sh.
    const std::string limit = std::getenv("LAMPA_SANITIZED") ? "" : "ulimit -v 1000000; ";
    const auto r = runCommand(limit + std::string(LAMPA_BINARY) + " compare " + path("huge.png") +
                              " " + path("huge.png"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("cannot hold"), std::string::npos) << r.output;
    // And the pixel limit, for a file that could hold it.
    const auto p = runCommand("LAMPA_MAX_IMAGE_PIXELS=100 " + std::string(LAMPA_BINARY) + " compare " +
                              path("huge.png") + " " + path("huge.png"));
    EXPECT_EQ(p.status, 2) << p.output;
    EXPECT_NE(p.output.find("LAMPA_MAX_IMAGE_PIXELS"), std::string::npos) << p.output;
}

TEST_F(CliEdges, ComparedPngsThatAreNotRegularFilesAreRefused) {
    ASSERT_EQ(::mkfifo(path("fifo.png").c_str(), 0666), 0);
    const auto r = runCommand("timeout 30 " + std::string(LAMPA_BINARY) + " compare " + path("fifo.png") + " " +
                              path("fifo.png"));
    EXPECT_EQ(r.status, 2) << r.output;
}

// A scene of one triangle (data: buffer) whose camera has the given JSON-escaped name.
std::string triangleScene(const std::string& cameraNameJson) {
    // 3 positions (float32 x3): (-1,-1,0) (1,-1,0) (0,1,0), base64 of the 36 bytes.
    const std::string b64 = "AACAvwAAgL8AAAAAAACAPwAAgL8AAAAAAAAAAAAAgD8AAAAA";
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1]}],
 "nodes":[{"mesh":0},{"camera":0,"translation":[0,0,3]}],
 "cameras":[{"name":)" + cameraNameJson + R"(,"type":"perspective","perspective":{"yfov":0.8,"znear":0.1}}],
 "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]}],
 "bufferViews":[{"buffer":0,"byteLength":36}],
 "buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" + b64 + R"("}]})";
}

TEST_F(CliEdges, CameraNamesThatPngTextCannotHoldStillMakeAValidPng) {
    const struct {
        const char* json;
        std::string expected;
    } cases[] = {
        {R"("a\u0000b")", "a\xEF\xBF\xBD" "b"},           // NUL: not text; replaced by U+FFFD
        {R"("K\u00fcche")", "K\xC3\xBC" "che"},            // UTF-8 kept as UTF-8 (iTXt)
        {R"("tab\there")", "tab\xEF\xBF\xBDhere"},         // control character
        {R"("plain")", "plain"},                           // ASCII stays tEXt
    };
    for (const auto& c : cases) {
        std::ofstream(path("s.gltf")) << triangleScene(c.json);
        const auto r = runLampa("render " + path("s.gltf") + " -o " + path("s.png") + " --size 16x16 -q");
        ASSERT_EQ(r.status, 0) << c.json << ": " << r.output;
        TextChunks text;
        ASSERT_NO_THROW(readPng(path("s.png"), &text)) << c.json;
        std::string camera;
        for (const auto& [k, v] : text)
            if (k == "Camera") camera = v;
        EXPECT_EQ(camera, c.expected) << c.json;
    }
}

}  // namespace
}  // namespace lampa
