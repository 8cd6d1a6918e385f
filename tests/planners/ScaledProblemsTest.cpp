// The reference problems scaled to a twentieth (problem 01's block becomes 10 cm) and ten times
// their size: every length of the problem is scaled, forces and masses are not (a torque limit
// scales with its lever). The plan rules' tolerances scale with the object (eps_gap = min(1 mm,
// L / 100)), so a planner that hides a millimetre gap in a fixed tolerance fails here first.
// ContactModeRRT plans each with an iteration limit, and the plan passes the independent checker.

#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>

#include <string>
#include <tuple>

#include "cmgp/checker/PlanChecker.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/io/ProblemWriter.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PlanBuilder.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

// Iterations per solve: enough for every scaled reference problem to be solved.
constexpr std::size_t kIterationLimit = 3000;

Vector2 scaled(const Vector2& p, double s) { return s * p; }

Polygon scaled(const Polygon& polygon, double s) {
    Polygon out;
    for (const Vector2& v : polygon) out.push_back(scaled(v, s));
    return out;
}

// `problem` with every length multiplied by s, written and loaded again so that everything derived
// from the lengths (outline, centre of mass, tolerances) is derived anew.
Problem scaledProblem(Problem problem, double s) {
    for (Polygon& piece : problem.objectPieces) piece = scaled(piece, s);
    problem.centerOfMass = scaled(problem.centerOfMass, s);
    for (Obstacle& obstacle : problem.environment) obstacle.polygon = scaled(obstacle.polygon, s);
    problem.supportMaxTorque *= s;
    problem.fingerRadius *= s;
    for (Segment& segment : problem.forbiddenSegments) segment = {scaled(segment.first, s), scaled(segment.second, s)};
    for (Box2& box : problem.fingerWorkspaces) box = Box2{scaled(box.min, s), scaled(box.max, s)};
    for (Vector2& finger : problem.initialFingers) finger = scaled(finger, s);
    problem.start.translation = scaled(problem.start.translation, s);
    problem.goal.pose.translation = scaled(problem.goal.pose.translation, s);
    for (int axis = 0; axis < 2; ++axis) {
        auto& radius = problem.goal.tolerance[static_cast<std::size_t>(axis)];
        if (radius) *radius *= s;
        auto& range = problem.bounds[static_cast<std::size_t>(axis)];
        range = {s * range.first, s * range.second};
    }
    problem.name += "_scaled";
    return parseProblem(problemToYaml(problem), problem.name + ".yaml");
}

class ScaledReferenceProblem : public ::testing::TestWithParam<std::tuple<std::string, double>> {};

TEST_P(ScaledReferenceProblem, IsSolvedWithAValidPlan) {
    const auto& [name, scale] = GetParam();
    const Problem problem = scaledProblem(loadProblem(test::problemPath(name)), scale);
    ManipulationSetup setup(problem, ManipulationSetup::problemSettings(problem));
    setup.setup();
    const auto& planner = dynamic_cast<const ContactModeRRT&>(*setup.getPlanner());
    setup.solve(ompl::base::PlannerTerminationCondition(
        [&planner] { return planner.iterations() >= kIterationLimit; }));
    ASSERT_TRUE(setup.haveExactSolutionPath());
    const Plan plan = buildPlan(*setup.manipulationSpace(), &setup.getSolutionPath(), PlanPlannerInfo{});
    EXPECT_TRUE(plan.solved);
    const PlanCheckReport report = checkPlan(problem, plan);
    for (const PlanViolation& violation : report.violations) ADD_FAILURE() << formatViolation(violation);
    ASSERT_TRUE(report.largestLoadedGap.has_value());
    EXPECT_LE(*report.largestLoadedGap, report.gapLimit);
}

std::string testName(const ::testing::TestParamInfo<std::tuple<std::string, double>>& info) {
    const double scale = std::get<1>(info.param);
    return "problem_" + std::get<0>(info.param) + (scale < 1.0 ? "_small" : "_large");
}

INSTANTIATE_TEST_SUITE_P(ReferenceProblems, ScaledReferenceProblem,
                         ::testing::Combine(::testing::Values("01_move_and_pivot_block", "02_pick_up_blade",
                                                              "03_unpacking", "04_block_up_cliff",
                                                              "05_obstacle_course", "06_inhand_t_shape",
                                                              "07_narrow_passage_pushing"),
                                            ::testing::Values(0.05, 10.0)),
                         testName);

}  // namespace
}  // namespace cmgp
