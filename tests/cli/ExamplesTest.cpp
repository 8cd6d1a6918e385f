// The example programs of examples/, run as a user would run them (built at
// <build>/examples/example_<Name>), with small limits: each exits 0 with the output it promises,
// and every plan they write passes the independent plan checker.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "cmgp/checker/PlanChecker.h"
#include "cmgp/io/PlanReader.h"
#include "cmgp/io/ProblemLoader.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

namespace fs = std::filesystem;

// Generous for the CI machine: each problem used here is solved in well under a second.
constexpr const char* kTimeLimit = "20";

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// The examples' build directory: next to the cmgp executable, at the top of the build tree.
fs::path examplesDir() { return fs::path(CMGP_EXECUTABLE).parent_path() / "examples"; }

// Runs example_<name> with the argument string; skips the test when the examples are not configured.
test::CommandResult runExample(const std::string& name, const std::string& arguments) {
    const fs::path program = examplesDir() / ("example_" + name);
    const std::string dir = test::makeTempDir();
    const std::string out = dir + "/stdout";
    const std::string err = dir + "/stderr";
    test::CommandResult result;
    if (!fs::exists(program)) {
        ADD_FAILURE() << program << " is missing: build the examples (CMGP_BUILD_EXAMPLES=ON, target example_"
                      << name << ")";
        return result;
    }
    const std::string command =
        quoted(program.string()) + " " + arguments + " >" + quoted(out) + " 2>" + quoted(err) + " </dev/null";
    const int status = std::system(command.c_str());
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = test::readFile(out);
    result.err = test::readFile(err);
    return result;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

void expectValidSolvedPlan(const std::string& problemPath, const std::string& planPath) {
    const Plan plan = readPlan(planPath);
    EXPECT_TRUE(plan.solved);
    EXPECT_GT(plan.steps.size(), 1u);
    const PlanCheckReport report = checkPlan(loadProblem(problemPath), plan);
    for (const PlanViolation& violation : report.violations) ADD_FAILURE() << formatViolation(violation);
}

class Examples : public ::testing::Test {
protected:
    void SetUp() override {
        if (!fs::is_directory(examplesDir())) GTEST_SKIP() << "examples not configured (CMGP_BUILD_EXAMPLES=OFF)";
    }
    const std::string dir_{test::makeTempDir()};
};

TEST_F(Examples, PlanProblemFileThenInspectThePlan) {
    const std::string problem = test::problemPath("01_move_and_pivot_block");
    const std::string plan = dir_ + "/plan.json";
    const auto planned = runExample("PlanProblemFile", quoted(problem) + " " + quoted(plan) + " " + kTimeLimit + " 7");
    ASSERT_EQ(planned.exitCode, 0) << planned.out << planned.err;
    EXPECT_TRUE(contains(planned.out, "move_and_pivot_block: Exact solution after ")) << planned.out;
    EXPECT_TRUE(contains(planned.out, "(reaches the goal) written to " + plan)) << planned.out;
    expectValidSolvedPlan(problem, plan);

    // One line per step after the header, then the summary and the checker's verdict.
    const auto inspected = runExample("InspectPlan", quoted(plan) + " " + quoted(problem));
    ASSERT_EQ(inspected.exitCode, 0) << inspected.out << inspected.err;
    const std::size_t steps = readPlan(plan).steps.size();
    EXPECT_TRUE(contains(inspected.out, "plan for move_and_pivot_block by ContactModeRRT (seed 7): " +
                                            std::to_string(steps) + " steps, solved"))
        << inspected.out;
    EXPECT_TRUE(contains(inspected.out, "    0 start    pose (2.000, 1.000, 0.000)  env 2 [")) << inspected.out;
    EXPECT_TRUE(contains(inspected.out, " contact-mode segments\n")) << inspected.out;
    EXPECT_TRUE(contains(inspected.out, "check: valid: " + std::to_string(steps) + " steps, 0 violations"))
        << inspected.out;
    const auto lines = static_cast<std::size_t>(std::count(inspected.out.begin(), inspected.out.end(), '\n'));
    EXPECT_EQ(lines, steps + 3);  // header, steps, summary, check
}

TEST_F(Examples, BuildProblemInCodeThenBenchmarkIt) {
    const std::string problem = dir_ + "/shelf.yaml";
    const std::string plan = dir_ + "/shelf.json";
    const auto built = runExample("BuildProblemInCode", std::string(kTimeLimit) + " " + quoted(problem) + " " +
                                                            quoted(plan));
    ASSERT_EQ(built.exitCode, 0) << built.out << built.err;
    // A 0.6 m square box of 0.5 kg: 4 outline vertices, centre of mass at the origin, weight 4.905 N.
    EXPECT_TRUE(
        contains(built.out, "box_onto_shelf: object outline of 4 vertices, centre of mass (0 0), weight 4.905 N"))
        << built.out;
    EXPECT_TRUE(contains(built.out, "box_onto_shelf: Exact solution, ")) << built.out;
    EXPECT_TRUE(contains(built.out, "on the shelf\n")) << built.out;
    EXPECT_EQ(loadProblem(problem).name, "box_onto_shelf");
    expectValidSolvedPlan(problem, plan);

    // Two planners, one run each of at most half a second: a log OMPL's tools can read.
    const std::string log = dir_ + "/bench.log";
    const auto benchmarked = runExample("BenchmarkPlanners", quoted(problem) + " " + quoted(log) + " 1 0.5");
    ASSERT_EQ(benchmarked.exitCode, 0) << benchmarked.out << benchmarked.err;
    EXPECT_TRUE(contains(benchmarked.out, "control_ContactModeRRT: ")) << benchmarked.out;
    EXPECT_TRUE(contains(benchmarked.out, "control_RRT: 0/1 solved") ||
                contains(benchmarked.out, "control_RRT: 1/1 solved"))
        << benchmarked.out;
    const std::string text = test::readFile(log);
    EXPECT_TRUE(contains(text, "Experiment box_onto_shelf")) << text.substr(0, 400);
    EXPECT_TRUE(contains(text, "control_ContactModeRRT\n"));
    EXPECT_TRUE(contains(text, "control_RRT\n"));
}

TEST_F(Examples, BadArgumentsPrintUsageOrAnErrorAndExitOne) {
    for (const std::string name : {"PlanProblemFile", "BenchmarkPlanners", "InspectPlan"}) {
        const auto r = runExample(name, "");
        EXPECT_EQ(r.exitCode, 1) << name;
        EXPECT_TRUE(contains(r.err, "usage: ")) << name << ": " << r.err;
    }
    const auto missing = runExample("InspectPlan", quoted(dir_ + "/missing.json"));
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(contains(missing.err, "missing.json: cannot read")) << missing.err;
    const auto tooMany = runExample("BuildProblemInCode", "1 2 3 4");
    EXPECT_EQ(tooMany.exitCode, 1);
    EXPECT_TRUE(contains(tooMany.err, "usage: ")) << tooMany.err;
}

}  // namespace
}  // namespace cmgp
