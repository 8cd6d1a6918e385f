#include "cmgp/io/ProblemLoader.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "cmgp/common/Exception.h"
#include "cmgp/geometry/ContactDetector.h"
#include "cmgp/io/ProblemWriter.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {


// A valid vertical-world problem using every optional field; each test below breaks one thing.
// The 2 x 2 block rests on the table at (2, 1); the box obstacle spans x in [4.5, 5.5], y in [0, 2].
const std::string kBase = R"(format: cmgp-problem/1
name: base_problem
description: "a base problem"
world:
  type: vertical
  gravity: [0.0, -10.0]
object:
  pieces:
    - [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]
  mass: 1.0
environment:
  - {name: table, polygon: [[-10.0, -3.0], [10.0, -3.0], [10.0, 0.0], [-10.0, 0.0]]}
  - {name: step, box: {center: [5.0, 1.0], size: [1.0, 2.0], angle: 0.0}}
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
  tolerance: [0.632, 0.632, 0.0632]
bounds: [[0.0, 4.0], [0.0, 4.0], [-6.3, 6.3]]
planner:
  rotation_weight: 1.0
  goal_bias: "0.25"
)";

// The same problem in a planar world.
const std::string kPlanarWorld = "world:\n  type: planar\n  support: {max_force: 1.0, max_torque: 2.5}\n";
const std::string kVerticalWorld = "world:\n  type: vertical\n  gravity: [0.0, -10.0]\n";

// `text` with the single occurrence of `from` replaced by `to`.
std::string replaced(const std::string& text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "not found: " << from;
    EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "not unique: " << from;
    if (at == std::string::npos) return text;
    std::string result = text;
    return result.replace(at, from.size(), to);
}

std::string mutated(const std::string& from, const std::string& to) { return replaced(kBase, from, to); }

std::string planar(const std::string& world) { return replaced(kBase, kVerticalWorld, world); }

// Expects the text to be rejected with "p.yaml: <message>".
void expectRejected(const std::string& yaml, const std::string& message) {
    CMGP_EXPECT_THROW_WITH(parseProblem(yaml, "p.yaml"), "p.yaml: " + message);
}

// Every field of two problems is identical (sourcePath aside), bit for bit.
void expectProblemsEqual(const Problem& a, const Problem& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.description, b.description);
    EXPECT_EQ(a.worldType, b.worldType);
    EXPECT_EQ(a.gravity, b.gravity);
    EXPECT_EQ(a.supportMaxForce, b.supportMaxForce);
    EXPECT_EQ(a.supportMaxTorque, b.supportMaxTorque);
    EXPECT_EQ(a.objectPieces, b.objectPieces);
    EXPECT_EQ(a.objectOutline.vertices(), b.objectOutline.vertices());
    EXPECT_EQ(a.mass, b.mass);
    EXPECT_EQ(a.centerOfMass, b.centerOfMass);
    ASSERT_EQ(a.environment.size(), b.environment.size());
    for (std::size_t i = 0; i < a.environment.size(); ++i) {
        EXPECT_EQ(a.environment[i].name, b.environment[i].name);
        EXPECT_EQ(a.environment[i].polygon, b.environment[i].polygon);
    }
    EXPECT_EQ(a.muEnvironment, b.muEnvironment);
    EXPECT_EQ(a.muManipulator, b.muManipulator);
    EXPECT_EQ(a.fingerCount, b.fingerCount);
    EXPECT_EQ(a.fingerRadius, b.fingerRadius);
    EXPECT_EQ(a.fingerMaxNormalForce, b.fingerMaxNormalForce);
    EXPECT_EQ(a.forbiddenSegments, b.forbiddenSegments);
    ASSERT_EQ(a.fingerWorkspaces.size(), b.fingerWorkspaces.size());
    for (std::size_t i = 0; i < a.fingerWorkspaces.size(); ++i) {
        EXPECT_EQ(a.fingerWorkspaces[i].min, b.fingerWorkspaces[i].min);
        EXPECT_EQ(a.fingerWorkspaces[i].max, b.fingerWorkspaces[i].max);
    }
    EXPECT_EQ(a.initialFingers, b.initialFingers);
    EXPECT_EQ(a.start.vector(), b.start.vector());
    EXPECT_EQ(a.goal.pose.vector(), b.goal.pose.vector());
    EXPECT_EQ(a.goal.tolerance, b.goal.tolerance);
    EXPECT_EQ(a.bounds, b.bounds);
    EXPECT_EQ(a.plannerParameters, b.plannerParameters);
}

// ---------------------------------------------------------------- valid files

TEST(ProblemLoader, BaseDocumentLoads) {
    const Problem p = parseProblem(kBase, "p.yaml");
    EXPECT_EQ(p.name, "base_problem");
    EXPECT_EQ(p.description, "a base problem");
    EXPECT_EQ(p.sourcePath, "p.yaml");
    EXPECT_EQ(p.worldType, WorldType::kVertical);
    EXPECT_EQ(p.gravity, Vector2(0.0, -10.0));
    EXPECT_DOUBLE_EQ(p.weight(), 10.0);
    EXPECT_DOUBLE_EQ(p.characteristicLength(), std::sqrt(2.0));
    EXPECT_EQ(p.centerOfMass, Vector2::Zero());
    EXPECT_DOUBLE_EQ(p.objectOutline.perimeter(), 8.0);
    ASSERT_EQ(p.environment.size(), 2u);
    EXPECT_EQ(p.environment[0].name, "table");
    EXPECT_EQ(p.fingerCount, 2);
    EXPECT_EQ(p.fingerMaxNormalForce, 6.0);
    ASSERT_EQ(p.forbiddenSegments.size(), 1u);
    ASSERT_EQ(p.fingerWorkspaces.size(), 2u);
    EXPECT_EQ(p.fingerWorkspaces[1].min, Vector2(-3.0, -3.0));
    EXPECT_EQ(p.initialFingers, (std::vector<Vector2>{Vector2(-1.0, 0.25), Vector2(1.0, 0.5)}));
    EXPECT_EQ(p.goal.tolerance[2], 0.0632);
    EXPECT_EQ(p.bounds[2], std::make_pair(-6.3, 6.3));
    // Planner values stay strings, in file order, quoted or not.
    EXPECT_EQ(p.plannerParameters,
              (std::vector<std::pair<std::string, std::string>>{{"rotation_weight", "1.0"}, {"goal_bias", "0.25"}}));
}

TEST(ProblemLoader, BoxBecomesCounterClockwisePolygon) {
    // Expected corners: centre (5, 1) +- half the size (0.5, 1), counter-clockwise from lower left.
    const Problem p = parseProblem(kBase, "p.yaml");
    EXPECT_EQ(p.environment[1].polygon,
              (Polygon{Vector2(4.5, 0.0), Vector2(5.5, 0.0), Vector2(5.5, 2.0), Vector2(4.5, 2.0)}));

    // Rotated by 90 degrees the 1 x 2 box lies along x: corners (5 +- 1, 1 -+ 0.5), still CCW.
    const Problem r = parseProblem(mutated("angle: 0.0}", "angle: 1.5707963267948966}"), "p.yaml");
    const Polygon& box = r.environment[1].polygon;
    ASSERT_EQ(box.size(), 4u);
    EXPECT_TRUE(test::matricesNear(box[0], Vector2(6.0, 0.5), 1e-12));
    EXPECT_TRUE(test::matricesNear(box[1], Vector2(6.0, 1.5), 1e-12));
    EXPECT_TRUE(test::matricesNear(box[2], Vector2(4.0, 1.5), 1e-12));
    EXPECT_TRUE(test::matricesNear(box[3], Vector2(4.0, 0.5), 1e-12));
    EXPECT_GT(signedArea(box), 0.0);

    // The angle may be left out (0).
    const Problem d = parseProblem(mutated(", angle: 0.0}", "}"), "p.yaml");
    EXPECT_EQ(d.environment[1].polygon, p.environment[1].polygon);
}

