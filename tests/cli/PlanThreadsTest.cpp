// `cmgp plan --threads N` (ManipulationSetup::solveInParallel, PlannerRace): with an iteration or
// node limit the plan is the same on every run for a given seed and N, one thread is the serial run,
// without a limit the first solution is kept, every plan passes the check, and bad values are usage
// errors.

#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "support/TestUtilities.h"

namespace cmgp {
namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// The plan without its wall-clock time, the one field that differs between identical runs.
std::string withoutTime(const std::string& json) {
    return std::regex_replace(json, std::regex("\"time_s\": *[-0-9.eE+]+"), "\"time_s\":0");
}

std::string plan(const std::string& problem, int seed, const std::string& extra) {
    const auto r = test::runCmgp("plan " + quoted(test::problemPath(problem)) + " --seed " + std::to_string(seed) +
                                 " --max-iterations 400 --quiet " + extra);
    EXPECT_EQ(r.exitCode, 0) << problem << " --seed " << seed << " " << extra << ": " << r.err;
    return withoutTime(r.out);
}

TEST(PlanThreads, TwoThreadsAreDeterministicWithAnIterationLimit) {
    for (const char* problem : {"01_move_and_pivot_block", "03_unpacking", "07_narrow_passage_pushing"}) {
        for (int seed = 1; seed <= 3; ++seed) {
            const std::string first = plan(problem, seed, "--threads 2");
            EXPECT_EQ(plan(problem, seed, "--threads 2"), first) << problem << " --seed " << seed;
            EXPECT_NE(first.find("\"valid\": true"), std::string::npos) << problem << " --seed " << seed;
        }
    }
}

TEST(PlanThreads, OneThreadIsTheSerialRun) {
    for (int seed = 1; seed <= 3; ++seed) {
        EXPECT_EQ(plan("05_obstacle_course", seed, "--threads 1"), plan("05_obstacle_course", seed, ""))
            << "--seed " << seed;
    }
}

TEST(PlanThreads, FourThreadsWithANodeLimitAreDeterministic) {
    const std::string extra = "--threads 4 --max-nodes 150 --planner ContactModeTree";
    EXPECT_EQ(plan("04_block_up_cliff", 7, extra), plan("04_block_up_cliff", 7, extra));
}

TEST(PlanThreads, WithoutAnIterationLimitTheFirstSolutionIsKeptAndValid) {
    // No iteration or node limit: the first planner to solve wins (timing-dependent, so only the
    // exit status, solved and valid, is fixed).
    for (int seed = 1; seed <= 3; ++seed) {
        const auto r = test::runCmgp("plan " + quoted(test::problemPath("03_unpacking")) + " --seed " +
                                     std::to_string(seed) + " --threads 3 --quiet --out /dev/null");
        EXPECT_EQ(r.exitCode, 0) << "--seed " << seed << ": " << r.err;
    }
}

TEST(PlanThreads, BadValuesAreUsageErrors) {
    const std::string p = quoted(test::problemPath("01_move_and_pivot_block"));
    struct Case {
        std::string arguments;
        std::string message;
    };
    for (const Case& c : std::vector<Case>{
             {"--threads 0", "cmgp: error: --threads: \"0\" is not an integer in [1, 64]"},
             {"--threads 65", "cmgp: error: --threads: \"65\" is not an integer in [1, 64]"},
             {"--threads two", "cmgp: error: --threads: \"two\" is not an integer in [1, 64]"},
             {"--threads 2 --planner RRT", "cmgp: error: --threads: only ContactModeRRT and ContactModeTree"},
         }) {
        const auto r = test::runCmgp("plan " + p + " " + c.arguments + " --quiet");
        EXPECT_EQ(r.exitCode, 1) << c.arguments;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.arguments << "\nstderr: " << r.err;
    }
}

}  // namespace
}  // namespace cmgp
