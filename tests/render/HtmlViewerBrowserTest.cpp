// Opens the viewer page in a real, headless Chromium (Debian's `chromium`, installed by
// scripts/install-deps.sh) and checks that it animates, that the panel follows the current step, and
// that it draws something. Skipped only when /usr/bin/chromium is absent. Chromium's start-up
// dominates the run time, so it runs at most twice per process: once playing the plan, once showing
// step 4 with both a DOM dump and a screenshot.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cmgp/io/AtomicFile.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/render/HtmlRenderer.h"
#include "render/HandMadePlan.h"
#include "render/PngImage.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

constexpr const char* kChromium = "/usr/bin/chromium";
// Virtual time the page runs for before the DOM is dumped and the screenshot taken [ms].
constexpr int kVirtualTimeBudgetMs = 2000;
constexpr int kWindowWidth = 1200;
constexpr int kWindowHeight = 800;
// How far from a finger disk's edge a finger-force arrow may end [m]: the page prints coordinates
// to the scene's decimals.
constexpr double kEdgeTolerance = 1e-3;

// What one Chromium run produced.
struct BrowserRun {
    int status{-1};
    std::string command;
    std::string dom;
    std::string errors;
    std::string screenshot;  // path of the PNG, when one was asked for
};

class HtmlViewerBrowserTest : public ::testing::Test {
protected:
    void SetUp() override {
        if (!std::filesystem::exists(kChromium)) {
            GTEST_SKIP() << kChromium << " is not installed (Debian package `chromium`, see scripts/install-deps.sh)";
        }
    }

    // The page of the hand-made plan, written once.
    static const std::string& dir() {
        static const std::string instance = [] {
            const std::string path = test::makeTempDir();
            const Problem problem = loadProblem(test::problemPath("01_move_and_pivot_block"));
            const Plan plan = test::handMadePlan();
            writeFileAtomically(path + "/viewer.html", renderHtml(problem, &plan));
            const Plan invalid = test::penetratingPlan(problem);
            writeFileAtomically(path + "/invalid.html", renderHtml(problem, &invalid));
            return path;
        }();
        return instance;
    }
    // Each Chromium run happens at most once per process, when a test first needs it.
    static const BrowserRun& playing() {
        static const BrowserRun instance = runChromium("autoplay&speed=0.25", false);
        return instance;
    }
    static const BrowserRun& stepFour() {
        static const BrowserRun instance = runChromium("step=4", true);
        return instance;
    }
    static const BrowserRun& invalidStepTwo() {
        static const BrowserRun instance = runChromium("step=2", false, "invalid.html");
        return instance;
    }

    // Runs headless Chromium on the page with the URL fragment, dumping the DOM after the virtual-time
    // budget (and taking a screenshot when asked).
    static BrowserRun runChromium(const std::string& fragment, bool screenshot,
                                  const std::string& page = "viewer.html") {
        static int counter = 0;
        const std::string name = dir() + "/run" + std::to_string(counter++);
        BrowserRun run;
        if (screenshot) run.screenshot = name + ".png";
        run.command = std::string("timeout 90 ") + kChromium +
                      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                      " --disable-background-networking --disable-component-update --disable-sync"
                      " --disable-dev-shm-usage --hide-scrollbars --user-data-dir='" +
                      test::makeTempDir() + "' --virtual-time-budget=" + std::to_string(kVirtualTimeBudgetMs) +
                      " --window-size=" + std::to_string(kWindowWidth) + "," + std::to_string(kWindowHeight) +
                      " --dump-dom" + (screenshot ? " --screenshot='" + run.screenshot + "'" : "") + " 'file://" +
                      dir() + "/" + page + "#" + fragment + "' >'" + name + ".out' 2>'" + name + ".err'";
        run.status = std::system(run.command.c_str());
        run.dom = test::readFile(name + ".out");
        run.errors = test::readFile(name + ".err");
        return run;
    }

    // The value of a body attribute in a dumped DOM.
    static std::string bodyAttribute(const std::string& dom, const std::string& attribute) {
        std::smatch match;
        if (!std::regex_search(dom, match, std::regex("<body[^>]*\\b" + attribute + "=\"([^\"]*)\""))) return "";
        return match[1];
    }