TEST(ProblemLoader, OptionalFieldsMayBeOmitted) {
    std::string text = kBase;
    for (const std::string& line :
         {std::string("description: \"a base problem\"\n"), std::string("  max_normal_force: 6.0\n"),
          std::string("  forbidden_segments:\n    - [[1.0, -0.2], [1.0, 0.2]]\n"),
          std::string("  workspaces:\n    - [[-4.0, -4.0], [4.0, 4.0]]\n    - [[-3.0, -3.0], [3.0, 3.0]]\n"),
          std::string("  initial:\n    - [-1.0, 0.25]\n    - [1.0, 0.5]\n"),
          std::string("planner:\n  rotation_weight: 1.0\n  goal_bias: \"0.25\"\n")}) {
        text = replaced(text, line, "");
    }
    const Problem p = parseProblem(text, "p.yaml");
    EXPECT_EQ(p.description, "");
    EXPECT_FALSE(p.fingerMaxNormalForce.has_value());
    EXPECT_TRUE(p.forbiddenSegments.empty());
    EXPECT_TRUE(p.fingerWorkspaces.empty());
    EXPECT_TRUE(p.initialFingers.empty());
    EXPECT_TRUE(p.plannerParameters.empty());
}

TEST(ProblemLoader, NullMaxNormalForceMeansUnlimited) {
    const Problem p = parseProblem(mutated("max_normal_force: 6.0", "max_normal_force: null"), "p.yaml");
    EXPECT_FALSE(p.fingerMaxNormalForce.has_value());
}

TEST(ProblemLoader, NullToleranceRadiusIgnoresAxis) {
    const Problem p = parseProblem(mutated("[0.632, 0.632, 0.0632]", "[0.632, ~, null]"), "p.yaml");
    EXPECT_EQ(p.goal.tolerance[0], 0.632);
    EXPECT_FALSE(p.goal.tolerance[1].has_value());
    EXPECT_FALSE(p.goal.tolerance[2].has_value());
    // Only x counts: 0.5 / 0.632 < 1 whatever y and theta are.
    EXPECT_TRUE(p.goal.contains(Pose2(2.5, 100.0, 3.0)));
    EXPECT_FALSE(p.goal.contains(Pose2(2.7, 1.0, -kPi / 2.0)));
}

TEST(ProblemLoader, GoalOutsideBoundsIsAccepted) {
    // Not a rule of the problem format: only the start must lie inside the bounds.
    const Problem p = parseProblem(mutated("pose: [2.0, 1.0, -1.5707963267948966]", "pose: [9.0, 1.0, 0.0]"), "p.yaml");
    EXPECT_EQ(p.goal.pose.x(), 9.0);
}

// The weight is the planner's force scale: zero gravity leaves it nothing to scale forces by.
TEST(ProblemLoader, ZeroGravityVerticalWorldIsRejected) {
    expectRejected(mutated("gravity: [0.0, -10.0]", "gravity: [0, 0]"),
                   "world.gravity: the weight m |g| = 0 N is outside [1e-12, 1e+12]");
}

TEST(ProblemLoader, EmptyEnvironmentIsAccepted) {
    std::string text = mutated(
        "  - {name: table, polygon: [[-10.0, -3.0], [10.0, -3.0], [10.0, 0.0], [-10.0, 0.0]]}\n"
        "  - {name: step, box: {center: [5.0, 1.0], size: [1.0, 2.0], angle: 0.0}}\n",
        "");
    text = replaced(text, "environment:\n", "environment: []\n");
    // In free space only the fingers hold the block (at rest, rule 5): unlimited finger forces.
    text = replaced(text, "max_normal_force: 6.0", "max_normal_force: null");
    EXPECT_TRUE(parseProblem(text, "p.yaml").environment.empty());
}

TEST(ProblemLoader, PlanarWorldLoads) {
    const Problem p = parseProblem(planar(kPlanarWorld), "p.yaml");
    EXPECT_EQ(p.worldType, WorldType::kPlanar);
    EXPECT_EQ(p.supportMaxForce, 1.0);
    EXPECT_EQ(p.supportMaxTorque, 2.5);
    EXPECT_DOUBLE_EQ(p.weight(), 9.81);
}

TEST(ProblemLoader, SupportFrictionGivesUniformPressureLimits) {
    // A 2 x 1 rectangle [-a, a] x [-b, b] (a = 1, b = 0.5) of mass 2 with mu = 0.5:
    // f_max = mu m g = 0.5 * 2 * 9.81 = 9.81 N, m_max = f_max c with c the mean distance of the
    // area from the centre, c = d/3 + (a^3 ln((d + b)/a) + b^3 ln((d + a)/b)) / (6ab), d = |(a, b)|
    // (integrating r over the four corner triangles in polar coordinates).
    std::string text = planar("world:\n  type: planar\n  support: {friction: 0.5}\n");
    text = replaced(text, "[[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]",
                    "[[-1.0, -0.5], [1.0, -0.5], [1.0, 0.5], [-1.0, 0.5]]");
    text = replaced(text, "  mass: 1.0\n", "  mass: 2.0\n");
    text = replaced(text, "start: [2.0, 1.0, 0.0]", "start: [2.0, 0.5, 0.0]");
    text = replaced(text, "    - [-1.0, 0.25]\n    - [1.0, 0.5]\n", "    - [-1.0, 0.25]\n    - [1.0, 0.25]\n");
    text = replaced(text, "    - [[1.0, -0.2], [1.0, 0.2]]\n", "    - [[1.0, -0.4], [1.0, 0.4]]\n");
    const Problem p = parseProblem(text, "p.yaml");
    const double a = 1.0;
    const double b = 0.5;
    const double d = std::hypot(a, b);
    const double c = d / 3.0 + (a * a * a * std::log((d + b) / a) + b * b * b * std::log((d + a) / b)) / (6.0 * a * b);
    EXPECT_NEAR(p.supportMaxForce, 9.81, 1e-12);
    EXPECT_NEAR(p.supportMaxTorque, 9.81 * c, 1e-12);
    EXPECT_NEAR(c, 0.5932, 1e-4);  // sanity: between b = 0.5 and |(a, b)| = 1.118
}

// f_max is the planar world's force scale: a frictionless table gives it none.
TEST(ProblemLoader, SupportFrictionZeroIsRejected) {
    expectRejected(planar("world:\n  type: planar\n  support: {friction: 0}\n"),
                   "world.support.friction: the support's f_max = mu m g = 0 N is outside [1e-12, 1e+12]");
}

