// ContactModePathSimplifier: its invariants on ContactModeRRT solutions of every reference problem
// (iteration-limited solves, a simplifier that runs until no shortcut helps: deterministic under the
// test main's seed): the simplified plan starts where the planner's did, reaches the goal, passes
// the independent checker, is never longer and never costs more. A worked example with a known
// shortcut: on problem 01's table, a path that pushes the block 1 m right (one relocation) and then
// 0.5 m back left (a second relocation) to a goal at x = 2.5 becomes one 0.5 m push with one
// relocation. The same path and seed give the same simplified plan.

#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/control/PathControl.h>
#include <ompl/util/RandomNumbers.h>

#include <filesystem>
#include <string>

#include "cmgp/checker/PlanChecker.h"
#include "cmgp/io/PlanWriter.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ContactModePathSimplifier.h"
#include "cmgp/planners/ContactModeRRT.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PlanBuilder.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

using ControlType = ContactModeControlSpace::ControlType;
using Kind = ContactModeControlSpace::Kind;

// Iterations per solve: enough for most runs of every reference problem.
constexpr std::size_t kIterationLimit = 500;
// Iterations for the solves the invariants need a solution of: enough for every run seen (problem
// 07's tail needs thousands).
constexpr std::size_t kSolvedIterationLimit = 20000;
// Lengths and costs closer than this are equal.
constexpr double kTolerance = 1e-9;
constexpr std::uint_fast32_t kRelocationSeed = 11;
// Relocations drawn for each push of the hand-made detour: enough that one lands on the face to
// push (the push back needs both fingers moved to the right face).
constexpr unsigned int kDetourRelocationAttempts = 200;

ompl::base::PlannerTerminationCondition never() {
    return ompl::base::PlannerTerminationCondition([] { return false; });
}

class SimplifiedReferenceProblem : public ::testing::TestWithParam<std::string> {};

TEST_P(SimplifiedReferenceProblem, KeepsStartAndGoalPassesTheCheckerAndIsNeverLonger) {
    const Problem problem = loadProblem(GetParam());
    ManipulationSetup setup(problem);
    setup.setup();
    const auto& planner = dynamic_cast<const ContactModeRRT&>(*setup.getPlanner());
    setup.solve(ompl::base::PlannerTerminationCondition(
        [&planner] { return planner.iterations() >= kSolvedIterationLimit; }));
    ASSERT_TRUE(setup.haveExactSolutionPath());
    ompl::control::PathControl& path = setup.getSolutionPath();
    const ompl::base::ScopedState<> start(setup.getStateSpace(), path.getState(0));
    const Plan before = buildPlan(*setup.manipulationSpace(), &path, {});

    ContactModePathSimplifier simplifier(setup.getSpaceInformation(), setup.getGoal());
    const ContactModePathSimplifier::Report report = simplifier.simplify(path, never());

    EXPECT_TRUE(report.checked);
    EXPECT_TRUE(setup.getStateSpace()->equalStates(path.getState(0), start.get()));
    EXPECT_TRUE(path.check()) << "OMPL's re-propagation disagrees with the simplified path";
    const Plan after = buildPlan(*setup.manipulationSpace(), &path, {});
    EXPECT_TRUE(after.solved);
    const PlanCheckReport check = checkPlan(problem, after);
    for (const PlanViolation& violation : check.violations) ADD_FAILURE() << formatViolation(violation);
    const PlanQuality qualityBefore = planQuality(before);
    const PlanQuality qualityAfter = planQuality(after);
    EXPECT_EQ(report.before.relocations, qualityBefore.relocations);
    EXPECT_EQ(report.after.relocations, qualityAfter.relocations);
    EXPECT_LE(qualityAfter.length, qualityBefore.length + kTolerance);
    const PlanObjective objective;
    const double l = setup.model().mechanics().characteristicLength;
    EXPECT_LE(objective.cost(qualityAfter, l), objective.cost(qualityBefore, l) + kTolerance);
    if (report.shortcuts > 0) {
        EXPECT_LT(objective.cost(qualityAfter, l), objective.cost(qualityBefore, l));
    }
}

