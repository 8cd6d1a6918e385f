// The geometric baseline's physics on problem 01 (a 2 x 2 block of 1 kg, weight 10 N, on a table;
// two fingers of at most 6 N normal force, mu_manipulator 0.8) and problem 07 (planar pushing):
// - resting on the table the block is in equilibrium without fingers; lifted 0.5 m it is not, even
//   pinched by two fingers (2 x 0.8 x 6 N = 9.6 N < 10 N, the problem file's own comment);
// - on the planar table the support holds the object anywhere;
// - pushing it 0.5 m right with a finger on its left face is quasi-static (sliding friction 3 N < 6 N),
//   sliding it without fingers is not;
// - a segment whose fingers change becomes a relocation at the first pose, then moves of at most
//   kGeometricSubStep.

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/planners/rrt/RRT.h>

#include "cmgp/common/Exception.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/GeometricBaseline.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

class GeometricBaselineTest : public ::testing::Test {
protected:
    explicit GeometricBaselineTest(const std::string& problem = "01_move_and_pivot_block")
        : control_(loadProblem(test::problemPath(problem))), geometric_(makeGeometricSetup(control_)) {
        geometric_->setup();
    }

    /// A state of the geometric setup: pose and the fingers at body-frame points (or off the object).
    ompl::base::ScopedState<> state(const Pose2& pose, const std::vector<std::optional<Vector2>>& fingers) const {
        ompl::base::ScopedState<> s(geometric_->getStateSpace());
        ManipulationStateSpace::setPose(s.get(), pose);
        for (unsigned int i = 0; i < fingers.size(); ++i) {
            if (fingers[i]) {
                ManipulationStateSpace::setFinger(s.get(), i,
                                                  control_.model().problem().objectOutline.project(*fingers[i]));
            } else {
                ManipulationStateSpace::setFinger(s.get(), i, std::nullopt);
            }
        }
        return s;
    }

    ManipulationSetup control_;
    std::unique_ptr<ompl::geometric::SimpleSetup> geometric_;
};

// geometric::RRT iterations (one condition evaluation each) of the smoke run.
constexpr unsigned int kRrtIterations = 200;

const std::optional<Vector2> kLeftFace = Vector2(-1.0, 0.0);
const std::optional<Vector2> kRightFace = Vector2(1.0, 0.0);
const std::optional<Vector2> kNoFinger;

TEST_F(GeometricBaselineTest, StatesNeedStaticEquilibrium) {
    const auto& si = geometric_->getSpaceInformation();
    EXPECT_TRUE(si->isValid(state(Pose2(2.0, 1.0, 0.0), {kNoFinger, kNoFinger}).get()));
    EXPECT_FALSE(si->isValid(state(Pose2(2.0, 1.5, 0.0), {kNoFinger, kNoFinger}).get()));
    EXPECT_FALSE(si->isValid(state(Pose2(2.0, 1.5, 0.0), {kLeftFace, kRightFace}).get()));
}

TEST_F(GeometricBaselineTest, PushingIsValidSlidingAloneIsNot) {
    const auto& si = geometric_->getSpaceInformation();
    const auto start = state(Pose2(2.0, 1.0, 0.0), {kLeftFace, kNoFinger});
    EXPECT_TRUE(si->checkMotion(start.get(), state(Pose2(2.5, 1.0, 0.0), {kLeftFace, kNoFinger}).get()));

    const auto bare = state(Pose2(2.0, 1.0, 0.0), {kNoFinger, kNoFinger});
    const auto slid = state(Pose2(2.5, 1.0, 0.0), {kNoFinger, kNoFinger});
    EXPECT_FALSE(si->checkMotion(bare.get(), slid.get()));
    ompl::base::ScopedState<> last(geometric_->getStateSpace());
    std::pair<ompl::base::State*, double> lastValid{last.get(), -1.0};
    EXPECT_FALSE(si->getMotionValidator()->checkMotion(bare.get(), slid.get(), lastValid));
    EXPECT_EQ(lastValid.second, 0.0);  // already the first sub-step is infeasible
    EXPECT_DOUBLE_EQ(ManipulationStateSpace::pose(last.get()).x(), 2.0);
}

