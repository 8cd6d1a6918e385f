// `cmgp check PROBLEM.yaml PLAN.json`: exit codes 0 (valid) / 2 (invalid) / 1 (bad input) and the
// output format (one "step <i>: <rule>: ..." line per violation, then a summary line).

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cmgp/math/Pose2.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

/// One step of a plan in which finger 0 sits at the middle of the block's left face.
std::string stepJson(double x, const std::string& event) {
    return "  {\"pose\": [" + std::to_string(x) + ", 1.0, 0.0], \"fingers\": [[-1.0, 0.0], null], " +
           "\"env_contacts\": [], \"event\": \"" + event + "\"}";
}

/// A plan for problem 01 (move_and_pivot_block): the block pushed along +x in two steps of `dx`
/// (the other finger is off the object).
std::string pushPlanJson(double dx, const std::string& problem = "move_and_pivot_block") {
    return "{\"format\": \"cmgp-plan/1\", \"problem\": \"" + problem + "\", \"solved\": false,\n" +
           " \"steps\": [\n" + stepJson(2.0, "start") + ",\n" + stepJson(2.0 + dx, "move") + ",\n" +
           stepJson(2.0 + 2.0 * dx, "move") + "\n ]}\n";
}

std::string arguments(const std::string& problem, const std::string& plan) {
    return "check '" + problem + "' '" + plan + "'";
}

TEST(CheckCommand, ValidPlanExitsZero) {
    const std::string dir = test::makeTempDir();
    const std::string plan = test::writeFile(dir, "plan.json", pushPlanJson(0.05));
    const test::CommandResult result = test::runCmgp(arguments(test::problemPath("01_move_and_pivot_block"), plan));
    EXPECT_EQ(result.exitCode, 0) << result.out << result.err;
    EXPECT_EQ(result.out, "valid: 3 steps, 0 violations\n");
}

