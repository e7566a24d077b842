// report.html in a real browser (issue 9 item 6): headless Chromium (Debian `chromium`, installed by
// tools/setup.sh) loads the report from disk, runs its inline script, and the DOM it dumps shows that the
// summary table lists every case of results.json, the "failures only" filter hides exactly the passing
// cases, sorting by differing pixels orders the rows, and the A/B image flips. Skipped without chromium,
// a failure under CI=true.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;

using test::fileText;

// What the appended probe script found, as JSON it writes into <pre id="probe">.
const char* const kProbe = R"(<script>
(function(){
 var out={};
 var rows=function(){return [].slice.call(document.querySelectorAll('#summary tbody tr'));};
 out.cases=rows().map(function(r){return r.cells[0].textContent;});
 show('bad');
 out.visibleBad=rows().filter(function(r){return r.style.display!='none';}).map(function(r){return r.cells[0].textContent;});
 out.visibleCardsBad=[].slice.call(document.querySelectorAll('.case')).filter(function(e){return e.style.display!='none';}).length;
 show('all');
 document.querySelector('#summary th[data-k="2"]').click();
 out.sortedByDiffering=rows().map(function(r){return r.cells[2].textContent;});
 var img=document.querySelector('img[data-a]');
 out.flipBefore=img?img.getAttribute('src'):null;
 if(img) img.click();
 out.flipAfter=img?img.getAttribute('src'):null;
 out.flipB=img?img.dataset.b:null;
 var slider=document.querySelector('.onion input');
 out.onionBefore=slider?slider.parentNode.querySelector('img.top').style.opacity:null;
 if(slider){slider.value=100;slider.dispatchEvent(new Event('input'));}
 out.onionAfter=slider?slider.parentNode.querySelector('img.top').style.opacity:null;
 var pre=document.createElement('pre');pre.id='probe';pre.textContent=JSON.stringify(out);document.body.appendChild(pre);
})();
</script>)";

class ReportBrowser : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lampa-browser-" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        if (!HasFailure()) fs::remove_all(dir_);
    }
    fs::path dir_;
};

TEST_F(ReportBrowser, ChromiumShowsEveryCaseFiltersSortsAndFlips) {
    if (test::runCommand("command -v chromium").status != 0) {
        if (test::underCi()) FAIL() << "chromium is missing (tools/setup.sh installs it)";
        GTEST_SKIP() << "skipped: chromium not installed";
    }
    // A suite with every status: 3 passes, 1 failure (a golden of another scene), 1 error (a broken file).
    const std::string src = LAMPA_SOURCE_DIR;
    const fs::path bad = dir_ / "broken.gltf";
    std::ofstream(bad) << R"({"asset":{"version":"2.0"},"meshes":[{"primitives":[{"attributes":{"POSITION":7}}]}],)"
                          R"("nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})";
    const std::string suite = src + "/scenes/demo_cull.gltf " + bad.string() + " --scene all --size 48x32 --golden " +
                              (dir_ / "golden").string();
    ASSERT_EQ(test::runLampa("compare " + suite + " --update-golden --out " + (dir_ / "u").string()).status, 2);
    fs::copy_file(dir_ / "golden" / "demo_cull-s2-main.png", dir_ / "golden" / "demo_cull-s1-main.png",
                  fs::copy_options::overwrite_existing);
    const test::CommandResult run = test::runLampa("compare " + suite + " --out " + (dir_ / "out").string());
    ASSERT_EQ(run.status, 2) << run.output;  // the error case decides the exit code

    const nlohmann::json results = nlohmann::json::parse(fileText(dir_ / "out" / "results.json"));
    std::set<std::string> all, bad_;
    for (const auto& c : results.at("cases")) {
        all.insert(c.at("name").get<std::string>());
        if (c.at("status") != "pass") bad_.insert(c.at("name").get<std::string>());
    }
    ASSERT_EQ(all.size(), 5u);
    ASSERT_EQ(bad_.size(), 2u);

    // The report as written, with the probe after its own script.
    std::string html = fileText(dir_ / "out" / "report.html");
    const size_t end = html.rfind("</body>");
    ASSERT_NE(end, std::string::npos);
    html.insert(end, kProbe);
    std::ofstream(dir_ / "out" / "probe.html") << html;
    const test::CommandResult dom = test::runCommand(
        "timeout 120 chromium --headless --disable-gpu --no-sandbox --user-data-dir=" + (dir_ / "profile").string() +
        " --dump-dom file://" + (dir_ / "out" / "probe.html").string() + " 2>/dev/null");
    ASSERT_EQ(dom.status, 0) << dom.output.substr(0, 2000);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(dom.output, m, std::regex("<pre id=\"probe\">([^<]*)</pre>")))
        << "the probe did not run: " << dom.output.substr(0, 2000);
    std::string probeText = m[1].str();
    for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{{"&quot;", "\""}, {"&amp;", "&"}}) {
        for (size_t p = 0; (p = probeText.find(from, p)) != std::string::npos;) probeText.replace(p, from.size(), to);
    }
    const nlohmann::json probe = nlohmann::json::parse(probeText);

    const auto names = probe.at("cases").get<std::vector<std::string>>();
    EXPECT_EQ(std::set<std::string>(names.begin(), names.end()), all) << probeText;
    EXPECT_EQ(names.size(), all.size()) << "a case listed twice: " << probeText;
    const auto visible = probe.at("visibleBad").get<std::vector<std::string>>();
    EXPECT_EQ(std::set<std::string>(visible.begin(), visible.end()), bad_) << probeText;
    EXPECT_EQ(probe.at("visibleCardsBad").get<int>(), 2) << probeText;
    // Sorted ascending by differing pixels: numbers in order (the error case has none and sorts as text).
    std::vector<double> numbers;
    for (const auto& t : probe.at("sortedByDiffering").get<std::vector<std::string>>()) {
        try {
            numbers.push_back(std::stod(t));
        } catch (...) {
        }
    }
    EXPECT_EQ(numbers.size(), 4u) << probeText;
    EXPECT_TRUE(std::is_sorted(numbers.begin(), numbers.end())) << probeText;
    EXPECT_GT(numbers.back(), 0) << "the failing case has differing pixels: " << probeText;
    // The A/B flip swaps the image's source to the other render.
    ASSERT_FALSE(probe.at("flipBefore").is_null()) << probeText;
    EXPECT_NE(probe.at("flipBefore"), probe.at("flipAfter")) << probeText;
    EXPECT_EQ(probe.at("flipAfter"), probe.at("flipB")) << probeText;
    // The onion skin's slider sets lampa's opacity over the other image (issue 23 item 7).
    EXPECT_EQ(probe.at("onionBefore"), "0.5") << probeText;
    EXPECT_EQ(probe.at("onionAfter"), "1") << probeText;
    // A failed golden says the command that accepts the render.
    std::smatch accept;
    ASSERT_TRUE(std::regex_search(run.output, accept, std::regex("to accept the render as the golden: lampa (compare [^)\n]*)")))
        << run.output;
    const test::CommandResult accepted = test::runLampa(accept[1].str());
    EXPECT_EQ(accepted.status, 0) << accept[1].str() << "\n" << accepted.output;
    EXPECT_NE(accepted.output.find("[golden changed]"), std::string::npos) << accepted.output;
    const test::CommandResult again = test::runLampa("compare " + suite + " --out " + (dir_ / "again").string());
    EXPECT_EQ(again.output.find("fail "), std::string::npos) << "the accepted golden now passes:\n" << again.output;
}

}  // namespace
}  // namespace lampa
