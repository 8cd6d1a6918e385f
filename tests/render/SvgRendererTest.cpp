#include "cmgp/render/SvgRenderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <regex>
#include <set>
#include <sstream>

#include "cmgp/io/ProblemLoader.h"
#include "render/HandMadePlan.h"
#include "render/XmlChecker.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

using test::elementsWithClass;
using test::XmlElement;

class SvgRendererTest : public ::testing::Test {
protected:
    Problem problem_{loadProblem(test::problemPath("01_move_and_pivot_block"))};
    Plan plan_{test::handMadePlan()};
};

std::size_t count(const XmlElement& root, const std::string& tag, const std::string& cssClass) {
    return elementsWithClass(root, tag, cssClass).size();
}

std::vector<double> numbers(const std::string& text) {
    std::string spaced = text;
    for (char& c : spaced) {
        if (c == ',') c = ' ';
    }
    std::istringstream in(spaced);
    std::vector<double> values;
    double v = 0.0;
    while (in >> v) values.push_back(v);
    return values;
}

TEST_F(SvgRendererTest, KeyStepsAreStartRelocationsModeChangesAndLast) {
    // From the construction in HandMadePlan.h: 0 start, 3 (r,r -> f,f), 4 relocate, 5 (s,f -> f), 7 last.
    EXPECT_EQ(planKeySteps(plan_), (std::vector<std::size_t>{0, 3, 4, 5, 7}));
    EXPECT_TRUE(planKeySteps(Plan{}).empty());
    Plan single;
    single.steps.push_back(plan_.steps.front());
    EXPECT_EQ(planKeySteps(single), (std::vector<std::size_t>{0}));
}

TEST_F(SvgRendererTest, PlanFigureIsWellFormedWithOneElementPerDrawnItem) {
    const XmlElement svg = test::parseXml(renderSvg(problem_, &plan_));
    EXPECT_EQ(svg.name, "svg");
    EXPECT_EQ(svg.attribute("xmlns").value_or(""), "http://www.w3.org/2000/svg");
    EXPECT_EQ(count(svg, "polygon", "environment"), 1u);  // the table
    EXPECT_EQ(count(svg, "path", "environment-outline"), 1u);
    EXPECT_EQ(count(svg, "polygon", "start"), 1u);
    EXPECT_EQ(count(svg, "polygon", "goal"), 1u);
    EXPECT_EQ(count(svg, "ellipse", "goal-region"), 1u);
    EXPECT_EQ(count(svg, "g", "key-step"), 5u);
    EXPECT_EQ(count(svg, "polygon", "key-pose"), 5u);           // steps 0, 3, 4, 5, 7; not 1, 2, 6
    EXPECT_EQ(count(svg, "line", "orientation"), 7u);           // the key poses, the start and the goal
    EXPECT_EQ(count(svg, "circle", "finger"), 10u);             // 2 fingers at each of 5 key steps
    EXPECT_EQ(count(svg, "circle", "new"), 1u);                 // finger 1 at the relocation (step 4)
    // Contacts at the key steps: 2 + 2 + 2 + 1 + 1.
    EXPECT_EQ(count(svg, "circle", "env-contact"), 8u);
    EXPECT_EQ(count(svg, "line", "normal"), 8u);
    EXPECT_EQ(count(svg, "circle", "right-slide"), 2u);  // step 0 only (steps 1, 2 are not key steps)
    EXPECT_EQ(count(svg, "circle", "separate"), 1u);
    EXPECT_EQ(count(svg, "circle", "fixed"), 5u);
    // Every environment force except the zero one of the separating contact at step 4.
    EXPECT_EQ(count(svg, "polygon", "env-force"), 7u);
    EXPECT_EQ(count(svg, "polygon", "finger-force"), 10u);
    EXPECT_EQ(count(svg, "polyline", "center-path"), 1u);
    EXPECT_EQ(numbers(elementsWithClass(svg, "polyline", "center-path")[0]->attribute("points").value()).size(),
              2 * plan_.steps.size());
    EXPECT_EQ(count(svg, "path", "tree"), 0u);

    // The relocation's new finger sits at body (0, 1) of pose (2.6, 1, 0), i.e. world (2.6, 2).
    const XmlElement* newFinger = elementsWithClass(svg, "circle", "new")[0];
    EXPECT_DOUBLE_EQ(std::stod(newFinger->attribute("cx").value()), 2.6);
    EXPECT_DOUBLE_EQ(std::stod(newFinger->attribute("cy").value()), 2.0);
    EXPECT_DOUBLE_EQ(std::stod(newFinger->attribute("r").value()), problem_.fingerRadius);
}