TEST(ProblemLoader, SmallStartPenetrationIsTolerated) {
    // 5e-4 m into the table: within the default 1e-3 m, beyond a tolerance of 1e-4 m.
    const std::string text = mutated("start: [2.0, 1.0, 0.0]", "start: [2.0, 0.9995, 0.0]");
    EXPECT_NO_THROW(parseProblem(text, "p.yaml"));
    ProblemLoadOptions strict;
    strict.maxPenetration = 1e-4;
    CMGP_EXPECT_THROW_WITH(parseProblem(text, "p.yaml", strict),
                           "p.yaml: start: the object penetrates the environment by 0.0005 m");
}

// A unit block resting on a 30 degree slope (the top face of a tilted box, normal (-1/2, sqrt(3)/2)
// through the origin: the block's centre is 0.5 m above it), no fingers touching, friction `mu`.
TEST(ProblemLoader, StartThatIsNotAtRestIsRejected) {
    // tan 30 deg = 0.577: friction 0.3 lets the block slide down, 0.7 holds it (plan-format.md rule 5).
    EXPECT_NO_THROW(parseProblem(test::blockOnSlopeProblem("0.7"), "p.yaml"));
    CMGP_EXPECT_THROW_WITH(parseProblem(test::blockOnSlopeProblem("0.3"), "p.yaml"),
                           "p.yaml: start: the object is not at rest at the start pose: 0 finger(s) and 2 environment "
                           "pair(s) within the gap limit of 1 mm leave 2.3");
}

// The parser gives the fields as written: no rule applied (a negative mass), nothing derived (the
// box stays a box, no centre of mass); a field it cannot read ends it, recorded for its turn.
TEST(ProblemLoader, ParserGivesTheFieldsAsWritten) {
    const ProblemDescription d = parseProblemDescription(mutated("mass: 1.0", "mass: -1.0"), "p.yaml");
    EXPECT_FALSE(d.unreadable.has_value());
    EXPECT_EQ(d.object->mass, -1.0);
    EXPECT_FALSE(d.object->centerOfMass.has_value());
    const ObstacleDescription& step = d.environment->at(1);
    EXPECT_EQ(step.name, "step");
    EXPECT_FALSE(step.polygon.has_value());
    EXPECT_EQ(step.box->center, Vector2(5.0, 1.0));
    EXPECT_EQ(step.box->size, Vector2(1.0, 2.0));
    EXPECT_EQ((*d.planner)[0], std::make_pair(std::string("rotation_weight"), std::string("1.0")));

    const ProblemDescription heavy = parseProblemDescription(mutated("mass: 1.0", "mass: heavy"), "p.yaml");
    ASSERT_TRUE(heavy.unreadable.has_value());
    EXPECT_EQ(heavy.unreadable->field, ProblemField::kObject);
    EXPECT_EQ(heavy.unreadable->path, "object.mass");
    EXPECT_EQ(heavy.unreadable->what, "expected a number, got heavy");
    EXPECT_TRUE(heavy.world.has_value());
    EXPECT_FALSE(heavy.environment.has_value());
}

// ---------------------------------------------------------------- reference problems

TEST(ProblemLoader, AllReferenceProblemsLoad) {
    const std::vector<std::string> paths = test::referenceProblemPaths();
    ASSERT_EQ(paths.size(), 7u);
    for (const std::string& path : paths) {
        SCOPED_TRACE(path);
        const Problem p = loadProblem(path);
        EXPECT_EQ(p.sourcePath, path);
        EXPECT_FALSE(p.name.empty());
        EXPECT_GE(p.objectOutline.vertices().size(), 4u);
    }
}

TEST(ProblemLoader, ReferenceProblemOneValues) {
    const Problem p = loadProblem(test::problemPath("01_move_and_pivot_block"));
    EXPECT_EQ(p.name, "move_and_pivot_block");
    EXPECT_EQ(p.worldType, WorldType::kVertical);
    EXPECT_DOUBLE_EQ(p.weight(), 10.0);
    EXPECT_EQ(p.fingerMaxNormalForce, 6.0);
    ASSERT_EQ(p.environment.size(), 1u);
    // The table box (centre (0, -1.5), size 20 x 3) as a polygon.
    EXPECT_EQ(p.environment[0].polygon,
              (Polygon{Vector2(-10.0, -3.0), Vector2(10.0, -3.0), Vector2(10.0, 0.0), Vector2(-10.0, 0.0)}));
    EXPECT_EQ(p.goal.pose.theta, -1.5707963267948966);
}

TEST(ProblemLoader, ReferenceProblemTwoForbiddenSegments) {
    const Problem p = loadProblem(test::problemPath("02_pick_up_blade"));
    ASSERT_EQ(p.forbiddenSegments.size(), 2u);
    EXPECT_EQ(p.forbiddenSegments[1].first, Vector2(-1.0, 0.2));
}

TEST(ProblemLoader, ReferenceProblemFourIgnoresGoalAngle) {
    const Problem p = loadProblem(test::problemPath("04_block_up_cliff"));
    EXPECT_EQ(p.fingerCount, 1);
    EXPECT_EQ(p.fingerRadius, 0.125);
    EXPECT_FALSE(p.goal.tolerance[2].has_value());
}

TEST(ProblemLoader, ReferenceProblemSixTShape) {
    // The T's union has 8 vertices; its centroid: bar area 0.5 at y = 0.25 and stem area 0.25 at
    // y = -0.25, so y = (0.125 - 0.0625) / 0.75 = 1/12.
    const Problem p = loadProblem(test::problemPath("06_inhand_t_shape"));
    EXPECT_EQ(p.objectPieces.size(), 2u);
    EXPECT_EQ(p.objectOutline.vertices().size(), 8u);
    EXPECT_NEAR(p.objectOutline.area(), 0.75, 1e-12);
    EXPECT_TRUE(test::matricesNear(p.centerOfMass, Vector2(0.0, 1.0 / 12.0), 1e-12));
    ASSERT_EQ(p.fingerWorkspaces.size(), 2u);
    EXPECT_EQ(p.fingerWorkspaces[0].max, Vector2(0.0, 1.5));
    EXPECT_EQ(p.initialFingers, (std::vector<Vector2>{Vector2(-0.5, 0.25), Vector2(0.5, 0.25)}));
    EXPECT_EQ(p.muEnvironment, 0.8);
}

TEST(ProblemLoader, ReferenceProblemSevenPlanarSupport) {
    const Problem p = loadProblem(test::problemPath("07_narrow_passage_pushing"));
    EXPECT_EQ(p.worldType, WorldType::kPlanar);
    EXPECT_EQ(p.supportMaxForce, 1.0);
    EXPECT_NEAR(p.supportMaxTorque, 2.236, 1e-3);
    EXPECT_EQ(p.supportMaxTorque / p.supportMaxForce, 2.23606797749979);
    EXPECT_FALSE(p.fingerMaxNormalForce.has_value());
    EXPECT_EQ(p.environment.size(), 6u);
}

// ---------------------------------------------------------------- writer round trip

TEST(ProblemLoader, ReferenceProblemsRoundTripThroughYaml) {
    for (const std::string& path : test::referenceProblemPaths()) {
        SCOPED_TRACE(path);
        const Problem loaded = loadProblem(path);
        const std::string yaml = problemToYaml(loaded);
        const Problem reparsed = parseProblem(yaml, "written.yaml");
        expectProblemsEqual(reparsed, loaded);
        EXPECT_EQ(problemToYaml(reparsed), yaml);
    }
}

