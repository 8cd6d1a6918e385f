// validateProblem() on descriptions made in code, no YAML involved: the derived fields of a worked
// example, the field path of a broken rule, and the turn in which a field the parser could not
// read is reported.

#include "cmgp/checker/ProblemValidation.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "cmgp/common/Exception.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {

// An L of the squares [0, 2] x [0, 1] and [0, 1] x [1, 2] on a table (support friction 0.5, mass
// 2 kg, no centre of mass given) with a 2 x 1 box obstacle centred at (5, 1), angle left out.
ProblemDescription lOnATable() {
    ProblemDescription d;
    d.format = kProblemFormat;
    d.name = "l_on_a_table";
    d.world = WorldDescription{"planar", std::nullopt, SupportDescription{std::nullopt, std::nullopt, 0.5}};
    d.object = ObjectDescription{std::vector<Polygon>{{{0.0, 0.0}, {2.0, 0.0}, {2.0, 1.0}, {0.0, 1.0}},
                                                      {{0.0, 1.0}, {1.0, 1.0}, {1.0, 2.0}, {0.0, 2.0}}},
                                 2.0, std::nullopt};
    d.environment = std::vector<ObstacleDescription>{
        {"shelf", std::nullopt, BoxDescription{Vector2(5.0, 1.0), Vector2(2.0, 1.0), std::nullopt}}};
    d.friction = FrictionDescription{0.3, 0.8};
    d.fingers = FingersDescription{1, 0.1, std::nullopt, std::nullopt, std::nullopt, std::nullopt};
    d.start = Pose2(0.0, 0.0, 0.0);
    d.goal = GoalDescription{Pose2(2.0, 0.0, 0.0), std::array<std::optional<double>, 3>{0.1, 0.1, std::nullopt}};
    d.bounds = std::array<std::pair<double, double>, 3>{{{-1.0, 7.0}, {-1.0, 3.0}, {-3.2, 3.2}}};
    d.planner = std::vector<std::pair<std::string, std::string>>{{"goal_bias", "0.3"}};
    return d;
}

TEST(ProblemValidation, DerivesTheFieldsOfADescription) {
    const Problem p = validateProblem(lOnATable(), "worked example");
    EXPECT_EQ(p.sourcePath, "worked example");
    EXPECT_EQ(p.worldType, WorldType::kPlanar);
    // The union of the two squares: one L of 6 vertices and area 3, whose area centroid
    // (2 (1, 0.5) + (0.5, 1.5)) / 3 = (5/6, 5/6) is the centre of mass.
    EXPECT_EQ(p.objectOutline.vertices().size(), 6u);
    EXPECT_NEAR(p.objectOutline.area(), 3.0, 1e-12);
    EXPECT_EQ(p.centerOfMass, p.objectOutline.centroid());
    EXPECT_TRUE(test::matricesNear(p.centerOfMass, Vector2(5.0 / 6.0, 5.0 / 6.0), 1e-12));
    // Uniform pressure: f_max = mu m g = 0.5 * 2 * 9.81, m_max = f_max c, c the mean distance of the
    // area from the centre of mass.
    EXPECT_EQ(p.supportMaxForce, 9.81);
    EXPECT_EQ(p.supportMaxTorque, 9.81 * p.objectOutline.meanDistanceFrom(p.centerOfMass));
    // The box as its corners, counter-clockwise from the lower left: (5, 1) -+ (1, 0.5).
    ASSERT_EQ(p.environment.size(), 1u);
    EXPECT_EQ(p.environment[0].name, "shelf");
    EXPECT_EQ(p.environment[0].polygon, (Polygon{{4.0, 0.5}, {6.0, 0.5}, {6.0, 1.5}, {4.0, 1.5}}));
    EXPECT_FALSE(p.fingerMaxNormalForce.has_value());
    EXPECT_TRUE(p.initialFingers.empty());
    EXPECT_EQ(p.goal.tolerance[1], 0.1);
    EXPECT_FALSE(p.goal.tolerance[2].has_value());
    EXPECT_EQ(p.plannerParameters, (std::vector<std::pair<std::string, std::string>>{{"goal_bias", "0.3"}}));
}

TEST(ProblemValidation, NamesTheFieldOfABrokenRule) {
    ProblemDescription clockwise = lOnATable();
    clockwise.environment->push_back({"cw", Polygon{{0.0, 5.0}, {0.0, 6.0}, {1.0, 6.0}, {1.0, 5.0}}, std::nullopt});
    CMGP_EXPECT_THROW_WITH(validateProblem(clockwise, "d"),
                           "d: environment[1].polygon: polygon is clockwise; list its vertices counter-clockwise");

    ProblemDescription bothShapes = lOnATable();
    (*bothShapes.environment)[0].polygon = Polygon{{4.0, 0.5}, {6.0, 0.5}, {6.0, 1.5}};
    CMGP_EXPECT_THROW_WITH(validateProblem(bothShapes, "d"), "d: environment[0]: give exactly one of polygon or box");

    ProblemDescription noMass = lOnATable();
    noMass.object->mass = std::nullopt;
    CMGP_EXPECT_THROW_WITH(validateProblem(noMass, "d"), "d: object.mass: missing required field");

    ProblemDescription nanSide = lOnATable();
    (*nanSide.environment)[0].box->size = Vector2(2.0, std::numeric_limits<double>::quiet_NaN());
    CMGP_EXPECT_THROW_WITH(validateProblem(nanSide, "d"),
                           "d: environment[0].box.size[1]: expected a finite number, got .nan");

    ProblemDescription tooManyFingers = lOnATable();
    tooManyFingers.fingers->count = kMaxFingerCount + 1;
    CMGP_EXPECT_THROW_WITH(validateProblem(tooManyFingers, "d"), "d: fingers.count: at most 100 fingers, got 101");
}

// The parser's error for a field comes in that field's turn: after the rules of the fields before
// it, before those of the fields after it.
TEST(ProblemValidation, ReportsAnUnreadableFieldInItsTurn) {
    ProblemDescription d = lOnATable();
    d.unreadable = UnreadableField{ProblemField::kEnvironment, "environment[1].colour", "unknown key"};
    CMGP_EXPECT_THROW_WITH(validateProblem(d, "d"), "d: environment[1].colour: unknown key");

    d.object->mass = 0.0;
    CMGP_EXPECT_THROW_WITH(validateProblem(d, "d"), "d: object.mass: must be > 0, got 0");

    d.object->mass = 2.0;
    d.start = Pose2(9.0, 0.0, 0.0);
    CMGP_EXPECT_THROW_WITH(validateProblem(d, "d"), "d: environment[1].colour: unknown key");
}

}  // namespace
}  // namespace cmgp
