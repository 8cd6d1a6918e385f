// ProblemBuilder: a problem built in code equals the same problem read from a file, field for
// field (derived fields included); defaults and derived quantities match their analytic values;
// every rule of the format still applies, with the builder's name and the field path in the message.

#include "cmgp/io/ProblemBuilder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "cmgp/io/ProblemLoader.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

constexpr double kHalfPi = 1.5707963267948966;
constexpr double kTwoPi = 6.283185307179586;

// The builder's version of examples/problems/04_block_up_cliff.yaml.
ProblemBuilder blockUpCliff() {
    ProblemBuilder builder("block_up_cliff");
    builder
        .description(
            "Paper problem 4: one finger takes a block from the floor up a 7 m cliff face and onto its top (push, "
            "push along the wall, pivot).")
        .verticalWorld({0.0, -10.0})
        .addObjectPiece({{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}})
        .mass(1.0)
        .addBoxObstacle("floor", {4.0, -1.5}, {8.0, 3.0})
        .addBoxObstacle("cliff", {-4.0, 2.0}, {8.0, 10.0}, 0.0)
        .friction(0.3, 0.8)
        .fingers(1, 0.125)
        .maxFingerNormalForce(50.0)
        .start({4.5, 0.5, 0.0})
        .goal({-3.0, 7.5, 0.0}, {0.2, 0.2, std::nullopt})
        .bounds({{{-8.0, 8.0}, {0.0, 9.0}, {-3.141592653589793, 3.141592653589793}}});
    return builder;
}

// The same problem as a file, written by hand with every optional field.
const std::string kEveryField = R"(format: cmgp-problem/1
name: every_field
description: "a \"quoted\" description"
world: {type: vertical, gravity: [0.0, -10.0]}
object:
  pieces:
    - [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]
  mass: 2.5
  center_of_mass: [0.1, -0.2]
environment:
  - {name: table, polygon: [[-10.0, -3.0], [10.0, -3.0], [10.0, 0.0], [-10.0, 0.0]]}
  - {box: {center: [5.0, 1.0], size: [1.0, 2.0], angle: 0.3}}
friction: {environment: 0.3, manipulator: 0.8}
fingers:
  count: 2
  radius: 0.15
  max_normal_force: 6.0
  forbidden_segments:
    - [[1.0, -0.2], [1.0, 0.2]]
  workspaces:
    - [[-4.0, -4.0], [4.0, 4.0]]
    - [[-3.0, -3.0], [3.0, 3.0]]
  initial:
    - [-1.0, 0.25]
    - [1.0, 0.5]
start: [2.0, 1.0, 0.0]
goal:
  pose: [2.0, 1.0, -1.5707963267948966]
  tolerance: [0.632, null, 0.0632]
bounds: [[0.0, 4.0], [0.0, 4.0], [-6.283185307179586, 6.283185307179586]]
planner:
  rotation_weight: "1.5"
  goal_bias: "0.25"
)";

ProblemBuilder everyField() {
    ProblemBuilder builder("every_field");
    builder.description("a \"quoted\" description")
        .verticalWorld({0.0, -10.0})
        .addObjectPiece({{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}})
        .mass(2.5)
        .centerOfMass({0.1, -0.2})
        .addObstacle("table", {{-10.0, -3.0}, {10.0, -3.0}, {10.0, 0.0}, {-10.0, 0.0}})
        .addBoxObstacle("", {5.0, 1.0}, {1.0, 2.0}, 0.3)
        .friction(0.3, 0.8)
        .fingers(2, 0.15)
        .maxFingerNormalForce(6.0)
        .addForbiddenSegment({{1.0, -0.2}, {1.0, 0.2}})
        .addFingerWorkspace({{-4.0, -4.0}, {4.0, 4.0}})
        .addFingerWorkspace({{-3.0, -3.0}, {3.0, 3.0}})
        .initialFingers({{-1.0, 0.25}, {1.0, 0.5}})
        .start({2.0, 1.0, 0.0})
        .goal({2.0, 1.0, -kHalfPi}, {0.632, std::nullopt, 0.0632})
        .bounds({{{0.0, 4.0}, {0.0, 4.0}, {-kTwoPi, kTwoPi}}})
        .plannerParameter("rotation_weight", "1.5")
        .plannerParameter("goal_bias", "0.25");
    return builder;
}

