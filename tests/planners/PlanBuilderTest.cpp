// buildPlan() on ContactModeRRT solutions of every reference problem, several seeds each (every
// solve's planner and samplers draw fresh seeds from the test main's fixed one; iteration limits
// keep the runs reproducible): OMPL's re-propagation of the solution path agrees with the tree, and
// the dense plan, with every mode and force the builder wrote, passes the independent checker.

#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/control/PathControl.h>

#include <filesystem>
#include <string>

#include "cmgp/checker/PlanChecker.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PlanBuilder.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

// Solves per reference problem.
constexpr int kRunsPerProblem = 10;
// Iterations per solve: enough for most runs of every reference problem (an unsolved run's
// approximate path is held to the same checks).
constexpr std::size_t kIterationLimit = 500;

class PlannedReferenceProblem : public ::testing::TestWithParam<std::string> {};

// PathControl::check() propagates every edge from its stored start state with the
// QuasistaticPropagator, one integration step per unit of duration, each step from the state
// OMPL stored (theta in [-pi, pi)), and compares the end with the stored state; buildPlan()
// replays the same edges with ForwardIntegrator::integrate(). Both must reproduce the tree.
TEST_P(PlannedReferenceProblem, SolutionsReplayExactlyAndPassTheChecker) {
    const Problem problem = loadProblem(GetParam());
    int solved = 0;
    for (int run = 0; run < kRunsPerProblem; ++run) {
        ManipulationSetup setup(problem);
        setup.setup();
        const auto& planner = dynamic_cast<const ContactModeRRT&>(*setup.getPlanner());
        setup.solve(ompl::base::PlannerTerminationCondition(
            [&planner] { return planner.iterations() >= kIterationLimit; }));
        ASSERT_TRUE(setup.haveSolutionPath()) << "run " << run;
        ompl::control::PathControl& path = setup.getSolutionPath();
        EXPECT_TRUE(path.check()) << "run " << run << ": OMPL's re-propagation disagrees with the tree";
        const Plan plan = buildPlan(*setup.manipulationSpace(), &path, PlanPlannerInfo{});
        const PlanCheckReport report = checkPlan(problem, plan);
        for (const PlanViolation& violation : report.violations) {
            ADD_FAILURE() << "run " << run << ": " << formatViolation(violation);
        }
        solved += plan.solved ? 1 : 0;
    }
    EXPECT_GT(solved, 0);
}

// "problem_01_move_and_pivot_block" (the file stems are [a-z0-9_]+).
std::string problemName(const ::testing::TestParamInfo<std::string>& info) {
    return "problem_" + std::filesystem::path(info.param).stem().string();
}

INSTANTIATE_TEST_SUITE_P(ReferenceProblems, PlannedReferenceProblem,
                         ::testing::ValuesIn(test::referenceProblemPaths()), problemName);

}  // namespace
}  // namespace cmgp
