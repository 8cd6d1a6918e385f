// `cmgp check PROBLEM.yaml PLAN.json`: exit codes 0 (valid) / 2 (invalid) / 1 (bad input) and the
// output format (one "step <i>: <rule>: ..." line per violation, then a summary line).

#include <gtest/gtest.h>

#include <string>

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
