// ModeGuidedControlSampler and ModeGuidedRRT on problem 01 (a 2 x 2 block of 1 kg on a table, two
// fingers of at most 6 N): without fingers the only way forward is a relocation (the block rests on
// the table, so placing fingers needs no kept finger); with a finger on the left face, pushing the
// block right is feasible (sliding friction 0.3 x 10 N = 3 N < 6 N), so the sampler moves it toward
// a target on the right. Stock control::RRT with the sampler solves the problem with a plan that
// OMPL re-propagates and cmgp's checker accepts (iteration-limited, so deterministic under the
// test main's fixed seed).

#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/control/PathControl.h>

#include "cmgp/checker/PlanChecker.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/ModeGuidedControlSampler.h"
#include "cmgp/planners/PlanBuilder.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

using ControlType = ContactModeControlSpace::ControlType;
using Kind = ContactModeControlSpace::Kind;

// control::RRT iterations (one ptc evaluation each) enough for problem 01.
constexpr unsigned int kRrtIterations = 30000;

class ModeGuidedSamplerTest : public ::testing::Test {
protected:
    ModeGuidedSamplerTest()
        : setup_(loadProblem(test::problemPath("01_move_and_pivot_block"))),
          source_(setup_.getStateSpace()),
          dest_(setup_.getStateSpace()) {
        setup_.setup();
        const Problem& problem = setup_.model().problem();
        ManipulationStateSpace::setPose(source_.get(), problem.start);
        for (unsigned int i = 0; i < 2; ++i) ManipulationStateSpace::setFinger(source_.get(), i, std::nullopt);
        ManipulationStateSpace::setPose(dest_.get(), Pose2(3.0, 1.0, 0.0));
        for (unsigned int i = 0; i < 2; ++i) ManipulationStateSpace::setFinger(dest_.get(), i, std::nullopt);
    }

    ManipulationSetup setup_;
    ompl::base::ScopedState<> source_;
    ompl::base::ScopedState<> dest_;
};

TEST_F(ModeGuidedSamplerTest, RelocatesFingersWhenNoModeCanMoveTheObject) {
    const auto& si = setup_.getSpaceInformation();
    ModeGuidedControlSampler sampler(si.get());
    ompl::control::Control* control = si->allocControl();
    const unsigned int steps = sampler.sampleTo(control, source_.get(), dest_.get());
    ASSERT_EQ(steps, 1u);
    const auto* c = control->as<ControlType>();
    EXPECT_EQ(c->kind, Kind::kRelocate);
    // The object stays where it was; at least one finger is now on the object, and the state is valid.
    const Pose2 reached = ManipulationStateSpace::pose(dest_.get());
    EXPECT_DOUBLE_EQ(reached.x(), 2.0);
    EXPECT_DOUBLE_EQ(reached.y(), 1.0);
    EXPECT_FALSE(placedContacts(setup_.manipulationSpace()->fingerContacts(dest_.get())).empty());
    EXPECT_TRUE(si->isValid(dest_.get()));
    si->freeControl(control);
}

TEST_F(ModeGuidedSamplerTest, PushesTowardTheTargetAndWritesTheReplayedState) {
    const auto& si = setup_.getSpaceInformation();
    // Finger 0 at the middle of the left face, (-1, 0) in the body frame.
    ManipulationStateSpace::setFinger(source_.get(), 0,
                                      setup_.model().problem().objectOutline.project(Vector2(-1.0, 0.0)));
    ASSERT_TRUE(si->isValid(source_.get()));
    ModeGuidedControlSampler sampler(si.get());
    ompl::control::Control* control = si->allocControl();
    const unsigned int steps = sampler.sampleTo(control, source_.get(), dest_.get());
    ASSERT_GE(steps, 1u);
    EXPECT_EQ(control->as<ControlType>()->kind, Kind::kMove);
    const Pose2 reached = ManipulationStateSpace::pose(dest_.get());
    EXPECT_GT(reached.x(), 2.0);
    EXPECT_NEAR(reached.y(), 1.0, 1e-3);
    // dest is exactly what OMPL's propagation of the control reproduces.
    ompl::base::ScopedState<> replay(setup_.getStateSpace());
    si->propagate(source_.get(), control, static_cast<int>(steps), replay.get());
    EXPECT_EQ(si->distance(replay.get(), dest_.get()), 0.0);
    EXPECT_EQ(ManipulationStateSpace::fingerCoordinate(dest_.get(), 0),
              ManipulationStateSpace::fingerCoordinate(source_.get(), 0));
    si->freeControl(control);
}

TEST(ModeGuidedRRT, SolvesProblem01WithAValidPlan) {
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    auto planner = std::make_shared<ModeGuidedRRT>(setup.getSpaceInformation());
    EXPECT_EQ(planner->getName(), "ModeGuidedRRT");
    setup.setPlanner(planner);
    setup.setup();
    // control::RRT evaluates the condition once per iteration: an exact iteration limit.
    unsigned int evaluations = 0;
    ASSERT_EQ(setup.solve(ompl::base::PlannerTerminationCondition(
                  [&evaluations] { return ++evaluations > kRrtIterations; })),
              ompl::base::PlannerStatus::EXACT_SOLUTION);
    auto& path = setup.getSolutionPath();
    EXPECT_TRUE(path.check());
    const Plan plan = buildPlan(*setup.manipulationSpace(), &path, PlanPlannerInfo{});
    EXPECT_TRUE(plan.solved);
    const PlanCheckReport report = checkPlan(setup.model().problem(), plan);
    for (const PlanViolation& v : report.violations) ADD_FAILURE() << v.step << " " << v.rule << ": " << v.message;
}

}  // namespace
}  // namespace cmgp
