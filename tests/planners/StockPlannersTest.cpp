// The stock OMPL control planners ManipulationSetup offers as baselines (random contact modes, no
// mode guidance) on cmgp's spaces: the state sampler copes with tree states outside the sampling
// bounds (control EST samples near them; OMPL's RealVectorStateSampler asserts on an empty
// interval), and every offered stock planner runs on every reference problem without crashing.

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>

#include <algorithm>
#include <string>

#include "cmgp/io/ProblemLoader.h"
#include "cmgp/planners/ManipulationSetup.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

TEST(ManipulationStateSampler, SamplesNearACentreOutsideTheBoundsWithinTheBounds) {
    ManipulationSetup setup(loadProblem(test::problemPath("01_move_and_pivot_block")));
    setup.setup();
    const auto& bounds = setup.model().problem().bounds;  // x in [0, 4], y in [0, 4]
    ompl::base::ScopedState<> centre(setup.manipulationSpace());
    ompl::base::ScopedState<> sample(setup.manipulationSpace());
    ompl::base::StateSamplerPtr sampler = setup.manipulationSpace()->allocStateSampler();
    // Far outside in x (beyond the upper bound) and y (below the lower one), much farther than the
    // neighbourhood size.
    for (const Pose2& outside : {Pose2(9.0, -3.0, 0.5), Pose2(-5.0, 12.0, -2.0)}) {
        ManipulationStateSpace::setPose(centre.get(), outside);
        for (int i = 0; i < 100; ++i) {
            sampler->sampleUniformNear(sample.get(), centre.get(), 0.1);
            const Pose2 pose = ManipulationStateSpace::pose(sample.get());
            EXPECT_GE(pose.x(), bounds[0].first);
            EXPECT_LE(pose.x(), bounds[0].second);
            EXPECT_GE(pose.y(), bounds[1].first);
            EXPECT_LE(pose.y(), bounds[1].second);
        }
    }
}

TEST(StockPlanners, EveryOfferedStockPlannerRunsOnEveryReferenceProblem) {
    const std::vector<std::string>& names = ManipulationSetup::plannerNames();
    ASSERT_NE(std::find(names.begin(), names.end(), "EST"), names.end());
    for (const std::string& path : test::referenceProblemPaths()) {
        for (const char* name : {"RRT", "KPIECE1", "SST", "EST", "PDST"}) {
            ManipulationSetup setup(loadProblem(path), {}, name);
            setup.setup();
            const ompl::base::PlannerStatus status = setup.solve(0.2);
            EXPECT_NE(status, ompl::base::PlannerStatus::CRASH) << path << " " << name;
            EXPECT_NE(status, ompl::base::PlannerStatus::INVALID_START) << path << " " << name;
        }
    }
}

}  // namespace
}  // namespace cmgp