TEST(ProblemLoader, BaseAndPlanarProblemsRoundTripThroughYaml) {
    for (const std::string& text :
         {kBase, planar(kPlanarWorld), planar("world:\n  type: planar\n  support: {friction: 0.4}\n")}) {
        const Problem loaded = parseProblem(text, "p.yaml");
        expectProblemsEqual(parseProblem(problemToYaml(loaded), "written.yaml"), loaded);
    }
}

TEST(ProblemLoader, WriterQuotesAwkwardStrings) {
    Problem p = parseProblem(kBase, "p.yaml");
    p.description = "quote \" backslash \\ newline \n tab \t bell \x07 # not a comment: {x}";
    p.environment[0].name = "- [weird]: name";
    p.plannerParameters = {{"key: with colon", "#value"}};
    const Problem q = parseProblem(problemToYaml(p), "written.yaml");
    EXPECT_EQ(q.description, p.description);
    EXPECT_EQ(q.environment[0].name, p.environment[0].name);
    EXPECT_EQ(q.plannerParameters, p.plannerParameters);
    // Strings are written whole: cut like a message at 2000 bytes, they did not read back.
    p.description = std::string(5000, 'x');
    EXPECT_EQ(parseProblem(problemToYaml(p), "written.yaml").description, p.description);
}

TEST(ProblemLoader, WriteProblemFile) {
    const std::string path = test::makeTempDir() + "/saved.yaml";
    const Problem p = parseProblem(kBase, "p.yaml");
    writeProblem(path, p);
    expectProblemsEqual(loadProblem(path), p);
}

// ---------------------------------------------------------------- file-level errors

TEST(ProblemLoader, RejectsMissingFile) {
    const std::string path = test::makeTempDir() + "/absent.yaml";
    CMGP_EXPECT_THROW_WITH(loadProblem(path), path + ": cannot read: No such file or directory");
}

TEST(ProblemLoader, MessagesNameTheLoadedFile) {
    const std::string path = test::writeFile(test::makeTempDir(), "bad.yaml", mutated("mass: 1.0", "mass: 0"));
    CMGP_EXPECT_THROW_WITH(loadProblem(path), path + ": object.mass: must be > 0, got 0");
}

TEST(ProblemLoader, RejectsYamlSyntaxErrorWithLine) {
    // yaml-cpp reports the unclosed list where it gives up: the start of the next entry, line 28.
    expectRejected(mutated("start: [2.0, 1.0, 0.0]", "start: [2.0, 1.0, 0.0"),
                   "line 28, column 5: YAML syntax error: end of sequence flow not found");
    expectRejected(mutated("  count: 2\n", "  count: 2\n - x\n"), "line 17, column 2: YAML syntax error");
}

TEST(ProblemLoader, RejectsEmptyAndNonMapDocuments) {
    expectRejected("", "the file is empty");
    expectRejected("# only a comment\n", "the file is empty");
    expectRejected("- 1\n- 2\n", "expected a cmgp-problem/1 map at the top level, got a list of 2");
    expectRejected(kBase + "---\nname: second\n", "expected one YAML document, found 2");
}

TEST(ProblemLoader, LoadOptionsAreValidated) {
    ProblemLoadOptions options;
    options.maxPenetration = -1.0;
    CMGP_EXPECT_THROW_WITH(parseProblem(kBase, "p.yaml", options), "maxPenetration must be finite and >= 0");
}

// ---------------------------------------------------------------- keys

TEST(ProblemLoader, RejectsUnknownTopLevelKey) {
    expectRejected(kBase + "extra: 1\n", "extra: unknown key (expected one of: format, name, description, world");
}

TEST(ProblemLoader, RejectsUnknownNestedKeys) {
    expectRejected(mutated("  radius: 0.15", "  raduis: 0.15"), "fingers.raduis: unknown key");
    expectRejected(mutated("  type: vertical", "  type: vertical\n  colour: blue"), "world.colour: unknown key");
    expectRejected(mutated("  mass: 1.0", "  mass: 1.0\n  inertia: 2.0"), "object.inertia: unknown key");
    expectRejected(mutated("{name: table, polygon", "{name: table, colour: red, polygon"),
                   "environment[0].colour: unknown key");
    expectRejected(mutated("angle: 0.0}", "angle: 0.0, depth: 1}"), "environment[1].box.depth: unknown key");
    expectRejected(mutated("manipulator: 0.8}", "manipulator: 0.8, support: 0.1}"), "friction.support: unknown key");
    expectRejected(mutated("  tolerance:", "  radius: 1\n  tolerance:"), "goal.radius: unknown key");
    expectRejected(planar("world:\n  type: planar\n  support: {max_force: 1, max_torque: 2, mu: 1}\n"),
                   "world.support.mu: unknown key");
}

TEST(ProblemLoader, RejectsDuplicateKeys) {
    expectRejected(mutated("name: base_problem\n", "name: base_problem\nname: other\n"), "name: duplicate key");
    expectRejected(mutated("  count: 2\n", "  count: 2\n  count: 3\n"), "fingers.count: duplicate key");
}

TEST(ProblemLoader, RejectsMissingRequiredFields) {
    expectRejected(mutated("format: cmgp-problem/1\n", ""), "format: missing required field");
    expectRejected(mutated("name: base_problem\n", ""), "name: missing required field");
    expectRejected(mutated(kVerticalWorld, ""), "world: missing required field");
    expectRejected(mutated("  type: vertical\n", ""), "world.type: missing required field");
    expectRejected(mutated("  mass: 1.0\n", ""), "object.mass: missing required field");
    expectRejected(mutated("friction: {environment: 0.3, manipulator: 0.8}\n", ""), "friction: missing required field");
    expectRejected(mutated("environment: 0.3, ", ""), "friction.environment: missing required field");
    expectRejected(mutated("  count: 2\n", ""), "fingers.count: missing required field");
    expectRejected(mutated("  radius: 0.15\n", ""), "fingers.radius: missing required field");
    expectRejected(mutated("start: [2.0, 1.0, 0.0]\n", ""), "start: missing required field");
    expectRejected(mutated("  tolerance: [0.632, 0.632, 0.0632]\n", ""), "goal.tolerance: missing required field");
    expectRejected(mutated("bounds: [[0.0, 4.0], [0.0, 4.0], [-6.3, 6.3]]\n", ""), "bounds: missing required field");
    expectRejected(mutated("center: [5.0, 1.0], ", ""), "environment[1].box.center: missing required field");
}

// ---------------------------------------------------------------- format, name, types

TEST(ProblemLoader, RejectsWrongFormat) {
    expectRejected(mutated("cmgp-problem/1", "cmgp-problem/2"),
                   "format: expected \"cmgp-problem/1\", got \"cmgp-problem/2\"");
}

TEST(ProblemLoader, RejectsInvalidName) {
    expectRejected(mutated("name: base_problem", "name: Base-Problem"),
                   "name: \"Base-Problem\" is not a valid name (use only a-z, 0-9 and _)");
    expectRejected(mutated("name: base_problem", "name: \"\""), "name: \"\" is not a valid name");
    expectRejected(mutated("name: base_problem", "name: [a]"), "name: expected a string, got a list of 1");
}