// "problem_01_move_and_pivot_block" (the file stems are [a-z0-9_]+).
std::string problemName(const ::testing::TestParamInfo<std::string>& info) {
    return "problem_" + std::filesystem::path(info.param).stem().string();
}

INSTANTIATE_TEST_SUITE_P(ReferenceProblems, SimplifiedReferenceProblem,
                         ::testing::ValuesIn(test::referenceProblemPaths()), problemName);

// solveAnytime() with three iteration-limited runs: each run solves problem 01 afresh, the cheapest
// simplified plan is kept as the solution path and its cost is the one reported.
// Problem 01 with its goal moved to the block pushed 0.5 m right, unrotated: short plans, so a
// simplification run to its end is quick.
Problem pushProblem() {
    Problem problem = loadProblem(test::problemPath("01_move_and_pivot_block"));
    problem.goal.pose = Pose2(2.5, 1.0, 0.0);
    problem.goal.tolerance = {0.02, 0.02, 0.02};
    return problem;
}

TEST(Anytime, KeepsTheCheapestOfItsRunsAsTheSolution) {
    constexpr std::size_t kRuns = 3;
    const Problem problem = pushProblem();
    ManipulationSetup setup(problem);
    setup.setup();
    const auto& planner = dynamic_cast<const ContactModeRRT&>(*setup.getPlanner());
    ManipulationSetup::AnytimeSettings settings;
    settings.simplifyTime = 1e9;  // [s]: each simplification runs to its end (deterministic)
    settings.maxRuns = kRuns;
    const ManipulationSetup::AnytimeResult result = setup.solveAnytime(
        ompl::base::PlannerTerminationCondition([&planner] { return planner.iterations() >= kIterationLimit; }),
        settings);
    EXPECT_EQ(result.runs, kRuns);
    ASSERT_GE(result.solutions, 1u);
    EXPECT_EQ(result.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    ASSERT_TRUE(setup.haveExactSolutionPath());
    const Plan plan = buildPlan(*setup.manipulationSpace(), &setup.getSolutionPath(), {});
    EXPECT_TRUE(plan.solved);
    EXPECT_TRUE(checkPlan(problem, plan).valid());
    const double l = setup.model().mechanics().characteristicLength;
    EXPECT_NEAR(settings.objective.cost(planQuality(plan), l), result.bestCost, kTolerance);
    ASSERT_TRUE(result.simplification.has_value());
    EXPECT_NEAR(settings.objective.cost(result.simplification->after, l), result.bestCost, kTolerance);
}

class DetourTest : public ::testing::Test {
protected:
    DetourTest() : setup_(pushProblem()) { setup_.setup(); }

    // Appends to `path` a relocation (drawn with `rng`) and the push from its last state toward
    // `target` with both table contacts in `slide`.
    void appendPush(ompl::control::PathControl& path, ModeGuidedExtension& extension, const Pose2& target,
                    ContactState slide, ompl::RNG& rng) {
        const ompl::base::State* from = path.getState(path.getStateCount() - 1);
        const ExtensionSource source =
            extension.source(from, setup_.model().contacts(ManipulationStateSpace::pose(from)));
        const ContactMode mode(std::vector<ContactState>(source.environment_O.size(), slide));
        const std::vector<Twist2> directions = extension.progressDirections(source, mode, target);
        ASSERT_FALSE(directions.empty());
        const auto append = [&](const ExtensionEdge& edge) {
            ompl::control::Control* control = setup_.getSpaceInformation()->allocControl();
            auto* c = control->as<ControlType>();
            c->kind = Kind::kRelocate;
            c->fingers.resize(setup_.manipulationSpace()->fingerCount());
            for (unsigned int i = 0; i < c->fingers.size(); ++i) {
                c->fingers[i] = ManipulationStateSpace::fingerCoordinate(edge.fingers, i);
            }
            path.append(edge.fingers, control, 1.0);
            c->kind = Kind::kMove;
            c->fingers.clear();
            c->move = edge.motion.command;
            ompl::base::ScopedState<> reached(setup_.getStateSpace(), edge.fingers);
            ManipulationStateSpace::setPose(reached.get(), edge.motion.path.back().pose);
            path.append(reached.get(), control, static_cast<double>(edge.motion.steps()));
            setup_.getSpaceInformation()->freeControl(control);
            return true;
        };
        ASSERT_TRUE(extension.extendRelocated(source, mode, target, directions, false, rng, append,
                                              [] { return false; }));
    }

    // Out to x = 3 and back to the goal at x = 2.5: two relocations, 1.5 m.
    ompl::control::PathControl detour() {
        ompl::control::PathControl path(setup_.getSpaceInformation());
        ompl::base::ScopedState<> start(setup_.getStateSpace());
        ManipulationStateSpace::setPose(start.get(), setup_.model().problem().start);
        for (unsigned int i = 0; i < 2; ++i) ManipulationStateSpace::setFinger(start.get(), i, std::nullopt);
        path.append(start.get());
        ModeGuidedExtension extension(setup_.getSpaceInformation().get());
        extension.settings().relocationAttempts = kDetourRelocationAttempts;
        ompl::RNG rng(kRelocationSeed);
        appendPush(path, extension, Pose2(3.0, 1.0, 0.0), ContactState::kRightSlide, rng);
        appendPush(path, extension, setup_.model().problem().goal.pose, ContactState::kLeftSlide, rng);
        return path;
    }

    ManipulationSetup setup_;
};

TEST_F(DetourTest, OutAndBackBecomesOnePush) {
    ompl::control::PathControl path = detour();
    const Plan before = buildPlan(*setup_.manipulationSpace(), &path, {});
    ASSERT_TRUE(before.solved);
    const PlanCheckReport check = checkPlan(setup_.model().problem(), before);
    for (const PlanViolation& violation : check.violations) ADD_FAILURE() << formatViolation(violation);
    ASSERT_TRUE(check.valid());
    const PlanQuality original = planQuality(before);
    ASSERT_EQ(original.relocations, 2u);
    ASSERT_NEAR(original.length, 1.5, 0.05);

    ContactModePathSimplifier simplifier(setup_.getSpaceInformation(), setup_.getGoal());
    const ContactModePathSimplifier::Report report = simplifier.simplify(path, never());
    ASSERT_TRUE(report.checked);
    EXPECT_GE(report.shortcuts, 1u);
    const Plan after = buildPlan(*setup_.manipulationSpace(), &path, {});
    EXPECT_TRUE(after.solved);
    EXPECT_TRUE(checkPlan(setup_.model().problem(), after).valid());
    const PlanQuality simplified = planQuality(after);
    EXPECT_EQ(simplified.relocations, 1u);
    EXPECT_NEAR(simplified.length, 0.5, 0.05);
    EXPECT_EQ(report.after.relocations, simplified.relocations);
    EXPECT_DOUBLE_EQ(report.after.length, simplified.length);
}

TEST_F(DetourTest, SameSeedGivesTheSamePlan) {
    constexpr std::uint_fast32_t kSimplifierSeed = 5;
    std::string plans[2];
    for (std::string& plan : plans) {
        ompl::control::PathControl path = detour();
        ContactModePathSimplifier simplifier(setup_.getSpaceInformation(), setup_.getGoal());
        simplifier.setSeed(kSimplifierSeed);
        simplifier.simplify(path, never());
        plan = planToJson(buildPlan(*setup_.manipulationSpace(), &path, {}));
    }
    EXPECT_EQ(plans[0], plans[1]);
}

TEST_F(DetourTest, ATerminatedSimplifierLeavesThePathAsItWas) {
    ompl::control::PathControl path = detour();
    const std::string original = planToJson(buildPlan(*setup_.manipulationSpace(), &path, {}));
    ContactModePathSimplifier simplifier(setup_.getSpaceInformation(), setup_.getGoal());
    const ContactModePathSimplifier::Report report =
        simplifier.simplify(path, ompl::base::PlannerTerminationCondition([] { return true; }));
    EXPECT_EQ(report.shortcuts, 0u);
    EXPECT_EQ(planToJson(buildPlan(*setup_.manipulationSpace(), &path, {})), original);
}

}  // namespace
}  // namespace cmgp
