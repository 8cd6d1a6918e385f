#include "cmgp/render/HtmlRenderer.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "cmgp/io/ProblemLoader.h"
#include "render/HandMadePlan.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

class HtmlRendererTest : public ::testing::Test {
protected:
    Problem problem_{loadProblem(test::problemPath("01_move_and_pivot_block"))};
    Plan plan_{test::handMadePlan()};
};

// The JSON embedded in <script type="application/json" id="plan-data">.
nlohmann::json embeddedData(const std::string& html) {
    const std::string open = "<script type=\"application/json\" id=\"plan-data\">";
    const std::size_t begin = html.find(open);
    EXPECT_NE(begin, std::string::npos);
    const std::size_t start = begin + open.size();
    const std::size_t end = html.find("</script>", start);
    return nlohmann::json::parse(html.substr(start, end - start));
}

bool hasId(const std::string& html, const std::string& id) {
    return html.find("id=\"" + id + "\"") != std::string::npos;
}

TEST_F(HtmlRendererTest, PageIsSelfContained) {
    const std::string html = renderHtml(problem_, &plan_);
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    // No external resources: no src/href attributes, stylesheets, imports, fonts or fetches. The
    // only URL is the SVG namespace name, which is never fetched.
    EXPECT_FALSE(std::regex_search(html, std::regex("\\b(src|href)\\s*=")));
    EXPECT_EQ(html.find("<link"), std::string::npos);
    EXPECT_EQ(html.find("@import"), std::string::npos);
    EXPECT_EQ(html.find("@font-face"), std::string::npos);
    EXPECT_EQ(html.find("url("), std::string::npos);
    EXPECT_EQ(html.find("fetch("), std::string::npos);
    EXPECT_EQ(html.find("XMLHttpRequest"), std::string::npos);
    std::string withoutNamespace = std::regex_replace(html, std::regex("http://www\\.w3\\.org/2000/svg"), "");
    EXPECT_EQ(withoutNamespace.find("http"), std::string::npos);
    EXPECT_EQ(withoutNamespace.find("//cdn"), std::string::npos);
}

TEST_F(HtmlRendererTest, HasTheControlsAndPanelAndEmbedsThePlan) {
    const std::string html = renderHtml(problem_, &plan_);
    for (const char* id : {"play", "step-back", "step-forward", "slider", "speed", "show-path", "panel", "step-index",
                           "step-number", "step-count", "event", "pose", "env-contacts", "fingers", "legend", "object"}) {
        EXPECT_TRUE(hasId(html, id)) << id;
    }
    EXPECT_FALSE(hasId(html, "show-tree"));  // no tree given
    EXPECT_NE(html.find("<body data-step=\"0\""), std::string::npos);
    EXPECT_NE(html.find("max=\"7\""), std::string::npos);  // the slider spans steps 0..7

    const nlohmann::json data = embeddedData(html);
    EXPECT_EQ(data["format"], "cmgp-viewer/1");
    EXPECT_EQ(data["plan"]["format"], "cmgp-plan/1");
    EXPECT_EQ(data["plan"]["problem"], "move_and_pivot_block");
    ASSERT_EQ(data["plan"]["steps"].size(), plan_.steps.size());
    EXPECT_EQ(data["plan"]["steps"][4]["event"], "relocate");
    EXPECT_EQ(data["plan"]["steps"][4]["env_contacts"][0]["mode"], "separate");
    EXPECT_EQ(data["derived"]["key_steps"], nlohmann::json::parse("[0, 3, 4, 5, 7]"));
    EXPECT_EQ(data["derived"]["new_fingers"][4], nlohmann::json::parse("[false, true]"));
    // Finger 1 at the relocation is on the top face: inward normal (0, -1) in the body frame.
    EXPECT_DOUBLE_EQ(data["derived"]["finger_normals"][4][1][1].get<double>(), -1.0);
    for (const char* mode : {"fixed", "left-slide", "right-slide", "separate"}) {
        EXPECT_TRUE(data["style"]["colors"].contains(mode)) << mode;
    }
}

TEST_F(HtmlRendererTest, EveryContactNamesItsObstacleAndNormalsTellACornerOnTwoApart) {
    // Problem 05: the bump (x in [-0.5, 0.5], y in [1, 1.5]) stands on the floor (top y = 1). A
    // block corner at the bump's foot (0.5, 1) touches both; the two contacts share the point and
    // differ in their normals. An obstacle without a name is called by its place in the file.
    Problem course = loadProblem(test::problemPath("05_obstacle_course"));
    Plan plan;
    plan.problemName = course.name;
    PlanStep step;
    step.pose = course.start;
    step.event = PlanEvent::kStart;
    step.fingers.resize(static_cast<std::size_t>(course.fingerCount));
    PlanContact onFloor;
    onFloor.point = Vector2(0.5, 1.0);
    onFloor.normal = Vector2(0.0, 1.0);
    PlanContact onBump = onFloor;
    onBump.normal = Vector2(1.0, 0.0);
    step.envContacts = {onFloor, onBump};
    plan.steps.push_back(step);
    EXPECT_EQ(embeddedData(renderHtml(course, &plan))["derived"]["contact_obstacles"],
              nlohmann::json::parse(R"([["floor", "bump"]])"));
    course.environment[1].name.clear();
    EXPECT_EQ(embeddedData(renderHtml(course, &plan))["derived"]["contact_obstacles"][0][1], "environment[1]");
    // The hand-made plan on problem 01: every contact is with the table.
    const nlohmann::json onTable = embeddedData(renderHtml(problem_, &plan_))["derived"]["contact_obstacles"];
    ASSERT_EQ(onTable.size(), plan_.steps.size());
    for (std::size_t k = 0; k < plan_.steps.size(); ++k) {
        EXPECT_EQ(onTable[k], nlohmann::json(std::vector<std::string>(plan_.steps[k].envContacts.size(), "table")));
    }
}

