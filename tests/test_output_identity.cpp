// Issue 22, items 1 and 2 (docs/reliability.md, "Outputs checked by identity", "Names from inputs are data"):
// every output of a run is checked against every input and every other output by device and inode before
// any work (a clash is exit 2 naming both roles), case and file names are unique by construction, and a
// name from a file never leaves the folder it was meant for. Each test leaves every file it did not ask for
// as it was.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "compare/case_list.h"
#include "io/error.h"
#include "io/file_names.h"
#include "io/output_files.h"
#include "test_support.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;
using test::runLampa;

using test::fileText;

class OutputIdentity : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lampa-identity-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        for (const char* f : {"room.gltf", "room.bin"})
            fs::copy_file(fs::path(LAMPA_SOURCE_DIR) / "scenes" / f, dir_ / f);
    }
    void TearDown() override {
        for (const auto& e : fs::recursive_directory_iterator(dir_))
            EXPECT_EQ(e.path().filename().string().find(".lampa-"), std::string::npos) << e.path();
        fs::remove_all(dir_);
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }
    // The room with its three cameras (and their nodes) renamed: room-named.gltf beside room.bin.
    std::string roomWithCameras(const std::vector<std::string>& names) const {
        nlohmann::json doc = nlohmann::json::parse(fileText(path("room.gltf")));
        for (auto& n : doc["nodes"])
            if (n.contains("camera")) n["name"] = names.at(n["camera"].get<size_t>());
        for (size_t i = 0; i < doc["cameras"].size(); ++i) doc["cameras"][i]["name"] = names.at(i);
        std::ofstream(path("room-named.gltf")) << doc.dump();
        return path("room-named.gltf");
    }
    fs::path dir_;
};

// ---- 1. Outputs checked by identity ------------------------------------------------------------------

TEST_F(OutputIdentity, AViewsFileCannotNameItselfAsAnOutput) {
    const std::string views = R"([{"scene": "room.gltf", "output": "a.png", "size": [8, 8]},
                                  {"scene": "room.gltf", "output": "views.json", "size": [8, 8]}])";
    write("views.json", views);
    const auto r = runLampa("render --views " + path("views.json") + " -q");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("[1] output"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("the views file"), std::string::npos) << r.output;
    EXPECT_EQ(fileText(path("views.json")), views);
    EXPECT_FALSE(fs::exists(path("a.png")));
}

TEST_F(OutputIdentity, TwoViewsWritingHardLinksOfOneFileAreRefused) {
    write("one.png", "old");
    fs::create_hard_link(path("one.png"), path("two.png"));
    write("views.json", R"([{"scene": "room.gltf", "output": "one.png", "size": [8, 8]},
                            {"scene": "room.gltf", "output": "two.png", "size": [8, 8]}])");
    const auto r = runLampa("render --views " + path("views.json") + " -q");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("two.png"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("one.png"), std::string::npos) << r.output;
    EXPECT_EQ(fileText(path("one.png")), "old");
    EXPECT_EQ(fs::hard_link_count(path("one.png")), 2u);
}

TEST_F(OutputIdentity, AnOutputThatIsAnInputIsExit2NamingBothRoles) {
    const auto r = runLampa("render " + path("room.gltf") + " -o " + path("room.gltf") + " --size 8x8");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("-o "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("the scene"), std::string::npos) << r.output;
}

