// PlanObjective's named weights and cost, and ContactPlanObjective's motion cost between two states
// of problem 01 (a 2 x 2 block: l from its area).

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>

#include "cmgp/common/Exception.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "cmgp/planners/PlanObjective.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

TEST(PlanObjective, NamedObjectivesWeighOneTermOrAll) {
    const PlanQuality quality{3, 5, 8.0};
    constexpr double l = 2.0;
    EXPECT_DOUBLE_EQ(PlanObjective::named("weighted").cost(quality, l), 8.0 / l + 3.0 + 5.0);
    EXPECT_DOUBLE_EQ(PlanObjective::named("length").cost(quality, l), 8.0 / l);
    EXPECT_DOUBLE_EQ(PlanObjective::named("relocations").cost(quality, l), 3.0);
    EXPECT_DOUBLE_EQ(PlanObjective::named("mode-switches").cost(quality, l), 5.0);
    EXPECT_EQ(PlanObjective::names().size(), 4u);
    for (const std::string& name : PlanObjective::names()) EXPECT_NO_THROW(PlanObjective::named(name));
    EXPECT_THROW(PlanObjective::named("shortest"), Exception);
}

TEST(ContactPlanObjective, MotionCostIsLengthOverLPlusARelocation) {
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    setup.setup();
    const double l = setup.model().mechanics().characteristicLength;
    const ContactPlanObjective objective(setup.getSpaceInformation(), PlanObjective{});
    ompl::base::ScopedState<> a(setup.getStateSpace());
    ompl::base::ScopedState<> b(setup.getStateSpace());
    ManipulationStateSpace::setPose(a.get(), Pose2(2.0, 1.0, 0.0));
    ManipulationStateSpace::setPose(b.get(), Pose2(2.5, 0.8, -0.3));
    for (unsigned int i = 0; i < 2; ++i) {
        ManipulationStateSpace::setFinger(a.get(), i, std::nullopt);
        ManipulationStateSpace::setFinger(b.get(), i, std::nullopt);
    }
    EXPECT_NEAR(objective.motionCost(a.get(), b.get()).value(), (0.5 + 0.2 + 0.3) / l, 1e-12);
    ManipulationStateSpace::setFinger(b.get(), 0, 0.5);
    EXPECT_NEAR(objective.motionCost(a.get(), b.get()).value(), (0.5 + 0.2 + 0.3) / l + 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(objective.stateCost(a.get()).value(), objective.identityCost().value());
}

}  // namespace
}  // namespace cmgp