TEST_F(HtmlRendererTest, TheLegendListsFingerWorkspacesWhenTheProblemHasThem) {
    // Problem 06 (in-hand T) bounds its fingers by workspaces; problem 01 does not.
    const Problem inHand = loadProblem(test::problemPath("06_inhand_t_shape"));
    ASSERT_FALSE(inHand.fingerWorkspaces.empty());
    ASSERT_TRUE(problem_.fingerWorkspaces.empty());
    const auto legend = [](const std::string& html) { return html.substr(html.find("<section id=\"legend\">")); };
    EXPECT_NE(legend(renderHtml(inHand, nullptr)).find("finger workspace</li>"), std::string::npos);
    EXPECT_EQ(legend(renderHtml(problem_, &plan_)).find("finger workspace"), std::string::npos);
}

TEST_F(HtmlRendererTest, TreeLayerAndCheckboxOnlyWithATree) {
    PlanningTree tree;
    tree.nodes = {Pose2(2.0, 1.0, 0.0), Pose2(2.6, 1.0, 0.0)};
    tree.edges = {{0, 1}};
    const std::string html = renderHtml(problem_, &plan_, &tree);
    EXPECT_TRUE(hasId(html, "show-tree"));
    EXPECT_NE(html.find("<g id=\"tree-layer\" style=\"display:none\">\n<path class=\"tree\""), std::string::npos);
}

TEST_F(HtmlRendererTest, SceneOnlyPageHasNoPlan) {
    const std::string html = renderHtml(problem_, nullptr);
    EXPECT_TRUE(embeddedData(html)["plan"].is_null());
    EXPECT_NE(html.find("scene only"), std::string::npos);
    EXPECT_NE(html.find("<span id=\"step-count\">0</span>"), std::string::npos);
}

TEST_F(HtmlRendererTest, NamesCannotBreakOutOfTheScript) {
    Problem problem = problem_;
    problem.name = "x</script><script>alert(1)</script>";
    Plan plan = plan_;
    plan.problemName = problem.name;
    const std::string html = renderHtml(problem, &plan);
    // The only closing script tags are the two of the page itself.
    std::size_t closings = 0;
    for (std::size_t at = html.find("</script>"); at != std::string::npos; at = html.find("</script>", at + 1)) {
        ++closings;
    }
    EXPECT_EQ(closings, 2u);
    EXPECT_EQ(embeddedData(html)["problem"]["name"], problem.name);
}

TEST_F(HtmlRendererTest, OutputIsDeterministic) {
    EXPECT_EQ(renderHtml(problem_, &plan_), renderHtml(problem_, &plan_));
}

TEST_F(HtmlRendererTest, ViolatingStepsCarryTheirRulesAndAreOutlinedRed) {
    // Step 2 of the penetrating plan is 0.5 m inside the table (HandMadePlan.h): the embedded plan
    // lists its violations for the panel, and the scene outlines each violating step red.
    const Plan plan = test::penetratingPlan(problem_);
    const std::string html = renderHtml(problem_, &plan);
    const nlohmann::json data = embeddedData(html);
    EXPECT_EQ(data["plan"]["valid"], false);
    bool penetrationAtStep2 = false;
    for (const nlohmann::json& violation : data["plan"]["violations"]) {
        penetrationAtStep2 |= violation["step"] == 2 && violation["rule"] == "penetration";
        EXPECT_FALSE(violation["what"].get<std::string>().empty());
    }
    EXPECT_TRUE(penetrationAtStep2) << data["plan"]["violations"].dump();
    EXPECT_TRUE(hasId(html, "step-violations"));
    EXPECT_TRUE(hasId(html, "show-violations"));
    EXPECT_NE(html.find("<polygon class=\"violation\" data-step=\"2\""), std::string::npos);
    EXPECT_NE(html.find("violates a rule"), std::string::npos);
    EXPECT_EQ(data["style"]["colors"]["violation"], "#ff0000");
}

TEST_F(HtmlRendererTest, ValidPlanHasNoViolationMarks) {
    const Plan plan = test::planWithCleanVerdict();
    const std::string html = renderHtml(problem_, &plan);
    const nlohmann::json data = embeddedData(html);
    EXPECT_EQ(data["plan"]["valid"], true);
    EXPECT_TRUE(data["plan"]["violations"].empty());
    EXPECT_EQ(html.find("class=\"violation\""), std::string::npos);
    EXPECT_EQ(html.find("violates a rule"), std::string::npos);
    EXPECT_FALSE(hasId(html, "show-violations"));
}

}  // namespace
}  // namespace cmgp