    // The #panel section of a dumped DOM.
    static std::string panel(const std::string& dom) {
        const std::size_t begin = dom.find("id=\"panel\"");
        if (begin == std::string::npos) return "";
        return dom.substr(begin, dom.find("</section>", begin) - begin);
    }

    static long occurrences(const std::string& text, const std::string& pattern) {
        const std::regex re(pattern);
        return std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator());
    }

    // Checks that the run succeeded and that the panel and the drawing show step k of the plan.
    void expectShowsStep(const BrowserRun& run, int k) {
        ASSERT_EQ(run.status, 0) << run.command << "\n" << run.errors;
        ASSERT_GE(k, 0);
        ASSERT_LT(static_cast<std::size_t>(k), plan_.steps.size());
        const PlanStep& step = plan_.steps[k];
        const std::string text = panel(run.dom);
        // Counted from 1, with the 0-based index of `cmgp check` beside it.
        EXPECT_NE(text.find("<span id=\"step-number\">" + std::to_string(k + 1) + "</span> of <span id=\"step-count\">" +
                            std::to_string(plan_.steps.size()) + "</span>"),
                  std::string::npos)
            << text;
        EXPECT_NE(text.find("<span id=\"step-index\">" + std::to_string(k) + "</span>"), std::string::npos) << text;
        EXPECT_NE(text.find(std::string("<span id=\"event\">") + planEventName(step.event) + "</span>"),
                  std::string::npos)
            << text;
        std::map<std::string, long> expected;
        for (const PlanContact& contact : step.envContacts) ++expected[contactStateName(contact.mode)];
        for (const char* mode : {"fixed", "left-slide", "right-slide", "separate"}) {
            EXPECT_EQ(occurrences(text, std::string("class=\"mode mode-") + mode + "\""), expected[mode])
                << "mode " << mode << " at step " << k << "\n"
                << text;
            if (expected[mode] > 0) {
                EXPECT_NE(text.find(std::string("</span>") + mode + "</td>"), std::string::npos) << mode;
            }
        }
        // Each contact row names its obstacle (the hand-made plan's are all with the table).
        EXPECT_EQ(occurrences(text, "<td>table</td>"), static_cast<long>(step.envContacts.size())) << text;
        // The drawing: one contact dot per environment contact and one disk per finger.
        EXPECT_EQ(occurrences(run.dom, "<circle class=\"env-contact "), static_cast<long>(step.envContacts.size()));
        EXPECT_EQ(occurrences(run.dom, "<circle class=\"finger"), static_cast<long>(step.fingers.size()));
        expectFingerArrowsEndOnTheDisks(run.dom);
        expectOrientationMarkerAt(run.dom, step.pose);
    }

    // The animated object's orientation marker runs from its body origin along its body x axis.
    static void expectOrientationMarkerAt(const std::string& dom, const Pose2& pose) {
        std::smatch match;
        ASSERT_TRUE(std::regex_search(dom, match, std::regex("<line id=\"object-orientation\"[^>]*>"))) << dom;
        const std::string line = match[0];
        const auto coordinate = [&](const std::string& name) {
            std::smatch value;
            EXPECT_TRUE(std::regex_search(line, value, std::regex(" " + name + "=\"([-0-9.]+)\""))) << line;
            return value.empty() ? 0.0 : std::stod(value[1]);
        };
        const Problem problem = loadProblem(test::problemPath("01_move_and_pivot_block"));
        const Vector2 tip = pose.transformPoint(Vector2(0.5 * problem.characteristicLength(), 0.0));
        EXPECT_NEAR(coordinate("x1"), pose.x(), kEdgeTolerance) << line;
        EXPECT_NEAR(coordinate("y1"), pose.y(), kEdgeTolerance) << line;
        EXPECT_NEAR(coordinate("x2"), tip.x(), kEdgeTolerance) << line;
        EXPECT_NEAR(coordinate("y2"), tip.y(), kEdgeTolerance) << line;
    }

    // Every finger-force arrow's tip (its fourth corner) lies on the edge of a finger disk.
    static void expectFingerArrowsEndOnTheDisks(const std::string& dom) {
        std::vector<std::array<double, 3>> disks;  // cx, cy, r
        const std::regex disk("<circle class=\"finger[^\"]*\" cx=\"([-0-9.e]+)\" cy=\"([-0-9.e]+)\" r=\"([-0-9.e]+)\"");
        for (auto it = std::sregex_iterator(dom.begin(), dom.end(), disk); it != std::sregex_iterator(); ++it) {
            disks.push_back({std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3])});
        }
        const std::regex arrow("<polygon class=\"force finger-force\" points=\"([^\"]*)\"");
        long arrows = 0;
        for (auto it = std::sregex_iterator(dom.begin(), dom.end(), arrow); it != std::sregex_iterator(); ++it) {
            std::string points = (*it)[1];
            std::replace(points.begin(), points.end(), ',', ' ');
            std::istringstream in(points);
            std::vector<double> xy;
            for (double v = 0.0; in >> v;) xy.push_back(v);
            ASSERT_EQ(xy.size(), 14u) << points;
            double gap = std::numeric_limits<double>::infinity();
            for (const auto& [cx, cy, r] : disks) gap = std::min(gap, std::abs(std::hypot(xy[6] - cx, xy[7] - cy) - r));
            EXPECT_LT(gap, kEdgeTolerance) << points;
            ++arrows;
        }
        EXPECT_GT(arrows, 0);
    }

    Plan plan_{test::handMadePlan()};
};