TEST_F(SvgRendererTest, WorldUnitsWithFlippedYAndUnmirroredText) {
    const XmlElement svg = test::parseXml(renderSvg(problem_, &plan_));
    const std::vector<double> view = numbers(svg.attribute("viewBox").value());
    ASSERT_EQ(view.size(), 4u);
    // Metres: the scene (table top near the block, block up to y = 2.4 while pivoting) is a few
    // metres across, not hundreds of pixels.
    EXPECT_GT(view[2], 4.0);
    EXPECT_LT(view[2], 20.0);
    const auto flipped = test::findElements(
        svg, [](const XmlElement& e, const auto&) { return e.attribute("transform").value_or("") == "scale(1,-1)"; });
    ASSERT_EQ(flipped.size(), 1u);
    // Every outline vertex (world y up) lies inside the view box once y is negated.
    for (const XmlElement* pose : test::findElements(*flipped[0], [](const XmlElement&e, const auto&) {
             return e.hasClass("key-pose") || e.hasClass("start");
         })) {
        const std::vector<double> xy = numbers(pose->attribute("points").value());
        ASSERT_EQ(xy.size(), 8u);  // the block's four corners
        for (std::size_t i = 0; i < xy.size(); i += 2) {
            EXPECT_GE(xy[i], view[0]);
            EXPECT_LE(xy[i], view[0] + view[2]);
            EXPECT_GE(-xy[i + 1], view[1]);
            EXPECT_LE(-xy[i + 1], view[1] + view[3]);
        }
    }
    // The start outline is in world coordinates: the block at (2, 1) spans [1, 3] x [0, 2].
    const std::vector<double> start =
        numbers(elementsWithClass(svg, "polygon", "start")[0]->attribute("points").value());
    EXPECT_EQ(start, (std::vector<double>{1.0, 0.0, 3.0, 0.0, 3.0, 2.0, 1.0, 2.0}));
    // Text is never inside the mirrored group, and the legend names the four modes.
    const auto texts = test::findElements(svg, [](const XmlElement& e, const auto&) { return e.name == "text"; });
    ASSERT_FALSE(texts.empty());
    std::string legendText;
    for (const XmlElement* text : texts) legendText += text->text + "\n";
    for (const char* mode : {"fixed", "left-slide", "right-slide", "separate"}) {
        EXPECT_NE(legendText.find(mode), std::string::npos) << mode;
    }
    EXPECT_NE(legendText.find("move_and_pivot_block"), std::string::npos);
    const auto mirroredText = test::findElements(svg, [](const XmlElement& e, const auto& ancestors) {
        if (e.name != "text") return false;
        for (const XmlElement* a : ancestors) {
            if (a->attribute("transform").value_or("").find("scale") != std::string::npos) return true;
        }
        return false;
    });
    EXPECT_TRUE(mirroredText.empty());
}

TEST_F(SvgRendererTest, StrokesScaleWithTheScene) {
    // Problem 04 (cliff, ~17 m across) versus problem 01 (~7 m): the start outline's stroke is in
    // proportion to the scene size.
    const Problem cliff = loadProblem(test::problemPath("04_block_up_cliff"));
    const auto stroke = [](const Problem& problem) {
        const XmlElement svg = test::parseXml(renderSvg(problem, nullptr));
        const std::vector<double> view = numbers(svg.attribute("viewBox").value());
        const double width =
            std::stod(elementsWithClass(svg, "polygon", "start")[0]->attribute("stroke-width").value());
        return width / std::max(view[2], view[3]);
    };
    EXPECT_GT(stroke(problem_), 0.0);
    EXPECT_NEAR(stroke(cliff) / stroke(problem_), 1.0, 0.5);
}

