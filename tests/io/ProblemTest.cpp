#include "cmgp/domain/Problem.h"

#include <cmath>

#include <gtest/gtest.h>

namespace cmgp {
namespace {


GoalRegion goalAt(const Pose2& pose, std::optional<double> rx, std::optional<double> ry, std::optional<double> rt) {
    GoalRegion goal;
    goal.pose = pose;
    goal.tolerance = {rx, ry, rt};
    return goal;
}

TEST(Problem, NormalizedDistanceSumsSquaredRatios) {
    // (0.3 / 0.6)^2 + (-0.2 / 0.4)^2 + (0.05 / 0.1)^2 = 0.25 + 0.25 + 0.25.
    const GoalRegion goal = goalAt(Pose2(1.0, 2.0, 0.5), 0.6, 0.4, 0.1);
    EXPECT_NEAR(goal.normalizedDistance(Pose2(1.3, 1.8, 0.55)), 0.75, 1e-12);
    EXPECT_TRUE(goal.contains(Pose2(1.3, 1.8, 0.55)));
    EXPECT_FALSE(goal.contains(Pose2(1.6, 2.0, 0.6)));  // 1 + 1 = 2
    EXPECT_EQ(goal.normalizedDistance(goal.pose), 0.0);
}

TEST(Problem, NormalizedDistanceWrapsTheAngle) {
    // Goal at theta = pi - 0.05, pose at -pi + 0.05: the wrapped difference is 0.1, not 2 pi - 0.1,
    // so (0.1 / 0.2)^2 = 0.25. A pose a full turn away is the same pose.
    const GoalRegion goal = goalAt(Pose2(0.0, 0.0, kPi - 0.05), 1.0, 1.0, 0.2);
    EXPECT_NEAR(goal.normalizedDistance(Pose2(0.0, 0.0, -kPi + 0.05)), 0.25, 1e-12);
    EXPECT_NEAR(goal.normalizedDistance(Pose2(0.0, 0.0, kPi - 0.05 + 4.0 * kPi)), 0.0, 1e-12);
}

TEST(Problem, NullRadiusIgnoresTheAxis) {
    const GoalRegion goal = goalAt(Pose2(0.0, 0.0, 0.0), 0.5, std::nullopt, std::nullopt);
    EXPECT_NEAR(goal.normalizedDistance(Pose2(0.25, 100.0, 3.0)), 0.25, 1e-12);
    const GoalRegion anywhere = goalAt(Pose2(0.0, 0.0, 0.0), std::nullopt, std::nullopt, std::nullopt);
    EXPECT_EQ(anywhere.normalizedDistance(Pose2(5.0, -5.0, 2.0)), 0.0);
}

TEST(Problem, WeightUsesGravityOrStandardGravity) {
    Problem problem;
    problem.mass = 2.0;
    problem.worldType = WorldType::kVertical;
    problem.gravity = Vector2(3.0, -4.0);
    EXPECT_DOUBLE_EQ(problem.weight(), 10.0);  // 2 * |(3, -4)|
    problem.worldType = WorldType::kPlanar;
    EXPECT_DOUBLE_EQ(problem.weight(), 2.0 * kStandardGravity);
}

TEST(Problem, CharacteristicLengthIsHalfTheBoundingBoxDiagonal) {
    // T shape: bounding box [-0.5, 0.5] x [-0.5, 0.5], half diagonal sqrt(2) / 2.
    Problem problem;
    problem.objectPieces = {{Vector2(-0.5, 0.0), Vector2(0.5, 0.0), Vector2(0.5, 0.5), Vector2(-0.5, 0.5)},
                            {Vector2(-0.25, -0.5), Vector2(0.25, -0.5), Vector2(0.25, 0.0), Vector2(-0.25, 0.0)}};
    EXPECT_DOUBLE_EQ(problem.characteristicLength(), std::sqrt(2.0) / 2.0);
    EXPECT_EQ(Problem{}.characteristicLength(), 0.0);
}

}  // namespace
}  // namespace cmgp
