// addPlanColumns() in a user's own ompl::tools::Benchmark, control and geometric, and
// recordPlanColumns() on a geometric setup: every run with a solution path (approximate ones
// included) gets the plan columns `cmgp bench` records, a run without one gets none, and a
// ContactModeRRT solution's plan passes the checker. Planners stop after a fixed number of
// iterations (or termination-condition evaluations), so the runs are reproducible.

#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <string>

#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/GeometricBaseline.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PlanColumns.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

// ContactModeRRT iterations of a run: enough for problem 01 with the test seed.
constexpr std::size_t kIterations = 200;
// geometric::RRT evaluates its termination condition once per iteration.
constexpr unsigned int kGeometricEvaluations = 200;
// The Benchmark's own limits: far beyond what the iteration limits take.
constexpr double kTimeLimit = 600.0;       // [s]
constexpr double kMemoryLimit = 16384.0;   // [MB]

class IterationLimitedRRT : public ContactModeRRT {
public:
    using ContactModeRRT::ContactModeRRT;
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override {
        return ContactModeRRT::solve(ompl::base::plannerOrTerminationCondition(
            ptc, ompl::base::PlannerTerminationCondition([this] { return iterations() >= kIterations; })));
    }
};

class EvaluationLimitedRRT : public ompl::geometric::RRT {
public:
    using ompl::geometric::RRT::RRT;
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override {
        unsigned int evaluations = 0;
        return ompl::geometric::RRT::solve(ompl::base::plannerOrTerminationCondition(
            ptc, ompl::base::PlannerTerminationCondition(
                     [&evaluations] { return ++evaluations > kGeometricEvaluations; })));
    }
};

ompl::tools::Benchmark::Request oneRun() {
    return ompl::tools::Benchmark::Request(kTimeLimit, kMemoryLimit, 1, 0.1, false, false, false);
}

const ompl::tools::Benchmark::RunProperties& onlyRun(const ompl::tools::Benchmark& benchmark) {
    const auto& experiment = benchmark.getRecordedExperimentData();
    EXPECT_EQ(experiment.planners.size(), 1u);
    EXPECT_EQ(experiment.planners.at(0).runs.size(), 1u);
    return experiment.planners.at(0).runs.at(0);
}

TEST(PlanColumns, AUsersControlBenchmarkRecordsThem) {
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    ompl::tools::Benchmark benchmark(setup, "mine");
    addPlanColumns(benchmark, setup);
    benchmark.addPlanner(std::make_shared<IterationLimitedRRT>(setup.getSpaceInformation()));
    benchmark.benchmark(oneRun());
    const ompl::tools::Benchmark::RunProperties& run = onlyRun(benchmark);
    ASSERT_EQ(run.at("solved BOOLEAN"), "1");
    EXPECT_EQ(run.at("plan valid BOOLEAN"), "1");
    EXPECT_EQ(run.at("plan reaches goal BOOLEAN"), "1");
    EXPECT_EQ(run.at("plan violations INTEGER"), "0");
    EXPECT_EQ(run.at("plan broken rules VARCHAR"), "");
    EXPECT_GE(std::stoul(run.at("plan steps INTEGER")), std::stoul(run.at("path nodes INTEGER")));
    EXPECT_GE(std::stoul(run.at("path contact modes INTEGER")), 1u);
}

// With a simplification budget the run also gets the simplifier's columns: the plan's quality and
// cost before and after, the simplified plan never longer nor dearer, and valid.
TEST(PlanColumns, ASimplifyingBenchmarkRecordsBeforeAndAfter) {
    constexpr double kSimplifyTime = 1e9;  // [s]: the simplifier runs to its end (deterministic)
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    ompl::tools::Benchmark benchmark(setup, "mine");
    addPlanColumns(benchmark, setup, kSimplifyTime);
    benchmark.addPlanner(std::make_shared<IterationLimitedRRT>(setup.getSpaceInformation()));
    benchmark.benchmark(oneRun());
    const ompl::tools::Benchmark::RunProperties& run = onlyRun(benchmark);
    ASSERT_EQ(run.at("solved BOOLEAN"), "1");
    EXPECT_EQ(run.at("plan valid BOOLEAN"), "1");
    EXPECT_EQ(run.at("simplified plan valid BOOLEAN"), "1");
    EXPECT_GE(std::stod(run.at("simplification time REAL")), 0.0);
    EXPECT_LE(std::stod(run.at("simplified plan length REAL")), std::stod(run.at("plan length REAL")) + 1e-9);
    EXPECT_LE(std::stod(run.at("simplified plan cost REAL")), std::stod(run.at("plan cost REAL")) + 1e-9);
}

TEST(PlanColumns, AGeometricRunWithoutAPathGetsNone) {
    // Geometric RRT on problem 01 adds no state within a few hundred iterations (a segment must be
    // quasi-statically feasible throughout), so the run has no path and no plan to check.
    ManipulationSetup control(loadProblem(test::problemPath("01_move_and_pivot_block")));
    const auto geometric = makeGeometricSetup(control);
    ompl::tools::Benchmark benchmark(*geometric, "mine");
    addPlanColumns(benchmark, *geometric);
    benchmark.addPlanner(std::make_shared<EvaluationLimitedRRT>(geometric->getSpaceInformation()));
    benchmark.benchmark(oneRun());
    const ompl::tools::Benchmark::RunProperties& run = onlyRun(benchmark);
    ASSERT_EQ(run.at("graph states INTEGER"), "1");
    EXPECT_EQ(run.count("path nodes INTEGER"), 0u);
    EXPECT_EQ(run.count("plan valid BOOLEAN"), 0u);
}

TEST(PlanColumns, AGeometricRunWithAPathGetsThem) {
    // The path of the start alone: a one-step plan that does not reach the goal.
    ManipulationSetup control(loadProblem(test::problemPath("01_move_and_pivot_block")));
    const auto geometric = makeGeometricSetup(control);
    geometric->setup();
    const ompl::base::SpaceInformationPtr& si = geometric->getSpaceInformation();
    auto path = std::make_shared<ompl::geometric::PathGeometric>(si, geometric->getProblemDefinition()->getStartState(0));
    geometric->getProblemDefinition()->addSolutionPath(path, /*approximate=*/true, /*difference=*/1.0, "test");
    ompl::tools::Benchmark::RunProperties run;
    run["time REAL"] = "0.5";
    EXPECT_EQ(recordPlanColumns(*geometric, *allocateGeometricPlanner(si, "GeometricRRT"), run), "");
    EXPECT_EQ(run.at("path nodes INTEGER"), "1");
    EXPECT_EQ(run.count("path contact modes INTEGER"), 0u);
    EXPECT_EQ(run.at("plan steps INTEGER"), "1");
    EXPECT_EQ(run.at("plan reaches goal BOOLEAN"), "0");
    EXPECT_EQ(run.at("plan valid BOOLEAN") == "1", run.at("plan violations INTEGER") == "0");
}

TEST(PlanColumns, WithoutThemABenchmarkHasNone) {
    // The columns come from addPlanColumns() alone, not from the setup.
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    ompl::tools::Benchmark benchmark(setup, "plain");
    benchmark.addPlanner(std::make_shared<IterationLimitedRRT>(setup.getSpaceInformation()));
    benchmark.benchmark(oneRun());
    EXPECT_EQ(onlyRun(benchmark).count("plan valid BOOLEAN"), 0u);
}

}  // namespace
}  // namespace cmgp
