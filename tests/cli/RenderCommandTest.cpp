// `cmgp render PROBLEM.yaml [PLAN.json] [--tree TREE.json] --svg FILE.svg | --html FILE.html`: writes
// the figure and the page; bad input (unreadable or mismatched files, missing or clashing outputs) exits 1 with one
// line naming the file and field, and writes nothing.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cmgp/io/PlanWriter.h"
#include "render/HandMadePlan.h"
#include "render/XmlChecker.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

class RenderCommand : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = test::makeTempDir();
        plan_ = dir_ + "/plan.json";
        writePlan(plan_, test::handMadePlan());
    }

    static void expectOneErrorLine(const test::CommandResult& result, const std::string& mentions) {
        EXPECT_EQ(result.exitCode, 1) << result.out << result.err;
        EXPECT_EQ(result.err.rfind("cmgp: error: ", 0), 0u) << result.err;
        EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << result.err;
        EXPECT_NE(result.err.find(mentions), std::string::npos) << result.err;
        EXPECT_TRUE(result.out.empty()) << result.out;
    }

    std::string problem_{test::problemPath("01_move_and_pivot_block")};
    std::string dir_;
    std::string plan_;
};

TEST_F(RenderCommand, WritesTheFigureAndThePage) {
    const test::CommandResult result = test::runCmgp("render '" + problem_ + "' '" + plan_ + "' --svg '" + dir_ +
                                                     "/plan.svg' --html '" + dir_ + "/plan.html'");
    EXPECT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(result.out.empty());
    EXPECT_TRUE(result.err.empty());
    const test::XmlElement svg = test::parseXml(test::readFile(dir_ + "/plan.svg"));
    EXPECT_EQ(test::elementsWithClass(svg, "polygon", "key-pose").size(), 5u);  // HandMadePlan.h
    const std::string html = test::readFile(dir_ + "/plan.html");
    EXPECT_NE(html.find("id=\"plan-data\""), std::string::npos);
    EXPECT_NE(html.find("\"event\":\"relocate\""), std::string::npos);
}

TEST_F(RenderCommand, SceneOnlyWithoutAPlan) {
    const test::CommandResult result = test::runCmgp("render '" + problem_ + "' --svg '" + dir_ + "/scene.svg'");
    EXPECT_EQ(result.exitCode, 0) << result.err;
    const test::XmlElement svg = test::parseXml(test::readFile(dir_ + "/scene.svg"));
    EXPECT_EQ(test::elementsWithClass(svg, "polygon", "start").size(), 1u);
    EXPECT_TRUE(test::elementsWithClass(svg, "", "key-pose").empty());
    EXPECT_FALSE(std::filesystem::exists(dir_ + "/scene.html"));
}

TEST_F(RenderCommand, NeedsAnOutput) {
    expectOneErrorLine(test::runCmgp("render '" + problem_ + "' '" + plan_ + "'"), "--svg / --html");
}

TEST_F(RenderCommand, RefusesToOverwriteAnInputOrTheOtherOutput) {
    const std::string before = test::readFile(plan_);
    expectOneErrorLine(test::runCmgp("render '" + problem_ + "' '" + plan_ + "' --html '" + plan_ + "'"),
                       "--html: " + plan_ + " is the plan file");
    EXPECT_EQ(test::readFile(plan_), before);
    expectOneErrorLine(test::runCmgp("render '" + problem_ + "' --svg '" + problem_ + "'"), "is the problem file");
    const std::string same = dir_ + "/same.out";
    expectOneErrorLine(test::runCmgp("render '" + problem_ + "' --svg '" + same + "' --html '" + same + "'"),
                       "is the --svg output");
    EXPECT_FALSE(std::filesystem::exists(same));
}

TEST_F(RenderCommand, PlanForAnotherProblemNamesTheProblemField) {
    Plan other = test::handMadePlan();
    other.problemName = "unpacking";
    const std::string path = dir_ + "/other.json";
    writePlan(path, other);
    expectOneErrorLine(test::runCmgp("render '" + problem_ + "' '" + path + "' --svg '" + dir_ + "/x.svg'"),
                       path + ": problem: the plan is for problem \"unpacking\"");
    EXPECT_FALSE(std::filesystem::exists(dir_ + "/x.svg"));
}