TEST(ProblemLoader, RejectsWrongTypes) {
    expectRejected(mutated("mass: 1.0", "mass: heavy"), "object.mass: expected a number, got heavy");
    expectRejected(mutated("mass: 1.0", "mass: \"1.0\""), "object.mass: expected a number, got the string \"1.0\"");
    expectRejected(mutated("mass: 1.0", "mass: [1.0]"), "object.mass: expected a number, got a list of 1");
    expectRejected(mutated("mass: 1.0", "mass:"), "object.mass: expected a number, got null");
    expectRejected(mutated("description: \"a base problem\"", "description: {a: 1}"),
                   "description: expected a string, got a map");
    expectRejected(mutated("friction: {environment: 0.3, manipulator: 0.8}", "friction: [0.3, 0.8]"),
                   "friction: expected a map, got a list of 2");
    expectRejected(
        mutated("  pieces:\n    - [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]\n", "  pieces: {a: 1}\n"),
        "object.pieces: expected a list, got a map");
    expectRejected(mutated("start: [2.0, 1.0, 0.0]", "start: [2.0, 1.0]"),
                   "start: expected [x, y, theta] (3 finite numbers), got a list of 2");
    expectRejected(mutated("start: [2.0, 1.0, 0.0]", "start: 2.0"),
                   "start: expected [x, y, theta] (3 finite numbers), got 2.0");
    expectRejected(mutated("    - [1.0, 0.5]", "    - [1.0, 0.5, 0.0]"),
                   "fingers.initial[1]: expected [x, y] (2 finite numbers), got a list of 3");
}

TEST(ProblemLoader, RejectsNonFiniteNumbers) {
    expectRejected(mutated("start: [2.0, 1.0, 0.0]", "start: [2.0, .inf, 0.0]"),
                   "start[1]: expected a finite number, got .inf");
    expectRejected(mutated("gravity: [0.0, -10.0]", "gravity: [.nan, -10.0]"),
                   "world.gravity[0]: expected a finite number, got .nan");
    expectRejected(mutated("mass: 1.0", "mass: 1e999"), "object.mass: expected a finite number, got 1e999");
    expectRejected(mutated("[[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]",
                           "[[-1.0, -1.0], [-.inf, -1.0], [1.0, 1.0], [-1.0, 1.0]]"),
                   "object.pieces[0][1][0]: expected a finite number, got -.inf");
}

TEST(ProblemLoader, AcceptsYamlNumberSpellings) {
    const Problem p = parseProblem(mutated("radius: 0.15", "radius: +1.5e-1"), "p.yaml");
    EXPECT_EQ(p.fingerRadius, 0.15);
    const Problem q = parseProblem(mutated("mass: 1.0", "mass: 2"), "p.yaml");
    EXPECT_EQ(q.mass, 2.0);
    EXPECT_EQ(parseProblem(mutated("mass: 1.0", "mass: 3."), "p.yaml").mass, 3.0);
    EXPECT_EQ(parseProblem(mutated("mass: 1.0", "mass: .5"), "p.yaml").mass, 0.5);
    EXPECT_EQ(parseProblem(mutated("mass: 1.0", "mass: 2E+1"), "p.yaml").mass, 20.0);
    expectRejected(mutated("mass: 1.0", "mass: 1e"), "object.mass: expected a number, got 1e");
    expectRejected(mutated("mass: 1.0", "mass: true"), "object.mass: expected a number, got true");
    expectRejected(mutated("mass: 1.0", "mass: 0x10"), "object.mass: expected a number, got 0x10");
}

// ---------------------------------------------------------------- polygons

TEST(ProblemLoader, RejectsPolygonWithTooFewVertices) {
    expectRejected(mutated("[[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]", "[[-1.0, -1.0], [1.0, -1.0]]"),
                   "object.pieces[0]: a polygon needs at least 3 vertices, got 2");
}

TEST(ProblemLoader, RejectsClockwisePolygon) {
    expectRejected(mutated("[[-10.0, -3.0], [10.0, -3.0], [10.0, 0.0], [-10.0, 0.0]]",
                           "[[-10.0, -3.0], [-10.0, 0.0], [10.0, 0.0], [10.0, -3.0]]"),
                   "environment[0].polygon: polygon is clockwise; list its vertices counter-clockwise");
}

TEST(ProblemLoader, RejectsNonConvexPolygon) {
    expectRejected(mutated("[[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]",
                           "[[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [0.0, 0.0], [-1.0, 1.0]]"),
                   "object.pieces[0]: polygon is not convex; split a non-convex shape into convex pieces");
}

TEST(ProblemLoader, RejectsZeroAreaPolygon) {
    expectRejected(mutated("[[-10.0, -3.0], [10.0, -3.0], [10.0, 0.0], [-10.0, 0.0]]",
                           "[[-10.0, -3.0], [0.0, -3.0], [10.0, -3.0]]"),
                   "environment[0].polygon: polygon has zero area");
}

TEST(ProblemLoader, RejectsRepeatedVertex) {
    expectRejected(mutated("[[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]",
                           "[[-1.0, -1.0], [1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]"),
                   "object.pieces[0]: vertices 1 and 2 coincide");
}

// ---------------------------------------------------------------- world

TEST(ProblemLoader, RejectsUnknownWorldType) {
    expectRejected(mutated("type: vertical", "type: horizontal"),
                   "world.type: expected \"vertical\" or \"planar\", got \"horizontal\"");
}

TEST(ProblemLoader, VerticalWorldNeedsGravity) {
    expectRejected(mutated("  gravity: [0.0, -10.0]\n", ""), "world.gravity: missing required field");
    expectRejected(mutated("gravity: [0.0, -10.0]", "gravity: [0.0, -10.0, 0.0]"),
                   "world.gravity: expected [g_x, g_y] (2 finite numbers), got a list of 3");
}

TEST(ProblemLoader, VerticalWorldHasNoSupport) {
    expectRejected(mutated("  gravity: [0.0, -10.0]\n", "  gravity: [0.0, -10.0]\n  support: {friction: 0.5}\n"),
                   "world.support: only a planar world has a support");
}

TEST(ProblemLoader, PlanarWorldNeedsSupport) {
    expectRejected(planar("world:\n  type: planar\n"), "world.support: missing required field");
    expectRejected(planar("world:\n  type: planar\n  support: {}\n"),
                   "world.support: expected {max_force, max_torque} or {friction}");
}

TEST(ProblemLoader, PlanarWorldHasNoGravity) {
    expectRejected(planar("world:\n  type: planar\n  gravity: [0, -10]\n  support: {friction: 0.5}\n"),
                   "world.gravity: only a vertical world has gravity");
}

TEST(ProblemLoader, RejectsBothSupportForms) {
    expectRejected(planar("world:\n  type: planar\n  support: {friction: 0.5, max_force: 1.0, max_torque: 1.0}\n"),
                   "world.support: give either friction or max_force and max_torque, not both");
}

TEST(ProblemLoader, RejectsIncompleteOrNonPositiveSupportLimits) {
    expectRejected(planar("world:\n  type: planar\n  support: {max_force: 1.0}\n"),
                   "world.support.max_torque: missing required field");
    expectRejected(planar("world:\n  type: planar\n  support: {max_force: 0, max_torque: 1.0}\n"),
                   "world.support.max_force: must be > 0, got 0");
    expectRejected(planar("world:\n  type: planar\n  support: {max_force: 1.0, max_torque: -2}\n"),
                   "world.support.max_torque: must be > 0, got -2");
    expectRejected(planar("world:\n  type: planar\n  support: {friction: -0.1}\n"),
                   "world.support.friction: must be >= 0, got -0.1");
}