TEST_F(GeometricBaselineTest, PlanOfASegmentRelocatesThenMoves) {
    const auto a = state(Pose2(2.0, 1.0, 0.0), {kNoFinger, kNoFinger});
    const auto b = state(Pose2(2.5, 1.0, 0.0), {kLeftFace, kNoFinger});
    const Plan plan = geometricPlan(*control_.manipulationSpace(), {a.get(), b.get()});
    // start, relocate, then ceil(0.5 / 0.2) = 3 moves.
    ASSERT_EQ(plan.steps.size(), 5u);
    EXPECT_EQ(plan.steps[0].event, PlanEvent::kStart);
    EXPECT_EQ(plan.steps[1].event, PlanEvent::kRelocate);
    EXPECT_DOUBLE_EQ(plan.steps[1].pose.x(), 2.0);
    ASSERT_TRUE(plan.steps[1].fingers[0].has_value());
    EXPECT_TRUE(plan.steps[1].fingers[0]->isApprox(Vector2(-1.0, 0.0)));
    for (std::size_t k = 2; k < 5; ++k) EXPECT_EQ(plan.steps[k].event, PlanEvent::kMove);
    EXPECT_DOUBLE_EQ(plan.steps.back().pose.x(), 2.5);
    EXPECT_FALSE(plan.solved);
}

class PlanarGeometricBaselineTest : public GeometricBaselineTest {
protected:
    PlanarGeometricBaselineTest() : GeometricBaselineTest("07_narrow_passage_pushing") {}
};

TEST_F(PlanarGeometricBaselineTest, TheSupportHoldsTheObjectAnywhere) {
    const auto& si = geometric_->getSpaceInformation();
    const Pose2 start = control_.model().problem().start;
    EXPECT_TRUE(si->isValid(state(start, {kNoFinger}).get()));
    EXPECT_TRUE(si->isValid(state(Pose2(start.x(), start.y(), 0.3), {kNoFinger}).get()));
}

TEST_F(GeometricBaselineTest, StockGeometricRrtRunsOnTheSetup) {
    // The planner starts from the valid start state and grows without crashing; whether it solves
    // the problem (it should not: the block must travel on contact manifolds) is not asserted.
    geometric_->setPlanner(allocateGeometricPlanner(geometric_->getSpaceInformation(), "GeometricRRT"));
    unsigned int evaluations = 0;
    const ompl::base::PlannerStatus status = geometric_->solve(
        ompl::base::PlannerTerminationCondition([&evaluations] { return ++evaluations > kRrtIterations; }));
    EXPECT_NE(status, ompl::base::PlannerStatus::INVALID_START);
    EXPECT_NE(status, ompl::base::PlannerStatus::CRASH);
}

TEST_F(GeometricBaselineTest, EveryGeometricPlannerIsAllocatedByName) {
    ASSERT_EQ(geometricPlannerNames(), std::vector<std::string>{"GeometricRRT"});
    const ompl::base::PlannerPtr planner = allocateGeometricPlanner(geometric_->getSpaceInformation(), "GeometricRRT");
    ASSERT_NE(dynamic_cast<ompl::geometric::RRT*>(planner.get()), nullptr);
    EXPECT_EQ(planner->getSpaceInformation(), geometric_->getSpaceInformation());
    EXPECT_EQ(planner->getName(), "RRT");
}

TEST_F(GeometricBaselineTest, AnUnknownGeometricPlannerNamesTheKnownOnes) {
    try {
        allocateGeometricPlanner(geometric_->getSpaceInformation(), "ContactModeRRT");
        FAIL() << "no exception";
    } catch (const Exception& error) {
        EXPECT_STREQ(error.what(), "unknown geometric planner \"ContactModeRRT\" (known: GeometricRRT)");
    }
}

}  // namespace
}  // namespace cmgp