TEST_F(HtmlViewerBrowserTest, AutoplayAdvancesAndThePanelFollows) {
    // At a quarter of 10 steps/s the 8-step plan is still playing after 2 s of virtual time
    // (about step 5); whatever step it reached, the panel must show that step's event and modes.
    const std::string step = bodyAttribute(playing().dom, "data-step");
    ASSERT_FALSE(step.empty()) << playing().dom.substr(0, 2000);
    const int k = std::stoi(step);
    EXPECT_GT(k, 0) << "the animation did not advance";
    expectShowsStep(playing(), k);
    EXPECT_EQ(bodyAttribute(playing().dom, "data-speed"), "0.25");
}

TEST_F(HtmlViewerBrowserTest, StepFragmentShowsTheRelocation) {
    // Step 4 is the relocation: contacts separate (left corner) and fixed (right corner), and the
    // relocated finger is highlighted.
    EXPECT_EQ(bodyAttribute(stepFour().dom, "data-step"), "4");
    expectShowsStep(stepFour(), 4);
    EXPECT_EQ(bodyAttribute(stepFour().dom, "data-playing"), "false");
    EXPECT_EQ(occurrences(stepFour().dom, "<circle class=\"finger new\""), 1);
}

TEST_F(HtmlViewerBrowserTest, ViolatingStepShowsItsRuleAndMessage) {
    // Step 2 of the penetrating plan is 0.5 m inside the table: the panel names the rule and says
    // what is wrong; the page of the unchecked plan shows no violation at any step.
    const BrowserRun& run = invalidStepTwo();
    ASSERT_EQ(run.status, 0) << run.command << "\n" << run.errors;
    EXPECT_EQ(bodyAttribute(run.dom, "data-step"), "2");
    EXPECT_NE(bodyAttribute(run.dom, "data-violations"), "0");
    const std::string text = panel(run.dom);
    EXPECT_NE(text.find("<span class=\"rule\">penetration</span>: "), std::string::npos) << text;
    EXPECT_EQ(bodyAttribute(stepFour().dom, "data-violations"), "0");
}

TEST_F(HtmlViewerBrowserTest, ScreenshotIsNotBlank) {
    ASSERT_TRUE(std::filesystem::exists(stepFour().screenshot)) << stepFour().errors;
    const test::RgbaImage image = test::decodePng(test::readFile(stepFour().screenshot));
    EXPECT_EQ(image.width, static_cast<std::uint32_t>(kWindowWidth));
    EXPECT_EQ(image.height, static_cast<std::uint32_t>(kWindowHeight));
    std::map<std::uint32_t, std::size_t> histogram;
    const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
    for (std::size_t i = 0; i < pixels; ++i) {
        const std::uint8_t* p = &image.rgba[4 * i];
        ++histogram[(std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2]];
    }
    std::size_t background = 0;
    for (const auto& entry : histogram) background = std::max(background, entry.second);
    EXPECT_GT(histogram.size(), 10u) << "too few distinct colours";
    EXPECT_GT(pixels - background, pixels / 20) << "almost every pixel has the background colour";
    // The table's interior is drawn in the environment grey #b4b4b4.
    EXPECT_GT(histogram[0xb4b4b4], pixels / 100);
}

}  // namespace
}  // namespace cmgp