// ---------------------------------------------------------------- object

TEST(ProblemLoader, RejectsEmptyObject) {
    expectRejected(mutated("  pieces:\n    - [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]\n", "  pieces: []\n"),
                   "object.pieces: the object needs at least one piece");
}

TEST(ProblemLoader, RejectsDisconnectedObject) {
    expectRejected(mutated("    - [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]\n",
                           "    - [[-1.0, -1.0], [-0.5, -1.0], [-0.5, 1.0], [-1.0, 1.0]]\n"
                           "    - [[0.5, -1.0], [1.0, -1.0], [1.0, 1.0], [0.5, 1.0]]\n"),
                   "object.pieces: the pieces do not form one connected object (their union has 2 separate parts)");
}

TEST(ProblemLoader, RejectsObjectWithHole) {
    // Four bars framing a 1 x 1 hole in the middle of the 2 x 2 block.
    expectRejected(mutated("    - [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]\n",
                           "    - [[-1.0, -1.0], [1.0, -1.0], [1.0, -0.5], [-1.0, -0.5]]\n"
                           "    - [[-1.0, 0.5], [1.0, 0.5], [1.0, 1.0], [-1.0, 1.0]]\n"
                           "    - [[-1.0, -0.5], [-0.5, -0.5], [-0.5, 0.5], [-1.0, 0.5]]\n"
                           "    - [[0.5, -0.5], [1.0, -0.5], [1.0, 0.5], [0.5, 0.5]]\n"),
                   "object.pieces: the union of the pieces has 1 hole(s)");
}

TEST(ProblemLoader, RejectsNonPositiveMass) {
    expectRejected(mutated("mass: 1.0", "mass: 0"), "object.mass: must be > 0, got 0");
    expectRejected(mutated("mass: 1.0", "mass: -2"), "object.mass: must be > 0, got -2");
}

TEST(ProblemLoader, ExplicitCenterOfMass) {
    const Problem p = parseProblem(mutated("  mass: 1.0\n", "  mass: 1.0\n  center_of_mass: [0.25, -0.5]\n"), "p.yaml");
    EXPECT_EQ(p.centerOfMass, Vector2(0.25, -0.5));
    expectRejected(mutated("  mass: 1.0\n", "  mass: 1.0\n  center_of_mass: 0.25\n"),
                   "object.center_of_mass: expected [x, y] (2 finite numbers), got 0.25");
}

// ---------------------------------------------------------------- environment

TEST(ProblemLoader, RejectsEnvironmentEntryWithBothOrNeitherShape) {
    expectRejected(mutated("{name: step, box:", "{name: step, polygon: [[0, 0], [1, 0], [0, 1]], box:"),
                   "environment[1]: give exactly one of polygon or box");
    expectRejected(mutated("{name: step, box: {center: [5.0, 1.0], size: [1.0, 2.0], angle: 0.0}}", "{name: step}"),
                   "environment[1]: give exactly one of polygon or box");
}

TEST(ProblemLoader, RejectsNonPositiveBoxSize) {
    expectRejected(mutated("size: [1.0, 2.0]", "size: [1.0, 0.0]"), "environment[1].box.size: both sides must be > 0");
}

TEST(ProblemLoader, RejectsMalformedEnvironment) {
    expectRejected(mutated("{name: table,", "{name: [table],"), "environment[0].name: expected a string");
    expectRejected(mutated("angle: 0.0}", "angle: flat}"), "environment[1].box.angle: expected a number, got flat");
}

// ---------------------------------------------------------------- friction and fingers

TEST(ProblemLoader, RejectsNegativeFriction) {
    expectRejected(mutated("environment: 0.3", "environment: -0.3"), "friction.environment: must be >= 0, got -0.3");
    expectRejected(mutated("manipulator: 0.8", "manipulator: -1"), "friction.manipulator: must be >= 0, got -1");
}

TEST(ProblemLoader, RejectsBadFingerCount) {
    expectRejected(mutated("count: 2", "count: 0"), "fingers.count: must be >= 1, got 0");
    expectRejected(mutated("count: 2", "count: 2.5"), "fingers.count: expected an integer, got 2.5");
    expectRejected(mutated("count: 2", "count: two"), "fingers.count: expected an integer, got two");
    expectRejected(mutated("count: 2", "count: 99999999999"), "fingers.count: expected an integer, got 99999999999");
}

TEST(ProblemLoader, RejectsNegativeRadius) {
    expectRejected(mutated("radius: 0.15", "radius: -0.1"), "fingers.radius: must be >= 0, got -0.1");
    EXPECT_EQ(parseProblem(mutated("radius: 0.15", "radius: 0"), "p.yaml").fingerRadius, 0.0);
}

TEST(ProblemLoader, RejectsNonPositiveMaxNormalForce) {
    expectRejected(mutated("max_normal_force: 6.0", "max_normal_force: 0"),
                   "fingers.max_normal_force: must be > 0, got 0");
}

TEST(ProblemLoader, RejectsForbiddenSegmentOffTheOutline) {
    expectRejected(mutated("[[1.0, -0.2], [1.0, 0.2]]", "[[1.1, -0.2], [1.1, 0.2]]"),
                   "fingers.forbidden_segments[0]: the segment does not lie on the object outline (within 1e-06 m)");
    // Both ends on the outline, but the segment cuts through the object.
    expectRejected(mutated("[[1.0, -0.2], [1.0, 0.2]]", "[[-1.0, -1.0], [1.0, 1.0]]"),
                   "fingers.forbidden_segments[0]: the segment does not lie on the object outline");
    expectRejected(mutated("[[1.0, -0.2], [1.0, 0.2]]", "[[1.0, -0.2]]"),
                   "fingers.forbidden_segments[0]: expected [[x, y], [x, y]] (a segment), got a list of 1");
}

TEST(ProblemLoader, ForbiddenSegmentAcrossTheArcOriginIsAccepted) {
    // Vertex 0 of the outline is the lower left corner; this segment runs through it.
    const Problem p = parseProblem(mutated("[[1.0, -0.2], [1.0, 0.2]]", "[[-1.0, -0.5], [-1.0, -1.0]]"), "p.yaml");
    EXPECT_EQ(p.forbiddenSegments.size(), 1u);
}

TEST(ProblemLoader, RejectsWrongNumberOfWorkspaces) {
    expectRejected(mutated("    - [[-3.0, -3.0], [3.0, 3.0]]\n", ""),
                   "fingers.workspaces: expected 2 boxes (one per finger), got 1");
}

TEST(ProblemLoader, RejectsEmptyWorkspace) {
    expectRejected(mutated("[[-3.0, -3.0], [3.0, 3.0]]", "[[-3.0, 3.0], [3.0, 3.0]]"),
                   "fingers.workspaces[1]: expected min < max in x and y, got [[-3, 3], [3, 3]]");
}

TEST(ProblemLoader, RejectsWrongNumberOfInitialFingers) {
    expectRejected(mutated("    - [1.0, 0.5]\n", ""), "fingers.initial: expected 2 points (one per finger), got 1");
    expectRejected(mutated("    - [1.0, 0.5]\n", "    - [1.0, 0.5]\n    - [1.0, 0.6]\n"),
                   "fingers.initial: expected 2 points (one per finger), got 3");
}