TEST(CheckCommand, InvalidPlanExitsTwoWithOneLinePerViolation) {
    // Steps of 0.3 m break the 0.25 density limit at steps 1 and 2 (the push itself is feasible).
    const std::string dir = test::makeTempDir();
    const std::string plan = test::writeFile(dir, "plan.json", pushPlanJson(0.3));
    const test::CommandResult result = test::runCmgp(arguments(test::problemPath("01_move_and_pivot_block"), plan));
    EXPECT_EQ(result.exitCode, 2) << result.out << result.err;
    EXPECT_EQ(result.out.rfind("step 1: dense: ", 0), 0u) << result.out;
    EXPECT_NE(result.out.find("\nstep 2: dense: "), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("(limit 0.25)"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("\ninvalid: 2 violations in 3 steps\n"), std::string::npos) << result.out;
}

/// A plan for problem 01 from step lines (JSON objects).
std::string planJson(const std::vector<std::string>& steps) {
    std::string text = "{\"format\": \"cmgp-plan/1\", \"problem\": \"move_and_pivot_block\", \"solved\": false,\n"
                       " \"steps\": [\n";
    for (std::size_t k = 0; k < steps.size(); ++k) text += steps[k] + (k + 1 < steps.size() ? ",\n" : "\n");
    return text + " ]}\n";
}

/// "[x, y]" with six decimals: the text resolution of a plan rounded to 1e-6.
std::string pair(double x, double y) { return "[" + std::to_string(x) + ", " + std::to_string(y) + "]"; }

/// One step of the push of problem 01 along +x with the forces of its analytic solution (finger
/// [3, 0] at the middle of the left face, floor corners [3.5, -1.05] and [6.5, -1.95]) and the floor
/// corners labelled `mode`.
std::string pushStepWithForces(double x, const std::string& event, const std::string& mode) {
    auto corner = [&](double cx, double normal, double tangential) {
        return "{\"point\": " + pair(cx, 0.0) + ", \"normal\": [0.0, 1.0], \"mode\": \"" + mode +
               "\", \"force\": " + pair(normal, tangential) + "}";
    };
    return "  {\"pose\": [" + std::to_string(x) + ", 1.0, 0.0], \"fingers\": [[-1.0, 0.0], null], " +
           "\"finger_forces\": [[3.0, 0.0], null], \"env_contacts\": [" + corner(x - 1.0, 3.5, -1.05) + ", " +
           corner(x + 1.0, 6.5, -1.95) + "], \"event\": \"" + event + "\"}";
}

TEST(CheckCommand, BlockRisingWithoutFingersIsRejectedWithTheNumbers) {
    // 3 mm up per step with no finger: once the corners are 3 mm above the table nothing holds the block.
    const std::string none = "\"fingers\": [null, null], \"env_contacts\": []";
    const std::string plan = planJson({"  {\"pose\": [2.0, 1.0, 0.0], " + none + ", \"event\": \"start\"}",
                                       "  {\"pose\": [2.0, 1.003, 0.0], " + none + ", \"event\": \"move\"}"});
    const std::string path = test::writeFile(test::makeTempDir(), "plan.json", plan);
    const test::CommandResult result = test::runCmgp(arguments(test::problemPath("01_move_and_pivot_block"), path));
    EXPECT_EQ(result.exitCode, 2) << result.out << result.err;
    EXPECT_EQ(result.out.rfind("step 1: quasistatic: ", 0), 0u) << result.out;
    EXPECT_NE(result.out.find("2 apart (gap >= 3 mm, limit 1 mm)"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("leave 10 N and 0 N m unbalanced (limit 0.05 N, 0.1 N m)"), std::string::npos)
        << result.out;
}

TEST(CheckCommand, PivotWrittenWithSixDecimalsIsValid) {
    // Problem 01 pivoted clockwise about its bottom-right corner (body (1, -1)) in exact SE(2)
    // steps of 0.08 rad, written to 1e-6 as a plan file is; fingers on the left and top faces.
    const Vector2 pivot(1.0, -1.0);
    const double omega = -0.08;
    const Twist2 xi(omega * pivot.y(), -omega * pivot.x(), omega);
    const std::string fingers = "\"fingers\": [[-1.0, 0.9], [0.8, 1.0]]";
    std::vector<std::string> steps;
    Pose2 X(2.0, 1.0, 0.0);
    for (int k = 0; k <= 8; ++k, X = exponential(X, xi)) {
        const Vector2 corner = X.transformPoint(pivot);
        steps.push_back("  {\"pose\": [" + std::to_string(X.x()) + ", " + std::to_string(X.y()) + ", " +
                        std::to_string(X.theta) + "], " + fingers + ", \"env_contacts\": [{\"point\": " +
                        pair(corner.x(), corner.y()) + ", \"normal\": [0.0, 1.0], \"mode\": \"fixed\"}], " +
                        "\"event\": \"" +
                        (k == 0 ? "start" : "move") + "\"}");
    }
    const std::string path = test::writeFile(test::makeTempDir(), "plan.json", planJson(steps));
    const test::CommandResult result = test::runCmgp(arguments(test::problemPath("01_move_and_pivot_block"), path));
    EXPECT_EQ(result.exitCode, 0) << result.out << result.err;
    EXPECT_EQ(result.out, "valid: 9 steps, 0 violations\n");
}

TEST(CheckCommand, DeclaredForcesAndLabelsAreChecked) {
    const std::string problem = test::problemPath("01_move_and_pivot_block");
    const std::string dir = test::makeTempDir();
    const std::string valid = test::writeFile(
        dir, "valid.json",
        planJson({pushStepWithForces(2.0, "start", "right-slide"), pushStepWithForces(2.05, "move", "right-slide")}));
    const test::CommandResult accepted = test::runCmgp(arguments(problem, valid));
    EXPECT_EQ(accepted.exitCode, 0) << accepted.out << accepted.err;

    // The labels swapped: the corners slide along +t, declared left-slide.
    const std::string swapped = test::writeFile(
        dir, "swapped.json",
        planJson({pushStepWithForces(2.0, "start", "left-slide"), pushStepWithForces(2.05, "move", "right-slide")}));
    const test::CommandResult rejected = test::runCmgp(arguments(problem, swapped));
    EXPECT_EQ(rejected.exitCode, 2) << rejected.out << rejected.err;
    EXPECT_EQ(rejected.out.rfind("step 0: labels: env_contacts[0] is declared left-slide but slips 50 mm along +t", 0),
              0u)
        << rejected.out;
}

TEST(CheckCommand, ProblemWhoseStartIsNotAtRestIsBadInput) {
    // A unit block on a 30 degree slope with mu = 0.3 < tan 30 deg and no finger: it would slide
    // away, so the problem is rejected before any plan is read (plan-format.md rule 5).
    const std::string dir = test::makeTempDir();
    const std::string problem = test::writeFile(dir, "slope.yaml", test::blockOnSlopeProblem("0.3"));
    const std::string plan = test::writeFile(dir, "plan.json", pushPlanJson(0.05, "slope"));
    const test::CommandResult result = test::runCmgp(arguments(problem, plan));
    EXPECT_EQ(result.exitCode, 1) << result.out << result.err;
    EXPECT_EQ(result.err.rfind("cmgp: error: " + problem + ": start: the object is not at rest at the start pose: ", 0),
              0u)
        << result.err;
    EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << result.err;  // one line
    EXPECT_TRUE(result.out.empty()) << result.out;
}

TEST(CheckCommand, MissingPlanFileIsBadInput) {
    const std::string dir = test::makeTempDir();
    const test::CommandResult result =
        test::runCmgp(arguments(test::problemPath("01_move_and_pivot_block"), dir + "/missing.json"));
    EXPECT_EQ(result.exitCode, 1) << result.out << result.err;
    EXPECT_EQ(result.err.rfind("cmgp: error: ", 0), 0u) << result.err;
    EXPECT_NE(result.err.find("missing.json"), std::string::npos) << result.err;
    EXPECT_TRUE(result.out.empty()) << result.out;
}

TEST(CheckCommand, MalformedPlanIsBadInput) {
    const std::string dir = test::makeTempDir();
    const std::string plan = test::writeFile(dir, "plan.json", "{\"format\": \"cmgp-plan/1\", \"steps\": [");
    const test::CommandResult result = test::runCmgp(arguments(test::problemPath("01_move_and_pivot_block"), plan));
    EXPECT_EQ(result.exitCode, 1) << result.out << result.err;
    EXPECT_EQ(result.err.rfind("cmgp: error: ", 0), 0u) << result.err;
    EXPECT_NE(result.err.find("plan.json"), std::string::npos) << result.err;
}

TEST(CheckCommand, PlanForAnotherProblemIsBadInput) {
    const std::string dir = test::makeTempDir();
    const std::string plan = test::writeFile(dir, "plan.json", pushPlanJson(0.05, "pick_up_blade"));
    const test::CommandResult result = test::runCmgp(arguments(test::problemPath("01_move_and_pivot_block"), plan));
    EXPECT_EQ(result.exitCode, 1) << result.out << result.err;
    EXPECT_NE(result.err.find("cmgp: error: " + plan + ": problem: "), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("pick_up_blade"), std::string::npos) << result.err;
}

TEST(CheckCommand, MissingArgumentIsUsageError) {
    const test::CommandResult result = test::runCmgp("check '" + test::problemPath("01_move_and_pivot_block") + "'");
    EXPECT_EQ(result.exitCode, 1) << result.out << result.err;
    EXPECT_EQ(result.err.rfind("cmgp: error: ", 0), 0u) << result.err;
}

}  // namespace
}  // namespace cmgp
