// Determinism across processes: `cmgp plan PROBLEM --seed N --max-iterations M --out PLAN` run twice
// writes byte-identical plans, except for `planner.time_s`, which is the wall time of the solve and
// necessarily differs; it is blanked before comparing. The time limit is set far above what M
// iterations take, so the iteration limit is always the one that stops the search. Several
// reference problems, vertical and planar, one and two fingers, with both mode planners.

#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "support/TestUtilities.h"

namespace cmgp {
namespace {

// Never reached by the iteration limits below (a wall-clock stop would break determinism).
constexpr const char* kTimeLimit = "600";

struct PlanRun {
    const char* problem;
    const char* planner;
    unsigned seed;
    unsigned iterations;
};

// The plan with its wall time blanked: `"time_s": <number>` -> `"time_s": null`.
std::string withoutWallTime(const std::string& json) {
    static const std::regex timeField("\"time_s\": *[-+0-9.eE]+");
    return std::regex_replace(json, timeField, "\"time_s\": null");
}

std::string plan(const PlanRun& run, const std::string& out) {
    const test::CommandResult result = test::runCmgp(
        "plan '" + test::problemPath(run.problem) + "' --planner " + run.planner + " --seed " + std::to_string(run.seed) +
        " --max-iterations " + std::to_string(run.iterations) + " --time-limit " + kTimeLimit + " --quiet --out '" +
        out + "'");
    EXPECT_TRUE(result.exitCode == 0 || result.exitCode == 2) << run.problem << ": " << result.err;
    return test::readFile(out);
}

// Readable test names: "06_inhand_t_shape_ContactModeRRT".
std::string runName(const ::testing::TestParamInfo<PlanRun>& info) {
    return std::string(info.param.problem) + "_" + info.param.planner;
}

class DeterminismTest : public ::testing::TestWithParam<PlanRun> {};

TEST_P(DeterminismTest, SameSeedAndIterationsGiveTheSamePlanInEveryProcess) {
    const PlanRun& run = GetParam();
    const std::string dir = test::makeTempDir();
    const std::string first = plan(run, dir + "/first.json");
    const std::string second = plan(run, dir + "/second.json");
    ASSERT_FALSE(first.empty());
    ASSERT_NE(first.find("\"time_s\""), std::string::npos) << "the plan records its wall time";
    EXPECT_NE(withoutWallTime(first), first) << "time_s was blanked";
    EXPECT_EQ(withoutWallTime(first), withoutWallTime(second)) << run.problem << " seed " << run.seed;
    EXPECT_TRUE(std::regex_search(first, std::regex("\"seed\": *" + std::to_string(run.seed) + "[,}]")))
        << "the seed is recorded";
}

INSTANTIATE_TEST_SUITE_P(ReferenceProblems, DeterminismTest,
                         ::testing::Values(PlanRun{"01_move_and_pivot_block", "ContactModeRRT", 7, 60},
                                           PlanRun{"02_pick_up_blade", "ContactModeRRT", 11, 40},
                                           PlanRun{"04_block_up_cliff", "ContactModeRRT", 5, 40},
                                           PlanRun{"06_inhand_t_shape", "ContactModeRRT", 3, 30},
                                           PlanRun{"07_narrow_passage_pushing", "ContactModeRRT", 13, 60},
                                           PlanRun{"01_move_and_pivot_block", "ContactModeTree", 7, 3}),
                         runName);

}  // namespace
}  // namespace cmgp