TEST(ProblemLoader, RejectsInitialFingerOffTheOutline) {
    expectRejected(
        mutated("[1.0, 0.5]", "[0.5, 0.5]"),
        "fingers.initial[1]: the point is 0.5 m from the object outline (it must lie on it, within 1e-06 m)");
    // Within 1e-6 of the outline is on it.
    EXPECT_NO_THROW(parseProblem(mutated("[1.0, 0.5]", "[1.0000005, 0.5]"), "p.yaml"));
}

// ---------------------------------------------------------------- start, goal, bounds

TEST(ProblemLoader, RejectsStartOutsideBounds) {
    expectRejected(mutated("start: [2.0, 1.0, 0.0]", "start: [2.0, 1.0, 7.0]"),
                   "start: theta = 7 lies outside bounds[2] = [-6.3, 6.3]");
    expectRejected(mutated("bounds: [[0.0, 4.0]", "bounds: [[2.5, 4.0]"),
                   "start: x = 2 lies outside bounds[0] = [2.5, 4]");
}

TEST(ProblemLoader, RejectsPenetratingStart) {
    // The block's bottom edge at y = 0.5 - 1 = -0.5: 0.5 m into the table.
    expectRejected(
        mutated("start: [2.0, 1.0, 0.0]", "start: [2.0, 0.5, 0.0]"),
        "start: the object penetrates the environment by 0.5 m at the start pose (at most 0.001 m is allowed)");
}

// The start is checked against the obstacles near it only; far ones (here 1000, listed first)
// neither hide a penetration nor count as one.
TEST(ProblemLoader, StartPenetrationIsFoundAmongManyFarObstacles) {
    std::string far;
    for (int i = 0; i < 1000; ++i) {
        far += "  - {box: {center: [" + std::to_string(100 + 2 * (i % 100)) + ", " + std::to_string(100 + 2 * (i / 100)) +
               "], size: [1, 1]}}\n";
    }
    const std::string crowded = mutated("environment:\n", "environment:\n" + far);
    EXPECT_EQ(parseProblem(crowded, "p.yaml").environment.size(), 1002u);
    expectRejected(replaced(crowded, "start: [2.0, 1.0, 0.0]", "start: [4.0, 1.0, 0.0]"),
                   "start: the object penetrates the environment by 0.5 m at the start pose");
}

TEST(ProblemLoader, RejectsNonPositiveToleranceRadius) {
    expectRejected(mutated("[0.632, 0.632, 0.0632]", "[0.632, 0.632, 0]"),
                   "goal.tolerance[2]: a radius must be > 0 (or null to ignore the axis), got 0");
    expectRejected(mutated("[0.632, 0.632, 0.0632]", "[0.632, 0.632]"),
                   "goal.tolerance: expected [r_x, r_y, r_theta] (3 radii, each > 0 or null), got a list of 2");
    expectRejected(mutated("[0.632, 0.632, 0.0632]", "[0.632, big, 1]"),
                   "goal.tolerance[1]: expected a number, got big");
}

TEST(ProblemLoader, RejectsMalformedGoalPose) {
    expectRejected(mutated("pose: [2.0, 1.0, -1.5707963267948966]", "pose: [2.0, 1.0]"),
                   "goal.pose: expected [x, y, theta] (3 finite numbers)");
}

TEST(ProblemLoader, RejectsBadBounds) {
    expectRejected(mutated("[[0.0, 4.0], [0.0, 4.0], [-6.3, 6.3]]", "[[0.0, 4.0], [4.0, 0.0], [-6.3, 6.3]]"),
                   "bounds[1]: expected min < max, got [4, 0]");
    expectRejected(mutated("[[0.0, 4.0], [0.0, 4.0], [-6.3, 6.3]]", "[[0.0, 4.0], [0.0, 4.0], [1.0, 1.0]]"),
                   "bounds[2]: expected min < max, got [1, 1]");
    expectRejected(mutated("[[0.0, 4.0], [0.0, 4.0], [-6.3, 6.3]]", "[[0.0, 4.0], [0.0, 4.0]]"),
                   "bounds: expected [[xmin, xmax], [ymin, ymax], [thetamin, thetamax]], got a list of 2");
    expectRejected(mutated("[[0.0, 4.0], [0.0, 4.0], [-6.3, 6.3]]", "[[0.0, 4.0], [0.0, 4.0, 5.0], [-6.3, 6.3]]"),
                   "bounds[1]: expected [min, max] (2 finite numbers), got a list of 3");
}

// ---------------------------------------------------------------- planner block

TEST(ProblemLoader, RejectsNonScalarPlannerValues) {
    expectRejected(mutated("goal_bias: \"0.25\"", "goal_bias: [0.25]"),
                   "planner.goal_bias: expected a single value (a number or a word), got a list of 1");
    expectRejected(mutated("goal_bias: \"0.25\"", "goal_bias:"), "planner.goal_bias: expected a single value");
    expectRejected(mutated("planner:\n  rotation_weight: 1.0\n  goal_bias: \"0.25\"\n", "planner: [1]\n"),
                   "planner: expected a map, got a list of 1");
}

// ---------------------------------------------------------------- scaling

// kBase with `count` more obstacles: 0.1 m boxes, each turned a little more, in rows of 50 spaced
// 0.4 m apart above the bounds (y >= 5), so they stay apart from each other and from the block.
std::string withSmallBoxes(int count) {
    std::string boxes;
    for (int k = 0; k < count; ++k) {
        boxes += "  - {box: {center: [" + std::to_string(-10.0 + 0.4 * (k % 50)) + ", " +
                 std::to_string(5.0 + 0.4 * (k / 50)) + "], size: [0.1, 0.1], angle: " + std::to_string(0.01 * k) +
                 "}}\n";
    }
    return replaced(kBase, "friction: {environment", boxes + "friction: {environment");
}

// Numbers at the edges of the ranges of ProblemLoader.h load, and the geometry at the edge of the
// coordinate range still has its contacts (a table 1e16 wide once had none: rounding).
TEST(ProblemLoader, NumbersAtTheEdgesOfTheirRangesLoad) {
    std::string text = mutated("{name: table, polygon: [[-10.0, -3.0], [10.0, -3.0], [10.0, 0.0], [-10.0, 0.0]]}",
                               "{name: table, box: {center: [0.0, -1.5], size: [2.0e6, 3.0], angle: 0.0}}");
    text = replaced(text, "mass: 1.0", "mass: 1e11");
    text = replaced(text, "max_normal_force: 6.0", "max_normal_force: 1e12");
    text = replaced(text, "bounds: [[0.0, 4.0]", "bounds: [[-1e6, 1e6]");
    const Problem p = parseProblem(text, "p.yaml");
    EXPECT_DOUBLE_EQ(p.weight(), 1e12);
    const Polygon& table = p.environment[0].polygon;
    EXPECT_EQ(table[0], Vector2(-kMaxProblemCoordinate, -3.0));
    EXPECT_EQ(table[2], Vector2(kMaxProblemCoordinate, 0.0));
    const ContactDetector detector(p.objectPieces, {table, p.environment[1].polygon});
    EXPECT_EQ(detector.contacts(p.start).size(), 2u);

    const std::string tiny = replaced(kBase, "{center: [5.0, 1.0], size: [1.0, 2.0]", "{center: [5.0, 1.0], size: [1e-6, 2.0]");
    EXPECT_NO_THROW(parseProblem(tiny, "p.yaml"));
    const std::string problem01 = test::readFile(test::problemPath("01_move_and_pivot_block"));
    EXPECT_EQ(parseProblem(replaced(problem01, "count: 2", "count: 100"), "p.yaml").fingerCount, kMaxFingerCount);
}

