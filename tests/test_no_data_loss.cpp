// Outputs are never destructive (docs/reliability.md): every example of issue 11's "data loss and
// clobbering" list, through the CLI as a user runs it. Each test checks that the refused or failed run
// left every file exactly as it was, and no temporary behind.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "image/image.h"
#include "io/json_text.h"
#include "io/output_files.h"
#include "scene/state_json.h"
#include "io/utf8_text.h"
#include "test_support.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;
using test::runLampa;

using test::fileText;

class NoDataLoss : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lampa-no-data-loss-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        // The room with its buffer, so the loader reads two files.
        for (const char* f : {"room.gltf", "room.bin"})
            fs::copy_file(fs::path(LAMPA_SOURCE_DIR) / "scenes" / f, dir_ / f);
        scene_ = path("room.gltf");
        sceneBytes_ = fileText(scene_);
        binBytes_ = fileText(path("room.bin"));
    }
    void TearDown() override {
        // No temporary of a refused or failed run may be left in the folder.
        for (const auto& e : fs::recursive_directory_iterator(dir_))
            EXPECT_EQ(e.path().filename().string().find(".lampa-"), std::string::npos) << e.path();
        EXPECT_EQ(fileText(scene_), sceneBytes_) << "the scene was changed";
        EXPECT_EQ(fileText(path("room.bin")), binBytes_) << "the scene's buffer was changed";
        fs::remove_all(dir_);
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    // A small PNG rendered once, for compare.
    std::string png(const std::string& name) {
        const auto r = runLampa("render " + scene_ + " -o " + path(name) + " --size 16x16 -q");
        EXPECT_EQ(r.status, 0) << r.output;
        return path(name);
    }
    fs::path dir_;
    std::string scene_, sceneBytes_, binBytes_;
};

TEST_F(NoDataLoss, RenderRefusesToWriteOverItsScene) {
    const auto r = runLampa("render " + scene_ + " -o " + scene_ + " --size 16x16");
    EXPECT_EQ(r.status, 2) << r.output;  // a clash of two roles is exit 2 (issue 22)
    EXPECT_NE(r.output.find("is also an input"), std::string::npos) << r.output;
}

TEST_F(NoDataLoss, RenderRefusesToWriteOverAFileTheSceneNames) {
    // room.bin is read by the loader, not named on the command line.
    const auto r = runLampa("render " + scene_ + " -o " + path("room.bin") + " --size 16x16");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("room.bin"), std::string::npos) << r.output;
}

TEST_F(NoDataLoss, HardLinkAndSymlinkToTheInputAreTheInput) {
    fs::create_hard_link(scene_, path("hard.png"));
    fs::create_symlink("room.gltf", path("soft.png"));
    for (const char* out : {"hard.png", "soft.png"}) {
        const auto r = runLampa("render " + scene_ + " -o " + path(out) + " --size 16x16");
        EXPECT_EQ(r.status, 2) << out << ": " << r.output;
    }
    EXPECT_TRUE(fs::is_symlink(path("soft.png")));
}