::testing::AssertionResult samePoints(const std::vector<Vector2>& actual, const std::vector<Vector2>& expected) {
    if (actual.size() != expected.size()) {
        return ::testing::AssertionFailure() << actual.size() << " points vs " << expected.size();
    }
    for (std::size_t i = 0; i < actual.size(); ++i) {
        if (actual[i] != expected[i]) {
            return ::testing::AssertionFailure() << "point " << i << ": (" << actual[i].transpose() << ") vs ("
                                                 << expected[i].transpose() << ")";
        }
    }
    return ::testing::AssertionSuccess();
}

// Every field except sourcePath, compared exactly (both come from the same loader).
void expectSameProblem(const Problem& actual, const Problem& expected) {
    EXPECT_EQ(actual.name, expected.name);
    EXPECT_EQ(actual.description, expected.description);
    EXPECT_EQ(actual.worldType, expected.worldType);
    EXPECT_EQ(actual.gravity, expected.gravity);
    EXPECT_EQ(actual.supportMaxForce, expected.supportMaxForce);
    EXPECT_EQ(actual.supportMaxTorque, expected.supportMaxTorque);
    ASSERT_EQ(actual.objectPieces.size(), expected.objectPieces.size());
    for (std::size_t i = 0; i < actual.objectPieces.size(); ++i) {
        EXPECT_TRUE(samePoints(actual.objectPieces[i], expected.objectPieces[i])) << "piece " << i;
    }
    EXPECT_TRUE(samePoints(actual.objectOutline.vertices(), expected.objectOutline.vertices()));
    EXPECT_EQ(actual.mass, expected.mass);
    EXPECT_EQ(actual.centerOfMass, expected.centerOfMass);
    ASSERT_EQ(actual.environment.size(), expected.environment.size());
    for (std::size_t i = 0; i < actual.environment.size(); ++i) {
        EXPECT_EQ(actual.environment[i].name, expected.environment[i].name);
        EXPECT_TRUE(samePoints(actual.environment[i].polygon, expected.environment[i].polygon)) << "obstacle " << i;
    }
    EXPECT_EQ(actual.muEnvironment, expected.muEnvironment);
    EXPECT_EQ(actual.muManipulator, expected.muManipulator);
    EXPECT_EQ(actual.fingerCount, expected.fingerCount);
    EXPECT_EQ(actual.fingerRadius, expected.fingerRadius);
    EXPECT_EQ(actual.fingerMaxNormalForce, expected.fingerMaxNormalForce);
    ASSERT_EQ(actual.forbiddenSegments.size(), expected.forbiddenSegments.size());
    for (std::size_t i = 0; i < actual.forbiddenSegments.size(); ++i) {
        EXPECT_EQ(actual.forbiddenSegments[i].first, expected.forbiddenSegments[i].first);
        EXPECT_EQ(actual.forbiddenSegments[i].second, expected.forbiddenSegments[i].second);
    }
    ASSERT_EQ(actual.fingerWorkspaces.size(), expected.fingerWorkspaces.size());
    for (std::size_t i = 0; i < actual.fingerWorkspaces.size(); ++i) {
        EXPECT_EQ(actual.fingerWorkspaces[i].min, expected.fingerWorkspaces[i].min);
        EXPECT_EQ(actual.fingerWorkspaces[i].max, expected.fingerWorkspaces[i].max);
    }
    EXPECT_TRUE(samePoints(actual.initialFingers, expected.initialFingers));
    EXPECT_EQ(actual.start.vector(), expected.start.vector());
    EXPECT_EQ(actual.goal.pose.vector(), expected.goal.pose.vector());
    EXPECT_EQ(actual.goal.tolerance, expected.goal.tolerance);
    EXPECT_EQ(actual.bounds, expected.bounds);
    EXPECT_EQ(actual.plannerParameters, expected.plannerParameters);
}

TEST(ProblemBuilder, ReferenceProblem04EqualsTheFile) {
    expectSameProblem(blockUpCliff().build(), loadProblem(test::problemPath("04_block_up_cliff")));
}

TEST(ProblemBuilder, EveryOptionalFieldEqualsTheHandWrittenFile) {
    expectSameProblem(everyField().build(), parseProblem(kEveryField, "every_field.yaml"));
}

TEST(ProblemBuilder, YamlReadsBackToTheBuiltProblem) {
    const ProblemBuilder builder = everyField();
    expectSameProblem(parseProblem(builder.toYaml(), "saved.yaml"), builder.build());
    EXPECT_EQ(builder.build().sourcePath, "every_field (ProblemBuilder)");
}