TEST_F(SvgRendererTest, TouchingObstaclesLeaveNoSeam) {
    // Problem 05's step stands on the table: filled alone, the two would leave an anti-aliased seam
    // along the table top under the step. Each obstacle is stroked in its fill colour, as wide as
    // the merged outline drawn over the outer boundary.
    const XmlElement svg = test::parseXml(renderSvg(loadProblem(test::problemPath("05_obstacle_course")), nullptr));
    const std::vector<const XmlElement*> obstacles = elementsWithClass(svg, "polygon", "environment");
    ASSERT_GE(obstacles.size(), 2u);
    const std::string outlineWidth =
        elementsWithClass(svg, "path", "environment-outline").at(0)->attribute("stroke-width").value();
    for (const XmlElement* obstacle : obstacles) {
        EXPECT_EQ(obstacle->attribute("stroke"), obstacle->attribute("fill"));
        EXPECT_EQ(obstacle->attribute("stroke-width").value_or(""), outlineWidth);
    }
}

TEST_F(SvgRendererTest, SceneOnlyHasNoPlanLayers) {
    const XmlElement svg = test::parseXml(renderSvg(problem_, nullptr));
    EXPECT_EQ(count(svg, "polygon", "start"), 1u);
    EXPECT_EQ(count(svg, "polygon", "goal"), 1u);
    EXPECT_EQ(count(svg, "polygon", "environment"), 1u);
    EXPECT_EQ(count(svg, "", "key-pose"), 0u);
    EXPECT_EQ(count(svg, "line", "orientation"), 2u);  // start and goal
    EXPECT_EQ(count(svg, "", "finger"), 0u);
    EXPECT_EQ(count(svg, "", "env-contact"), 0u);
    EXPECT_EQ(count(svg, "", "force"), 0u);
    EXPECT_EQ(count(svg, "", "center-path"), 0u);
    EXPECT_EQ(test::findElements(
                  svg, [](const XmlElement& e, const auto&) { return e.attribute("id").value_or("") == "legend"; })
                  .size(),
              1u);
}

TEST_F(SvgRendererTest, EveryReferenceProblemRendersAsWellFormedSvg) {
    for (const std::string& path : test::referenceProblemPaths()) {
        SCOPED_TRACE(path);
        const Problem problem = loadProblem(path);
        const std::string text = renderSvg(problem, nullptr);
        XmlElement svg;
        ASSERT_NO_THROW(svg = test::parseXml(text));
        EXPECT_EQ(count(svg, "polygon", "environment"), problem.environment.size());
        EXPECT_EQ(count(svg, "rect", "workspace"), problem.fingerWorkspaces.size());
        // The start outline has as many vertices as the object's outline (8 for problem 06's T).
        const std::vector<double> start =
            numbers(elementsWithClass(svg, "polygon", "start")[0]->attribute("points").value());
        EXPECT_EQ(start.size(), 2 * problem.objectOutline.vertices().size());
        EXPECT_EQ(text.find("nan"), std::string::npos);
        EXPECT_EQ(text.find("inf"), std::string::npos);
    }
}

TEST_F(SvgRendererTest, TreeEdgesAreDrawnOneSegmentEach) {
    PlanningTree tree;
    tree.nodes = {Pose2(2.0, 1.0, 0.0), Pose2(2.6, 1.0, 0.0), Pose2(2.5, 1.5, -0.3), Pose2(1.5, 1.0, 0.0)};
    tree.edges = {{0, 1}, {1, 2}, {0, 3}};
    const XmlElement svg = test::parseXml(renderSvg(problem_, &plan_, &tree));
    const auto paths = elementsWithClass(svg, "path", "tree");
    ASSERT_EQ(paths.size(), 1u);
    const std::string d = paths[0]->attribute("d").value();
    EXPECT_EQ(std::count(d.begin(), d.end(), 'M'), 3);
    EXPECT_EQ(std::count(d.begin(), d.end(), 'L'), 3);
}