TEST_F(RenderCommand, BadPlanFieldIsNamedAndNothingIsWritten) {
    std::string text = test::readFile(plan_);
    const std::string pose = "\"pose\":[2.0,1.0,0.0]";
    ASSERT_NE(text.find(pose), std::string::npos) << text.substr(0, 400);
    text.replace(text.find(pose), pose.size(), "\"pose\":[2.0,1.0]");
    const std::string bad = test::writeFile(dir_, "bad.json", text);
    expectOneErrorLine(test::runCmgp("render '" + problem_ + "' '" + bad + "' --html '" + dir_ + "/x.html'"),
                       "steps[0].pose");
    EXPECT_FALSE(std::filesystem::exists(dir_ + "/x.html"));
}

TEST_F(RenderCommand, DrawsThePlanningTreeThatPlanWrote) {
    // `cmgp plan --tree` writes the tree; `cmgp render --tree` draws it as `cmgp plan --html` does,
    // with the page's show / hide toggle.
    const std::string plan = dir_ + "/planned.json";
    const std::string tree = dir_ + "/tree.json";
    const test::CommandResult planned = test::runCmgp("plan '" + problem_ + "' --seed 3 --max-iterations 60 "
                                                      "--simplify-time 0 --quiet --out '" + plan + "' --tree '" +
                                                      tree + "' --html '" + dir_ + "/planned.html'");
    ASSERT_NE(planned.exitCode, 1) << planned.err;
    const test::CommandResult result = test::runCmgp("render '" + problem_ + "' '" + plan + "' --tree '" + tree +
                                                     "' --html '" + dir_ + "/rendered.html' --svg '" + dir_ +
                                                     "/rendered.svg'");
    EXPECT_EQ(result.exitCode, 0) << result.err;
    const std::string html = test::readFile(dir_ + "/rendered.html");
    EXPECT_NE(html.find("id=\"show-tree\""), std::string::npos);
    // The same tree, drawn the same way, as the page `cmgp plan --html` wrote.
    const auto treeLayer = [](const std::string& page) {
        const std::size_t begin = page.find("<g id=\"tree-layer\"");
        return page.substr(begin, page.find("</g>", begin) - begin);
    };
    EXPECT_EQ(treeLayer(html), treeLayer(test::readFile(dir_ + "/planned.html")));
    const test::XmlElement svg = test::parseXml(test::readFile(dir_ + "/rendered.svg"));
    EXPECT_FALSE(test::elementsWithClass(svg, "", "tree").empty());
}

TEST_F(RenderCommand, TreeOfAnotherProblemOrMalformedIsOneLineAndNothingIsWritten) {
    const std::string other = test::writeFile(
        dir_, "other.json", "{\"format\": \"cmgp-tree/1\", \"problem\": \"unpacking\", \"nodes\": [], \"edges\": []}");
    expectOneErrorLine(test::runCmgp("render '" + problem_ + "' --tree '" + other + "' --svg '" + dir_ + "/x.svg'"),
                       other + ": problem: the tree is for problem \"unpacking\"");
    const std::string bad = test::writeFile(dir_, "bad.json",
                                            "{\"format\": \"cmgp-tree/1\", \"problem\": \"move_and_pivot_block\", "
                                            "\"nodes\": [[0, 0, 0]], \"edges\": [[0, 4]]}");
    expectOneErrorLine(test::runCmgp("render '" + problem_ + "' --tree '" + bad + "' --svg '" + dir_ + "/x.svg'"),
                       bad + ": edges[0]: index beyond the 1 nodes");
    expectOneErrorLine(test::runCmgp("render '" + problem_ + "' --tree '" + bad + "' --svg '" + bad + "'"),
                       "--svg: " + bad + " is the tree file");
    EXPECT_FALSE(std::filesystem::exists(dir_ + "/x.svg"));
}

TEST_F(RenderCommand, MissingFilesAndDirectoriesAreBadInput) {
    expectOneErrorLine(test::runCmgp("render '" + dir_ + "/missing.yaml' --svg '" + dir_ + "/x.svg'"), "missing.yaml");
    expectOneErrorLine(test::runCmgp("render '" + problem_ + "' --svg '" + dir_ + "/no/such/dir/x.svg'"),
                       "does not exist");
}

}  // namespace
}  // namespace cmgp