TEST(ProblemBuilder, NumbersRoundTripBitForBit) {
    // 0.1 + 0.2 = 0.30000000000000004 is not the double nearest 0.3: a rounded writer would lose it.
    const double x = 0.1 + 0.2;
    const Problem problem = blockUpCliff().start({4.5 + x, 0.5, 0.0}).build();
    EXPECT_EQ(problem.start.x(), 4.5 + x);
}

TEST(ProblemBuilder, CenterOfMassDefaultsToTheAreaCentroid) {
    // An L of the unit squares [0,2]x[0,1] (area 2, centroid (1, 0.5)) and [0,1]x[1,2] (area 1,
    // centroid (0.5, 1.5)): centroid (2 (1, 0.5) + (0.5, 1.5)) / 3 = (5/6, 5/6). On a table, so
    // that alone it is at rest at the start (plan rule 5).
    const ProblemBuilder lOnly = ProblemBuilder("l_shape")
                                     .planarWorldWithFriction(0.5)
                                     .addObjectPiece({{0.0, 0.0}, {2.0, 0.0}, {2.0, 1.0}, {0.0, 1.0}})
                                     .addObjectPiece({{0.0, 1.0}, {1.0, 1.0}, {1.0, 2.0}, {0.0, 2.0}})
                                     .mass(1.0)
                                     .friction(0.3, 0.8)
                                     .fingers(1, 0.1)
                                     .start({0.0, 0.0, 0.0})
                                     .goal({1.0, 0.0, 0.0}, {0.1, 0.1, 0.1})
                                     .bounds({{{-1.0, 3.0}, {-1.0, 3.0}, {-3.2, 3.2}}});
    const Problem l = lOnly.build();
    EXPECT_NEAR(l.centerOfMass.x(), 5.0 / 6.0, 1e-12);
    EXPECT_NEAR(l.centerOfMass.y(), 5.0 / 6.0, 1e-12);
    EXPECT_NEAR(l.objectOutline.area(), 3.0, 1e-12);
    EXPECT_EQ(l.objectOutline.vertices().size(), 6u);
}

TEST(ProblemBuilder, PlanarSupportFrictionGivesTheUniformPressureLimits) {
    // Problem format: f_max = mu m g, m_max = mu m g c with c the mean distance of the area from the
    // centre of mass. For a square of side a, c = a (sqrt(2) + ln(1 + sqrt(2))) / 6 = 0.38260 a.
    constexpr double kMu = 0.5;
    constexpr double kMass = 2.0;
    const Problem problem = ProblemBuilder("planar_square")
                                .planarWorldWithFriction(kMu)
                                .addObjectPiece({{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}})
                                .mass(kMass)
                                .friction(0.3, 0.8)
                                .fingers(1, 0.1)
                                .start({0.0, 0.0, 0.0})
                                .goal({1.0, 0.0, 0.0}, {0.1, 0.1, std::nullopt})
                                .bounds({{{-2.0, 2.0}, {-2.0, 2.0}, {-3.2, 3.2}}})
                                .build();
    const double force = kMu * kMass * kStandardGravity;
    const double meanDistance = (std::sqrt(2.0) + std::log(1.0 + std::sqrt(2.0))) / 6.0;
    EXPECT_EQ(problem.worldType, WorldType::kPlanar);
    EXPECT_NEAR(problem.supportMaxForce, force, 1e-12);
    EXPECT_NEAR(problem.supportMaxTorque, force * meanDistance, 1e-3 * force * meanDistance);
    EXPECT_TRUE(problem.environment.empty());

    const Problem limits = ProblemBuilder(problem.name)
                               .planarWorld(1.0, 2.5)
                               .addObjectPiece(problem.objectPieces[0])
                               .mass(kMass)
                               .friction(0.3, 0.8)
                               .fingers(1, 0.1)
                               .start(problem.start)
                               .goal(problem.goal.pose, problem.goal.tolerance)
                               .bounds(problem.bounds)
                               .build();
    EXPECT_EQ(limits.supportMaxForce, 1.0);
    EXPECT_EQ(limits.supportMaxTorque, 2.5);
}