TEST_F(SvgRendererTest, OutputIsDeterministicAndUsesFixedPrecision) {
    const std::string first = renderSvg(problem_, &plan_);
    EXPECT_EQ(first, renderSvg(problem_, &plan_));
    EXPECT_EQ(first.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>", 0), 0u);
    // No exponents (the character before a number is never a hex digit, unlike in colours "#d55e00").
    EXPECT_FALSE(std::regex_search(first, std::regex("(^|[^#0-9a-fA-F])[-0-9.]+[eE][-+]?[0-9]")));
    EXPECT_EQ(first.find("\"-0\""), std::string::npos);
    EXPECT_EQ(first.find("nan"), std::string::npos);
}

TEST_F(SvgRendererTest, ALongPlanShowsItsNodePosesOnly) {
    // 1000 move steps of 0.002 m in one contact mode: its two key steps are the only object outlines
    // besides the start and the goal.
    Plan plan;
    plan.problemName = problem_.name;
    for (int k = 0; k < 1000; ++k) {
        PlanStep step;
        step.pose = Pose2(2.0 + 0.002 * k, 1.0, 0.0);
        step.event = k == 0 ? PlanEvent::kStart : PlanEvent::kMove;
        plan.steps.push_back(step);
    }
    const XmlElement svg = test::parseXml(renderSvg(problem_, &plan));
    EXPECT_EQ(count(svg, "polygon", "key-pose"), 2u);
    const auto scene = test::findElements(
        svg, [](const XmlElement& e, const auto&) { return e.attribute("id").value_or("") == "scene"; });
    ASSERT_EQ(scene.size(), 1u);
    const auto outlines = test::findElements(*scene[0], [](const XmlElement& e, const auto&) {
        return e.name == "polygon" && !e.hasClass("environment") && !e.hasClass("force");
    });
    EXPECT_EQ(outlines.size(), 4u);  // start, goal, two key poses
}

// The endpoints (x1, y1, x2, y2) of a line element.
std::vector<double> endpoints(const XmlElement& line) {
    return {std::stod(line.attribute("x1").value()), std::stod(line.attribute("y1").value()),
            std::stod(line.attribute("x2").value()), std::stod(line.attribute("y2").value())};
}

TEST_F(SvgRendererTest, OrientationMarkersShowHowTheSquareIsTurned) {
    // Problem 01's square block starts at (2, 1, 0) and must end at (2, 1, -pi/2): the same outline,
    // told apart by the markers along the body x axis, half a characteristic length long.
    const XmlElement svg = test::parseXml(renderSvg(problem_, nullptr));
    const auto markers = elementsWithClass(svg, "line", "orientation");
    ASSERT_EQ(markers.size(), 2u);
    const double length = 0.5 * problem_.characteristicLength();
    const std::vector<double> start = endpoints(*markers[0]);
    const std::vector<double> goal = endpoints(*markers[1]);
    const double tolerance = 1e-3;
    EXPECT_NEAR(start[0], 2.0, tolerance);
    EXPECT_NEAR(start[1], 1.0, tolerance);
    EXPECT_NEAR(start[2], 2.0 + length, tolerance);
    EXPECT_NEAR(start[3], 1.0, tolerance);
    EXPECT_NEAR(goal[2], 2.0, tolerance);
    EXPECT_NEAR(goal[3], 1.0 - length, tolerance);
}

// The tail (midpoint of the shaft's two tail corners) and the tip of an arrow polygon.
std::pair<Vector2, Vector2> tailAndTip(const XmlElement& arrow) {
    const std::vector<double> xy = numbers(arrow.attribute("points").value());
    EXPECT_EQ(xy.size(), 14u);  // seven corners
    return {Vector2(0.5 * (xy[0] + xy[12]), 0.5 * (xy[1] + xy[13])), Vector2(xy[6], xy[7])};
}

TEST_F(SvgRendererTest, ArrowsAreAtMostOneCharacteristicLongAndEndOnTheFingerDisks) {
    // A pinch of 100 times the weight at the last step: the largest force is drawn one
    // characteristic length long (not 100), and the legend says which force that is.
    Plan plan = plan_;
    plan.steps.back().fingerForces = {Vector2(1000.0, 0.0), Vector2(1000.0, 0.0)};
    const XmlElement svg = test::parseXml(renderSvg(problem_, &plan));
    const double length = problem_.characteristicLength();
    const double tolerance = 1e-3;
    double longest = 0.0;
    for (const XmlElement* arrow : elementsWithClass(svg, "polygon", "force")) {
        const auto [tail, tip] = tailAndTip(*arrow);
        EXPECT_LE((tip - tail).norm(), length + tolerance);
        longest = std::max(longest, (tip - tail).norm());
    }
    EXPECT_NEAR(longest, length, tolerance);
    const std::string text = renderSvg(problem_, &plan);
    EXPECT_NE(text.find("largest force 1000 N = "), std::string::npos);
    // Each finger-force arrow ends on its finger's disk edge, one finger radius from its centre.
    for (const XmlElement* step : elementsWithClass(svg, "g", "key-step")) {
        const auto fingers = elementsWithClass(*step, "circle", "finger");
        for (const XmlElement* arrow : elementsWithClass(*step, "polygon", "finger-force")) {
            const Vector2 tip = tailAndTip(*arrow).second;
            double nearest = std::numeric_limits<double>::infinity();
            for (const XmlElement* finger : fingers) {
                const Vector2 centre(std::stod(finger->attribute("cx").value()),
                                     std::stod(finger->attribute("cy").value()));
                nearest = std::min(nearest, (tip - centre).norm());
            }
            EXPECT_NEAR(nearest, problem_.fingerRadius, tolerance);
        }
    }
}

TEST_F(SvgRendererTest, RejectsNonFiniteNumbersAndBadTreeEdges) {
    Plan bad = plan_;
    bad.steps[2].pose.theta = std::numeric_limits<double>::quiet_NaN();
    CMGP_EXPECT_THROW_WITH(renderSvg(problem_, &bad), "plan: steps[2].pose");
    bad = plan_;
    bad.steps[4].envContacts[1].force = Vector2(std::numeric_limits<double>::infinity(), 0.0);
    CMGP_EXPECT_THROW_WITH(renderSvg(problem_, &bad), "steps[4].env_contacts[1].force");
    PlanningTree tree;
    tree.nodes = {Pose2(2.0, 1.0, 0.0)};
    tree.edges = {{0, 1}};
    CMGP_EXPECT_THROW_WITH(renderSvg(problem_, &plan_, &tree), "tree: edges[0]");
}

TEST_F(SvgRendererTest, NamesAreEscaped) {
    Problem problem = problem_;
    problem.name = "a<b & \"c\"";
    problem.environment[0].name = "</polygon>";
    const std::string text = renderSvg(problem, nullptr);
    const XmlElement svg = test::parseXml(text);
    EXPECT_EQ(elementsWithClass(svg, "polygon", "environment")[0]->attribute("data-name").value(), "</polygon>");
    EXPECT_NE(text.find("a&lt;b &amp; &quot;c&quot;"), std::string::npos);
}

TEST(XmlChecker, RejectsMalformedDocuments) {
    // The checker itself must reject what a browser's XML parser rejects.
    EXPECT_NO_THROW(test::parseXml("<?xml version=\"1.0\"?>\n<a x=\"1\"><b/>t&amp;<!-- c --></a>\n"));
    EXPECT_THROW(test::parseXml("<a><b></a></b>"), std::runtime_error);
    EXPECT_THROW(test::parseXml("<a x=1/>"), std::runtime_error);
    EXPECT_THROW(test::parseXml("<a x=\"1\" x=\"2\"/>"), std::runtime_error);
    EXPECT_THROW(test::parseXml("<a>&nbsp;</a>"), std::runtime_error);
    EXPECT_THROW(test::parseXml("<a>x & y</a>"), std::runtime_error);
    EXPECT_THROW(test::parseXml("<a x=\"<\"/>"), std::runtime_error);
    EXPECT_THROW(test::parseXml("<a/><b/>"), std::runtime_error);
    EXPECT_THROW(test::parseXml("<a>"), std::runtime_error);
    EXPECT_THROW(test::parseXml("<a><!-- x -- y --></a>"), std::runtime_error);
}

std::vector<const XmlElement*> elementsWithId(const XmlElement& root, const std::string& id) {
    return test::findElements(root, [&](const XmlElement& e, const auto&) { return e.attribute("id") == id; });
}

std::vector<const XmlElement*> elementsNamed(const XmlElement& root, const std::string& name) {
    return test::findElements(root, [&](const XmlElement& e, const auto&) { return e.name == name; });
}

// The text of every <text> element of the legend, in order.
std::vector<std::string> legendTexts(const XmlElement& svg) {
    std::vector<std::string> texts;
    for (const XmlElement* legend : elementsWithId(svg, "legend")) {
        for (const XmlElement* text : elementsNamed(*legend, "text")) texts.push_back(text->text);
    }
    return texts;
}

bool contains(const std::vector<std::string>& texts, const std::string& wanted) {
    return std::find(texts.begin(), texts.end(), wanted) != texts.end();
}

TEST_F(SvgRendererTest, StepsThatBreakARuleAreOutlinedRedWithALegendEntry) {
    // Step 2 of the penetrating plan is 0.5 m inside the table: its verdict names step 2 with the
    // rule "penetration"; every violating step gets one red outline, titled with its rules.
    const Plan plan = test::penetratingPlan(problem_);
    ASSERT_TRUE(plan.verdict && !plan.verdict->valid());
    std::set<std::size_t> steps;
    for (const PlanVerdictViolation& violation : plan.verdict->violations) steps.insert(violation.step);
    const XmlElement svg = test::parseXml(renderSvg(problem_, &plan));
    const auto marks = elementsWithClass(svg, "polygon", "violation");
    ASSERT_EQ(marks.size(), steps.size());
    const auto atStep2 = std::find_if(marks.begin(), marks.end(), [](const XmlElement* mark) {
        return mark->attribute("data-step").value_or("") == "2";
    });
    ASSERT_NE(atStep2, marks.end());
    EXPECT_NE((*atStep2)->attribute("data-rules").value_or("").find("penetration"), std::string::npos);
    const auto titles = elementsNamed(**atStep2, "title");
    ASSERT_EQ(titles.size(), 1u);
    EXPECT_NE(titles.front()->text.find("penetration: "), std::string::npos) << titles.front()->text;
    for (const XmlElement* group : elementsWithId(svg, "violations")) {
        EXPECT_EQ(group->attribute("stroke").value_or(""), "#ff0000");
    }
    const std::vector<std::string> legend = legendTexts(svg);
    EXPECT_TRUE(contains(legend, "violates a rule"));
    EXPECT_TRUE(contains(legend, "invalid: " + std::to_string(plan.verdict->violations.size()) + " violations at " +
                                     std::to_string(steps.size()) + " steps"));
}

TEST_F(SvgRendererTest, ValidOrUncheckedPlansHaveNoViolationMarks) {
    const Plan valid = test::planWithCleanVerdict();
    const XmlElement checked = test::parseXml(renderSvg(problem_, &valid));
    EXPECT_TRUE(elementsWithClass(checked, "polygon", "violation").empty());
    EXPECT_TRUE(elementsWithId(checked, "violations").empty());
    EXPECT_FALSE(contains(legendTexts(checked), "violates a rule"));
    EXPECT_TRUE(contains(legendTexts(checked), "valid"));

    const XmlElement unchecked = test::parseXml(renderSvg(problem_, &plan_));
    EXPECT_TRUE(elementsWithClass(unchecked, "polygon", "violation").empty());
    EXPECT_FALSE(contains(legendTexts(unchecked), "valid"));
}

}  // namespace
}  // namespace cmgp