TEST(ProblemLoader, RejectsNumbersOutsideTheirRanges) {
    expectRejected(mutated("size: [1.0, 2.0]", "size: [2.1e6, 2.0]"),
                   "environment[1].box.size[0]: out of range: expected a number in [1e-06, 2e+06]");
    expectRejected(mutated("size: [1.0, 2.0]", "size: [1.0, 1e-7]"),
                   "environment[1].box.size[1]: out of range: expected a number in [1e-06, 2e+06]");
    expectRejected(mutated("center: [5.0, 1.0]", "center: [5.0, 1.1e6]"), "environment[1].box.center[1]: out of range");
    expectRejected(mutated("center: [5.0, 1.0], size: [1.0, 2.0]", "center: [9.9e5, 1.0], size: [1e5, 2.0]"),
                   "environment[1].box: vertex 1 = [1.04e+06, 0] lies outside [-1e+06, 1e+06]");
    expectRejected(mutated("[10.0, -3.0], [10.0, 0.0]", "[2e6, -3.0], [10.0, 0.0]"),
                   "environment[0].polygon[1][0]: out of range: expected a number in [-1e+06, 1e+06]");
    expectRejected(mutated("- {name: step, box: {center: [5.0, 1.0], size: [1.0, 2.0], angle: 0.0}}",
                           "- {name: step, polygon: [[5.0, 1.0], [5.0000005, 1.0], [5.0, 1.0000005]]}"),
                   "environment[1].polygon: the polygon is 7.07107e-07 m across, smaller than 1e-06 m");
    expectRejected(mutated("angle: 0.0", "angle: 1e7"), "environment[1].box.angle: out of range");
    expectRejected(mutated("mass: 1.0", "mass: 1e13"), "object.mass: out of range: expected a number in [1e-12, 1e+12]");
    expectRejected(mutated("mass: 1.0", "mass: 1e-13"), "object.mass: out of range");
    expectRejected(mutated("mass: 1.0", "mass: 1e12"),
                   "world.gravity: the weight m |g| = 1e+13 N is outside [1e-12, 1e+12] (the force scale of the planner)");
    expectRejected(mutated("gravity: [0.0, -10.0]", "gravity: [0.0, -1e13]"), "world.gravity[1]: out of range");
    expectRejected(mutated("max_normal_force: 6.0", "max_normal_force: 1e13"), "fingers.max_normal_force: out of range");
    expectRejected(mutated("radius: 0.15", "radius: 2e6"), "fingers.radius: out of range");
    expectRejected(mutated("environment: 0.3", "environment: 1e13"), "friction.environment: out of range");
    expectRejected(mutated("start: [2.0, 1.0, 0.0]", "start: [2.0, 1.0, 1e7]"), "start[2]: out of range");
    expectRejected(mutated("pose: [2.0, 1.0, -1.5707963267948966]", "pose: [-2e6, 1.0, 0.0]"), "goal.pose[0]: out of range");
    expectRejected(mutated("tolerance: [0.632, 0.632, 0.0632]", "tolerance: [1e-13, 0.632, 0.0632]"),
                   "goal.tolerance[0]: out of range");
    expectRejected(mutated("[[0.0, 4.0], [0.0, 4.0]", "[[0.0, 4.0], [0.0, 1e300]"), "bounds[1][1]: out of range");
    expectRejected(mutated("[[-4.0, -4.0], [4.0, 4.0]]", "[[-4.0, -4.0], [4.0, 4e6]]"), "fingers.workspaces[0][1][1]: out of range");
    expectRejected(mutated("  mass: 1.0\n", "  mass: 1.0\n  center_of_mass: [0.25, 3e6]\n"),
                   "object.center_of_mass[1]: out of range");
    expectRejected(planar("world:\n  type: planar\n  support: {max_force: 1e13, max_torque: 2.5}\n"),
                   "world.support.max_force: out of range");
    expectRejected(planar("world:\n  type: planar\n  support: {max_force: 1.0, max_torque: 1e-13}\n"),
                   "world.support.max_torque: out of range");
    expectRejected(planar("world:\n  type: planar\n  support: {friction: 1e-14}\n"),
                   "world.support.friction: the support's f_max = mu m g = 9.81e-14 N is outside [1e-12, 1e+12]");
}

TEST(ProblemLoader, RejectsMoreFingersThanTheProgramHolds) {
    expectRejected(mutated("count: 2", "count: 101"), "fingers.count: at most 100 fingers, got 101");
    expectRejected(mutated("count: 2", "count: 1000000000"), "fingers.count: at most 100 fingers, got 1000000000");
    expectRejected(mutated("count: 2", "count: 99999999999"), "fingers.count: expected an integer, got 99999999999");
}

// The environment list is read while it is parsed (its entries are not kept as a tree), unless it
// carries an anchor; both ways give the same obstacles, and the same first error, in field order.
TEST(ProblemLoader, StreamedAndKeptEnvironmentsAgree) {
    const std::string anchored = mutated("environment:\n", "environment: &all\n");
    const Problem streamed = parseProblem(kBase, "p.yaml");
    const Problem kept = parseProblem(anchored, "p.yaml");
    ASSERT_EQ(streamed.environment.size(), 2u);
    ASSERT_EQ(kept.environment.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(streamed.environment[i].name, kept.environment[i].name);
        EXPECT_EQ(streamed.environment[i].polygon, kept.environment[i].polygon);
    }
    const std::string badEntry = "{name: step, box: {center: [5.0, 1.0], size: [1.0, 2.0], angle: 0.0}}";
    const std::string unknownKey = "{name: step, box: {center: [5.0, 1.0], size: [1.0, 2.0], angle: 0.0}, colour: red}";
    expectRejected(mutated(badEntry, unknownKey), "environment[1].colour: unknown key");
    expectRejected(replaced(anchored, badEntry, unknownKey), "environment[1].colour: unknown key");
    // An earlier field's error comes first, as if the environment had been read in its turn.
    expectRejected(replaced(mutated(badEntry, unknownKey), "format: cmgp-problem/1", "format: cmgp-problem/2"),
                   "format: expected \"cmgp-problem/1\"");
    expectRejected(mutated("friction: {", "environment: []\nfriction: {"), "environment: duplicate key");
}

TEST(ProblemLoader, ThousandsOfSeparateObstaclesStaySeparate) {
    // The near-linear load (its time is measured by scripts/load-scaling.sh) must not merge or drop
    // obstacles that do not touch: every box is an environment outline of its own.
    constexpr int kObstacles = 4000;
    const std::size_t base = parseProblem(kBase, "p.yaml").environment.size();
    const Problem problem = parseProblem(withSmallBoxes(kObstacles), "p.yaml");
    EXPECT_EQ(problem.environment.size(), base + kObstacles);
}

}  // namespace
}  // namespace cmgp