TEST(ProblemBuilder, MissingRequiredFieldsAreReportedByBuild) {
    CMGP_EXPECT_THROW_WITH(ProblemBuilder("empty").build(), "empty (ProblemBuilder): world: missing required field");
    const ProblemBuilder noStart = ProblemBuilder("no_start")
                  .verticalWorld({0.0, -10.0})
                  .addObjectPiece({{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}})
                  .mass(1.0)
                  .friction(0.3, 0.8)
                  .fingers(1, 0.1)
                  .goal({1.0, 0.0, 0.0}, {0.1, 0.1, 0.1})
                  .bounds({{{-1.0, 3.0}, {-1.0, 3.0}, {-3.2, 3.2}}});
    CMGP_EXPECT_THROW_WITH(noStart.build(), "no_start (ProblemBuilder): start: missing required field");
    CMGP_EXPECT_THROW_WITH(ProblemBuilder("no_mass").verticalWorld({0.0, -10.0}).addObjectPiece(
                               {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}})
                               .build(),
                           "object.mass: missing required field");
    CMGP_EXPECT_THROW_WITH(ProblemBuilder("no_count")
                               .verticalWorld({0.0, -10.0})
                               .addObjectPiece({{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}})
                               .mass(1.0)
                               .friction(0.3, 0.8)
                               .maxFingerNormalForce(1.0)
                               .build(),
                           "fingers.count: missing required field");
}

TEST(ProblemBuilder, EveryRuleOfTheFormatStillApplies) {
    CMGP_EXPECT_THROW_WITH(
        blockUpCliff().addObstacle("clockwise", {{0.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}, {1.0, 0.0}}).build(),
        "block_up_cliff (ProblemBuilder): environment[2].polygon:");
    CMGP_EXPECT_THROW_WITH(blockUpCliff().mass(-1.0).build(), "object.mass:");
    CMGP_EXPECT_THROW_WITH(blockUpCliff().start({4.5, 0.2, 0.0}).build(), "start");
    CMGP_EXPECT_THROW_WITH(ProblemBuilder("Bad-Name").build(), "is not a valid name");
    CMGP_EXPECT_THROW_WITH(blockUpCliff().fingers(1, std::numeric_limits<double>::infinity()).build(),
                           "fingers.radius: expected a finite number, got .inf");
    CMGP_EXPECT_THROW_WITH(blockUpCliff().initialFingers({{0.5, 0.0}, {-0.5, 0.0}}).build(), "fingers.initial");
    CMGP_EXPECT_THROW_WITH(blockUpCliff().addFingerWorkspace({{0.0, 0.0}, {1.0, 1.0}}).addFingerWorkspace(
                               {{0.0, 0.0}, {1.0, 1.0}})
                               .build(),
                           "fingers.workspaces");
}

// Strings go to the problem as they are: through YAML text a description over 2000 bytes came back
// cut ("… (N more bytes)"), and one quoting more than 200 bytes did not parse.
TEST(ProblemBuilder, StringsReachTheProblemWhole) {
    for (const std::string& text : {std::string(5000, 'x'), "a \"" + std::string(300, 'y') + "\" b"}) {
        const ProblemBuilder builder = blockUpCliff().description(text);
        EXPECT_EQ(builder.build().description, text);
        EXPECT_EQ(parseProblem(builder.toYaml(), "saved.yaml").description, text);
    }
}

TEST(ProblemBuilder, RepeatedPlannerParameterIsRejected) {
    CMGP_EXPECT_THROW_WITH(
        blockUpCliff().plannerParameter("goal_bias", "0.1").plannerParameter("goal_bias", "0.2").build(),
        "block_up_cliff (ProblemBuilder): planner.goal_bias: duplicate key");
}

TEST(ProblemBuilder, LaterSettersOverwriteAndAddersAppend) {
    const Problem problem = blockUpCliff()
                                .friction(0.1, 0.2)
                                .friction(0.4, 0.9)
                                .verticalWorld({0.0, -9.81})
                                .addBoxObstacle("ledge", {0.0, 12.0}, {1.0, 1.0}, kHalfPi / 2.0)
                                .build();
    EXPECT_EQ(problem.muEnvironment, 0.4);
    EXPECT_EQ(problem.muManipulator, 0.9);
    EXPECT_EQ(problem.gravity, Vector2(0.0, -9.81));
    ASSERT_EQ(problem.environment.size(), 3u);
    EXPECT_EQ(problem.environment[2].name, "ledge");
    // A unit box turned by 45 degrees about (0, 12): its corners lie sqrt(2)/2 from the centre on the axes.
    for (const Vector2& corner : problem.environment[2].polygon) {
        EXPECT_NEAR((corner - Vector2(0.0, 12.0)).norm(), std::sqrt(0.5), 1e-12);
        EXPECT_NEAR(std::abs(corner.x() - 0.0) * std::abs(corner.y() - 12.0), 0.0, 1e-12);
    }
}

}  // namespace
}  // namespace cmgp
