// The JSON contract of `lampa compare` (docs/ci.md): every results.json and two-PNG JSON that the modes write
// validates against docs/schema/compare-*.schema.json (all keys required, none extra), and the schema files
// are the ones tools/ci_contract/make_compare_schemas.py writes. python3-jsonschema does the validating.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace lampa::test {
namespace {

namespace fs = std::filesystem;

const std::string kSource = LAMPA_SOURCE_DIR;

CommandResult validate(const std::string& schema, const std::string& file) {
    return runCommand("python3 '" + kSource + "/tools/ci_contract/validate_json.py' '" + kSource + "/docs/schema/" + schema +
                      "' '" + file + "'");
}

bool haveJsonschema(std::string* why) {
    if (runCommand("python3 -c 'import jsonschema'").status == 0) return true;
    *why = "python3-jsonschema not installed";
    return false;
}

TEST(CompareSchema, EveryModeWritesWhatTheSchemaSays) {
    std::string why;
    if (!haveJsonschema(&why)) {
        if (underCi()) FAIL() << why << " (CI=true)";
        GTEST_SKIP() << "skipped: " << why;
    }
    ASSERT_EQ(runCommand("python3 '" + kSource + "/tools/ci_contract/make_compare_schemas.py' --check").status, 0)
        << "docs/schema/compare-*.schema.json are stale: run tools/ci_contract/make_compare_schemas.py";
    const fs::path dir = fs::temp_directory_path() / ("lampa-schema-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string d = dir.string(), cull = kSource + "/scenes/demo_cull.gltf",
                      atten = kSource + "/scenes/demo_attenuation.gltf";
    // Reference mode with an error case (a missing scene), every scene of a file, float comparison.
    EXPECT_EQ(runLampa("compare '" + cull + "' '" + d + "/missing.gltf' --scene all --float --size 32x24 --out '" + d +
                       "/ref'").status, 2);
    // Golden mode: written, then judged (one golden removed: a failure naming it).
    EXPECT_EQ(runLampa("compare '" + cull + "' '" + atten + "' --size 32x24 --golden '" + d + "/g' --update-golden --out '" +
                       d + "/g1'").status, 0);
    for (const auto& e : fs::directory_iterator(d + "/g")) {
        fs::remove(e.path());
        break;
    }
    EXPECT_EQ(runLampa("compare '" + cull + "' '" + atten + "' --size 32x24 --golden '" + d + "/g' --out '" + d + "/g2'")
                  .status, 1);
    // A shard, warn levels, one convention.
    EXPECT_EQ(runLampa("compare '" + cull + "' '" + atten + "' --size 32x24 --shard 2/2 --convention gl --tolerance 2 "
                       "--warn-tolerance 1 --out '" + d + "/s'").status, 0);
    for (const char* run : {"ref", "g1", "g2", "s"}) {
        const auto v = validate("compare-results.schema.json", d + "/" + run + "/results.json");
        EXPECT_EQ(v.status, 0) << run << ":\n" << v.output;
    }
    // Two PNGs, identical and different.
    const std::string a = d + "/a.png", b = d + "/b.png";
    ASSERT_EQ(runLampa("render '" + cull + "' -o '" + a + "' --size 32x24 -q").status, 0);
    ASSERT_EQ(runLampa("reference '" + atten + "' -o '" + b + "' --size 32x24").status, 0);
    EXPECT_EQ(runLampa("compare '" + a + "' '" + a + "' --json '" + d + "/same.json'").status, 0);
    EXPECT_EQ(runLampa("compare '" + a + "' '" + b + "' --json '" + d + "/diff.json'").status, 1);
    for (const char* j : {"same.json", "diff.json"}) {
        const auto v = validate("compare-image.schema.json", d + "/" + j);
        EXPECT_EQ(v.status, 0) << j << ":\n" << v.output;
    }

    // The schema can fail: a key dropped, a key added, a sentinel instead of null.
    nlohmann::json doc = nlohmann::json::parse(std::ifstream(d + "/ref/results.json"));
    const auto rejects = [&](const nlohmann::json& bad, const char* what) {
        std::ofstream(d + "/bad.json") << bad.dump();
        EXPECT_EQ(validate("compare-results.schema.json", d + "/bad.json").status, 1) << what;
    };
    nlohmann::json bad = doc;
    bad["cases"][0].erase("vsGl");
    rejects(bad, "a case without vsGl");
    bad = doc;
    bad["cases"][0]["extra"] = 1;
    rejects(bad, "an unknown key");
    bad = doc;
    bad["cases"][0]["cameraIndex"] = -1;
    rejects(bad, "a -1 sentinel");
    fs::remove_all(dir);
}

}  // namespace
}  // namespace lampa::test