TEST_F(NoDataLoss, ReferenceRefusesToWriteOverItsScene) {
    for (const std::string opt : {"-o ", "-o x.png --float ", "-o y.png --vertex-dump "}) {
        const auto r = runLampa("reference " + scene_ + " --size 16x16 " + opt + scene_);
        EXPECT_EQ(r.status, 2) << opt << r.output;
    }
    EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(NoDataLoss, CompareRefusesToWriteOverItsImages) {
    const std::string a = png("a.png"), b = png("b.png");
    const std::string aBytes = fileText(a), bBytes = fileText(b);
    EXPECT_EQ(runLampa("compare " + a + " " + b + " --diff " + a).status, 2);
    EXPECT_EQ(runLampa("compare " + a + " " + b + " --json " + b).status, 2);
    EXPECT_EQ(fileText(a), aBytes);
    EXPECT_EQ(fileText(b), bBytes);
}

TEST_F(NoDataLoss, DirectoriesAndSpecialFilesAreRefused) {
    fs::create_directories(path("empty-dir"));
    std::vector<std::string> outs = {path("empty-dir"), "/dev/null"};
    if (::geteuid() == 0) {  // what /dev/full is: a character device (1, 7)
        ASSERT_EQ(::mknod(path("full").c_str(), S_IFCHR | 0666, makedev(1, 7)), 0);
        outs.push_back(path("full"));
    }
    ::mkfifo(path("fifo").c_str(), 0666);
    outs.push_back(path("fifo"));
    for (const std::string& out : outs) {
        const auto r = runLampa("render " + scene_ + " -o " + out + " --size 16x16");
        EXPECT_EQ(r.status, 4) << out << ": " << r.output;
        EXPECT_NE(r.output.find(out), std::string::npos) << r.output;
    }
    EXPECT_TRUE(fs::is_directory(path("empty-dir")));
    EXPECT_TRUE(fs::is_empty(path("empty-dir")));
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
    if (::geteuid() == 0) {
        EXPECT_TRUE(fs::is_character_file(path("full")));
    }
    EXPECT_TRUE(fs::is_fifo(path("fifo")));
}

TEST_F(NoDataLoss, AFailedRunLeavesEveryOutputAsItWas) {
    // reference: the PNG would succeed, the float output cannot (its folder "missing" is a file): neither is
    // written, the old PNG stays.
    std::ofstream(path("r.png")) << "old";
    std::ofstream(path("missing")) << "a file, not a folder";
    auto r = runLampa("reference " + scene_ + " --size 16x16 -o " + path("r.png") + " --float " +
                      path("missing/f.bin"));
    EXPECT_EQ(r.status, 4) << r.output;
    EXPECT_EQ(fileText(path("r.png")), "old");
    r = runLampa("reference " + scene_ + " --size 16x16 -o " + path("r2.png") + " --vertex-dump " +
                 path("missing/v.tsv"));
    EXPECT_EQ(r.status, 4) << r.output;
    EXPECT_FALSE(fs::exists(path("r2.png")));
    // A missing folder on an output's way is made (the one rule of every command), and goes again when the run
    // fails: here the PNG's folders, when the float output cannot be written.
    r = runLampa("reference " + scene_ + " --size 16x16 -o " + path("made/deep/r.png") + " --float " +
                 path("missing/f.bin"));
    EXPECT_EQ(r.status, 4) << r.output;
    EXPECT_FALSE(fs::exists(path("made"))) << r.output;
    r = runLampa("reference " + scene_ + " --size 16x16 -o " + path("made/deep/r.png"));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::is_regular_file(path("made/deep/r.png"))) << r.output;
    // compare: the diff would succeed, the JSON cannot.
    const std::string a = png("a.png");
    r = runLampa("compare " + a + " " + a + " --diff " + path("d.png") + " --json " + path("missing/x.json"));
    EXPECT_EQ(r.status, 4) << r.output;
    EXPECT_FALSE(fs::exists(path("d.png")));
    // render with a bad scene: the earlier output is not removed.
    std::ofstream(path("keep.png")) << "old";
    r = runLampa("render " + path("nope.gltf") + " -o " + path("keep.png"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_EQ(fileText(path("keep.png")), "old");
}

// A suite whose outputs fail leaves no folder it made: --out (and its parents) go again, in scene and trace
// mode; a folder that was there stays (io/created_folders.h).
TEST_F(NoDataLoss, AFailedSuiteLeavesNoFolderItMade) {
    fs::create_directories(path("g"));
    std::ofstream(path("missing")) << "a file, not a folder";  // so "missing/j.xml" cannot be written
    auto r = runLampa("compare " + path("nope.gltf") + " --golden " + path("g") + " --out " + path("new/out") +
                      " --junit " + path("missing/j.xml"));
    EXPECT_EQ(r.status, 4) << r.output;
    EXPECT_FALSE(fs::exists(path("new"))) << r.output;
    r = runLampa("compare " + path("nope.trace") + " --frames 0 --out " + path("new/out"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_FALSE(fs::exists(path("new"))) << r.output;
    fs::create_directories(path("was"));
    r = runLampa("compare " + path("nope.gltf") + " --golden " + path("g") + " --out " + path("was") + " --junit " +
                 path("missing/j.xml"));
    EXPECT_EQ(r.status, 4) << r.output;
    EXPECT_TRUE(fs::is_directory(path("was")));
}

TEST_F(NoDataLoss, TwoOutputsNamingOneFileAreRefused) {
    const std::string a = png("a.png");
    const auto r = runLampa("compare " + a + " " + a + " --diff " + path("same") + " --json " + path("same"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--diff"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--json"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("same")));
}

TEST_F(NoDataLoss, ASymlinkedOutputIsWrittenThroughAndStaysALink) {
    std::ofstream(path("target.png")) << "old";
    fs::create_symlink("target.png", path("link.png"));
    const auto r = runLampa("render " + scene_ + " -o " + path("link.png") + " --size 16x16 -q");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::is_symlink(path("link.png")));
    EXPECT_EQ(readPng(path("target.png")).width, 16);
}

// Ill-formed UTF-8 as lampa's writers replace it: one U+FFFD per maximal subpart (Unicode §3.9), so the
// character after a bad byte is never lost, and the same as nlohmann's error_handler_t::replace, so JSON,
// XML and PNG text agree (io/utf8_text.h).
TEST_F(NoDataLoss, IllFormedUtf8IsReplacedByMaximalSubparts) {
    const std::string r = "\xEF\xBF\xBD";
    const std::pair<std::string, std::string> cases[] = {
        {"plain K\xC3\xBC" "che \xF0\x9F\x92\xA1", "plain K\xC3\xBC" "che \xF0\x9F\x92\xA1"},  // kept
        {"\xFF" "a", r + "a"},                     // not a lead byte
        {"\xE2\x82" "A", r + "A"},                 // truncated: one subpart, the A kept
        {"\xE2" "AB", r + "AB"},
        {"\xC0\xAF", r + r},                       // overlong '/': C0 never starts a sequence
        {"\xE0\x80\xAF", r + r + r},               // overlong: E0 needs A0..BF next
        {"\xED\xA0\x80" "x", r + r + r + "x"},     // a lone surrogate (CESU-8)
        {"\xF4\x90\x80\x80", r + r + r + r},       // past U+10FFFF
        {"\xF0\x9F\x92", r},                       // truncated at the end
        {"\x80\x80", r + r},                       // lone continuations
    };
    for (const auto& [in, expected] : cases) {
        EXPECT_EQ(toValidUtf8(in), expected) << in;
        EXPECT_EQ(isValidUtf8(in), in == expected) << in;
        // nlohmann's replacement, read back, is the same string.
        const JsonText t = jsonText(nlohmann::json{{"k", in}}, -1);
        EXPECT_EQ(nlohmann::json::parse(t.text)["k"], expected) << in;
        EXPECT_EQ(t.replacedStrings, in == expected ? 0u : 1u) << in;
    }
    // Keys count too, at any depth; valid documents are exactly dump().
    const nlohmann::json doc = {{"a\xFF", {1, {{"b", "\xC3"}}, "ok"}}, {"fine", "\xE2\x82\xAC"}};
    EXPECT_EQ(jsonText(doc, 2).replacedStrings, 2u);
    const nlohmann::json valid = {{"fine", "\xE2\x82\xAC"}, {"n", {1, 2.5, nullptr}}};
    EXPECT_EQ(jsonText(valid, 2).text, valid.dump(2));
    EXPECT_EQ(jsonText(valid, 2).replacedStrings, 0u);
}

// A path that is not UTF-8 (a Linux file name may hold any bytes) reaches JSON outputs: the run still writes
// every file, each ill-formed sequence as U+FFFD, and says so on stderr (io/json_text.h). Before, dump()
// threw type_error.316 after all the work: exit 70, no results.json, no report.
TEST_F(NoDataLoss, PathsThatAreNotUtf8StillGiveEveryOutput) {
    Image img;
    img.width = img.height = 2;
    img.rgba.assign(16, 255);
    const std::string a = path("\xFF" "a.png"), b = path("b.png"), shown = path("\xEF\xBF\xBD" "a.png");
    writePng(a, img);
    writePng(b, img);
    auto r = runLampa("compare '" + a + "' " + b + " --json " + path("c.json"));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(nlohmann::json::parse(fileText(path("c.json")))["a"], shown);
    EXPECT_NE(r.output.find("lampa: note: " + path("c.json") + ": 1 string(s) held invalid UTF-8, replaced by U+FFFD"),
              std::string::npos) << r.output;
    // Scene mode: a scene that is not there (an error case, nothing drawn) under a name that is not UTF-8.
    r = runLampa("compare '" + path("\xFF" "x.gltf") + "' --golden " + path("g") + " --update-golden --out " +
                 path("out") + " --junit " + path("j.xml"));
    EXPECT_EQ(r.status, 2) << r.output;
    const nlohmann::json results = nlohmann::json::parse(fileText(path("out/results.json")));
    EXPECT_EQ(results["cases"][0]["scene"], path("\xEF\xBF\xBD" "x.gltf"));
    EXPECT_NE(r.output.find("lampa: note: " + path("out/results.json") + ": 2 string(s) held invalid UTF-8"),
              std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_regular_file(path("out/report.html")));
    EXPECT_NE(fileText(path("j.xml")).find(path("\xEF\xBF\xBD" "x.gltf")), std::string::npos);
    // A state file (the viewer's screenshot writes the scene path in it) the same way.
    ::testing::internal::CaptureStderr();
    writeStateFile(path("s.json"), nlohmann::json{{"info", {{"scene", "\xFF.gltf"}}}});
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(nlohmann::json::parse(fileText(path("s.json")))["info"]["scene"], "\xEF\xBF\xBD.gltf");
    EXPECT_NE(err.find(path("s.json") + ": 1 string(s) held invalid UTF-8"), std::string::npos) << err;
}

// The library contract itself: nothing reaches a path before commit(), and a destroyed OutputFiles
// removes its temporaries.
TEST_F(NoDataLoss, OutputFilesWritesNothingBeforeCommit) {
    {
        OutputFiles out;
        out.write(path("one.txt"), std::string_view("1"));
        out.write(path("two.txt"), std::string_view("2"));
        EXPECT_FALSE(fs::exists(path("one.txt")));
    }
    EXPECT_FALSE(fs::exists(path("one.txt")));
    EXPECT_FALSE(fs::exists(path("two.txt")));
    OutputFiles out;
    out.write(path("one.txt"), std::string_view("1"));
    out.write(path("two.txt"), std::string_view("2"));
    out.commit();
    EXPECT_EQ(fileText(path("one.txt")), "1");
    EXPECT_EQ(fileText(path("two.txt")), "2");
}

}  // namespace
}  // namespace lampa