// A golden that is also the --junit file: judged (the golden is an input) or updated (two outputs), the
// run is refused before anything is drawn and the golden keeps its bytes.
TEST_F(OutputIdentity, AGoldenNamedAsTheJunitFileIsRefused) {
    fs::create_directories(path("goldens"));
    auto r = runLampa("compare " + path("room.gltf") + " --camera door --size 8x8 --golden " + path("goldens") +
                      " --update-golden --out " + path("out1"));
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string golden = path("goldens/room-s0-door.png");
    const std::string bytes = fileText(golden);
    ASSERT_FALSE(bytes.empty());
    for (const char* update : {"", " --update-golden"}) {
        r = runLampa("compare " + path("room.gltf") + " --camera door --size 8x8 --golden " + path("goldens") + update +
                     " --out " + path("out2") + " --junit " + golden);
        EXPECT_EQ(r.status, 2) << update << ": " << r.output;
        EXPECT_NE(r.output.find("--junit"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("golden of case room-s0-door"), std::string::npos) << r.output;
        EXPECT_EQ(fileText(golden), bytes) << update;
        EXPECT_FALSE(fs::exists(path("out2/room-s0-door/lampa.png"))) << "drawn before the check";
    }
}

// Trace mode: the trace is an input of the whole run, the --junit file one of its outputs.
TEST_F(OutputIdentity, TheTraceCannotBeTheJunitFile) {
    fs::copy_file(fs::path(LAMPA_SOURCE_DIR) / "tests/fuzz/seeds/trace/values.trace", path("p.trace"));
    const std::string bytes = fileText(path("p.trace"));
    const auto r = runLampa("compare " + path("p.trace") + " --out " + path("out") + " --junit " + path("p.trace"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--junit"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("the trace"), std::string::npos) << r.output;
    EXPECT_EQ(fileText(path("p.trace")), bytes);
}

TEST_F(OutputIdentity, OutputFilesChecksInputsAddedAfterTheOutputs) {
    write("in.txt", "keep");
    fs::create_hard_link(path("in.txt"), path("link.txt"));
    OutputFiles out;
    out.declare(path("link.txt"), "--json");
    EXPECT_THROW(out.addInput(path("in.txt"), "the scene"), OutputClash);
    EXPECT_EQ(fileText(path("in.txt")), "keep");
}

// ---- 2. Names from inputs are data, never paths ----------------------------------------------------------

TEST(FileNames, AComponentIsNeverSpecialNorASeparatorNorLong) {
    EXPECT_EQ(fileNameComponent(".."), "_.");
    EXPECT_EQ(fileNameComponent("."), "_");
    EXPECT_EQ(fileNameComponent(""), "unnamed");
    EXPECT_EQ(fileNameComponent("a/b\\c"), "a_b_c");
    EXPECT_EQ(fileNameComponent(std::string("a\0b", 3)), "a_b");
    EXPECT_EQ(fileNameComponent(".hidden"), "_hidden");
    EXPECT_EQ(fileNameComponent("Tür"), "T__r");  // UTF-8 bytes are not kept: names stay ASCII
    EXPECT_EQ(fileNameComponent(std::string(1000, 'x')).size(), kMaxNameComponent);
    EXPECT_EQ(fileNameComponent("door-2.left_x"), "door-2.left_x");
}

TEST(FileNames, UniqueNamesAreUniqueAfterEverySuffix) {
    UniqueNames u;
    u.reserve("x-c1");
    EXPECT_EQ(u.take("x", "-c0").name, "x");
    const auto second = u.take("x", "-c1");  // "x-c1" is reserved: counted on
    EXPECT_EQ(second.name, "x-c1-2");
    EXPECT_TRUE(second.renamed);
    EXPECT_EQ(u.take("x-c1-2", "-c3").name, "x-c1-2-c3");
    // Many takes of one name stay linear and distinct.
    std::set<std::string> seen;
    for (int i = 0; i < 10000; ++i) EXPECT_TRUE(seen.insert(u.take("y", "-c").name).second);
}

TEST(CaseNames, CollisionsAfterDeduplicationAreResolved) {
    // Cameras "x", "x" and "x-c1" of one scene: the repeats take -c<index>, and "x-c1" is a camera's own name.
    std::vector<compare::CaseKey> keys;
    for (int i = 0; i < 3; ++i) keys.push_back({"room.gltf", 0, i, i == 2 ? "x-c1" : "x", std::nullopt});
    std::vector<std::string> notes;
    const std::vector<std::string> names = compare::stableCaseNames(keys, &notes);
    EXPECT_EQ(names[2], "room-s0-x-c1");  // its own name kept
    EXPECT_EQ(names[0], "room-s0-x-c0");
    EXPECT_EQ(names[1], "room-s0-x-c1-2");
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("room-s0-x-c1-2"), std::string::npos) << notes[0];
    // Deterministic: the same list gives the same names.
    EXPECT_EQ(compare::stableCaseNames(keys), names);
    // The longest name any key can give is still one file-name component (docs/schema: at most 255).
    const std::string huge(1000, 'n');
    std::vector<compare::CaseKey> longKeys(2, compare::CaseKey{huge + ".gltf", 1 << 30, 1 << 30, huge, 1 << 30});
    longKeys[1].cameraIndex = (1 << 30) - 1;
    for (const std::string& n : compare::stableCaseNames(longKeys)) EXPECT_LE(n.size(), 255u) << n;
    // A camera called ".." is a name, not a folder.
    const compare::CaseKey dots{"room.gltf", 0, 0, "..", std::nullopt};
    EXPECT_EQ(compare::stableCaseName(dots).find('/'), std::string::npos);
}

TEST_F(OutputIdentity, CameraNamesStayInThePatternsFolder) {
    const std::string scene = roomWithCameras({"..", "x", "x"});
    fs::create_directories(path("shots"));
    const auto r = runLampa("render " + scene + " --camera all -o " + path("shots/{camera}") + " --size 8x8 -q");
    ASSERT_EQ(r.status, 0) << r.output;
    std::set<std::string> files;
    for (const auto& e : fs::directory_iterator(path("shots"))) files.insert(e.path().filename().string());
    EXPECT_EQ(files, (std::set<std::string>{"_.", "x", "x-c2"}));
    EXPECT_NE(r.output.find("x-c2"), std::string::npos) << "the rename is reported: " << r.output;
    EXPECT_TRUE(fs::is_regular_file(path("shots/_.")));
}

TEST_F(OutputIdentity, CamerasWhoseNamesCollideAfterDeduplicationGetTheirOwnGoldens) {
    const std::string scene = roomWithCameras({"x", "x", "x-c1"});
    const auto r = runLampa("compare " + scene + " --camera all --size 8x8 --golden " + path("g") +
                            " --update-golden --out " + path("out"));
    ASSERT_EQ(r.status, 0) << r.output;
    std::set<std::string> goldens;
    for (const auto& e : fs::directory_iterator(path("g"))) goldens.insert(e.path().filename().string());
    EXPECT_EQ(goldens, (std::set<std::string>{"room-named-s0-x-c0.png", "room-named-s0-x-c1.png",
                                              "room-named-s0-x-c1-2.png"}));
    const nlohmann::json results = nlohmann::json::parse(fileText(path("out/results.json")));
    EXPECT_EQ(results["cases"].size(), 3u);
}

// ---- 4 (the views part). Linear checks; every missing scene before any drawing ---------------------------

TEST_F(OutputIdentity, EveryMissingSceneOfAViewsFileIsReportedBeforeRendering) {
    // 20,000 views: the old output check compared each output with every earlier one (quadratic: minutes);
    // now every scene is checked first and the run stops at once, naming both missing scenes.
    nlohmann::json views = nlohmann::json::array();
    for (int i = 0; i < 20000; ++i) views.push_back({{"scene", "room.gltf"}, {"output", "v" + std::to_string(i) + ".png"}});
    views[3]["scene"] = "gone-a.gltf";
    views[19999]["scene"] = "gone-b.gltf";
    write("views.json", views.dump());
    const auto r = runLampa("render --views " + path("views.json"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("[3].scene"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("gone-b.gltf"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("v0.png")));
}

TEST_F(OutputIdentity, ANulInsideAViewsPathIsBadInputNamingTheField) {
    for (const char* field : {"scene", "output", "state"}) {
        nlohmann::json v = {{"scene", "room.gltf"}, {"output", "a.png"}};
        v[field] = std::string("room.gltf\0.png", 14);
        write("views.json", nlohmann::json::array({v}).dump());
        const auto r = runLampa("render --views " + path("views.json") + " -q");
        EXPECT_EQ(r.status, 2) << field << ": " << r.output;
        EXPECT_NE(r.output.find(std::string("[0].") + field), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("NUL"), std::string::npos) << r.output;
    }
    EXPECT_FALSE(fs::exists(path("a.png")));
}

}  // namespace
}  // namespace lampa
